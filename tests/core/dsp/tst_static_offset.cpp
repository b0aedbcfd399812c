// The static offset at rest and the dynamic bias (issue 11, docs/method.md "Dynamic bias"):
// analytic records whose offset at rest and extra bias in motion are known exactly, and a Monte
// Carlo check that the offset's uncertainty covers the truth with coloured noise at rest.
#include <QtTest>

#include <cmath>
#include <numbers>
#include <random>

#include "dsp/record_analysis.h"
#include "dsp/static_offset.h"

using namespace rb;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRest_s = 30.0, kMotion_s = 240.0;  // 30 periods of 8 s
constexpr double kLevel = 1.0, kOffset = 0.05, kMotionBias = 0.03, kNoise = 0.01;

// Rest at kLevel, 30 periods of an 8 s sine of 8 deg, rest again.
double stand(double t) {
  if (t < kRest_s || t > kRest_s + kMotion_s) return kLevel;
  return kLevel + 8.0 * std::sin(2.0 * kPi * (t - kRest_s) / 8.0);
}

bool moving(double t) {
  return t > kRest_s && t < kRest_s + kMotion_s;
}

dsp::TimedSeries sampled(double rate, double from, double to, double (*f)(double)) {
  dsp::TimedSeries s;
  for (double t = from; t <= to; t += 1.0 / rate) {
    s.time_s.push_back(t);
    s.value.push_back(f(t));
  }
  return s;
}

// The device at 10 Hz: the stand plus the offset, plus the extra bias in motion, plus noise.
dsp::TimedSeries device(double from, double to, std::mt19937& rng) {
  std::normal_distribution<double> w(0.0, kNoise);
  dsp::TimedSeries d = sampled(10.0, from + 0.013, to, stand);
  for (std::size_t k = 0; k < d.size(); ++k)
    d.value[k] += kOffset + (moving(d.time_s[k]) ? kMotionBias : 0.0) + w(rng);
  return d;
}

}  // namespace

class TestStaticOffset : public QObject {
  Q_OBJECT
 private slots:
  void restSpansAreFoundAndSettlingIsLeftOut() {
    const auto spans = dsp::findRestSpans(sampled(100.0, 0.0, 300.0, stand));
    QCOMPARE(spans.size(), std::size_t{2});
    QVERIFY(std::fabs(spans[0].begin_s) < 1e-9);
    QVERIFY(std::fabs(spans[0].from_s - 0.25 * kRest_s) < 0.02);
    QVERIFY(std::fabs(spans[0].to_s - kRest_s) < 0.02);
    QVERIFY(std::fabs(spans[1].begin_s - (kRest_s + kMotion_s)) < 0.02);
    // The turning points of the sine are still for far less than 2 s: no span there.
    const auto none = dsp::findRestSpans(sampled(100.0, 40.0, 250.0, stand));
    QVERIFY(none.empty());
  }

  // The whole record, rest and motion, analysed at once (the CLI's case).
  void dynamicBiasIsTheMotionsMeanMinusTheOffsetAtRest() {
    std::mt19937 rng(7);
    const auto x = sampled(100.0, 0.0, 300.0, stand);
    const auto r = dsp::analyzeRecords(x, device(0.0, 300.0, rng)).result;
    QVERIFY(r.staticOffset);
    const double u = r.staticOffset->uncertainty_deg;
    qInfo("offset at rest %.5f (u %.5f), dynamic bias %.5f (u %.5f), sigma %.5f, total %.5f",
          r.staticOffset->offset_deg, u, r.dynamicBias_deg, r.dynamicBiasUncertainty_deg,
          r.errorRms_deg, r.totalError_deg);
    QVERIFY(std::fabs(r.staticOffset->offset_deg - kOffset) < 4.0 * u);
    // 450 settled samples of white noise: u = 0.01 / sqrt(450) = 4.7e-4.
    QVERIFY(u > 3e-4 && u < 7e-4);
    QVERIFY(std::fabs(r.dynamicBias_deg - kMotionBias) < 4.0 * r.dynamicBiasUncertainty_deg);
    QVERIFY(std::fabs(r.dynamicBias_deg - kMotionBias) < 2e-3);
    QCOMPARE(r.totalError_deg, std::hypot(r.dynamicBias_deg, r.errorRms_deg));
    QVERIFY(r.totalErrorUncertainty_deg > 0.0);
  }

  // A session's case: the analysed window is all motion, the rest lies before it.
  void restOutsideTheWindowGivesTheOffset() {
    std::mt19937 rng(8);
    const auto x = sampled(100.0, 0.0, 300.0, stand);
    const auto y = device(0.0, 300.0, rng);
    const auto rest = dsp::measureStaticOffset(dsp::timeWindow(x, 0.0, kRest_s),
                                               dsp::timeWindow(y, 0.0, kRest_s));
    QVERIFY(rest);
    const double from = kRest_s + 8.0, to = kRest_s + kMotion_s - 8.0;
    const auto r = dsp::analyzeRecords(dsp::timeWindow(x, from, to), dsp::timeWindow(y, from, to),
                                       {}, {}, rest)
                       .result;
    QVERIFY(std::fabs(r.bias_deg - (kOffset + kMotionBias)) < 1e-3);
    QVERIFY(std::fabs(r.dynamicBias_deg - kMotionBias) < 2e-3);
    QCOMPARE(r.dynamicBias_deg, r.bias_deg - rest->offset_deg);
  }

  void withoutRestTheDynamicBiasIsTheMean() {
    std::mt19937 rng(9);
    const double from = kRest_s + 8.0, to = kRest_s + kMotion_s - 8.0;
    const auto r =
        dsp::analyzeRecords(sampled(100.0, from, to, stand), device(from, to, rng)).result;
    QVERIFY(!r.staticOffset);
    QCOMPARE(r.dynamicBias_deg, r.bias_deg);
    QCOMPARE(r.dynamicBiasUncertainty_deg, r.biasUncertainty_deg);
  }

  // 400 rests of 20 s at 10 Hz with AR(1) noise (phi = 0.7, so n_eff = n * 0.3 / 1.7): the
  // interval offset +- 1.96 u covers the truth in 95 % of them, within 92-98 %.
  void offsetUncertaintyCoversWithColouredNoise() {
    std::mt19937 rng(20261220);
    std::normal_distribution<double> w(0.0, kNoise);
    const dsp::TimedSeries x = sampled(100.0, 0.0, 20.0, [](double) { return kLevel; });
    int covered = 0;
    constexpr int kRecords = 400;
    for (int i = 0; i < kRecords; ++i) {
      dsp::TimedSeries y = sampled(10.0, 0.0, 20.0, [](double) { return kLevel + kOffset; });
      double ar = w(rng) / std::sqrt(1.0 - 0.49);
      for (double& v : y.value) {
        ar = 0.7 * ar + w(rng);
        v += ar;
      }
      const auto o = dsp::measureStaticOffset(x, y);
      QVERIFY(o);
      if (std::fabs(o->offset_deg - kOffset) <= 1.96 * o->uncertainty_deg) ++covered;
    }
    const double coverage = static_cast<double>(covered) / kRecords;
    qInfo("static offset, AR(1) noise: coverage %.1f %% of %d rests", 100 * coverage, kRecords);
    QVERIFY2(coverage >= 0.92 && coverage <= 0.98, qPrintable(QString::number(coverage)));
  }
};

QTEST_APPLESS_MAIN(TestStaticOffset)
#include "tst_static_offset.moc"
