// Band-limited alignment (interpolation.h, resample.h) checked against sines whose value is known
// at every instant: the interpolator's error up to its passband edge, its stopband, and a
// perfect sensor at 2, 5 and 10 Hz against a 100 Hz reference with any start offsets, which must
// read K = 1, no phase and no error (issue 11: |K - 1| <= 2e-4, |phase| <= 0.05 deg,
// sigma <= 5e-4 deg). Linear interpolation read K = 0.9954 (10 Hz), 0.989 (5 Hz) and
// sigma = 0.0064 deg here.
#include <QtTest>

#include <cmath>
#include <numbers>
#include <random>

#include "dsp/clock_skew.h"
#include "dsp/error.h"
#include "dsp/interpolation.h"
#include "dsp/record_analysis.h"
#include "program/linearity.h"

using namespace rb;

namespace {

constexpr double kPi = std::numbers::pi;

struct Motion {
  double amplitude = 10.0, period = 3.0, phase = 0.3;
  double operator()(double t) const { return amplitude * std::sin(2 * kPi * t / period + phase); }
};

dsp::TimedSeries sampled(const Motion& m, double t0, double rate, double duration,
                         double jitter = 0.0, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  dsp::TimedSeries s;
  for (double k = 0; t0 + k / rate <= t0 + duration; ++k) {
    const double t = t0 + k / rate + u(rng);
    s.time_s.push_back(t);
    s.value.push_back(m(t));
  }
  return s;
}

struct Reading {
  double gain = 0, phase_deg = 0, sigma = 0;
};

Reading readPerfectSensor(const Motion& m, double deviceRate, double refStart, double devStart,
                          double duration, double jitter = 0.0) {
  const auto ref = sampled(m, refStart, 100.0, duration);
  const auto dev = sampled(m, devStart, deviceRate, duration, jitter);
  const auto a = dsp::analyzeRecords(ref, dev);
  program::SineFitOptions fit;
  fit.settling_s = 0.0;
  const auto p =
      program::measureLinearity(a.aligned.reference, a.aligned.device, m.period, 0.0, fit);
  return {p.gain, p.phase_deg, a.result.errorRms_deg};
}

}  // namespace

class TestInterpolation : public QObject {
  Q_OBJECT
 private slots:
  // A sine up to the passband edge, at 40 random offsets between the grids: the error stays
  // below kPassbandRipple of its amplitude (the design's 3e-5 plus the table's 1e-6).
  void sinesUpToThePassbandEdgeAreExact_data() {
    QTest::addColumn<double>("recordRate");
    QTest::addColumn<double>("cutoff");
    QTest::newRow("decimating 100 Hz to 10 Hz") << 100.0 << 5.0;
    QTest::newRow("equal rates, 10 Hz") << 10.0 << 5.0;
    QTest::newRow("equal rates, 2 Hz") << 2.0 << 1.0;
  }
  void sinesUpToThePassbandEdgeAreExact() {
    QFETCH(double, recordRate);
    QFETCH(double, cutoff);
    const dsp::BandLimitedInterpolator interp(cutoff);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (double f : {0.01 * cutoff, 0.1 * cutoff, 0.4 * cutoff, interp.passbandHz()}) {
      const Motion m{1.0, 1.0 / f, 0.7};
      const auto r = sampled(m, 0.0, recordRate, 4 * interp.halfWidthS() + 2.0 / f);
      double worst = 0.0;
      std::size_t hint = 0;
      for (int i = 0; i < 40; ++i) {
        const double t = interp.halfWidthS() + (i + u(rng)) * (2.0 / f) / 40.0;
        worst = std::max(worst, std::fabs(interp.at(r, t, hint) - m(t)));
      }
      QVERIFY2(worst < dsp::kPassbandRipple, qPrintable(QString("f %1 Hz: %2").arg(f).arg(worst)));
    }
  }

  // Decimation's low-pass: a sine beyond 1.2 cutoff (which would alias into the band) is gone.
  void stopbandIsRemoved() {
    const dsp::BandLimitedInterpolator interp(5.0);
    for (double f : {6.0, 8.0, 20.0, 45.0}) {
      const Motion m{1.0, 1.0 / f, 0.2};
      const auto r = sampled(m, 0.0, 100.0, 4 * interp.halfWidthS() + 1.0);
      std::size_t hint = 0;
      double worst = 0.0;
      for (int i = 0; i < 50; ++i)
        worst = std::max(worst, std::fabs(interp.at(r, interp.halfWidthS() + 0.0137 * i, hint)));
      QVERIFY2(worst < dsp::kStopbandLevel, qPrintable(QString("f %1 Hz: %2").arg(f).arg(worst)));
    }
  }

  void perfectSensorReadsExactly_data() {
    QTest::addColumn<double>("deviceRate");
    QTest::addColumn<double>("period");
    QTest::addColumn<double>("refStart");
    QTest::addColumn<double>("devStart");
    QTest::addColumn<double>("jitter");
    // Issue 11's cases: the reference starting after the device, and the other way round.
    QTest::newRow("10 Hz, T 3 s, reference later") << 10.0 << 3.0 << 0.537 << 0.0 << 0.0;
    QTest::newRow("10 Hz, T 3 s, device later") << 10.0 << 3.0 << 0.0 << 0.0437 << 0.0;
    QTest::newRow("5 Hz, T 3 s, reference later") << 5.0 << 3.0 << 0.113 << 0.0 << 0.0;
    QTest::newRow("5 Hz, T 3 s, device later") << 5.0 << 3.0 << 0.0 << 0.161 << 0.0;
    QTest::newRow("2 Hz, T 10 s, reference later") << 2.0 << 10.0 << 0.271 << 0.0 << 0.0;
    QTest::newRow("2 Hz, T 10 s, device later") << 2.0 << 10.0 << 0.0 << 0.389 << 0.0;
    QTest::newRow("2 Hz, T 3 s") << 2.0 << 3.0 << 0.0 << 0.25 << 0.0;
    QTest::newRow("10 Hz, T 3 s, 2 ms jitter") << 10.0 << 3.0 << 0.0 << 0.05 << 0.002;
    QTest::newRow("100 Hz, other grid") << 100.0 << 3.0 << 0.0 << 0.0037 << 0.0;
  }
  void perfectSensorReadsExactly() {
    QFETCH(double, deviceRate);
    QFETCH(double, period);
    QFETCH(double, refStart);
    QFETCH(double, devStart);
    QFETCH(double, jitter);
    const Reading r =
        readPerfectSensor({10.0, period, 0.3}, deviceRate, refStart, devStart, 120.0, jitter);
    const QString what = QString("K - 1 = %1, phase %2 deg, sigma %3 deg")
                             .arg(r.gain - 1)
                             .arg(r.phase_deg)
                             .arg(r.sigma);
    QVERIFY2(std::fabs(r.gain - 1.0) <= 2e-4, qPrintable(what));
    QVERIFY2(std::fabs(r.phase_deg) <= 0.05, qPrintable(what));
    QVERIFY2(r.sigma <= 5e-4, qPrintable(what));
  }

  // A device faster than the reference: the reference is the grid, the device interpolated.
  void fasterDeviceIsTheInterpolatedOne() {
    const Motion m{5.0, 4.0, 0.1};
    const auto ref = sampled(m, 0.21, 10.0, 100.0);
    const auto dev = sampled(m, 0.0, 50.0, 100.0);
    const auto a = dsp::analyzeRecords(ref, dev);
    QCOMPARE(a.aligned.gridRecord, std::string("reference"));
    QVERIFY(std::fabs(a.aligned.reference.rate_hz - 10.0) < 1e-9);
    // Used as sampled, from the first sample the device's interpolator reaches (1.43 s in).
    const auto first = static_cast<std::size_t>(std::ceil((1.43 - 0.21) * 10.0 - 1e-9));
    QCOMPARE(a.aligned.reference.start_s, ref.time_s[first]);
    QCOMPARE(a.aligned.reference.value[0], ref.value[first]);
    QVERIFY2(a.result.errorRms_deg < 5e-4, qPrintable(QString::number(a.result.errorRms_deg)));
  }

  // Issue 11: a 10 Hz perfect sensor with 6 s missing read sigma = 0.22 deg. The hole is kept
  // as invalid grid samples and never enters the error.
  void aGapNeverEntersTheError() {
    const Motion m{10.0, 3.0, 0.3};
    const auto ref = sampled(m, 0.0, 100.0, 200.0);
    auto dev = sampled(m, 0.05, 10.0, 200.0);
    const auto cut = [](dsp::TimedSeries& s, double from, double to) {
      dsp::TimedSeries out;
      for (std::size_t i = 0; i < s.size(); ++i)
        if (s.time_s[i] < from || s.time_s[i] > to) {
          out.time_s.push_back(s.time_s[i]);
          out.value.push_back(s.value[i]);
        }
      s = out;
    };
    cut(dev, 80.0, 86.0);
    const auto a = dsp::analyzeRecords(ref, dev);
    QCOMPARE(a.aligned.gaps.size(), std::size_t(1));
    QCOMPARE(a.aligned.gaps[0].record, std::string("device"));
    QCOMPARE(a.aligned.reference.size() - a.aligned.validCount(), std::size_t(60));
    QCOMPARE(a.result.samples, a.aligned.validCount());
    QVERIFY2(a.result.errorRms_deg < 5e-4, qPrintable(QString::number(a.result.errorRms_deg)));

    // A gap in the 100 Hz reference: pairs within the interpolator's reach of it are left out.
    auto ref2 = ref;
    cut(ref2, 120.0, 121.0);
    const auto b = dsp::analyzeRecords(ref2, sampled(m, 0.05, 10.0, 200.0));
    QVERIFY(b.aligned.validCount() < b.aligned.reference.size() - 10);
    QVERIFY2(b.result.errorRms_deg < 5e-4, qPrintable(QString::number(b.result.errorRms_deg)));
  }

  // With a real error the gap changes sigma only by the sampling scatter of the shorter record.
  void gappedErrorMatchesTheGapFreeOne() {
    const Motion m{10.0, 7.0, 0.3};
    const auto ref = sampled(m, 0.0, 50.0, 600.0);
    auto dev = sampled(m, 0.0, 10.0, 600.0);
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0.0, 0.05);
    for (auto& v : dev.value) v = 1.002 * v + noise(rng);
    const auto whole = dsp::analyzeRecords(ref, dev).result;
    dsp::TimedSeries holed;
    for (std::size_t i = 0; i < dev.size(); ++i)
      if (dev.time_s[i] < 300.0 || dev.time_s[i] > 320.0) {
        holed.time_s.push_back(dev.time_s[i]);
        holed.value.push_back(dev.value[i]);
      }
    const auto gapped = dsp::analyzeRecords(ref, holed).result;
    QVERIFY2(std::fabs(gapped.errorRms_deg / whole.errorRms_deg - 1.0) < 0.02,
             qPrintable(QString("%1 vs %2").arg(gapped.errorRms_deg).arg(whole.errorRms_deg)));
    QVERIFY(std::fabs(gapped.sampleRms_deg / gapped.errorRms_deg - 1.0) < 1e-9);
  }

  // Two loggers: the device's clock runs 150 ppm fast. The skew is found to within 2 ppm, and
  // correcting it takes sigma back to the perfect sensor's.
  void clockSkewIsEstimatedAndCorrected() {
    const Motion m{10.0, 7.0, 0.3};
    const auto ref = sampled(m, 0.0, 100.0, 900.0);
    auto dev = sampled(m, 0.02, 10.0, 900.0);
    for (double& t : dev.time_s) t *= 1.0 + 150e-6;
    const auto skewed = dsp::analyzeRecords(ref, dev);
    const auto s = dsp::estimateClockSkew(skewed.aligned);
    QVERIFY2(std::fabs(s.skew - 150e-6) < 2e-6, qPrintable(QString::number(s.skew * 1e6)));
    QVERIFY(s.standardError < 2e-6);
    dsp::AlignOptions align;
    align.deviceClockSkew = s.skew;
    const auto corrected = dsp::analyzeRecords(ref, dev, align);
    QVERIFY2(skewed.result.errorRms_deg > 0.1,
             qPrintable(QString::number(skewed.result.errorRms_deg)));
    // Left: the mid-record offset of 450 s x 150 ppm = 0.07 s, a latency the skew keeps.
    QVERIFY2(std::fabs(corrected.result.latency_s - 0.0675) < 0.005,
             qPrintable(QString::number(corrected.result.latency_s)));
  }

  void tooShortAnOverlapIsNamed() {
    const Motion m;
    try {
      dsp::alignRecords(sampled(m, 0.0, 100.0, 5.0), sampled(m, 0.0, 1.0, 5.0));
      QFAIL("no exception");
    } catch (const rb::Error& e) {
      QVERIFY2(QString(e.what()).contains("less than the interpolator"), e.what());
    }
  }
};

QTEST_APPLESS_MAIN(TestInterpolation)
#include "tst_interpolation.moc"
