// Settings of the wizard that must do what they say (issue 12, item 17): the lab's PKCS#12
// certificate signs the protocol (imported with no password on any command line, checked with
// pdfsig), the sensor rate field reaches a serial sensor, metadata edited after going Back is
// written to the session, and exporting the protocol onto its own path keeps it.
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QLineEdit>
#include <QProcess>
#include <QtTest>

#include "io/csv_reader.h"
#include "report/signing.h"
#include "seapath_pair.h"
#include "session/session_import.h"
#include "session/session_reader.h"
#include "test_data.h"
#include "tool_log.h"
#include "ui_test_support.h"
#include "wizard/protocol_page.h"
#include "wizard/run_controller.h"

using namespace rb;

namespace {

constexpr const char* kP12Secret = "P12-lab-5e7c9a";

QString pairFile(const QString& which) {
  return test::seapathPairFile(which);
}

session::ImportedRecord record(const QString& which, const QString& name) {
  return test::seapathRecord(which, name);
}

bool run(const QString& program, const QStringList& args, QString* output = nullptr) {
  QProcess p;
  p.setProcessChannelMode(QProcess::MergedChannels);
  p.start(program, args);
  if (!p.waitForFinished(60000)) return false;
  if (output) *output = QString::fromLocal8Bit(p.readAll());
  return p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0;
}

QByteArray contents(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

}  // namespace

class TestWizardSettings : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void labCertificateSignsTheProtocol();
  void exportOntoItsOwnPathKeepsIt();
  void serialSensorTakesTheRateField();
  void metadataEditedAfterBackReachesTheSession();

 private:
  QString path(const QString& name) const { return dir_.filePath(name); }
  QString freshSession(const QString& name) const;
  void makeLabCertificate();
  // Issues the protocol of `context`'s session on `page` and waits for it.
  static bool issued(ui::ProtocolPage& page);

  QTemporaryDir dir_;
};

void TestWizardSettings::initTestCase() {
  QVERIFY(dir_.isValid());
  test::isolateSettings(dir_);
  RB_REQUIRE_DATA(pairFile("330"));
  RB_REQUIRE_DATA(pairFile("200"));
  session::SessionMetadata meta;
  meta.device.type = "Seapath";
  meta.device.serial = "SP-330";
  meta.device.tolerance_deg = 1.0;
  meta.operatorName = "QA test";
  try {
    session::importRecords(path("template.rbsession"), meta, record("330", "stand"),
                           record("200", "sensor"));
  } catch (const std::exception& e) {
    QFAIL(e.what());  // the reader's message names the file and line
  }
  // certutil, pk12util and openssl first on PATH: each logs its argv and environment.
  QVERIFY(
      test::installToolLog(path("bin"), path("tools.log"), {"certutil", "pk12util", "openssl"}));
}

QString TestWizardSettings::freshSession(const QString& name) const {
  const QString to = path(name);
  QFile::remove(to);
  if (!QFile::copy(path("template.rbsession"), to)) qFatal("cannot copy the session");
  QFile(to).setPermissions(QFileDevice::ReadOwner | QFileDevice::WriteOwner);
  return to;
}

// The lab's CA (trusted in the lab's NSS database, as the lab's administrator sets it up) and
// its signer, in a PKCS#12 file without a friendly name, protected by a password.
void TestWizardSettings::makeLabCertificate() {
  QVERIFY(run("openssl", {"req", "-x509", "-newkey", "rsa:2048", "-nodes", "-sha256", "-days", "30",
                          "-keyout", path("ca.key"), "-out", path("ca.pem"), "-subj",
                          "/CN=Motion Lab CA/O=Motion Test Lab", "-addext",
                          "basicConstraints=critical,CA:TRUE", "-addext",
                          "keyUsage=critical,keyCertSign,cRLSign"}));
  QVERIFY(run("openssl",
              {"req", "-new", "-newkey", "rsa:2048", "-nodes", "-keyout", path("signer.key"),
               "-out", path("signer.csr"), "-subj", "/CN=Motion Lab Signer/O=Motion Test Lab"}));
  QFile ext(path("signer.ext"));
  QVERIFY(ext.open(QIODevice::WriteOnly));
  ext.write("keyUsage=critical,digitalSignature,nonRepudiation\n");
  ext.close();
  QVERIFY(run("openssl", {"x509", "-req", "-in", path("signer.csr"), "-CA", path("ca.pem"),
                          "-CAkey", path("ca.key"), "-CAcreateserial", "-days", "30", "-sha256",
                          "-extfile", path("signer.ext"), "-out", path("signer.pem")}));
  QFile secret(path("p12-password"));
  QVERIFY(secret.open(QIODevice::WriteOnly));
  secret.write(QByteArray(kP12Secret) + "\n");
  secret.close();
  QVERIFY(run("openssl", {"pkcs12", "-export", "-inkey", path("signer.key"), "-in",
                          path("signer.pem"), "-certfile", path("ca.pem"), "-out", path("lab.p12"),
                          "-passout", "file:" + path("p12-password")}));
  report::CertificateStore(path("nss")).create();
  QVERIFY(run("certutil", {"-A", "-d", "sql:" + path("nss"), "-n", "Motion Lab CA", "-t", "CT,C,C",
                           "-i", path("ca.pem")}));
}

bool TestWizardSettings::issued(ui::ProtocolPage& page) {
  page.issue();
  return QTest::qWaitFor([&] { return !page.busy(); }, 120000) && page.isComplete();
}

// The lab's certificate (a PKCS#12 file in the lab settings) signs the protocol: imported into
// the NSS database at the first signed issue of a test, its password asked for once and never
// on a command line; pdfsig names the lab's signer, and no self-signed test certificate is made.
void TestWizardSettings::labCertificateSignsTheProtocol() {
  makeLabCertificate();
  ui::LabSettings lab;
  lab.name = "Motion Test Lab";
  lab.nssDirectory = path("nss");
  lab.certificatePath = path("lab.p12");
  int asked = 0;
  const auto prompt = [&](const QString&, const QString& label) -> std::optional<QString> {
    ++asked;
    if (!label.contains("lab.p12")) return std::nullopt;
    return QString::fromLatin1(kP12Secret);
  };
  ui::TestContext context;
  context.metadata.operatorName = "QA test";
  context.sessionPath = freshSession("signed.rbsession");
  ui::ProtocolPage page(context, lab);
  page.setPasswordPrompt(prompt);
  page.initializePage();
  page.setLanguage("en");
  QVERIFY2(issued(page), qPrintable(page.problem()));
  QCOMPARE(asked, 1);
  QVERIFY2(page.signatureValid(), qPrintable(test::child<QLabel>(&page, "protocolStatus")->text()));
  QVERIFY(test::child<QLabel>(&page, "protocolStatus")->text().contains("Motion Lab Signer"));
  QString pdfsig;
  QVERIFY(run("pdfsig", {"-nssdir", "sql:" + path("nss"), context.protocolPath}, &pdfsig));
  QVERIFY2(pdfsig.contains("Signer Certificate Common Name: Motion Lab Signer"),
           qPrintable(pdfsig));
  QVERIFY2(pdfsig.contains("Signature is Valid"), qPrintable(pdfsig));
  QVERIFY2(pdfsig.contains("Certificate is Trusted"), qPrintable(pdfsig));
  // Issued again (an amendment): the same certificate, not asked again.
  QVERIFY2(issued(page), qPrintable(page.problem()));
  QCOMPARE(asked, 1);
  QVERIFY(run("pdfsig", {"-nssdir", "sql:" + path("nss"), context.protocolPath}, &pdfsig));
  QVERIFY2(pdfsig.contains("Signer Certificate Common Name: Motion Lab Signer"),
           qPrintable(pdfsig));
  // The next test imports it again (already there: found by its subject) and signs with it.
  ui::TestContext next;
  next.metadata.operatorName = "QA test";
  next.sessionPath = freshSession("signed-next.rbsession");
  ui::ProtocolPage nextPage(next, lab);
  nextPage.setPasswordPrompt(prompt);
  nextPage.initializePage();
  QVERIFY2(issued(nextPage), qPrintable(nextPage.problem()));
  QCOMPARE(asked, 2);
  QVERIFY(nextPage.signatureValid());
  QVERIFY(run("pdfsig", {"-nssdir", "sql:" + path("nss"), next.protocolPath}, &pdfsig));
  QVERIFY2(pdfsig.contains("Signer Certificate Common Name: Motion Lab Signer"),
           qPrintable(pdfsig));
  // Only the lab's certificates are in the database: no test certificate was made.
  QString listing;
  QVERIFY(run("certutil", {"-L", "-d", "sql:" + path("nss")}, &listing));
  QVERIFY2(!listing.contains(report::kTestCertificateNickname), qPrintable(listing));
  const QByteArray log = contents(path("tools.log"));
  QVERIFY(log.contains("pk12util"));
  QVERIFY2(!log.contains(kP12Secret),
           "the PKCS#12 password appears in a child's argv or environment");
  // Cancelled: nothing is issued, and the page says why.
  ui::TestContext cancelled;
  cancelled.metadata.operatorName = "QA test";
  cancelled.sessionPath = freshSession("signed-cancelled.rbsession");
  ui::ProtocolPage cancelledPage(cancelled, lab);
  cancelledPage.setPasswordPrompt([](const QString&, const QString&) { return std::nullopt; });
  cancelledPage.initializePage();
  cancelledPage.issue();
  QVERIFY(!cancelledPage.busy());
  QVERIFY(cancelled.protocolPath.isEmpty());
  const QString status = test::child<QLabel>(&cancelledPage, "protocolStatus")->text();
  QVERIFY2(status.contains("password of the lab's certificate was not given"), qPrintable(status));
}

// Exporting the protocol onto its own path (spelled as it is or otherwise) leaves it whole and
// says so; exporting elsewhere copies it.
void TestWizardSettings::exportOntoItsOwnPathKeepsIt() {
  ui::TestContext context;
  context.metadata.operatorName = "QA test";
  context.sessionPath = freshSession("export.rbsession");
  ui::ProtocolPage page(context, {});
  page.initializePage();
  test::child<QCheckBox>(&page, "sign")->setChecked(false);
  QVERIFY2(issued(page), qPrintable(page.problem()));
  const QByteArray pdf = contents(context.protocolPath);
  QVERIFY(pdf.startsWith("%PDF"));
  const QFileInfo own(context.protocolPath);
  for (const QString& target :
       {context.protocolPath, own.absolutePath() + "/./" + own.fileName()}) {
    page.exportTo(target);
    QVERIFY(QTest::qWaitFor([&] { return !page.problem().isEmpty(); }, 10000));
    QVERIFY2(page.problem().contains("is the protocol itself"), qPrintable(page.problem()));
    QCOMPARE(contents(context.protocolPath), pdf);
    QVERIFY(!QFile::exists(context.protocolPath + ".part"));
  }
  const QString copy = path("exported/copy.pdf");
  QVERIFY(QDir().mkpath(path("exported")));
  page.exportTo(copy);
  QVERIFY(QTest::qWaitFor([&] { return QFile::exists(copy); }, 10000));
  QTRY_COMPARE(contents(copy), pdf);
  QTRY_VERIFY(page.problem().isEmpty());
}

// The sensor rate field is the output rate of a serial sensor too (its dejitter grid and
// silence timeout), not only of the simulated one.
void TestWizardSettings::serialSensorTakesTheRateField() {
  hw::TestLifecycle test;
  ui::TestWizard wizard(test, {}, path("rate"));
  wizard.show();
  wizard.prefillDemo(test::demoRecordPath());
  test::child<QComboBox>(wizard.setupPage(), "sensorPort")->setCurrentText("/dev/ttyUSB7");
  test::child<QComboBox>(wizard.setupPage(), "sensorFormat")->setCurrentText("psxn23");
  test::child<QDoubleSpinBox>(wizard.setupPage(), "sensorRate")->setValue(25);
  wizard.next();
  QTRY_COMPARE(wizard.currentId(), int(ui::TestWizard::Conditions));
  const ui::Connections& c = wizard.context().connections;
  QCOMPARE(c.sensor, QStringLiteral("/dev/ttyUSB7"));
  const auto sensor = ui::makeSensorFor(c);
  QCOMPARE(sensor->nominalRate_hz(), 25.0);
  QCOMPARE(sensor->settings().value("format").toString(), QStringLiteral("psxn23"));
}

// Metadata edited after going Back to the setup page is written to the test's session.
void TestWizardSettings::metadataEditedAfterBackReachesTheSession() {
  hw::TestLifecycle test;
  ui::TestWizard wizard(test, {}, path("metadata"));
  test::ErrorLog errors;
  wizard.setErrorHandler(errors.handler());
  wizard.show();
  QVERIFY(test::passSetup(wizard, 10, 50));
  const QString session = wizard.context().sessionPath;
  wizard.requestBack();
  QTRY_COMPARE(wizard.currentId(), int(ui::TestWizard::Setup));
  test::child<QLineEdit>(wizard.setupPage(), "customer")->setText("Edited customer Ltd");
  test::child<QLineEdit>(wizard.setupPage(), "serial")->setText("SN-0099");
  wizard.next();
  QTRY_COMPARE(wizard.currentId(), int(ui::TestWizard::Conditions));
  QCOMPARE(wizard.context().sessionPath, session);  // the same session, not a new one
  QSignalSpy closed(&test.session(), &hw::SessionStore::closed);
  wizard.reject();
  QVERIFY(closed.wait(10000));
  const session::SessionReader reader(session);
  QCOMPARE(reader.metadata().customer.name, QStringLiteral("Edited customer Ltd"));
  QCOMPARE(reader.metadata().device.serial, QStringLiteral("SN-0099"));
  QVERIFY2(errors.messages.isEmpty(), qPrintable(errors.messages.join('\n')));
}

QTEST_MAIN(TestWizardSettings)
#include "tst_wizard_settings.moc"
