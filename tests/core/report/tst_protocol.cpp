// The protocol: every ISO/IEC 17025 7.8.2.1 item in the text poppler extracts, English and
// Russian (Cyrillic), the embedded signature valid for pdfsig and verifyPdf, one changed byte
// rejected by pdfsig, verifyPdf and `rollbench-cli verify`, amended protocols.
#include <QJsonArray>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTranslator>
#include <QtTest>
#include <cmath>

#include "report/preview.h"
#include "report/protocol.h"
#include "session/session_review.h"

using namespace rb;

class ProtocolTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir dir_;
  QString session_;
  QString nss() const { return dir_.filePath("nss"); }
  static QByteArray read(const QString& path);

 private slots:
  void initTestCase();
  void containsEvery17025Item();
  void russianRendersCyrillic();
  void languageIsIndependentOfTheInterface();
  void signedProtocolVerifies();
  void oneChangedByteIsRejected();
  void amendedProtocolReferencesTheReplaced();
};

QByteArray ProtocolTest::read(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void ProtocolTest::initTestCase() {
  session_ = dir_.filePath("protocol.rbsession");
  session::SessionMetadata m;
  m.device = {"MEMS gyro vertical",
              "GV-9",
              "SN-777",
              "1.4",
              "Acme",
              "a gyro vertical",
              "as new",
              "2024-04-30",
              0.5,
              dsp::Band{0.02, 0.5},
              0.01};
  m.customer = {"Northern Shipyard", "12 Quay, Arkhangelsk", "qa@shipyard.example"};
  m.lab = {"Motion Test Lab", "5 Lab Street, City", "lab@example.org"};
  m.testSite = "Stand hall 2";
  m.operatorName = "A. Operator";
  m.stand.model = "RS-2";
  m.stand.encoderUncertainty_deg = 0.005;
  auto w = session::SessionWriter::create(session_, m);
  const auto ref = w->addStream({"stand", session::StreamRole::Reference, "deg", "sim", 20});
  const auto dev = w->addStream({"sensor", session::StreamRole::Device, "deg", "sim", 20});
  const QJsonObject program{
      {"harmonics",
       QJsonArray{QJsonObject{{"frequency_hz", 0.1}, {"amplitude_deg", 5.0}, {"phase_rad", 0.0}},
                  QJsonObject{{"frequency_hz", 0.2}, {"amplitude_deg", 2.0}, {"phase_rad", 0.3}}}}};
  const auto lin = w->beginRun(session::RunKind::Linearity, "linearity", {}, 0.0);
  w->endRun(lin, session::RunStatus::Completed, 1.0);
  w->storeAnalysis({lin,
                    "linearity",
                    {},
                    "stage 1",
                    "stand",
                    "sensor",
                    {},
                    QJsonObject{{"tolerance", 0.01},
                                {"gain_mean", 0.995},
                                {"gain_std", 0.002},
                                {"pass", true},
                                {"points", QJsonArray{QJsonObject{{"period_s", 5},
                                                                  {"amplitude_deg", 5},
                                                                  {"gain", 0.995},
                                                                  {"phase_deg", -1.2},
                                                                  {"residual_deg", 0.01},
                                                                  {"thd", 0.002},
                                                                  {"pass", true},
                                                                  {"u_gain", 0.0012},
                                                                  {"u_phase_deg", 0.05},
                                                                  {"u_dof", 48},
                                                                  {"decision", "pass"}}}}}});
  const auto run = w->beginRun(session::RunKind::Dynamic, "dynamic", program, 10.0);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.1);
  for (int k = 0; k < 20 * 600; ++k) {
    const double t = 10.0 + k / 20.0;
    const double x = 5.0 * std::sin(2 * M_PI * 0.1 * t) + 2.0 * std::sin(2 * M_PI * 0.2 * t + 0.3);
    w->append(ref, t, x);
    w->append(dev, t, x + noise(rng));
  }
  w->endRun(run, session::RunStatus::Completed, 10.0 + 600);
  w->close();
  session::reanalyze(session_, run, {}, "A. Operator", "initial analysis");
}

void ProtocolTest::containsEvery17025Item() {
  const session::SessionReader reader(session_);
  report::ProtocolOptions o;
  o.authorisedBy = "Dr. B. Head";
  o.issued = QDateTime(QDate(2024, 5, 3), QTime(12, 0), Qt::UTC);
  const auto doc = report::renderProtocol(reader, o);
  const QStringList pages = report::pageTexts(doc.pdf);
  QVERIFY(pages.size() >= 2);
  QCOMPARE(pages.size(), doc.pages);
  const QString all = pages.join('\n').simplified();
  for (int i = 0; i < pages.size(); ++i) {  // d) the id and "page x of y" on every page
    QVERIFY2(pages[i].contains(doc.protocolId),
             qPrintable(QStringLiteral("no id on page %1").arg(i + 1)));
    QVERIFY(pages[i].simplified().contains(
        QStringLiteral("Page %1 of %2").arg(i + 1).arg(pages.size())));
  }
  QVERIFY(pages.back().contains("End of report"));  // d) the end
  const QStringList expected{"Test report",         // a) title
                             "Motion Test Lab",
                             "5 Lab Street, City",  // b) lab
                             "Stand hall 2",        // c) where the work was done
                             "Northern Shipyard",
                             "12 Quay, Arkhangelsk",  // e) customer
                             "Gryazin",
                             "doi:10.17586/2226-1494-2023-23-3-652-658",
                             "RollBench",  // f) method, software
                             "MEMS gyro vertical",
                             "SN-777",
                             "as new",  // g) item, serial, condition
                             "2024-04-30",
                             "2024-05-03",                      // h) received, j) issued
                             "Not applicable",                  // k) sampling
                             "relate only to the item tested",  // l)
                             "K(T, A)",
                             "0.9950",
                             "U(K)",
                             "0.0024",  // U = 2 u
                             "with k = 2",
                             "confidence interval",
                             "Bias",
                             "Total error",  // issue 11: sqrt(b^2 + sigma^2) with its U
                             "Error power spectral density",
                             "Amplitude spectra",           // m)
                             "Deviations from the method",  // n)
                             "Dr. B. Head",                 // o) authorising person
                             "external providers",          // p)
                             "Decision rule",
                             "CONFORMS"};  // 7.8.3.1 b, 7.8.6
  for (const auto& text : expected) QVERIFY2(all.contains(text), qPrintable("missing: " + text));
  // i) the test date: the day the runs were recorded.
  QVERIFY(all.contains(reader.runs().front().startedUtc.left(10)));
  // The sigma printed is the stored result's (0.1 deg noise: truth 0.1 within 0.005).
  const double sigma =
      reader.latestAnalysis(reader.lastRun(session::RunKind::Dynamic)->id, "dynamic")
          ->result["error_rms_deg"]
          .toDouble();
  QVERIFY(std::abs(sigma - 0.1) < 0.005);
  QVERIFY(all.contains(QString::number(sigma, 'f', 4)));
  QCOMPARE(doc.conformity, QStringLiteral("conforms"));
  QVERIFY(doc.deviations.isEmpty());
}

void ProtocolTest::russianRendersCyrillic() {
  const session::SessionReader reader(session_);
  report::ProtocolOptions o;
  o.language = report::Language::Russian;
  const auto doc = report::renderProtocol(reader, o);
  const QString all = report::pageTexts(doc.pdf).join('\n').simplified();
  QVERIFY(all.contains(QStringLiteral("Протокол испытаний")));
  QVERIFY(all.contains(QStringLiteral("Результаты относятся только к испытанному объекту")));
  QVERIFY(all.contains(QStringLiteral("Страница 1 из")));
  // No English left in the fixed texts, the values' units or the technical records.
  QVERIFY(all.contains(QStringLiteral("отсчётов")));
  QVERIFY(all.contains(QStringLiteral("Технические записи")));
  for (const char* english : {"samples", " Hz", "Technical records", "Session id", "revision"})
    QVERIFY2(!all.contains(QLatin1String(english)), english);
  const QString pdf = dir_.filePath("ru.pdf");
  QFile f(pdf);
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write(doc.pdf);
  f.close();
  // Rendered by pdftoppm, as one would look at it: the title region holds dark glyph pixels.
  QCOMPARE(QProcess::execute("pdftoppm",
                             {"-png", "-r", "50", "-f", "1", "-l", "1", pdf, dir_.filePath("ru")}),
           0);
  const QImage page(dir_.filePath("ru-1.png"));
  QVERIFY(!page.isNull());
  int dark = 0;
  for (int y = page.height() * 6 / 100; y < page.height() * 12 / 100; ++y)
    for (int x = 0; x < page.width(); ++x) dark += qGray(page.pixel(x, y)) < 100;
  QVERIFY2(dark > 200, "the title was not drawn");
}

// The protocol's language is its own: a Russian interface (its translator installed) leaves an
// English protocol English, and a Russian protocol leaves the interface's translation untouched.
void ProtocolTest::languageIsIndependentOfTheInterface() {
  const session::SessionReader reader(session_);
  QTranslator interface;
  QVERIFY(interface.load(QStringLiteral(":/i18n/rollbench_ru.qm")));
  QCoreApplication::installTranslator(&interface);
  report::ProtocolOptions o;
  o.language = report::Language::English;
  const QString english = report::pageTexts(report::renderProtocol(reader, o).pdf).join('\n');
  QCoreApplication::removeTranslator(&interface);
  QVERIFY(english.contains(QStringLiteral("Test report")));
  QVERIFY(!english.contains(QStringLiteral("Протокол испытаний")));
  o.language = report::Language::Russian;
  const QString russian =
      report::pageTexts(report::renderProtocol(reader, o).pdf).join('\n').simplified();
  QVERIFY(russian.contains(QStringLiteral("Правило принятия решения")));
  QVERIFY(!russian.contains(QStringLiteral("Decision rule")));
  QCOMPARE(QCoreApplication::translate("rb::report::ProtocolTextSource", "End of report"),
           QStringLiteral("End of report"));
}

void ProtocolTest::signedProtocolVerifies() {
  report::IssueOptions o;
  o.nssDirectory = nss();
  o.sign = true;
  o.protocol.authorisedBy = "Dr. B. Head";
  const QString pdf = dir_.filePath("signed.pdf");
  const auto issued = report::issueProtocol(session_, pdf, o);
  QVERIFY(issued.isSigned && issued.selfSigned);
  const auto check = report::verifyPdf(pdf, report::CertificateStore(nss()));
  QVERIFY2(check.ok(), qPrintable(check.problems.join("; ")));
  QVERIFY(check.selfSigned);
  QVERIFY(
      report::pageTexts(read(pdf)).join(' ').simplified().contains("SELF-SIGNED TEST CERTIFICATE"));
  QProcess pdfsig;
  pdfsig.start("pdfsig", {"-nssdir", "sql:" + nss(), "-nocert", pdf});
  QVERIFY(pdfsig.waitForFinished(30000));
  QVERIFY(pdfsig.readAllStandardOutput().contains("Signature is Valid"));
  const auto protocols = session::SessionReader(session_).protocols();
  QVERIFY(std::any_of(protocols.begin(), protocols.end(), [&](const auto& p) {
    return p.protocolId == issued.protocolId && p.isSigned;
  }));
}

void ProtocolTest::oneChangedByteIsRejected() {
  const QString signedPdf = dir_.filePath("signed.pdf"), changed = dir_.filePath("changed.pdf");
  QByteArray bytes = read(signedPdf);
  QVERIFY(!bytes.isEmpty());
  const auto m =
      QRegularExpression("/ByteRange\\s*\\[\\s*(\\d+)\\s+(\\d+)").match(QString::fromLatin1(bytes));
  QVERIFY(m.hasMatch());
  const qsizetype offset = m.captured(2).toLongLong() / 2;  // inside the first signed range
  bytes[offset] = static_cast<char>(bytes[offset] ^ 0x01);
  QFile f(changed);
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write(bytes);
  f.close();
  QVERIFY(!report::verifyPdf(changed, report::CertificateStore(nss())).ok());
  QProcess pdfsig;
  pdfsig.start("pdfsig", {"-nssdir", "sql:" + nss(), "-nocert", changed});
  QVERIFY(pdfsig.waitForFinished(30000));
  QVERIFY(!pdfsig.readAllStandardOutput().contains("Signature is Valid"));
  QCOMPARE(QProcess::execute(ROLLBENCH_CLI, {"verify", changed, "--nss", nss()}), 1);
  QCOMPARE(QProcess::execute(ROLLBENCH_CLI, {"verify", signedPdf, "--nss", nss()}), 0);
}

void ProtocolTest::amendedProtocolReferencesTheReplaced() {
  const QString first = session::SessionReader(session_).protocols().front().protocolId;
  report::IssueOptions o;
  o.protocol.replaces = first;
  o.protocol.amendmentReason = "customer address corrected";
  const QString pdf = dir_.filePath("amended.pdf");
  const auto issued = report::issueProtocol(session_, pdf, o);
  QVERIFY(issued.protocolId != first);
  const QString text = report::pageTexts(read(pdf)).join(' ').simplified();
  QVERIFY(text.contains("replaces protocol " + first));
  QVERIFY(text.contains("customer address corrected"));
  const auto records = session::SessionReader(session_).protocols();
  QCOMPARE(records.back().replaces, first);
  QVERIFY(session::SessionReader(session_).verify().ok());
}

QTEST_MAIN(ProtocolTest)
#include "tst_protocol.moc"
