// A session's noise at rest in sigma's budget (issue 15): a rest run with its "noise" analysis
// (the allan JSON, as the wizard's rest step stores it) makes the next analysis of the dynamic
// run carry "sensor drift (at rest)" = restDrift(noise, T), stored with its parameters so that
// `session verify` reproduces it; without one the budget is unchanged. The rest record is a random
// walk of strength q per sample at 50 Hz, so sigma_A(tau) = K sqrt(tau/3) with K = q sqrt(50)
// (NIST SP 1065); the component must be within the 68 % interval's reach of K sqrt(T/6). The
// protocol states the noise under "Sensor noise at rest".
#include <QTemporaryDir>
#include <QtTest>
#include <random>

#include "../../support/sample_sessions.h"
#include "dsp/uncertainty.h"
#include "json/analysis_json.h"
#include "json/noise_json.h"
#include "json/uncertainty_json.h"
#include "noise/stability.h"
#include "report/preview.h"
#include "report/protocol.h"

using namespace rb;

namespace {

const dsp::UncertaintyComponent* drift(const dsp::UncertaintyBudget& b) {
  for (const auto& c : b.budget)
    if (c.source == "sensor drift (at rest)") return &c;
  return nullptr;
}

dsp::UncertaintyBudget budgetOf(const session::AnalysisRecord& a) {
  return *json::budgetFromJson(a.result["uncertainty"].toObject());
}

// A rest run after the dynamic one: 1200 s of a random walk of the device, and its noise.
QJsonObject addRestRun(const QString& path, double q) {
  using namespace rb::session;
  const SessionReader before(path);
  const double start = before.lastRun(RunKind::Dynamic)->end_s + 10.0;
  const double rate = 50;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> step(0.0, q);
  std::vector<double> t, v;
  double walk = 0;
  for (int k = 0; k < 60000; ++k) {
    t.push_back(start + k / rate);
    v.push_back(walk += step(rng));
  }
  noise::StabilityOptions o;
  o.tau0_s = 1 / rate;
  const QJsonObject result =
      json::stabilityToJson(noise::analyzeStability(v, o), o, {"sensor", "roll_deg", rate});
  auto w = SessionWriter::openForAppend(path);
  // A stream of its own: an appending writer adds streams (the first device stream stays the
  // dynamic run's).
  const StreamId dev = w->addStream({"sensor at rest", StreamRole::Device, "deg", "sim", rate});
  const RunId run = w->beginRun(RunKind::Rest, "sensor at rest", {}, start);
  w->append(dev, t, v);
  w->endRun(run, RunStatus::Completed, t.back());
  w->storeAnalysis({run, "noise", {}, "the sensor at rest", {}, "sensor", {}, result});
  w->close();
  return result;
}

}  // namespace

class TestSessionRestNoise : public QObject {
  Q_OBJECT
 private slots:
  void restNoiseEntersTheBudgetAndReproduces() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path =
        test::writeSampleSession(dir.filePath("rest.rbsession"), test::SampleSession{});
    const qint64 run = session::SessionReader(path).lastRun(session::RunKind::Dynamic)->id;
    const auto first = *session::SessionReader(path).latestAnalysis(run, "dynamic");
    QVERIFY(!drift(budgetOf(first)));
    QVERIFY(!session::restNoiseOf(session::SessionReader(path)));

    const double q = 2e-4, K = q * std::sqrt(50.0);
    const QJsonObject noise = addRestRun(path, q);
    const auto second = session::reanalyze(path, run, {}, "QA", "with the noise at rest");
    const auto budget = budgetOf(second);
    const auto* c = drift(budget);
    QVERIFY(c);
    QCOMPARE(c->type, 'B');
    // Exactly what restDrift gives on the stored noise for the analysed duration.
    const double T = second.result["duration_s"].toDouble();
    const auto expected = dsp::restDrift(*json::restNoiseFromStability(noise), T);
    QVERIFY(!expected.extrapolated);  // T/2 ~ 55 s within the rest record's 0.02 ... 327 s
    QCOMPARE(c->u_deg, expected.u_deg);
    // Against the truth: a single record's sigma_A at ~55 s has edf ~ 30 or more; 35 %.
    const double truth = K * std::sqrt(T / 6);
    qInfo(
        "sensor drift (at rest): u = %.5g deg, truth K sqrt(T/6) = %.5g deg, T = %.1f s, "
        "u_c %.5g -> %.5g deg",
        c->u_deg, truth, T, budgetOf(first).combined_deg, budget.combined_deg);
    QVERIFY2(std::fabs(c->u_deg / truth - 1) < 0.35,
             qPrintable(QStringLiteral("%1 vs %2").arg(c->u_deg).arg(truth)));
    QVERIFY(budget.combined_deg > budgetOf(first).combined_deg);
    // Stored with the parameters, and reproduced from the raw data by them.
    QVERIFY(second.parameters["analysis"].toObject().contains("rest_noise"));
    const session::SessionReader reader(path);
    const auto check = session::checkReproduction(reader, second);
    QVERIFY2(check.reproduces(), qPrintable(check.worstKey));
    // The analysis stored before the rest run reproduces too: its parameters held no rest noise.
    const auto before = session::checkReproduction(reader, first);
    QVERIFY2(before.reproduces(), qPrintable(before.worstKey));
    QVERIFY(reader.verify().ok());

    // The protocol's subsection, with the figures, their units, the record and the references.
    report::ProtocolOptions o;
    o.authorisedBy = "Dr. B. Head";
    o.issued = QDateTime(QDate(2024, 5, 3), QTime(12, 0), Qt::UTC);
    const QString text = report::pageTexts(report::renderProtocol(reader, o).pdf).join('\n');
    const QString all = text.simplified();
    for (const char* part :
         {"Sensor noise at rest", "White angle noise N", "Random walk K", "°/s^½",
          "60000 samples at 50 Hz (1200.0 s)", "Sensor drift in the budget of σ",
          "IEEE Std 952-1997", "NIST SP 1065", "Overlapping Allan deviation of the angle at rest"})
      QVERIFY2(all.contains(QString::fromUtf8(part)), part);
  }
};

QTEST_MAIN(TestSessionRestNoise)
#include "tst_session_rest_noise.moc"
