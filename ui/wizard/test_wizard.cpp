#include "wizard/test_wizard.h"

#include <QMessageBox>

#include "wizard/conditions_page.h"
#include "wizard/linearity_page.h"
#include "wizard/program_page.h"
#include "wizard/protocol_page.h"
#include "wizard/recording_page.h"
#include "wizard/results_page.h"
#include "wizard/session_store.h"
#include "wizard/setup_page.h"

namespace rb::ui {

TestWizard::TestWizard(const LabSettings& lab, const QString& sessionFolder, QWidget* parent)
    : QWizard(parent),
      context_(std::make_unique<TestContext>()),
      store_(std::make_unique<SessionStore>()) {
  setObjectName("testWizard");
  setWindowTitle(tr("New test"));
  setWizardStyle(QWizard::ModernStyle);
  setOption(QWizard::NoBackButtonOnLastPage);
  setOption(QWizard::HaveHelpButton, false);
  setMinimumSize(1200, 780);
  context_->metadata.lab.name = lab.name;
  context_->metadata.lab.address = lab.address;
  errorHandler_ = [this](const QString& title, const QString& message) {
    QMessageBox::warning(this, title, message);
  };
  setup_ = add(Setup, new SetupPage(*context_, *store_));
  setup_->setSessionFolder(sessionFolder);
  conditions_ = add(Conditions, new ConditionsPage(*context_));
  program_ = add(Program, new ProgramPage(*context_, *store_));
  linearity_ = add(Linearity, new LinearityPage(*context_, *store_));
  recording_ = add(Recording, new RecordingPage(*context_, *store_));
  results_ = add(Results, new ResultsPage(*context_));
  protocol_ = add(Protocol, new ProtocolPage(*context_, lab));
  connect(protocol_, &ProtocolPage::sessionSaved, this, &TestWizard::sessionSaved);
}

TestWizard::~TestWizard() {
  // The pages hold the context and the store, so they go first: a running recording is aborted
  // and its run closed in the file while the store's thread still runs.
  for (int id : pageIds()) {
    QWizardPage* p = page(id);
    removePage(id);
    delete p;
  }
}

template <typename Page>
Page* TestWizard::add(PageId id, Page* page) {
  setPage(id, page);
  connect(page, &WizardPage::failed, this, [this](const QString& title, const QString& message) {
    if (errorHandler_) errorHandler_(title, message);
  });
  return page;
}

void TestWizard::prefillDemo(const QString& fieldRecord) {
  setup_->prefillDemo();
  if (!fieldRecord.isEmpty()) conditions_->setFieldRecord(fieldRecord, "roll_deg");
}

void TestWizard::reject() {
  if (recording_->running()) {
    const auto answer = QMessageBox::question(
        this, tr("Recording"),
        tr("A recording is running. Abort it? The session keeps what was recorded."));
    if (answer != QMessageBox::Yes) return;
    recording_->abort();
  }
  QWizard::reject();
}

}  // namespace rb::ui
