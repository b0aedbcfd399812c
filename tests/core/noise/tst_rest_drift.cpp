// The budget's "sensor drift (at rest)" component (dsp/uncertainty.h, docs/method.md "Budget"):
// u = the rest record's overlapping Allan deviation at tau = T/2, T the dynamic record's length.
// Truth from simulated noise whose Allan deviation is exact (NIST SP 1065 table 4; IEEE Std 952
// annex C):
//  - a random walk of the angle with steps of standard deviation q every tau0:
//    sigma_A(tau) = K sqrt(tau / 3), K = q / sqrt(tau0) (the rate random walk's law);
//  - white angle noise s: sigma_A(tau) = s sqrt(tau0 / tau), so the component vanishes against
//    the white noise's own sigma s as the record grows (no double counting).
// Through the path a session takes: analyzeStability -> json::stabilityToJson ->
// json::restNoiseFromStability -> dsp::makeBudget.
#include <QtTest>
#include <cmath>
#include <random>

#include "dsp/error.h"
#include "dsp/uncertainty.h"
#include "json/noise_json.h"
#include "noise/stability.h"

using namespace rb;

namespace {

std::vector<double> randomWalk(double q, std::size_t n, std::mt19937_64& rng) {
  std::normal_distribution<double> step(0.0, q);
  std::vector<double> v(n);
  double walk = 0;
  for (auto& x : v) x = (walk += step(rng));
  return v;
}

std::vector<double> whiteNoise(double s, std::size_t n, std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, s);
  std::vector<double> v(n);
  for (auto& x : v) x = g(rng);
  return v;
}

struct Rest {
  noise::StabilityResult stability;
  dsp::RestNoise noise;
};

Rest analyseRest(const std::vector<double>& angle, double tau0) {
  noise::StabilityOptions o;
  o.tau0_s = tau0;
  Rest r;
  r.stability = noise::analyzeStability(angle, o);
  const auto j = json::stabilityToJson(r.stability, o, {"rest", "roll_deg", 1.0 / tau0});
  const auto n = json::restNoiseFromStability(j);
  if (!n) throw rb::Error("no rest noise from the stability JSON");
  r.noise = *n;
  return r;
}

// A dynamic result with only what the budget reads from it besides its PSD.
dsp::AnalysisResult dynamicResult(double duration_s) {
  dsp::AnalysisResult r;
  r.duration_s = duration_s;
  r.errorRms_deg = 0.1;
  r.degreesOfFreedom = 200;
  r.varianceOfVariance_deg4 = 2 * std::pow(0.01, 2) / 200;
  return r;
}

const dsp::UncertaintyComponent* drift(const dsp::UncertaintyBudget& b) {
  for (const auto& c : b.budget)
    if (c.source == "sensor drift (at rest)") return &c;
  return nullptr;
}

double meanOf(const std::vector<double>& x) {
  double m = 0;
  for (double a : x) m += a;
  return m / static_cast<double>(x.size());
}

}  // namespace

class TestRestDrift : public QObject {
  Q_OBJECT

 private slots:
  // A perfect power law sigma = c tau^(1/2) at octave taus: the log-log interpolation is exact
  // between them; beyond the largest tau the model (K = c sqrt 3) gives the same law.
  void interpolatesLogLogAndExtrapolatesWithTheModel() {
    dsp::RestNoise n;
    const double c = 0.003;
    for (double tau = 0.1; tau < 100; tau *= 2) {
      n.tau_s.push_back(tau);
      n.sigma_deg.push_back(c * std::sqrt(tau));
    }
    n.randomWalk = c * std::sqrt(3.0);
    n.record_s = 400;
    for (double T : {0.2, 3.0, 17.0, 100.0, 102.4}) {
      const auto d = dsp::restDrift(n, T);
      QVERIFY(!d.extrapolated);
      QCOMPARE(d.tau_s, T / 2);
      QVERIFY(std::fabs(d.u_deg / (c * std::sqrt(T / 2)) - 1) < 1e-12);
    }
    const auto far = dsp::restDrift(n, 1000.0);
    QVERIFY(far.extrapolated);
    QVERIFY(std::fabs(far.u_deg / (c * std::sqrt(500.0)) - 1) < 1e-12);
    QVERIFY_THROWS_EXCEPTION(rb::Error, dsp::restDrift(n, 0.0));
    QVERIFY_THROWS_EXCEPTION(rb::Error, dsp::restDrift(dsp::RestNoise{}, 10.0));
  }

  // A random walk of the angle at rest, 2^14 samples at 10 Hz (1638 s): u for a 100 s dynamic
  // record (tau = 50 s, inside the measured taus) and for an 8000 s one (tau = 4000 s, beyond the
  // largest tau of 204.8 s: the fitted model, with a note). Per record, the truth K sqrt(tau/3)
  // must lie inside the 68 % interval of the octave point nearest tau in about 68 % of 60
  // records (binomial 3 sigma at 60: +-0.18); the mean of u^2 over the records within 30 % of
  // the truth's square (its standard error ~ sqrt(2/edf/60), edf ~ 20 at 51.2 s: 4 %, plus the
  // log-log interpolation's and the fit's bias).
  void randomWalkGivesItsAllanDeviationAtHalfTheRecord() {
    const double q = 1e-3, tau0 = 0.1, K = q / std::sqrt(tau0);
    std::mt19937_64 rng(20261221);
    std::vector<double> inside2, beyond2;
    int covered = 0;
    const int records = 60;
    for (int r = 0; r < records; ++r) {
      const Rest rest = analyseRest(randomWalk(q, 1 << 14, rng), tau0);
      const auto d = dsp::restDrift(rest.noise, 100.0);
      QVERIFY(!d.extrapolated);
      inside2.push_back(d.u_deg * d.u_deg / (K * K * 50.0 / 3.0));
      // The octave point at 51.2 s and its interval.
      for (const auto& p : rest.stability.points)
        if (std::fabs(p.tau_s - 51.2) < 1e-9) {
          const double truth = K * std::sqrt(p.tau_s / 3.0);
          if (p.lower <= truth && truth <= p.upper) ++covered;
        }
      dsp::UncertaintyInputs in;
      in.restNoise = rest.noise;
      const auto budget = dsp::makeBudget(dynamicResult(8000.0), in);
      const auto* c = drift(budget);
      QVERIFY(c);
      QCOMPARE(c->type, 'B');
      QCOMPARE(c->dof, dsp::kTypeBDof);
      QCOMPARE(budget.notes.size(), std::size_t(1));
      QVERIFY(QString::fromStdString(budget.notes[0]).contains("extrapolated"));
      beyond2.push_back(c->u_deg * c->u_deg / (K * K * 4000.0 / 3.0));
    }
    const double share = covered / double(records);
    QVERIFY2(std::fabs(share - 0.683) < 0.18, qPrintable(QString::number(share)));
    QVERIFY2(std::fabs(meanOf(inside2) - 1) < 0.3, qPrintable(QString::number(meanOf(inside2))));
    QVERIFY2(std::fabs(meanOf(beyond2) - 1) < 0.3, qPrintable(QString::number(meanOf(beyond2))));
  }

  // White angle noise s = 0.02 deg at 100 Hz for 100 s; a 60 s dynamic record: u ~
  // s sqrt(0.01 / 30) = 3.7e-4 deg, within 30 % (the octave points near 30 s have edf ~ 6-7), and
  // below 2 % of s: negligible beside the white noise's own share of sigma.
  void whiteNoiseAddsAlmostNothing() {
    const double s = 0.02, tau0 = 0.01;
    std::mt19937_64 rng(5);
    const Rest rest = analyseRest(whiteNoise(s, 10000, rng), tau0);
    const auto d = dsp::restDrift(rest.noise, 60.0);
    const double truth = s * std::sqrt(tau0 / 30.0);
    QVERIFY2(std::fabs(d.u_deg / truth - 1) < 0.3, qPrintable(QString::number(d.u_deg / truth)));
    QVERIFY(d.u_deg < 0.02 * s);
  }

  // Without a rest run the budget is the same as before the component existed.
  void noRestNoiseLeavesTheBudgetAlone() {
    const auto without = dsp::makeBudget(dynamicResult(100.0), {});
    QVERIFY(!drift(without));
    QVERIFY(without.notes.empty());
    dsp::RestNoise n;
    n.tau_s = {1.0, 2.0};
    n.sigma_deg = {0.01, 0.014};
    dsp::UncertaintyInputs in;
    in.restNoise = n;
    const auto with = dsp::makeBudget(dynamicResult(3.0), in);
    QCOMPARE(with.budget.size(), without.budget.size() + 1);
    QVERIFY(with.combined_deg > without.combined_deg);
    QVERIFY(with.notes.empty());  // tau = 1.5 s lies inside the measured taus
  }
};

QTEST_APPLESS_MAIN(TestRestDrift)
#include "tst_rest_drift.moc"
