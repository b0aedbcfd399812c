// One verdict everywhere (issue 13, defect 2 and the banner): a session whose linearity stage
// failed is FAIL on the results page and in the session browser, as the protocol states it
// ("DOES NOT CONFORM"), never "Within the specified limit"; with the stage passed the same data
// is PASS. Both come from session::decideVerdict.
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "browser/session_browser.h"
#include "browser/session_view.h"
#include "sample_sessions.h"
#include "session/session_review.h"
#include "ui_test_support.h"
#include "wizard/results_page.h"

using namespace rb;

namespace {

struct Fixture {
  QString path;
  qint64 dynamicRun = 0;
};

// The sample session (the sensor is the stand plus white noise of σ = 0.1°, T = 0.5°) with a
// stage-1 table that passed or failed.
Fixture makeSession(const QString& path, bool linearityPass) {
  test::SampleSession sample;
  sample.serial = linearityPass ? "LIN-PASS" : "LIN-FAIL";
  test::writeSampleSession(path, sample);
  test::addLinearityTable(path, linearityPass);
  return {path, session::SessionReader(path).lastRun(session::RunKind::Dynamic)->id};
}

}  // namespace

class TestVerdictBanner : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void resultsPageShowsTheSessionVerdict_data();
  void resultsPageShowsTheSessionVerdict();
  void browserShowsTheSessionVerdict_data();
  void browserShowsTheSessionVerdict();

 private:
  QTemporaryDir dir_;
  Fixture failed_, passed_;
};

void TestVerdictBanner::initTestCase() {
  QVERIFY(dir_.isValid());
  test::isolateSettings(dir_);
  QDir().mkpath(dir_.filePath("sessions"));
  failed_ = makeSession(dir_.filePath("sessions/fail.rbsession"), false);
  passed_ = makeSession(dir_.filePath("sessions/pass.rbsession"), true);
}

void TestVerdictBanner::resultsPageShowsTheSessionVerdict_data() {
  QTest::addColumn<bool>("linearityPass");
  QTest::addColumn<QString>("word");
  QTest::addColumn<QString>("reason");
  QTest::newRow("linearity failed") << false << "FAIL"
                                    << "linearity stage failed";
  QTest::newRow("linearity passed") << true << "PASS"
                                    << "within the tolerance T = 0.5°";
}

void TestVerdictBanner::resultsPageShowsTheSessionVerdict() {
  QFETCH(bool, linearityPass);
  QFETCH(QString, word);
  QFETCH(QString, reason);
  const Fixture& f = linearityPass ? passed_ : failed_;
  ui::TestContext context;
  context.sessionPath = f.path;
  context.dynamicRunId = f.dynamicRun;
  context.metadata = session::SessionReader(f.path).metadata();
  ui::ResultsPage page(context);
  page.initializePage();
  QTRY_VERIFY_WITH_TIMEOUT(!page.busy(), 60000);
  QVERIFY(context.result);
  // σ of the white noise: 0.1° within 10 %, well inside T = 0.5° — only the linearity stage
  // decides between the two.
  QVERIFY(std::abs(context.result->errorRms_deg - 0.1) < 0.01);
  QCOMPARE(page.verdictBanner()->word(), word);
  QVERIFY2(page.verdictBanner()->reasons().contains(reason),
           qPrintable(page.verdictBanner()->reasons()));
  QVERIFY(page.verdictBanner()->isVisibleTo(&page));
  const QString details = test::child<QLabel>(&page, "details")->text();
  QVERIFY2(!details.contains("Within the specified limit"), qPrintable(details));
  // The same verdict as the protocol's (session::sessionVerdict).
  const auto v = session::sessionVerdict(session::SessionReader(f.path));
  QCOMPARE(v.conformity, QString(linearityPass ? "conforms" : "does not conform"));
}

void TestVerdictBanner::browserShowsTheSessionVerdict_data() {
  resultsPageShowsTheSessionVerdict_data();
}

void TestVerdictBanner::browserShowsTheSessionVerdict() {
  QFETCH(bool, linearityPass);
  QFETCH(QString, word);
  QFETCH(QString, reason);
  const Fixture& f = linearityPass ? passed_ : failed_;
  session::reanalyze(f.path, f.dynamicRun, {}, "QA", "before browsing");
  ui::SessionBrowser browser;
  QSignalSpy loaded(browser.model(), &ui::SessionTableModel::loaded);
  browser.setFolder(dir_.filePath("sessions"));
  QVERIFY(loaded.wait(30000));
  browser.setFilter(linearityPass ? "LIN-PASS" : "LIN-FAIL");
  QCOMPARE(browser.proxy()->rowCount(), 1);
  const QModelIndex cell = browser.proxy()->index(0, ui::SessionTableModel::Verdict);
  QCOMPARE(cell.data().toString(), word.toLower());
  QVERIFY2(cell.data(Qt::ToolTipRole).toString().contains(reason),
           qPrintable(cell.data(Qt::ToolTipRole).toString()));

  ui::SessionView view;
  QSignalSpy viewLoaded(&view, &ui::SessionView::loaded);
  view.open(f.path);
  QVERIFY(viewLoaded.wait(30000));
  QCOMPARE(view.verdictBanner()->word(), word);
  QVERIFY(view.verdictBanner()->reasons().contains(reason));
  QVERIFY(view.verdictBanner()->isVisibleTo(&view));
}

QTEST_MAIN(TestVerdictBanner)
#include "tst_verdict_banner.moc"
