// The QA browser lists a folder of sessions (made from the real NBP1406 Seapath pair), filters
// and sorts them, opens one read-only, re-analyses it as a new revision, compares two and
// verifies them, a protocol beside its session included.
#include <QDir>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>

#include "browser/session_browser.h"
#include "browser/session_view.h"
#include "io/csv_reader.h"
#include "report/evidence.h"
#include "report/protocol.h"
#include "seapath_pair.h"
#include "session/session_import.h"
#include "session_forgery.h"
#include "test_data.h"
#include "ui_test_support.h"

using namespace rb;

namespace {

QString pairFile(const QString& which) {
  return test::seapathPairFile(which);
}

session::ImportedRecord record(const QString& which, const QString& name) {
  return test::seapathRecord(which, name);
}

}  // namespace

class TestSessionBrowser : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void listsFiltersAndSorts();
  void opensReanalysesAndVerifies();
  void comparesTwoSessions();
  void verifiesASessionBesideItsProtocol();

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
  // The view reloads: both revisions listed, the latest on the plot; checking the first
  // overlays it.
  QVERIFY(viewLoaded.wait(30000));
  QListWidget* revisions = view.revisions();
  QTRY_COMPARE(revisions->count(), 2);
  QVERIFY2(revisions->item(0)->text().startsWith("rev. 1") &&
               revisions->item(1)->text().contains("QA re-analysis"),
           qPrintable(revisions->item(1)->text()));
  QCOMPARE(revisions->item(1)->checkState(), Qt::Checked);
  auto* plot = view.findChild<ui::SpectrumPlot*>();
  QCOMPARE(plot->curveCount(), 1);
  // The curve is the stored PSD of rev. 2 (the view keeps it apart from the result's JSON):
  // decimated by peaks, so its largest density survives exactly.
  const dsp::Spectrum stored = ui::psdFromJson(reader.latestAnalysis(run->id, "dynamic")->result);
  double storedTop = 0.0, shownTop = 0.0;
  for (std::size_t i = 0; i < stored.density.size(); ++i)
    if (stored.frequency_hz[i] > 0.0) storedTop = std::max(storedTop, stored.density[i]);
  for (const auto& point : *plot->graph(0)->data()) shownTop = std::max(shownTop, point.value);
  QVERIFY(storedTop > 0.0);
  QCOMPARE(shownTop, storedTop);
  revisions->item(0)->setCheckState(Qt::Checked);
  QCOMPARE(plot->curveCount(), 2);
  QVERIFY(plot->graph(0)->name().startsWith("rev. 1") &&
          plot->graph(1)->name().startsWith("rev. 2"));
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
  // Each curve names the analysis revision it is (one session was re-analysed above: rev. 2).
  const QString names = plot->graph(0)->name() + " | " + plot->graph(1)->name();
  QVERIFY2(names.contains("rev. 1") && names.contains("rev. 2"), qPrintable(names));
}

// A signed protocol beside its session: the browser's Verify says that the lab's signatures of
// the PDF and of the session hold and that the session is the protocol's data; beside another
// session, that it is another session; after a forged sample edit (every CRC, digest, chain and
// seal recomputed, as docs/session-format.md allows), which checks fail and which still hold.
void TestSessionBrowser::verifiesASessionBesideItsProtocol() {
  const QString folder = dir_.filePath("with-protocol"), nss = dir_.filePath("nss");
  QVERIFY(QDir().mkpath(folder));
  session::SessionMetadata meta;
  meta.device.serial = "SP-P1";
  const QString path = folder + "/SP-P1.rbsession", pdf = folder + "/SP-P1.pdf";
  try {
    session::importRecords(path, meta, record("330", "stand"), record("200", "sensor"));
    report::IssueOptions o;
    o.nssDirectory = nss;
    o.sign = true;
    report::issueProtocol(path, pdf, o);
  } catch (const std::exception& e) {
    QFAIL(e.what());
  }
  // The protocol beside a session it was not computed from.
  QVERIFY(QFile::copy(dir_.filePath("SP-330.rbsession"), folder + "/SP-330.rbsession"));
  QVERIFY(QFile::copy(pdf, folder + "/SP-330.pdf"));
  const auto verifyFolder = [&] {
    ui::SessionBrowser browser;
    browser.setNssDirectory(nss);
    QSignalSpy loaded(browser.model(), &ui::SessionTableModel::loaded);
    browser.setFolder(folder);
    if (!loaded.wait(30000)) return QStringList();
    browser.table()->selectAll();
    QSignalSpy verified(&browser, &ui::SessionBrowser::verified);
    browser.verifySelected();
    return verified.wait(60000) ? verified.at(0).at(0).toString().split('\n') : QStringList();
  };
  const auto line = [](const QStringList& lines, const QString& start, const QString& text) {
    for (const QString& l : lines)
      if (l.startsWith(start + ": ") && l.contains(text)) return true;
    return false;
  };
  // The session view's Verify: the keyless checks, then the lab's signature.
  const auto verifyInView = [&]() -> std::pair<bool, QString> {
    ui::SessionView view;
    view.setNssDirectory(nss);
    QSignalSpy viewLoaded(&view, &ui::SessionView::loaded);
    view.open(path);
    if (!viewLoaded.wait(30000)) return {false, "not loaded"};
    QSignalSpy verified(&view, &ui::SessionView::verified);
    view.verify();
    if (!verified.wait(60000)) return {false, "not verified"};
    return {verified.at(0).at(0).toBool(), verified.at(0).at(1).toString()};
  };
  const QString digest = session::SessionReader(path).contentDigest();  // recorded at close
  QCOMPARE(digest.size(), 64);
  const QStringList good = verifyFolder();
  const QString all = good.join('\n');
  QVERIFY2(line(good, "SP-P1.rbsession", "chunks, audit chain and seal intact"), qPrintable(all));
  QVERIFY2(line(good, "SP-P1.rbsession", "lab's signature holds"), qPrintable(all));
  QVERIFY2(line(good, "SP-P1.rbsession", "self-signed test certificate"), qPrintable(all));
  QVERIFY2(line(good, "SP-P1.pdf", "signature valid"), qPrintable(all));
  QVERIFY2(
      line(good, "SP-P1.pdf", "the data this protocol was computed from (content digest " + digest),
      qPrintable(all));
  QVERIFY2(line(good, "SP-330.rbsession", "carries no signature of the lab"), qPrintable(all));
  QVERIFY2(line(good, "SP-330.pdf", report::dataDiffersText() + ": it is another session"),
           qPrintable(all));
  QVERIFY2(!all.contains("NOT") && !all.contains("DAMAGED"), qPrintable(all));
  const auto [viewOk, viewReport] = verifyInView();
  QVERIFY2(viewOk && viewReport.contains("lab's signature holds"), qPrintable(viewReport));

  session::testing::forgeSample(path, 0.5);
  const QStringList forged = verifyFolder();
  const QString forgedAll = forged.join('\n');
  // The keyless checks hold (that is the forgery); the lab's signatures name what changed.
  QVERIFY2(line(forged, "SP-P1.rbsession", "chunks, audit chain and seal intact"),
           qPrintable(forgedAll));
  QVERIFY2(line(forged, "SP-P1.rbsession", "lab's signature does NOT hold"), qPrintable(forgedAll));
  QVERIFY2(line(forged, "SP-P1.rbsession", "the data differs from the data that was signed"),
           qPrintable(forgedAll));
  QVERIFY2(line(forged, "SP-P1.pdf", "signature valid"), qPrintable(forgedAll));
  QVERIFY2(line(forged, "SP-P1.pdf", report::dataDiffersText() + " (content digest "),
           qPrintable(forgedAll));
  QVERIFY2(line(forged, "SP-P1.pdf", "the protocol states " + digest), qPrintable(forgedAll));
  const auto [forgedOk, forgedReport] = verifyInView();
  QVERIFY2(!forgedOk, qPrintable(forgedReport));
  QVERIFY2(forgedReport.contains("chunks, audit chain and seal are intact") &&
               forgedReport.contains("the data differs from the data that was signed"),
           qPrintable(forgedReport));
}

QTEST_MAIN(TestSessionBrowser)
#include "tst_session_browser.moc"
