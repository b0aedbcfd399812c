// Property test: over many random targets and stands, a synthesised program never exceeds the
// stand's angle, rate or acceleration limit — checked on the sampled motion, and the analytic
// derivatives are checked against finite differences of the sampled angle.
#include <QTest>
#include <cmath>
#include <random>

#include "program/program_eval.h"
#include "program/roll_response.h"
#include "program/synthesis.h"

using namespace rb;
using namespace rb::program;

namespace {

struct Case {
  dsp::Spectrum target;
  StandLimits limits;
  SynthesisOptions options;
};

Case randomCase(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const SeaState sea{u(rng) < 0.5 ? SeaModel::PiersonMoskowitz : SeaModel::Jonswap,
                     0.5 + 7.5 * u(rng), 5.0 + 12.0 * u(rng), 1.0 + 6.0 * u(rng)};
  const RollModel roll{6.0 + 14.0 * u(rng), 0.03 + 0.25 * u(rng), 0.5 + 0.5 * u(rng)};
  Case c;
  c.target = rollSpectrum(SeaSpectrum(sea), roll, 1.0, 0.001);
  c.limits.maxAngle_deg = 2.0 + 30.0 * u(rng);
  c.limits.maxRate_dps = 1.0 + 20.0 * u(rng);
  c.limits.maxAcc_dps2 = 0.5 + 20.0 * u(rng);
  c.limits.maxFrequency_hz = 0.3 + 1.5 * u(rng);
  c.options.harmonics = 10 + static_cast<std::size_t>(50 * u(rng));
  c.options.duration_s = 300.0 + 600.0 * u(rng);
  c.options.ramp_s = 2.0 + 20.0 * u(rng);
  c.options.phases = u(rng) < 0.5 ? PhaseMethod::Random : PhaseMethod::MinimumCrest;
  c.options.seed = rng();
  c.options.clippingIterations = 40;
  return c;
}

}  // namespace

class TestProgramLimits : public QObject {
  Q_OBJECT
 private slots:
  void limitsAreNeverExceeded() {
    std::mt19937_64 rng(20240601);
    int made = 0, scaled = 0, refused = 0;
    for (int trial = 0; trial < 120; ++trial) {
      const Case c = randomCase(rng);
      SynthesisResult r;
      try {
        r = synthesizeProgram(c.target, c.limits, c.options);
      } catch (const SynthesisRefused& e) {
        ++refused;  // a refusal is allowed; its reason names the binding quantity
        QVERIFY(QString(e.what()).contains("peak"));
        continue;
      }
      ++made;
      scaled += r.program.fidelity.scaled ? 1 : 0;
      // An independent sampling: 50 Hz (not the synthesis check rate), exact evaluate() per sample.
      const double rate = 50.0;
      const auto n = static_cast<std::size_t>(r.program.duration_s * rate);
      for (std::size_t i = 0; i <= n; ++i) {
        const MotionState m = evaluate(r.program, static_cast<double>(i) / rate);
        QVERIFY2(std::abs(m.angle_deg) <= c.limits.maxAngle_deg,
                 qPrintable(QString("trial %1 angle").arg(trial)));
        QVERIFY2(std::abs(m.rate_dps) <= c.limits.maxRate_dps,
                 qPrintable(QString("trial %1 rate").arg(trial)));
        QVERIFY2(std::abs(m.acc_dps2) <= c.limits.maxAcc_dps2,
                 qPrintable(QString("trial %1 acc %2 > %3 at %4 s, ramp %5, fmax %6")
                                .arg(trial)
                                .arg(m.acc_dps2)
                                .arg(c.limits.maxAcc_dps2)
                                .arg(i / rate)
                                .arg(r.program.ramp_s)
                                .arg(highestFrequency(r.program))));
      }
      for (const auto& h : r.program.harmonics) QVERIFY(h.frequency_hz <= c.limits.maxFrequency_hz);
    }
    qInfo("%d programs made (%d scaled), %d refused", made, scaled, refused);
    QVERIFY(made > 80);
    QVERIFY(scaled > 10);  // the random stands do bind: the test exercises the scaling
  }

  void derivativesMatchFiniteDifferences_data() {
    QTest::addColumn<double>("ramp");
    QTest::newRow("no ramps") << 0.0;
    QTest::newRow("10 s ramps") << 10.0;
  }
  void derivativesMatchFiniteDifferences() {
    QFETCH(double, ramp);
    StandProgram p;
    p.harmonics = {{0.05, 3.0, 0.3}, {0.11, 1.5, 2.0}, {0.23, 0.4, -1.0}};
    p.duration_s = 200.0;
    p.ramp_s = ramp;
    const double h = 1e-3;
    for (double t = 0.5; t < 199.5; t += 0.37) {
      const MotionState m = evaluate(p, t);
      const double a0 = evaluate(p, t - h).angle_deg, a1 = evaluate(p, t + h).angle_deg;
      const double r0 = evaluate(p, t - h).rate_dps, r1 = evaluate(p, t + h).rate_dps;
      // Central differences: error ~ h^2 f''' / 6 ~ 1e-6 here.
      QVERIFY(std::abs((a1 - a0) / (2 * h) - m.rate_dps) < 1e-5);
      QVERIFY(std::abs((r1 - r0) / (2 * h) - m.acc_dps2) < 1e-5);
    }
    // The ramps start and end at rest.
    QCOMPARE(evaluate(p, 0.0).angle_deg * (ramp > 0 ? 1.0 : 0.0), 0.0);
    if (ramp > 0) QVERIFY(std::abs(evaluate(p, p.duration_s).angle_deg) < 1e-12);
  }

  void sampledMotionEqualsEvaluation() {
    StandProgram p;
    p.harmonics = {{0.05, 3.0, 0.3}, {0.11, 1.5, 2.0}};
    p.duration_s = 3000.0;  // long enough for many phasor re-anchorings
    p.ramp_s = 7.0;
    const SampledMotion s = sampleMotion(p, 10.0);
    QCOMPARE(s.size(), std::size_t(30001));
    for (std::size_t i = 0; i < s.size(); i += 997) {
      const MotionState m = evaluate(p, static_cast<double>(i) / 10.0);
      QVERIFY(std::abs(s.angle_deg[i] - m.angle_deg) < 1e-9);
      QVERIFY(std::abs(s.rate_dps[i] - m.rate_dps) < 1e-9);
      QVERIFY(std::abs(s.acc_dps2[i] - m.acc_dps2) < 1e-9);
    }
  }

  void waveformEvaluation() {
    StandProgram p;
    p.waveform = Waveform{2.0, {0.0, 1.0, 4.0, 9.0, 16.0}};  // x = (t rate)^2 = 4 t^2
    p.duration_s = 2.0;
    const MotionState m = evaluate(p, 1.25);
    QCOMPARE(m.angle_deg, 6.5);  // halfway between 4 and 9
    QCOMPARE(m.rate_dps, 10.0);  // central differences of 4 t^2 interpolated: 8 t at 1.25 s
    QCOMPARE(m.acc_dps2, 8.0);   // second difference: exact for a parabola
    QCOMPARE(evaluate(p, 3.0).angle_deg, 0.0);  // outside the program
  }
};

QTEST_APPLESS_MAIN(TestProgramLimits)
#include "tst_program_limits.moc"
