// Equalisation on a simulated stand with a non-flat response, and the servo model itself.
#include <QTest>
#include <cmath>
#include <numbers>

#include "dsp/error.h"
#include "program/equalisation.h"
#include "program/servo_model.h"
#include "program/sine_fit.h"
#include "program/synthesis.h"
#include "test_targets.h"

using namespace rb;
using namespace rb::program;

namespace {

constexpr double kRate = 20.0;  // the stand's command and feedback rate, Hz

// A sluggish, resonant stand: 0.3 Hz servo with 25 % damping and 0.15 s of delay.
const ServoModel kStand({0.3, 0.25, 0.15, 1.0});

dsp::UniformSeries run(const StandProgram& p, const ServoModel& stand = kStand) {
  return {0.0, kRate, stand.simulate(sampleAngle(p, kRate), kRate)};
}

StandProgram targetProgram() {
  SynthesisOptions o;
  o.harmonics = 30;
  o.duration_s = 600.0;
  return synthesizeProgram(testing::jonswapRoll(), {}, o).program;
}

}  // namespace

class TestEqualisation : public QObject {
  Q_OBJECT
 private slots:
  void servoMatchesItsFrequencyResponse_data() {
    QTest::addColumn<double>("frequency");
    QTest::newRow("0.05 Hz") << 0.05;
    QTest::newRow("0.2 Hz, near resonance") << 0.2;
    QTest::newRow("0.3 Hz, at resonance") << 0.3;
  }
  void servoMatchesItsFrequencyResponse() {
    QFETCH(double, frequency);
    // A sine at 200 Hz (interpolation loss sinc^2(f / 200) < 1e-5) through the servo; after the
    // transient (25 % damping: e-fold 2.1 s) the fit gives |H| and arg H.
    const double rate = 200.0, period = 1.0 / frequency;
    StandProgram p;
    p.harmonics = {{frequency, 1.0, 0.0}};
    p.duration_s = 40.0 * period;
    const dsp::UniformSeries out{0.0, rate, kStand.simulate(sampleAngle(p, rate), rate)};
    const SineFit fit = fitSine(out, frequency, {30.0, false, 5, 0.0});
    const auto h = kStand.response(frequency);
    QVERIFY2(std::abs(fit.components[0].amplitude / std::abs(h) - 1.0) < 1e-4,
             qPrintable(QString::number(fit.components[0].amplitude / std::abs(h))));
    QVERIFY(std::abs(wrapPhase(fit.components[0].phase_rad - std::arg(h))) < 1e-4);
  }

  void servoStaticGainAndBadParameters() {
    QVERIFY(std::abs(ServoModel({1.0, 0.7, 0.0, 0.98}).response(0.0) - 0.98) < 1e-15);
    QVERIFY_THROWS_EXCEPTION(Error, ServoModel({0.0, 0.7, 0.0, 1.0}));
    QVERIFY_THROWS_EXCEPTION(Error, ServoModel({1.0, -0.1, 0.0, 1.0}));
    QVERIFY_THROWS_EXCEPTION(Error, ServoModel({1.0, 0.7, -1.0, 1.0}));
  }

  void convergesWithinFiveIterations_data() {
    QTest::addColumn<bool>("correctPhase");
    QTest::newRow("amplitude only") << false;
    QTest::newRow("amplitude and phase (waveform replication)") << true;
  }
  void convergesWithinFiveIterations() {
    QFETCH(bool, correctPhase);
    const StandProgram target = targetProgram();
    EqualisationOptions o;
    o.correctPhase = correctPhase;
    Equaliser eq(target, o);
    while (!eq.converged() && !eq.exhausted()) eq.update(run(eq.command()));
    QVERIFY(eq.converged());
    QVERIFY(eq.history().size() <= 5);
    // The stand is not flat: the first run misses the target by more than the tolerance
    // (|H| reaches 1 / (2 zeta) = 2 at 0.3 Hz; at 0.15 Hz it is 1.3 = +2.3 dB).
    QVERIFY(eq.history().front().maxLevelError_db > 1.0);
    QVERIFY(eq.history().back().maxLevelError_db <= 1.0);
    if (correctPhase) QVERIFY(eq.history().back().maxPhaseError_deg < 5.0);
    // A last, independent check of what the stand did with the final command.
    const SineFit fit =
        fitSines(run(eq.command()), std::vector<double>{target.harmonics[5].frequency_hz},
                 {target.ramp_s + 5.0, false, 5, target.duration_s - target.ramp_s});
    const double level =
        20.0 * std::log10(fit.components[0].amplitude / target.harmonics[5].amplitude_deg);
    QVERIFY(std::abs(level) <= 1.0);
    for (const auto& step : eq.history())
      qInfo("iteration %zu: max level error %.3f dB, phase %.2f deg", step.iteration,
            step.maxLevelError_db, step.maxPhaseError_deg);
  }

  void correctionRespectsLimits() {
    StandProgram target = targetProgram();
    target.limits.maxAcc_dps2 = 1.05 * target.fidelity.peakAcc_dps2;  // hardly any room to boost
    Equaliser eq(target);
    const ServoModel weak({1.0, 0.7, 0.0, 0.7});  // a stand that makes only 70 % of the command
    eq.update(run(eq.command(), weak));
    QVERIFY(eq.command().fidelity.scaled);
    const auto warnings = eq.history().back().warnings;
    QVERIFY(!warnings.empty());
    QVERIFY(programPeaks(eq.command()).acc_dps2 <= target.limits.maxAcc_dps2);
  }

  void refusesWaveformTargets() {
    StandProgram w;
    w.waveform = Waveform{10.0, std::vector<double>(100, 0.0)};
    w.duration_s = 9.9;
    QVERIFY_THROWS_EXCEPTION(Error, Equaliser{w});
  }
};

QTEST_APPLESS_MAIN(TestEqualisation)
#include "tst_equalisation.moc"
