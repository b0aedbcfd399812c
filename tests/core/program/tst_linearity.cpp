// Stage 1: the sine fit, the K(T, A) table and the multisine variant, on simulated runs whose gain
// and phase are known exactly.
#include <QTest>
#include <cmath>
#include <numbers>
#include <random>

#include "dsp/error.h"
#include "dsp/resample.h"
#include "program/linearity.h"
#include "program/program_eval.h"
#include "program/servo_model.h"

using namespace rb;
using namespace rb::program;

namespace {

constexpr double kPi = std::numbers::pi;

struct Run {
  dsp::UniformSeries reference, device;
};

// No tone's 1st..3rd harmonic on another's 1st..3rd (grid indices m).
void verifyHarmonicsApart(const std::vector<double>& m) {
  for (std::size_t i = 0; i < m.size(); ++i)
    for (std::size_t j = 0; j < m.size(); ++j)
      for (double h : {1.0, 2.0, 3.0})
        for (double g : {1.0, 2.0, 3.0})
          if (i != j) QVERIFY(std::abs(h * m[i] - g * m[j]) >= 1.0);
}

// x = A sin(w t), y = K A sin(w t + phase) + drift t + noise; rate 100 Hz.
Run harmonicRun(double period, double amplitude, double gain, double phaseDeg, double noise,
                double duration, std::uint64_t seed, double drift = 0.0,
                double secondHarmonic = 0.0) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, noise);
  Run r{{0.0, 100.0, {}}, {0.0, 100.0, {}}};
  const double w = 2.0 * kPi / period;
  for (std::size_t i = 0; i < static_cast<std::size_t>(duration * 100.0); ++i) {
    const double t = static_cast<double>(i) / 100.0;
    r.reference.value.push_back(amplitude * std::sin(w * t));
    const double phi = w * t + phaseDeg * kPi / 180.0;
    r.device.value.push_back(gain * amplitude *
                                 (std::sin(phi) + secondHarmonic * std::sin(2.0 * phi)) +
                             drift * t + n(rng));
  }
  return r;
}

// The sensor seen through a second-order response (2 Hz, damping 0.6) with gain 0.995.
const ServoModel kSensor({2.0, 0.6, 0.0, 0.995});

Run throughSensor(const StandProgram& p, double rate) {
  Run r{{0.0, rate, sampleAngle(p, rate)}, {0.0, rate, {}}};
  r.device.value = kSensor.simulate(r.reference.value, rate);
  return r;
}

}  // namespace

class TestLinearity : public QObject {
  Q_OBJECT
 private slots:
  void recoversGainAndPhase_data() {
    QTest::addColumn<double>("period");
    QTest::addColumn<double>("amplitude");
    for (double t : kLinearityPeriods_s)
      for (double a : kLinearityAmplitudes_deg)
        QTest::newRow(qPrintable(QString("T %1 s, A %2 deg").arg(t).arg(a))) << t << a;
  }
  void recoversGainAndPhase() {
    QFETCH(double, period);
    QFETCH(double, amplitude);
    const double noise = 0.01, duration = 300.0;
    const Run run = harmonicRun(period, amplitude, 0.995, -2.5, noise, duration, 7);
    const LinearityPoint p =
        measureLinearity(run.reference, run.device, period, amplitude, {5.0, false, 5, 0.0});
    // Least-squares theory: sd(K) = noise sqrt(2 / N) / A, sd(phase) = the same in rad.
    const double samples = (duration - 5.0) * 100.0;
    const double sdK = noise * std::sqrt(2.0 / samples) / amplitude;
    // The criterion: K to 1e-4 and phase to 0.05 deg under 0.01 deg of noise; both are
    // also within 5 standard deviations of the estimate.
    QVERIFY2(std::abs(p.gain - 0.995) < 1e-4, qPrintable(QString::number(p.gain - 0.995)));
    QVERIFY(std::abs(p.gain - 0.995) < 5.0 * sdK);
    QVERIFY(std::abs(p.phase_deg + 2.5) < 0.05);
    QVERIFY(std::abs(p.phase_deg + 2.5) < 5.0 * sdK * 180.0 / kPi);
    QVERIFY(std::abs(p.residual_deg / noise - 1.0) < 0.05);  // the residual is the noise
    QVERIFY(std::abs(p.amplitudeReference_deg - amplitude) < 1e-9);
    QVERIFY(p.pass);
  }

  void steadySpanLeavesTheRampsOut() {
    // A harmonic run with one-period ramps, RUN 1.3 s into the recording and 3 s of rest after
    // it, through a lagging sensor (0.5 Hz, damping 0.7: |H| = 0.99048 at T = 5 s). The steady
    // span gives |H|; a fit from 2 periods in to the record's end (the wizard's old fit) weighs
    // the ramp out, where the lagging output's envelope is late, and reads K too high.
    const double period = 5.0, rate = 100.0, runStart = 1.3;
    const ServoModel sensor({0.5, 0.7, 0.0, 1.0});
    const StandProgram p = makeHarmonicProgram(period, 10.0, 8, period, StandLimits{});
    std::vector<double> x(static_cast<std::size_t>(runStart * rate), 0.0);
    const auto motion = sampleAngle(p, rate);
    x.insert(x.end(), motion.begin(), motion.end());
    x.resize(x.size() + static_cast<std::size_t>(3.0 * rate), 0.0);
    const auto y = sensor.simulate(x, rate);
    dsp::TimedSeries reference, device;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double t = static_cast<double>(i) / rate;
      reference.time_s.push_back(t), reference.value.push_back(x[i]);
      device.time_s.push_back(t), device.value.push_back(y[i]);
    }
    const double truth = std::abs(sensor.response(1.0 / period));
    const TimeSpan span = steadySpan(p, runStart, period, period);
    QCOMPARE(span.from_s, runStart + 2.0 * period);
    QCOMPARE(span.to_s, runStart + 9.0 * period);  // 8 cycles, one settling: 7 whole ones
    const auto steady = dsp::alignRecords(dsp::timeWindow(reference, span.from_s, span.to_s),
                                          dsp::timeWindow(device, span.from_s, span.to_s));
    const auto k = measureLinearity(steady.reference, steady.device, period, 10.0).gain;
    QVERIFY2(std::abs(k - truth) < 2e-4, qPrintable(QString("K %1, |H| %2").arg(k).arg(truth)));
    const auto whole = dsp::alignRecords(reference, device);
    const auto biased =
        measureLinearity(whole.reference, whole.device, period, 10.0, {2.0 * period, false, 5, 0.0})
            .gain;
    QVERIFY2(biased - truth > 1e-3, qPrintable(QString("K %1, |H| %2").arg(biased).arg(truth)));
    QVERIFY_THROWS_EXCEPTION(Error, steadySpan(p, runStart, 50.0, 0.0));
  }

  void driftIsFittedOutByDefault() {
    // 0.002 deg/s of drift over a run that does not start at a zero of the sine's odd part.
    const Run run = harmonicRun(7.0, 2.0, 0.995, -1.0, 0.0, 100.0, 1, 0.002);
    SineFitOptions o;
    o.settling_s = 3.0;  // the default options otherwise: drift fitted
    QVERIFY(o.fitDrift);
    const auto withDrift = measureLinearity(run.reference, run.device, 7.0, 2.0, o);
    QVERIFY(std::abs(withDrift.gain - 0.995) < 1e-9);  // exact model, no noise
    QVERIFY(std::abs(withDrift.phase_deg + 1.0) < 1e-7);
    o.fitDrift = false;
    const auto without = measureLinearity(run.reference, run.device, 7.0, 2.0, o);
    QVERIFY(std::abs(without.gain - 0.995) > 1e-4);  // the drift leaks into the fit
  }

  void driftWithNoiseIsUnbiased() {
    // 200 noisy records with drift, default options: the mean K is within 3 standard errors of
    // the truth, and the drift does not inflate u(K) (within 15 % of the empirical sd).
    double sum = 0.0, sum2 = 0.0, meanU = 0.0;
    const std::size_t records = 200;
    for (std::size_t r = 0; r < records; ++r) {
      const Run run = harmonicRun(7.0, 2.0, 0.995, -1.0, 0.02, 100.0, 100 + r, 0.005);
      const auto p = measureLinearity(run.reference, run.device, 7.0, 2.0, {3.0});
      sum += p.gain, sum2 += p.gain * p.gain, meanU += p.uGain;
    }
    const auto n = static_cast<double>(records);
    const double mean = sum / n, sd = std::sqrt((sum2 - sum * sum / n) / (n - 1.0));
    meanU /= n;
    QVERIFY2(std::abs(mean - 0.995) < 3.0 * sd / std::sqrt(n),
             qPrintable(QString("mean K %1, sd %2").arg(mean).arg(sd)));
    QVERIFY2(std::abs(meanU / sd - 1.0) < 0.15, qPrintable(QString::number(meanU / sd)));
  }

  void thdOfASecondHarmonic() {
    const Run run = harmonicRun(5.0, 5.0, 1.0, 0.0, 0.0, 100.0, 1, 0.0, 0.02);
    const auto p = measureLinearity(run.reference, run.device, 5.0, 5.0);
    QVERIFY(std::abs(p.thd - 0.02) < 1e-9);
    QVERIFY(std::abs(p.gain - 1.0) < 1e-9);
  }

  void fitUsesWholeCyclesAfterSettling() {
    const Run run = harmonicRun(3.0, 2.0, 1.0, 0.0, 0.0, 20.0, 1);
    const SineFit fit = fitSine(run.reference, 1.0 / 3.0, {4.0, false, 5, 0.0});
    QCOMPARE(fit.cycles, 5.0);  // (20 - 4) / 3 = 5.33 -> 5 whole cycles
    QVERIFY(std::abs(fit.end_s - fit.start_s - 15.0) < 1e-9);
    QVERIFY_THROWS_EXCEPTION(Error, fitSine(run.reference, 1.0 / 3.0, {18.0, false, 5, 0.0}));
  }

  void tablePassFail() {
    std::vector<LinearityPoint> points;
    for (double k : {0.991, 0.995, 0.998, 1.004})
      points.push_back({5.0, 5.0, k, 0.0, 0.0, 0.0, 5.0, 5.0 * k, false});
    const auto pass = makeLinearityTable(points, 0.01);
    QVERIFY(pass.pass);
    QVERIFY(std::abs(pass.gainMean - 0.997) < 1e-12);
    // Sample standard deviation of {0.991, 0.995, 0.998, 1.004}: sqrt(90e-6 / 3) = 0.0054772.
    QVERIFY(std::abs(pass.gainStd - 0.0054772) < 1e-6);
    const auto fail = makeLinearityTable(points, 0.006);
    QVERIFY(!fail.pass);
    QVERIFY(!fail.points[0].pass && fail.points[1].pass);
  }

  void multisineAgreesWithHarmonicTable_data() {
    QTest::addColumn<double>("amplitude");
    for (double a : kLinearityAmplitudes_deg)
      QTest::newRow(qPrintable(QString("%1 deg").arg(a))) << a;
  }
  void multisineAgreesWithHarmonicTable() {
    QFETCH(double, amplitude);
    const double rate = 50.0;
    const StandLimits limits;
    const auto multi = throughSensor(
        makeLinearityMultisine(kLinearityPeriods_s, amplitude, 2, 10.0, limits), rate);
    // Settle 10 s after the 10 s ramp in; stop at the ramp out (2 x 210 s steady part).
    const auto fast = measureMultisineLinearity(multi.reference, multi.device, kLinearityPeriods_s,
                                                {}, {20.0, false, 5, 430.0});
    QCOMPARE(fast.size(), kLinearityPeriods_s.size());
    for (std::size_t k = 0; k < fast.size(); ++k) {
      const double period = fast[k].period_s;  // the tone's own (5 s moves to 210/41 s)
      const auto run =
          throughSensor(makeHarmonicProgram(period, amplitude, 20, 10.0, limits), rate);
      const double rampOut = 10.0 + 20.0 * period;
      const auto slow =
          measureLinearity(run.reference, run.device, period, amplitude, {20.0, false, 5, rampOut});
      const auto h = kSensor.response(1.0 / period);
      // The simulated sensor sees the samples joined linearly, whose gain is sinc^2(f / rate)
      // (zero phase): the exact K is |H| sinc^2. Both variants against it: 5e-5 in K, 0.01 deg.
      const double x = kPi / (period * rate), gain = std::abs(h) * std::pow(std::sin(x) / x, 2);
      QVERIFY2(std::abs(slow.gain - gain) < 5e-5, qPrintable(QString::number(slow.gain - gain)));
      QVERIFY2(std::abs(fast[k].gain - gain) < 5e-5,
               qPrintable(QString::number(fast[k].gain - gain)));
      QVERIFY(std::abs(slow.phase_deg - std::arg(h) * 180.0 / kPi) < 0.01);
      QVERIFY(std::abs(fast[k].phase_deg - std::arg(h) * 180.0 / kPi) < 0.01);
      QVERIFY(std::abs(fast[k].gain - slow.gain) < 1e-4);
    }
  }

  void multisineTonesKeepHarmonicsApart() {
    // T_c = 210 s: 3, 5, 7, 10 s are m = 70, 42, 30, 21, and 2 x 21 = 42. The 5 s tone moves to
    // m = 41; then no h m_i = g m_j for h, g in 1..3 (i != j).
    const MultisineTones tones = linearityMultisineTones(kLinearityPeriods_s);
    QCOMPARE(tones.commonPeriod_s, 210.0);
    const std::vector<double> m{70.0, 41.0, 30.0, 21.0};
    for (std::size_t k = 0; k < m.size(); ++k)
      QVERIFY(std::abs(tones.frequencies_hz[k] * 210.0 - m[k]) < 1e-9);
    verifyHarmonicsApart(m);
    const auto p = makeLinearityMultisine(kLinearityPeriods_s, 5.0, 2, 10.0, {});
    for (std::size_t k = 0; k < m.size(); ++k)
      QCOMPARE(p.harmonics[k].frequency_hz, tones.frequencies_hz[k]);
  }

  void shorterCommonPeriodKeepsHarmonicsApart() {
    // T_c = 70 s (the demo's quick plan): 3, 5, 7, 10 s are m = 23 (70/3 = 23.3), 14, 10, 7, and
    // 14 = 2 x 7: the 5 s tone moves down to m = 13; then no h m_i = g m_j (i != j).
    const MultisineTones tones = linearityMultisineTones(kLinearityPeriods_s, 70.0);
    QCOMPARE(tones.commonPeriod_s, 70.0);
    const std::vector<double> m{23.0, 13.0, 10.0, 7.0};
    for (std::size_t k = 0; k < m.size(); ++k)
      QVERIFY(std::abs(tones.frequencies_hz[k] * 70.0 - m[k]) < 1e-9);
    verifyHarmonicsApart(m);
    // A period longer than the common period has no place on its grid.
    QVERIFY_THROWS_EXCEPTION(rb::Error, linearityMultisineTones(kLinearityPeriods_s, 8.0));
    // One common period of the program through K = 0.99 gives 0.99 at every tone's own period.
    const auto p = makeLinearityMultisine(kLinearityPeriods_s, 5.0, 1, 5.0, {}, 70.0);
    QCOMPARE(p.duration_s, 80.0);
    const double rate = 20.0;
    dsp::UniformSeries x{0.0, rate, {}}, y{0.0, rate, {}};
    for (std::size_t i = 0; i < static_cast<std::size_t>(70.0 * rate); ++i) {
      const double t = static_cast<double>(i) / rate;
      double v = 0.0;
      for (const auto& h : p.harmonics)
        v += h.amplitude_deg * std::sin(2 * kPi * h.frequency_hz * t);
      x.value.push_back(v), y.value.push_back(0.99 * v);
    }
    const auto points = measureMultisineLinearity(x, y, kLinearityPeriods_s, {}, {}, 0.01, 70.0);
    QCOMPARE(points.size(), std::size_t{4});
    for (std::size_t k = 0; k < m.size(); ++k) {
      QVERIFY(std::abs(points[k].period_s - 70.0 / m[k]) < 1e-9);
      QVERIFY(std::abs(points[k].gain - 0.99) < 1e-9);
    }
  }

  void multisinePointsCarryTheirTonesAmplitudeAndThd() {
    // The multisine's tones (peak 5 deg) through a device with gain 0.995 and a 2nd harmonic of
    // 1 %, 2 %, 3 %, 4 % of each tone; the 10 s tone's 2nd harmonic no longer lands on a tone.
    const auto program = makeLinearityMultisine(kLinearityPeriods_s, 5.0, 2, 10.0, {});
    const double rate = 20.0;
    Run run{{0.0, rate, {}}, {0.0, rate, {}}};
    for (std::size_t i = 0; i < static_cast<std::size_t>(420.0 * rate); ++i) {
      const double t = static_cast<double>(i) / rate;
      double x = 0.0, y = 0.0;
      for (std::size_t k = 0; k < program.harmonics.size(); ++k) {
        const auto& h = program.harmonics[k];
        const double arg = 2.0 * kPi * h.frequency_hz * t + h.phase_rad;
        x += h.amplitude_deg * std::sin(arg);
        y += 0.995 * h.amplitude_deg * (std::sin(arg) + 0.01 * (k + 1) * std::sin(2.0 * arg));
      }
      run.reference.value.push_back(x);
      run.device.value.push_back(y);
    }
    std::vector<double> nominal;
    for (const auto& h : program.harmonics) nominal.push_back(h.amplitude_deg);
    const auto points =
        measureMultisineLinearity(run.reference, run.device, kLinearityPeriods_s, nominal);
    const auto fitted = measureMultisineLinearity(run.reference, run.device, kLinearityPeriods_s);
    for (std::size_t k = 0; k < points.size(); ++k) {
      QCOMPARE(points[k].amplitude_deg, nominal[k]);  // the tone's, not the peak's 5 deg
      QVERIFY(nominal[k] < 4.0);
      QVERIFY(std::abs(fitted[k].amplitude_deg - nominal[k]) < 1e-9);
      QVERIFY(std::abs(points[k].period_s - 1.0 / program.harmonics[k].frequency_hz) < 1e-12);
      QVERIFY2(std::abs(points[k].gain - 0.995) < 1e-9,
               qPrintable(QString::number(points[k].gain)));
      QVERIFY2(std::abs(points[k].thd - 0.01 * (k + 1)) < 1e-9,
               qPrintable(QString::number(points[k].thd)));
    }
    // On the old grid (1/3, 1/5, 1/7, 1/10 Hz) the 10 s tone's 2nd harmonic is fitted as part of
    // the 5 s tone: its K is off by the distortion.
    std::vector<double> old{1.0 / 3.0, 1.0 / 5.0, 1.0 / 7.0, 1.0 / 10.0};
    for (std::size_t i = 0; i < run.device.size(); ++i) {
      const double t = static_cast<double>(i) / rate;
      const double arg = 2.0 * kPi * old[3] * t;
      run.device.value[i] =
          0.995 * (std::sin(2.0 * kPi * old[1] * t) + std::sin(arg) + 0.04 * std::sin(2.0 * arg));
    }
    const SineFit onOld = fitSines(run.device, old);
    QVERIFY(std::abs(onOld.components[1].amplitude - 0.995) > 0.01);
  }

  void multisineProgramShape() {
    const auto p = makeLinearityMultisine(kLinearityPeriods_s, 5.0, 2, 10.0, {});
    QCOMPARE(commonPeriod(kLinearityPeriods_s), 210.0);
    QCOMPARE(p.duration_s, 2 * 210.0 + 20.0);
    QVERIFY2(std::abs(p.fidelity.peakAngle_deg - 5.0) < 0.01,
             qPrintable(QString::number(p.fidelity.peakAngle_deg)));
    QVERIFY_THROWS_EXCEPTION(Error, commonPeriod({3.001, 7.003}));  // LCM 21016 s
    StandLimits small;
    small.maxAngle_deg = 4.0;
    QVERIFY_THROWS_EXCEPTION(Error,
                             makeLinearityMultisine(kLinearityPeriods_s, 5.0, 2, 10.0, small));
    QVERIFY_THROWS_EXCEPTION(Error, makeHarmonicProgram(3.0, 5.0, 10, 5.0, small));
  }
};

QTEST_APPLESS_MAIN(TestLinearity)
#include "tst_linearity.moc"
