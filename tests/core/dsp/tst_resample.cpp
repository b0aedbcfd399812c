// Alignment of two records onto one grid: linear functions are interpolated exactly; sines up to
// the interpolator's passband edge, from a record with jittered times or with single samples
// missing (steps below the gap threshold), come out within stated bounds of their known values.
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "dsp/error.h"
#include "dsp/interpolation.h"
#include "dsp/resample.h"

using namespace rb;

namespace {

dsp::TimedSeries line(double t0, double dt, std::size_t n, double slope, double offset) {
  dsp::TimedSeries s;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = t0 + dt * static_cast<double>(i);
    s.time_s.push_back(t);
    s.value.push_back(offset + slope * t);
  }
  return s;
}

constexpr double kPi = std::numbers::pi;

// A unit sine at f_hz sampled at `rate` from t0 for `duration`, times jittered uniformly by
// ±jitter of a step (the value is the sine's at the jittered time: what a logger stamps), and
// every `dropEvery`-th sample left out (0: none).
dsp::TimedSeries sine(double f_hz, double t0, double rate, double duration, double jitter = 0.0,
                      std::size_t dropEvery = 0, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  dsp::TimedSeries s;
  const auto n = static_cast<std::size_t>(duration * rate);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = t0 + (static_cast<double>(i) + u(rng)) / rate;
    if (dropEvery > 0 && i % dropEvery == dropEvery / 2) continue;
    s.time_s.push_back(t);
    s.value.push_back(std::sin(2.0 * kPi * f_hz * t + 0.4));
  }
  return s;
}

// The largest error of the aligned reference against the sine's value at each valid grid time.
double worstReferenceError(const dsp::AlignedPair& a, double f_hz) {
  double worst = 0.0;
  for (std::size_t k = 0; k < a.reference.size(); ++k) {
    if (!a.valid.empty() && !a.valid[k]) continue;
    const double t = a.reference.start_s + static_cast<double>(k) / a.reference.rate_hz;
    worst = std::max(worst, std::fabs(a.reference.value[k] - std::sin(2.0 * kPi * f_hz * t + 0.4)));
  }
  return worst;
}

}  // namespace

class TestResample : public QObject {
  Q_OBJECT
 private:
  static void frequencies() {
    QTest::addColumn<double>("f");
    for (double f : {0.1, 1.0, 2.5, 4.0}) QTest::newRow(qPrintable(QString("%1 Hz").arg(f))) << f;
  }

 private slots:
  void alignsOverTheOverlapAtTheLowerRate() {
    const auto ref = line(10.0, 0.01, 5000, 0.5, 1.0);    // 100 Hz, 10 .. 59.99 s
    const auto dev = line(12.345, 0.04, 1000, 0.5, 2.0);  // 25 Hz, 12.345 .. 52.305 s
    const auto a = dsp::alignRecords(ref, dev);
    QVERIFY(std::fabs(a.reference.rate_hz - 25.0) < 1e-9);
    QCOMPARE(a.reference.start_s, 12.345);
    QCOMPARE(a.reference.size(), a.device.size());
    QCOMPARE(a.reference.size(), std::size_t(1000));
    for (std::size_t k = 0; k < a.reference.size(); ++k) {
      const double t = a.reference.start_s + static_cast<double>(k) / a.reference.rate_hz;
      QVERIFY(std::fabs(a.reference.value[k] - (1.0 + 0.5 * t)) < 1e-9);
      QVERIFY(std::fabs(a.device.value[k] - (2.0 + 0.5 * t)) < 1e-9);
    }
    QVERIFY(a.gaps.empty());
  }

  // A 100 Hz reference onto a 10 Hz device grid: sines at 0.1 Hz (roll) up to the passband edge
  // (0.8 of the grid's Nyquist frequency, 4 Hz), with the device starting between samples.
  // Bound: the interpolator's design ripple, 5e-5 of the amplitude (interpolation.h). Linear
  // interpolation of the same record errs by (2 pi f / 100 Hz)^2 / 8 = 2e-3 at 4 Hz.
  void sinesUpToThePassbandEdge_data() { frequencies(); }
  void sinesUpToThePassbandEdge() {
    QFETCH(double, f);
    const auto a = dsp::alignRecords(sine(f, 0.0, 100.0, 60.0), sine(f, 0.0537, 10.0, 55.0));
    QCOMPARE(a.interpolationPassbandHz, 4.0);
    const double worst = worstReferenceError(a, f);
    QVERIFY2(worst < dsp::kPassbandRipple, qPrintable(QString::number(worst)));
  }

  // The same with the reference's times jittered by ±30 % of its 10 ms step, as a logger on a
  // busy PC stamps them. The record is first put on its own median step by cubic interpolation
  // (the kernel's sum is a quadrature of uniform samples: on the jittered times it erred by
  // 1.8e-3 of the amplitude at 0.1 Hz and 3.8e-2 at 4 Hz). Bound: the design ripple in the roll
  // band (<= 1 Hz), and above it a seventh of linear interpolation's 2e-3 at 4 Hz.
  void jitteredTimes_data() { frequencies(); }
  void jitteredTimes() {
    QFETCH(double, f);
    const auto a = dsp::alignRecords(sine(f, 0.0, 100.0, 60.0, 0.3), sine(f, 0.0537, 10.0, 55.0));
    QVERIFY(a.gaps.empty());
    const double worst = worstReferenceError(a, f);
    const double bound = f <= 1.0 ? dsp::kPassbandRipple : 3e-4;
    QVERIFY2(worst < bound, qPrintable(QString("%1 (bound %2)").arg(worst).arg(bound)));
  }

  // Single samples missing from the reference (every 37th: a step of 2 periods, below the
  // 3-period gap threshold, so no gap is reported and every grid time stays valid). They erred by
  // 3.5e-3 at 0.1 Hz and 8.0e-2 at 4 Hz before the cubic step. Bounds as for jitter.
  void missingSingleSamples_data() { frequencies(); }
  void missingSingleSamples() {
    QFETCH(double, f);
    const auto a =
        dsp::alignRecords(sine(f, 0.0, 100.0, 60.0, 0.0, 37), sine(f, 0.0537, 10.0, 55.0));
    QVERIFY(a.gaps.empty());
    QCOMPARE(a.validCount(), a.reference.size());
    const double worst = worstReferenceError(a, f);
    const double bound = f <= 1.0 ? dsp::kPassbandRipple : 3e-4;
    QVERIFY2(worst < bound, qPrintable(QString("%1 (bound %2)").arg(worst).arg(bound)));
  }

  // Both records near 10 Hz (the device at 9.95 Hz, so that it is the grid whatever the jittered
  // record's median step), the reference's times jittered by ±30 %: a roll-band sine (0.1 and
  // 0.2 Hz) comes out within the design ripple. (Near the records' own Nyquist frequency a cubic
  // cannot rebuild irregular samples: 7.8e-3 at 1 Hz, so the bound is for the roll band only.)
  void jitteredTimesAtEqualRates() {
    for (double f : {0.1, 0.2}) {
      const auto a =
          dsp::alignRecords(sine(f, 0.0, 10.0, 120.0, 0.3), sine(f, 0.0537, 9.95, 115.0));
      QCOMPARE(a.gridRecord, std::string("device"));
      const double worst = worstReferenceError(a, f);
      QVERIFY2(worst < dsp::kPassbandRipple, qPrintable(QString("%1 Hz: %2").arg(f).arg(worst)));
    }
  }

  // A burst: pairs of stamps 1 us apart every 50 samples (frames that queued behind a stall),
  // with 0.02 deg of noise on each value. The cubic through crowded nodes would amplify the
  // noise by the ratio of the spacings (1e4); there the step is linear, bounded by its samples.
  void crowdedStampsStayBounded() {
    const double f = 0.1;
    auto ref = sine(f, 0.0, 100.0, 120.0);
    std::mt19937 rng(5);
    std::normal_distribution<double> noise(0.0, 0.02);
    for (std::size_t i = 50; i + 1 < ref.size(); i += 50) ref.time_s[i] = ref.time_s[i + 1] - 1e-6;
    for (auto& v : ref.value) v += noise(rng);
    const auto a = dsp::alignRecords(ref, sine(f, 0.0537, 10.0, 115.0));
    const double worst = worstReferenceError(a, f);
    // The kernel averages the noise down; 5 sigma of one sample is far above what it leaves.
    QVERIFY2(worst < 0.1, qPrintable(QString::number(worst)));
  }

  void reportsGaps() {
    auto ref = line(0.0, 1.0, 100, 0.0, 0.0);
    for (std::size_t i = 50; i < ref.size(); ++i) ref.time_s[i] += 7.0;  // 8 s step at sample 50
    const auto dev = line(0.0, 1.0, 120, 0.0, 0.0);
    const auto a = dsp::alignRecords(ref, dev);
    QCOMPARE(a.gaps.size(), std::size_t(1));
    QCOMPARE(a.gaps[0].record, std::string("reference"));
    QCOMPARE(a.gaps[0].index, std::size_t(50));
    QCOMPARE(a.gaps[0].length_s, 8.0);
  }

  // The median step, by its count of few distinct values or by selection, is the middle one of
  // the sorted steps: stamps written as "%.3f" (a handful of rounded values of 1 ms, the
  // counted path), the same with one step in 50 doubled (the median stays 1 ms), and jittered
  // stamps (every step distinct, the selection).
  void medianRateIsTheMiddleStep() {
    std::mt19937 random(7);
    std::normal_distribution<double> jitter(0.0, 1e-5);
    for (int kind = 0; kind < 3; ++kind) {
      dsp::TimedSeries r;
      double t = 0.0;
      for (int i = 0; i < 20001; ++i) {
        r.time_s.push_back(kind == 2 ? t + jitter(random) : std::round(t * 1000.0) / 1000.0);
        r.value.push_back(0.0);
        t += kind == 1 && i % 50 == 49 ? 0.002 : 0.001;
      }
      std::vector<double> steps;
      for (std::size_t i = 1; i < r.time_s.size(); ++i)
        steps.push_back(r.time_s[i] - r.time_s[i - 1]);
      std::sort(steps.begin(), steps.end());
      QCOMPARE(dsp::medianRate(r), 1.0 / steps[steps.size() / 2]);
      QVERIFY(std::fabs(dsp::medianRate(r) - 1000.0) < 1.0);
    }
  }

  void rejectsUnusableRecords_data() {
    QTest::addColumn<int>("defect");
    QTest::addColumn<QString>("message");
    QTest::newRow("non-monotonic time") << 0 << "not increasing at sample 5";
    QTest::newRow("repeated time") << 1 << "not increasing at sample 3";
    QTest::newRow("no overlap") << 2 << "do not overlap";
    QTest::newRow("one sample") << 3 << "fewer than 2 samples";
    QTest::newRow("NaN value") << 4 << "non-finite value at sample 2";
  }
  void rejectsUnusableRecords() {
    QFETCH(int, defect);
    QFETCH(QString, message);
    auto ref = line(0.0, 1.0, 10, 1.0, 0.0);
    auto dev = line(0.0, 1.0, 10, 1.0, 0.0);
    switch (defect) {
      case 0:
        dev.time_s[5] = 3.5;
        break;
      case 1:
        dev.time_s[3] = dev.time_s[2];
        break;
      case 2:
        dev = line(100.0, 1.0, 10, 1.0, 0.0);
        break;
      case 3:
        dev = line(0.0, 1.0, 1, 1.0, 0.0);
        break;
      case 4:
        ref.value[2] = std::nan("");
        break;
    }
    try {
      dsp::alignRecords(ref, dev);
      QFAIL("no exception");
    } catch (const rb::Error& e) {
      QVERIFY2(QString(e.what()).contains(message), e.what());
    }
  }
};

QTEST_APPLESS_MAIN(TestResample)
#include "tst_resample.moc"
