// The noise model and the intervals on simulated noise whose truth is exact:
//  - white frequency-like noise of standard deviation s at tau0: AVAR(tau) = s^2 tau0 / tau,
//    so N = s sqrt(tau0) (IEEE Std 952 annex C);
//  - a random walk with steps of standard deviation q: AVAR(tau) = q^2 tau / (3 tau0) for
//    tau >> tau0, so K = q / sqrt(tau0).
// Statistical claims are checked by Monte Carlo over many records.
#include <QtTest>
#include <cmath>
#include <random>

#include "dsp/error.h"
#include "noise/stability.h"

using namespace rb::noise;

namespace {

std::vector<double> whiteNoise(double s, std::size_t n, std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, s);
  std::vector<double> v(n);
  for (auto& x : v) x = g(rng);
  return v;
}

}  // namespace

class TestAllanModel : public QObject {
  Q_OBJECT

 private slots:
  // 400 records of white noise, 1024 samples each: the 68.3 % interval of OADEV must cover the
  // exact s sqrt(tau0/tau) in 68.3 % of them; binomial 3-sigma band at 400 records: +-7 %.
  //  - with the noise type known (alpha = 0), at every octave tau: this checks the EDF and the
  //    chi-square bounds;
  //  - with the noise type identified per tau, where at least 64 averages remain (m <= 16): the
  //    identification on fewer points errs often enough to lower the coverage (measured here:
  //    0.60 at 32 averages, 0.54-0.63 below), which the method's users must know.
  void intervalCoverageOnWhiteNoise_data() {
    QTest::addColumn<bool>("known");
    QTest::addColumn<int>("maxM");
    QTest::newRow("noise type known") << true << 256;
    QTest::newRow("noise type identified") << false << 16;
  }
  void intervalCoverageOnWhiteNoise() {
    QFETCH(bool, known);
    QFETCH(int, maxM);
    const double s = 0.01, tau0 = 0.1;
    std::mt19937_64 rng(20261216);
    StabilityOptions o;
    o.deviation = Deviation::Oadev;
    o.tau0_s = tau0;
    if (known) o.fixedAlpha = 0;
    const int records = 400;
    std::vector<int> covered;
    std::vector<int> ms;
    for (int r = 0; r < records; ++r) {
      const auto res = analyzeStability(whiteNoise(s, 1024, rng), o);
      if (covered.empty()) covered.assign(res.points.size(), 0);
      for (std::size_t k = 0; k < res.points.size(); ++k) {
        const auto& p = res.points[k];
        if (ms.size() < res.points.size()) ms.push_back(p.m);
        const double truth = s * std::sqrt(tau0 / p.tau_s);
        if (p.lower <= truth && truth <= p.upper) ++covered[k];
      }
    }
    for (std::size_t k = 0; k < covered.size(); ++k) {
      if (ms[k] > maxM) continue;
      const double share = covered[k] / double(records);
      QVERIFY2(std::fabs(share - 0.683) < 0.07,
               qPrintable(QStringLiteral("m=%1: coverage %2").arg(ms[k]).arg(share)));
    }
  }

  // White noise plus a random walk: the fit recovers N and K. Over 40 records the mean of each
  // estimate lies within 3 standard errors of the truth plus a 5 % allowance for the fit's
  // model bias (the octave points are correlated, so the weights are approximate).
  void fitRecoversWhiteNoiseAndRandomWalk() {
    const double s = 0.02, q = 2e-4, tau0 = 0.05;
    const double trueN = s * std::sqrt(tau0), trueK = q / std::sqrt(tau0);
    std::mt19937_64 rng(7);
    StabilityOptions o;
    o.deviation = Deviation::Oadev;
    o.tau0_s = tau0;
    std::vector<double> ns, ks;
    for (int r = 0; r < 40; ++r) {
      auto v = whiteNoise(s, 20000, rng);
      std::normal_distribution<double> step(0.0, q);
      double walk = 0;
      for (auto& x : v) x += (walk += step(rng));
      const auto res = analyzeStability(v, o);
      QVERIFY(res.model.white.has_value());
      QVERIFY(res.model.randomWalk.has_value());
      ns.push_back(*res.model.white);
      ks.push_back(*res.model.randomWalk);
    }
    auto check = [](const std::vector<double>& x, double truth, const char* what) {
      double m = 0, v = 0;
      for (double a : x) m += a;
      m /= x.size();
      for (double a : x) v += (a - m) * (a - m);
      const double se = std::sqrt(v / (x.size() - 1) / x.size());
      QVERIFY2(
          std::fabs(m - truth) < 3 * se + 0.05 * truth,
          qPrintable(
              QStringLiteral("%1: mean %2, truth %3, se %4").arg(what).arg(m).arg(truth).arg(se)));
    };
    check(ns, trueN, "white noise N");
    check(ks, trueK, "random walk K");
  }

  void refusesShortAndNonFiniteRecords() {
    StabilityOptions o;
    QVERIFY_THROWS_EXCEPTION(rb::Error, analyzeStability(std::vector<double>(10, 1.0), o));
    std::vector<double> v(100, 0.5);
    v[42] = std::nan("");
    try {
      analyzeStability(v, o);
      QFAIL("no exception");
    } catch (const rb::Error& e) {
      QVERIFY2(QString(e.what()).contains("sample 43"), e.what());
    }
  }
};

QTEST_APPLESS_MAIN(TestAllanModel)
#include "tst_allan_model.moc"
