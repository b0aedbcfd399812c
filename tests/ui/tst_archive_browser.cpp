// The session browser with the lab's archive as its source, against a real PostgreSQL 15 server
// the test starts: the connection in QSettings never holds a password; local sessions pushed on
// request and on close; the archive listed and filtered; a session opened read-only from a pulled
// copy with the identical SHA-256; two compared; a model's trend chart; and the offline queue
// visible while the server is down and drained once it is back, nothing lost.
#include <QCryptographicHash>
#include <QDialog>
#include <QFile>
#include <QSignalSpy>
#include <QtTest>

#include "archive/archive_schema.h"
#include "browser/archive_settings.h"
#include "browser/archive_trend_chart.h"
#include "browser/session_browser.h"
#include "pg_cluster.h"
#include "sample_sessions.h"
#include "ui_test_support.h"

using namespace rb;

namespace {

QString sha256Of(const QString& path) {
  QFile f(path);
  f.open(QIODevice::ReadOnly);
  return QString::fromLatin1(
      QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256).toHex());
}

}  // namespace

class TestArchiveBrowser : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void cleanupTestCase() { pg_.stop(); }
  void settingsHoldNoPassword();
  void pushListOpenCompareTrend();
  void queueIsVisibleAndDrainsWhenTheServerIsBack();

 private:
  QString url() const { return pg_.url("rb_dba", "postgres"); }
  QString local(const QString& name, test::SampleSession s) {
    return test::writeSampleSession(dir_.filePath("local/" + name), s);
  }
  test::PgCluster pg_;
  QTemporaryDir dir_;
};

void TestArchiveBrowser::initTestCase() {
  QVERIFY(dir_.isValid());
  test::isolateSettings(dir_);
  // The offline queue under the temporary folder too (QStandardPaths' test mode would share one).
  QStandardPaths::setTestModeEnabled(false);
  qputenv("XDG_DATA_HOME", dir_.filePath("data").toLocal8Bit());
  QDir(dir_.path()).mkdir("local");
  const QString why = pg_.start();
  QVERIFY2(why.isEmpty(), qPrintable("the PostgreSQL test server did not start: " + why));
  archive::ArchiveConnection c(url());
  archive::initArchive(c);
}

void TestArchiveBrowser::settingsHoldNoPassword() {
  ui::ArchiveSettings s{"postgresql://qa:hunter2@archive.lab/rollbench", true};
  QVERIFY_THROWS_EXCEPTION(archive::ArchiveError, s.save());
  s.url = url();
  s.save();
  const ui::ArchiveSettings loaded = ui::ArchiveSettings::load();
  QCOMPARE(loaded.url, url());
  QVERIFY(loaded.pushOnClose);
  QSettings settings;
  settings.sync();
  QFile file(settings.fileName());
  QVERIFY(file.open(QIODevice::ReadOnly));
  QVERIFY(!file.readAll().contains("hunter2"));
  for (const QString& key : settings.allKeys())
    QVERIFY2(!key.contains("password"), qPrintable(key));
}

void TestArchiveBrowser::pushListOpenCompareTrend() {
  const QString a = local("a.rbsession", {"GUI-1", "GUI-MODEL", 0.1, 0.5, 120, 50, 71, true});
  const QString b = local("b.rbsession", {"GUI-2", "GUI-MODEL", 0.2, 0.5, 120, 50, 72, true});
  ui::SessionBrowser browser;
  browser.archive()->setUrl(url());
  browser.setFolder(dir_.filePath("local"));
  QSignalSpy loaded(browser.model(), &ui::SessionTableModel::loaded);
  QVERIFY(loaded.wait(30000));
  QCOMPARE(browser.proxy()->rowCount(), 2);
  // On request: the selected local session.
  QSignalSpy pushed(browser.archive(), &ui::ArchiveSource::pushed);
  browser.table()->selectRow(0);
  browser.pushSelected();
  QVERIFY(pushed.wait(60000));
  // On close: a finished test, when the settings say so.
  browser.archive()->sessionFinished(b, false);
  browser.archive()->sessionFinished(a, true);
  browser.archive()->sessionFinished(b, true);
  while (pushed.size() < 3) QVERIFY(pushed.wait(60000));

  QSignalSpy listed(browser.archivePanel()->model(), &ui::ArchiveTableModel::loaded);
  browser.setArchiveMode(true);
  QVERIFY(listed.wait(30000));
  QCOMPARE(browser.proxy()->rowCount(), 2);
  browser.archivePanel()->findChild<QLineEdit*>("archiveSerial")->setText("GUI-2");
  browser.archivePanel()->refresh();
  QVERIFY(listed.wait(30000));
  QCOMPARE(browser.proxy()->rowCount(), 1);
  QCOMPARE(browser.archivePanel()->model()->row(0).serial, QStringLiteral("GUI-2"));

  QSignalSpy opened(&browser, &ui::SessionBrowser::openRequested);
  browser.table()->selectRow(0);
  browser.openSelected();
  QVERIFY(opened.wait(30000));
  const QString copy = opened.first().first().toString();
  QCOMPARE(sha256Of(copy), sha256Of(b));
  QVERIFY(
      !(QFileInfo(copy).permissions() & QFileDevice::WriteOwner));  // read-only (root ignores it)

  browser.archivePanel()->findChild<QLineEdit*>("archiveSerial")->clear();
  browser.archivePanel()->refresh();
  QVERIFY(listed.wait(30000));
  browser.table()->selectAll();
  browser.compareSelected();
  QTRY_VERIFY_WITH_TIMEOUT(browser.findChild<QDialog*>("compareDialog"), 60000);

  browser.archivePanel()->showTrend("GUI-MODEL");
  QTRY_VERIFY_WITH_TIMEOUT(browser.findChild<ui::ArchiveTrendChart*>("archiveTrendChart"), 30000);
  QCOMPARE(browser.findChild<ui::ArchiveTrendChart*>("archiveTrendChart")->pointCount(), 2);
}

void TestArchiveBrowser::queueIsVisibleAndDrainsWhenTheServerIsBack() {
  const QString c = local("c.rbsession", {"GUI-3", "GUI-MODEL", 0.1, 0.5, 60, 50, 73, true});
  ui::SessionBrowser browser;
  browser.archive()->setUrl(url());
  browser.archive()->setRetryInterval(500);
  QLabel* queue = browser.archivePanel()->queueLabel();
  pg_.stopServer();
  QSignalSpy changed(browser.archive(), &ui::ArchiveSource::queueChanged);
  browser.archive()->push(c);
  QTRY_VERIFY_WITH_TIMEOUT(queue->text().contains("1") && !queue->toolTip().isEmpty() &&
                               queue->toolTip().contains("cannot connect"),
                           30000);
  QCOMPARE(browser.archive()->waiting(), 1);
  QFile::remove(c);  // the queue holds its own copy
  const QString why = pg_.serverStart();
  QVERIFY2(why.isEmpty(), qPrintable(why));
  QSignalSpy pushed(browser.archive(), &ui::ArchiveSource::pushed);
  QVERIFY(pushed.wait(60000));  // the retry timer drains it
  QTRY_COMPARE_WITH_TIMEOUT(browser.archive()->waiting(), 0, 30000);
  QTRY_VERIFY_WITH_TIMEOUT(queue->text().contains(tr("empty")), 30000);
  archive::ArchiveConnection check(url());
  QCOMPARE(archive::listSessions(check, {"GUI-3", {}, {}, {}, 0}).size(), std::size_t{1});
}

QTEST_MAIN(TestArchiveBrowser)
#include "tst_archive_browser.moc"
