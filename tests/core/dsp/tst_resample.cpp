// Alignment of two records onto one grid: linear functions exactly; sines up to 0.4 of the
// sampling rate, jittered timestamps and gaps within the error bound of linear interpolation,
// which any interpolator worth the name meets (h^2/8 max|x''|, the Taylor remainder).
#include <QtTest>
#include <numbers>
#include <random>

#include "dsp/error.h"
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

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// A sine of amplitude 1 at frequency f sampled at the given times.
dsp::TimedSeries sine(const std::vector<double>& times, double f) {
  dsp::TimedSeries s;
  for (double t : times) s.time_s.push_back(t), s.value.push_back(std::sin(kTwoPi * f * t));
  return s;
}

std::vector<double> uniformTimes(double t0, double dt, std::size_t n) {
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = t0 + dt * static_cast<double>(i);
  return t;
}

// The bound of linear interpolation for a unit sine at f with steps up to h: h^2/8 (2 pi f)^2.
double linearBound(double f, double h) { return h * h / 8.0 * kTwoPi * f * kTwoPi * f; }

// The largest error of a grid series against the unit sine at f, skipping the grid times
// for which `skip` is true.
template <class Skip>
double worstError(const dsp::UniformSeries& u, double f, Skip skip) {
  double worst = 0.0;
  for (std::size_t k = 0; k < u.size(); ++k) {
    const double t = u.start_s + static_cast<double>(k) / u.rate_hz;
    if (!skip(t)) worst = std::max(worst, std::fabs(u.value[k] - std::sin(kTwoPi * f * t)));
  }
  return worst;
}

}  // namespace

class TestResample : public QObject {
  Q_OBJECT
 private slots:
  void alignsOverTheOverlapAtTheLowerRate() {
    const auto ref = line(10.0, 0.01, 5000, 0.5, 1.0);   // 100 Hz, 10 .. 59.99 s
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

  // 10 Hz records of sines at 0.05, 0.2 and 0.4 of the rate, onto a 7.3 Hz grid that never
  // falls on a sample. Tolerance: the linear bound h^2/8 (2 pi f)^2 (0.0123, 0.197, 0.790),
  // plus 1e-12 of rounding.
  void sinesNearTheBandEdge_data() {
    QTest::addColumn<double>("frequency");
    QTest::newRow("0.05 fs") << 0.5;
    QTest::newRow("0.2 fs") << 2.0;
    QTest::newRow("0.4 fs") << 4.0;
  }
  void sinesNearTheBandEdge() {
    QFETCH(double, frequency);
    const auto ref = sine(uniformTimes(0.0, 0.1, 600), frequency);
    const auto dev = sine(uniformTimes(0.037, 0.1, 600), frequency);
    dsp::AlignOptions o;
    o.rateHz = 7.3;
    const auto a = dsp::alignRecords(ref, dev, o);
    QVERIFY(a.reference.size() > 400);
    const double bound = linearBound(frequency, 0.1) + 1e-12;
    const auto none = [](double) { return false; };
    const double r = worstError(a.reference, frequency, none), d = worstError(a.device, frequency, none);
    QVERIFY2(r <= bound && d <= bound, qPrintable(QString("%1 %2 > %3").arg(r).arg(d).arg(bound)));
  }

  // Timestamps jittered by up to +-30 % of the 20 ms step (a logger's receive times), values
  // the sine at the true times. Tolerance: the linear bound with the longest step, 1.6 x 20 ms.
  void jitteredTimestamps() {
    std::mt19937_64 rng(1406);
    std::uniform_real_distribution<double> jitter(-0.3, 0.3);
    std::vector<double> times = uniformTimes(0.0, 0.02, 3000);
    for (std::size_t i = 1; i + 1 < times.size(); ++i) times[i] += 0.02 * jitter(rng);
    const double f = 1.5;  // 0.03 of the rate: roll-band motion of a 50 Hz sensor, fast
    const auto dev = sine(times, f);
    const auto ref = sine(uniformTimes(0.0, 0.01, 6000), f);
    dsp::AlignOptions o;
    o.rateHz = 33.0;
    const auto a = dsp::alignRecords(ref, dev, o);
    QVERIFY(a.gaps.empty());  // no step reaches 3 x the median
    const double bound = linearBound(f, 1.6 * 0.02) + 1e-12;
    const double worst = worstError(a.device, f, [](double) { return false; });
    QVERIFY2(worst <= bound, qPrintable(QString("%1 > %2").arg(worst).arg(bound)));
  }

  // A 10 Hz record with 8 s missing: the gap is reported where it is, and away from it (1 s,
  // more than any interpolator's half-width here) the values keep the linear bound for 10 Hz.
  // What the grid holds inside the gap is not asserted: no interpolator can know it.
  void gapIsReportedAndTheRestIsIntact() {
    std::vector<double> times;
    for (double t : uniformTimes(0.0, 0.1, 1200))
      if (t < 40.0 - 1e-9 || t > 48.0 - 1e-9) times.push_back(t);
    const double f = 0.2;
    const auto ref = sine(uniformTimes(0.0, 0.05, 2400), f);
    const auto dev = sine(times, f);
    dsp::AlignOptions o;
    o.rateHz = 9.0;
    const auto a = dsp::alignRecords(ref, dev, o);
    QCOMPARE(a.gaps.size(), std::size_t(1));
    QCOMPARE(a.gaps[0].record, std::string("device"));
    QCOMPARE(a.gaps[0].index, std::size_t(400));        // the sample at 48 s
    QVERIFY(std::fabs(a.gaps[0].start_s - 39.9) < 1e-9);  // the last sample before it
    QVERIFY(std::fabs(a.gaps[0].length_s - 8.1) < 1e-9);
    const double bound = linearBound(f, 0.1) + 1e-12;
    const double worst = worstError(a.device, f, [](double t) { return t > 38.9 && t < 49.0; });
    QVERIFY2(worst <= bound, qPrintable(QString("%1 > %2").arg(worst).arg(bound)));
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
      case 0: dev.time_s[5] = 3.5; break;
      case 1: dev.time_s[3] = dev.time_s[2]; break;
      case 2: dev = line(100.0, 1.0, 10, 1.0, 0.0); break;
      case 3: dev = line(0.0, 1.0, 1, 1.0, 0.0); break;
      case 4: ref.value[2] = std::nan(""); break;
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
