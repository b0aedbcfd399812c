// Every open clears the session view (issue 13, defect 3): after a good session, opening a file
// that is no session, or a damaged one, shows nothing of the previous one — no PSD, no K chart,
// no "intact" line in the log, Re-analyse and Verify disabled — only the new file's error or
// report; and a file that failed to open stays out of Recent.
#include <QApplication>
#include <QFile>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include "browser/session_view.h"
#include "main/main_window.h"
#include "sample_sessions.h"
#include "ui_test_support.h"

using namespace rb;

namespace {

// A sample session with a stage-1 table, so that the K chart has something to draw.
QString goodSession(const QString& path) {
  test::writeSampleSession(path, {});
  test::addLinearityTable(path, true);
  return path;
}

QString writeFile(const QString& path, const QByteArray& bytes) {
  QFile f(path);
  if (!f.open(QIODevice::WriteOnly)) qFatal("cannot write %s", qPrintable(path));
  f.write(bytes);
  return path;
}

// The same session with a run of bytes in its middle overwritten.
QString damagedCopy(const QString& good, const QString& path) {
  QFile::copy(good, path);
  QFile f(path);
  if (!f.open(QIODevice::ReadWrite)) qFatal("cannot open %s", qPrintable(path));
  f.seek(f.size() / 2);
  f.write(QByteArray(4096, '\x5a'));
  return path;
}

QStringList logLines(ui::SessionView& view) {
  QStringList lines;
  auto* log = test::child<QListWidget>(&view, "reviewLog");
  for (int i = 0; i < log->count(); ++i) lines << log->item(i)->text();
  return lines;
}

bool enabled(ui::SessionView& view, const char* button) {
  return test::child<QPushButton>(&view, button)->isEnabled();
}

int psdCurves(ui::SessionView& view) {
  return view.findChild<ui::SpectrumPlot*>()->curveCount();
}

int kSeries(ui::SessionView& view) {
  return view.findChild<ui::LinearityChart*>()->seriesCount();
}

// Opens the good session and verifies it: the view full of it.
void showGood(ui::SessionView& view, const QString& path) {
  QSignalSpy loaded(&view, &ui::SessionView::loaded);
  view.open(path);
  QVERIFY(loaded.wait(30000));
  QSignalSpy verified(&view, &ui::SessionView::verified);
  view.verify();
  QVERIFY(verified.wait(30000));
  QVERIFY(psdCurves(view) > 0);
  QVERIFY(kSeries(view) > 0);
  QVERIFY(logLines(view).join('\n').contains("intact"));
  QVERIFY(enabled(view, "reanalyse") && enabled(view, "verify"));
  QVERIFY(view.verdictBanner()->isVisibleTo(&view));
}

}  // namespace

class TestSessionViewOpen : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void aFailedOpenLeavesAnEmptyView();
  void aDamagedFileShowsOnlyItsOwnReport();
  void failedFilesStayOutOfRecent();

 private:
  QTemporaryDir dir_;
  QString good_;
};

void TestSessionViewOpen::initTestCase() {
  QVERIFY(dir_.isValid());
  test::isolateSettings(dir_);
  good_ = goodSession(dir_.filePath("good.rbsession"));
}

void TestSessionViewOpen::aFailedOpenLeavesAnEmptyView() {
  ui::SessionView view;
  showGood(view, good_);
  const QString notASession =
      writeFile(dir_.filePath("notes.rbsession"), "stand,sensor\n1,2\n3,4\n");
  QSignalSpy failed(&view, &ui::SessionView::openFailed);
  view.open(notASession);
  QVERIFY(failed.wait(30000));
  QCOMPARE(psdCurves(view), 0);
  QCOMPARE(kSeries(view), 0);
  QVERIFY2(logLines(view).isEmpty(), qPrintable(logLines(view).join('\n')));
  QVERIFY(!enabled(view, "reanalyse"));
  QVERIFY(!enabled(view, "verify"));
  QVERIFY(!view.verdictBanner()->isVisibleTo(&view));
  // The summary holds the error, nothing of the good session (its serial SN-0042).
  QVERIFY(!view.summaryText().isEmpty());
  QVERIFY2(!view.summaryText().contains("SN-0042"), qPrintable(view.summaryText()));
  QCOMPARE(failed.at(0).at(1).toString(), view.summaryText());
}

void TestSessionViewOpen::aDamagedFileShowsOnlyItsOwnReport() {
  ui::SessionView view;
  showGood(view, good_);
  const QString damaged = damagedCopy(good_, dir_.filePath("damaged.rbsession"));
  QSignalSpy loaded(&view, &ui::SessionView::loaded);
  QSignalSpy failed(&view, &ui::SessionView::openFailed);
  view.open(damaged);
  QVERIFY(QTest::qWaitFor([&] { return loaded.count() + failed.count() > 0; }, 30000));
  // Opened with its damage reported or refused: either way the good file's "intact" is gone.
  QVERIFY2(!logLines(view).join('\n').contains("intact"), qPrintable(logLines(view).join('\n')));
  if (failed.count() > 0) {
    QCOMPARE(psdCurves(view), 0);
    QVERIFY(!enabled(view, "verify"));
    return;
  }
  QVERIFY(enabled(view, "verify"));
  QSignalSpy verified(&view, &ui::SessionView::verified);
  view.verify();
  QVERIFY(verified.wait(30000));
  QVERIFY(!verified.at(0).at(0).toBool());
  const QString log = logLines(view).join('\n');
  QVERIFY2(log.contains("damaged") && !log.contains("intact"), qPrintable(log));
}

void TestSessionViewOpen::failedFilesStayOutOfRecent() {
  ui::AppSettings settings;
  hw::TestLifecycle test;
  ui::MainWindow window(settings, test);
  // The main window reports a failed open in a message box: close each as it comes.
  QTimer closer;
  connect(&closer, &QTimer::timeout, [] {
    if (QWidget* box = QApplication::activeModalWidget()) box->close();
  });
  closer.start(50);
  QSignalSpy loaded(window.sessionView(), &ui::SessionView::loaded);
  window.openSession(good_);
  QVERIFY(loaded.wait(30000));
  QVERIFY(settings.recentSessions().contains(QFileInfo(good_).absoluteFilePath()));
  const QString bad = writeFile(dir_.filePath("bad.rbsession"), "not a session");
  QSignalSpy failed(window.sessionView(), &ui::SessionView::openFailed);
  window.openSession(bad);
  QVERIFY(failed.wait(30000));
  QVERIFY(!settings.recentSessions().contains(QFileInfo(bad).absoluteFilePath()));
  QVERIFY(settings.recentSessions().contains(QFileInfo(good_).absoluteFilePath()));
}

QTEST_MAIN(TestSessionViewOpen)
#include "tst_session_view_open.moc"
