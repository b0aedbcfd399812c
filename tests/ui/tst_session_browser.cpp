// The QA browser lists a folder of sessions (made from the real NBP1406 Seapath pair), filters
// and sorts them, opens one read-only, re-analyses it as a new revision, compares two and
// verifies them.
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "browser/session_browser.h"
#include "browser/session_view.h"
#include "io/csv_reader.h"
#include "session/session_import.h"
#include "test_data.h"
#include "ui_test_support.h"

using namespace rb;

namespace {

QString pairFile(const QString& which) {
  return test::dataPath("field/openrvdas_NBP1406_seapath" + which +
                        "/psxn23_roll_pitch_heading_heave.csv");
}

session::ImportedRecord record(const QString& which, const QString& name) {
  const QString path = pairFile(which);
  io::CsvOptions options;
  options.valueColumn = "roll_deg";
  return {io::readAngleRecord(path.toStdString(), options).series, name, path};
}

}  // namespace

class TestSessionBrowser : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void listsFiltersAndSorts();
  void opensReanalysesAndVerifies();
  void comparesTwoSessions();

 private:
  QTemporaryDir dir_;
  double sigmaA_ = 0, sigmaB_ = 0;
};

void TestSessionBrowser::initTestCase() {
  QVERIFY(dir_.isValid());
  test::isolateSettings(dir_);
  RB_REQUIRE_DATA(pairFile("330"));
  RB_REQUIRE_DATA(pairFile("200"));
  // Two sessions of the same real pair, one each way round, with different serial numbers.
  for (const auto& [serial, reference, device] :
       {std::tuple{"SP-330", "330", "200"}, std::tuple{"SP-200", "200", "330"}}) {
    session::SessionMetadata meta;
    meta.device.type = "Seapath";
    meta.device.serial = serial;
    meta.device.tolerance_deg = 1.0;
    meta.operatorName = "QA test";
    try {
      session::importRecords(dir_.filePath(QString(serial) + ".rbsession"), meta,
                             record(reference, "stand"), record(device, "sensor"));
    } catch (const std::exception& e) {
      QFAIL(e.what());  // the reader's message names the file and line
    }
  }
  sigmaA_ = *session::summarizeSession(dir_.filePath("SP-330.rbsession")).errorRms_deg;
  sigmaB_ = *session::summarizeSession(dir_.filePath("SP-200.rbsession")).errorRms_deg;
  QVERIFY(sigmaA_ > 0 && sigmaB_ > 0);
}

void TestSessionBrowser::listsFiltersAndSorts() {
  ui::SessionBrowser browser;
  QSignalSpy loaded(browser.model(), &ui::SessionTableModel::loaded);
  browser.setFolder(dir_.path());
  QVERIFY(loaded.wait(30000));
  QCOMPARE(browser.proxy()->rowCount(), 2);
  browser.proxy()->sort(ui::SessionTableModel::Serial, Qt::AscendingOrder);
  const auto cell = [&](int row, int column) {
    return browser.proxy()->index(row, column).data().toString();
  };
  QCOMPARE(cell(0, ui::SessionTableModel::Serial), QString("SP-200"));
  QCOMPARE(cell(0, ui::SessionTableModel::Sigma), QString::number(sigmaB_, 'f', 4));
  QCOMPARE(cell(1, ui::SessionTableModel::Sigma), QString::number(sigmaA_, 'f', 4));
  // a Seapath against its twin stays well inside a 1° limit
  QCOMPARE(cell(0, ui::SessionTableModel::Verdict), QString("pass"));
  QCOMPARE(cell(0, ui::SessionTableModel::Signature), QString("no protocol"));
  browser.setFilter("SP-330");
  QCOMPARE(browser.proxy()->rowCount(), 1);
  QCOMPARE(cell(0, ui::SessionTableModel::Serial), QString("SP-330"));
}

void TestSessionBrowser::opensReanalysesAndVerifies() {
  ui::SessionBrowser browser;
  QSignalSpy loaded(browser.model(), &ui::SessionTableModel::loaded);
  browser.setFolder(dir_.path());
  QVERIFY(loaded.wait(30000));
  QSignalSpy open(&browser, &ui::SessionBrowser::openRequested);
  browser.table()->selectRow(0);
  browser.openSelected();
  QCOMPARE(open.count(), 1);
  const QString path = open.at(0).at(0).toString();
  ui::SessionView view;
  QSignalSpy viewLoaded(&view, &ui::SessionView::loaded);
  view.open(path);
  QVERIFY(viewLoaded.wait(30000));
  const auto summary = session::summarizeSession(path);
  QVERIFY(view.summaryText().contains(summary.serial));
  QVERIFY(view.summaryText().contains(QString::number(*summary.errorRms_deg, 'f', 4)));
  QSignalSpy reanalysed(&view, &ui::SessionView::reanalysed);
  view.reanalyse();
  QVERIFY(reanalysed.wait(30000));
  session::SessionReader reader(path);
  const auto run = reader.lastRun(session::RunKind::Dynamic);
  QCOMPARE(reader.latestAnalysis(run->id, "dynamic")->revision, 2);
  QSignalSpy verified(&view, &ui::SessionView::verified);
  view.verify();
  QVERIFY(verified.wait(30000));
  QVERIFY2(verified.at(0).at(0).toBool(), qPrintable(verified.at(0).at(1).toString()));
}

void TestSessionBrowser::comparesTwoSessions() {
  ui::SessionBrowser browser;
  QSignalSpy loaded(browser.model(), &ui::SessionTableModel::loaded);
  browser.setFolder(dir_.path());
  QVERIFY(loaded.wait(30000));
  browser.table()->selectAll();
  QCOMPARE(browser.selectedPaths().size(), 2);
  browser.compareSelected();
  QTRY_VERIFY(browser.findChild<QDialog*>("compareDialog"));
  auto* plot = browser.findChild<QDialog*>("compareDialog")->findChild<ui::SpectrumPlot*>();
  QCOMPARE(plot->curveCount(), 2);
}

QTEST_MAIN(TestSessionBrowser)
#include "tst_session_browser.moc"
