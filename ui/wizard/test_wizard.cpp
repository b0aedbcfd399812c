#include "wizard/test_wizard.h"

#include <QAbstractButton>
#include <QEvent>
#include <QMessageBox>
#include <QShortcut>
#include <QTimer>

#include "common/retranslate.h"
#include "recorder/test_lifecycle.h"
#include "wizard/conditions_page.h"
#include "wizard/imo_profile_page.h"
#include "wizard/linearity_page.h"
#include "wizard/program_page.h"
#include "wizard/protocol_page.h"
#include "wizard/recording_page.h"
#include "wizard/rest_page.h"
#include "wizard/results_page.h"
#include "wizard/setup_page.h"

namespace rb::ui {

TestWizard::TestWizard(hw::TestLifecycle& test, const LabSettings& lab,
                       const QString& sessionFolder, QWidget* parent)
    : QWizard(parent), context_(std::make_unique<TestContext>()), test_(test) {
  setObjectName("testWizard");
  retranslate(this, [this] { setWindowTitle(tr("New test")); });
  setWizardStyle(QWizard::ModernStyle);
  setOption(QWizard::NoBackButtonOnLastPage);
  setOption(QWizard::HaveHelpButton, false);
  // Opens at 1200 x 780 where the screen has room, but fits a 1024 x 700 one (issue 13): a
  // fixed minimum of 1200 x 780 put the buttons off such a screen.
  resize(1200, 780);
  context_->metadata.lab.name = lab.name;
  context_->metadata.lab.address = lab.address;
  errorHandler_ = [this](const QString& title, const QString& message) {
    QMessageBox::warning(this, title, message);
  };
  question_ = [this](const QString& title, const QString& text) {
    return QMessageBox::question(this, title, text) == QMessageBox::Yes;
  };
  setup_ = add(Setup, new SetupPage(*context_, test_));
  setup_->setSessionFolder(sessionFolder);
  conditions_ = add(Conditions, new ConditionsPage(*context_, test_));
  program_ = add(Program, new ProgramPage(*context_, test_));
  rest_ = add(Rest, new RestPage(*context_, test_));
  linearity_ = add(Linearity, new LinearityPage(*context_, test_));
  recording_ = add(Recording, new RecordingPage(*context_, test_));
  results_ = add(Results, new ResultsPage(*context_));
  protocol_ = add(Protocol, new ProtocolPage(*context_, lab));
  imoProfile_ = add(ImoProfile, new ImoProfilePage(*context_, test_));
  connect(protocol_, &ProtocolPage::sessionSaved, this, &TestWizard::sessionSaved);
  // Back goes through requestBack (QWizard connects the button to back() itself).
  disconnect(button(BackButton), SIGNAL(clicked()), this, SLOT(back()));
  connect(button(BackButton), &QAbstractButton::clicked, this, &TestWizard::requestBack);
  auto* backKey = new QShortcut(QKeySequence(Qt::ALT | Qt::Key_Left), this);
  connect(backKey, &QShortcut::activated, this, &TestWizard::requestBack);
  connect(&test_, &hw::TestLifecycle::liveChanged, this, &TestWizard::updateBackButton);
  connect(this, &QWizard::currentIdChanged, this, &TestWizard::updateBackButton);
  connect(&test_, &hw::TestLifecycle::runFinished, this, &TestWizard::onRunFinished,
          Qt::QueuedConnection);  // after the pages have seen the run's end
  connect(&test_, &hw::TestLifecycle::fault, this, [this](const QString& reason) {
    if (errorHandler_) errorHandler_(tr("Test stopped"), reason);
  });
}

TestWizard::~TestWizard() {
  // The pages hold the context, so they go first; the run and the session belong to the owner.
  for (int id : pageIds()) {
    QWizardPage* p = page(id);
    removePage(id);
    delete p;
  }
  if (test_.runLive()) test_.stopRun(tr("the test's window was closed"));
  test_.session().close();
}

template <typename Page>
Page* TestWizard::add(PageId id, Page* page) {
  setPage(id, page);
  connect(page, &WizardPage::failed, this, [this](const QString& title, const QString& message) {
    if (errorHandler_) errorHandler_(title, message);
  });
  // QWizard re-enables Back whenever a page's completeness changes.
  connect(page, &QWizardPage::completeChanged, this, &TestWizard::updateBackButton,
          Qt::QueuedConnection);
  return page;
}

void TestWizard::prefillDemo(const QString& fieldRecord) {
  setup_->prefillDemo();
  if (!fieldRecord.isEmpty()) conditions_->setFieldRecord(fieldRecord, "roll_deg");
}

int TestWizard::nextId() const {
  switch (currentId()) {
    case Conditions:
      return context_->imo ? ImoProfile : Program;
    case ImoProfile:
      return Recording;
    case Protocol:
      return -1;  // the last page (the profile page's id comes after it)
    default:
      return QWizard::nextId();
  }
}

bool TestWizard::runLive() const {
  return test_.runLive();
}

void TestWizard::updateBackButton() {
  if (runLive()) button(BackButton)->setEnabled(false);
}

QString TestWizard::stopQuestion(StopFor purpose) {
  const QString after =
      tr("The stand ramps down under control and the session keeps what was recorded.");
  switch (purpose) {
    case StopFor::Back:
      return tr("A run of the stand is live. Stop it and go back? %1").arg(after);
    case StopFor::Cancel:
      return tr("A run of the stand is live. Stop it and cancel the test? %1").arg(after);
    case StopFor::Close:
      break;
  }
  return tr("A run of the stand is live. Stop it and close RollBench? %1").arg(after);
}

// The reason recorded in the session (in the interface language, as the operator saw it).
QString TestWizard::stopReason(StopFor purpose) {
  switch (purpose) {
    case StopFor::Back:
      return tr("stopped by the operator (go back)");
    case StopFor::Cancel:
      return tr("stopped by the operator (cancel the test)");
    case StopFor::Close:
      break;
  }
  return tr("stopped by the operator (close RollBench)");
}

bool TestWizard::stopRunThen(StopFor purpose, std::function<void()> then) {
  if (!runLive()) {
    then();
    return true;
  }
  if (!question_ || !question_(tr("Stop the run"), stopQuestion(purpose))) return false;
  afterStop_ = std::move(then);
  const QString reason = stopReason(purpose);
  // Each page stops its own run (the linearity grid and the trial loop drop what follows).
  if (linearity_->running())
    linearity_->abort(reason);
  else if (rest_->running())
    rest_->abort(reason);
  else if (program_->trialRunning())
    program_->abortTrial(reason);
  else if (recording_->running())
    recording_->abort(reason);
  else
    test_.stopRun(reason);
  return true;
}

void TestWizard::onRunFinished() {
  if (!afterStop_ || runLive()) return;
  auto then = std::move(afterStop_);
  afterStop_ = nullptr;
  then();
}

void TestWizard::requestBack() {
  if (afterStop_) return;  // already stopping
  stopRunThen(StopFor::Back, [this] { back(); });
}

void TestWizard::reject() {
  if (afterStop_) return;  // already stopping: closes when the stand has stopped
  stopRunThen(StopFor::Cancel, [this] {
    test_.session().close();
    QWizard::reject();
  });
}

}  // namespace rb::ui
