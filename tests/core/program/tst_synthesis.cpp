// Multisine synthesis: band variances, whole cycles, phases, limits and refusals.
#include <QTest>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "dsp/error.h"
#include "program/synthesis.h"
#include "test_targets.h"

using namespace rb;
using namespace rb::program;

namespace {

dsp::Spectrum targetNamed(const QString& name) {
  if (name == "jonswap") return testing::jonswapRoll();
  return analyzeRecordSpectrum(testing::lmg1903Roll().series).psd;
}

// The program's angle from its documented formula (program_eval.h: w(t) times the multisine),
// computed here and not by program::evaluate, so the limits are checked on an independent path.
double angleAt(const StandProgram& p, double t) {
  double s = 0.0;
  for (const auto& h : p.harmonics)
    s += h.amplitude_deg * std::sin(2.0 * std::numbers::pi * h.frequency_hz * t + h.phase_rad);
  const double edge = std::min(t, p.duration_s - t);
  const bool ramp = p.ramp_s > 0 && edge < p.ramp_s;
  return (ramp ? 0.5 * (1.0 - std::cos(std::numbers::pi * edge / p.ramp_s)) : 1.0) * s;
}

struct Extremes {
  double angle = 0.0, rate = 0.0, acc = 0.0;
};

// Largest |angle|, |rate| and |acceleration| by central differences at step h, on a grid
// offset from the program's own sampling instants.
Extremes sampledExtremes(const StandProgram& p, double h) {
  Extremes e;
  for (double t = h * 1.37; t + h < p.duration_s; t += h) {
    const double a0 = angleAt(p, t - h), a1 = angleAt(p, t), a2 = angleAt(p, t + h);
    e.angle = std::max(e.angle, std::abs(a1));
    e.rate = std::max(e.rate, std::abs(a2 - a0) / (2.0 * h));
    e.acc = std::max(e.acc, std::abs(a2 - 2.0 * a1 + a0) / (h * h));
  }
  return e;
}

double totalVariance(const Prediction& p, bool predicted) {
  double v = 0.0;
  for (const auto& b : p.bands) v += predicted ? b.predicted_deg2 : b.target_deg2;
  return v;
}

}  // namespace

class TestSynthesis : public QObject {
  Q_OBJECT
 private slots:
  void matchesBandVariances_data() {
    QTest::addColumn<QString>("target");
    QTest::addColumn<int>("harmonics");
    QTest::addColumn<int>("phases");
    QTest::newRow("JONSWAP roll, 48 harmonics, min crest")
        << "jonswap" << 48 << int(PhaseMethod::MinimumCrest);
    QTest::newRow("JONSWAP roll, 60 harmonics, random")
        << "jonswap" << 60 << int(PhaseMethod::Random);
    QTest::newRow("LMG1903 record, 48 harmonics, min crest")
        << "lmg1903" << 48 << int(PhaseMethod::MinimumCrest);
    QTest::newRow("LMG1903 record, 30 harmonics, random")
        << "lmg1903" << 30 << int(PhaseMethod::Random);
  }
  void matchesBandVariances() {
    QFETCH(QString, target);
    QFETCH(int, harmonics);
    QFETCH(int, phases);
    SynthesisOptions o;
    o.harmonics = static_cast<std::size_t>(harmonics);
    o.phases = static_cast<PhaseMethod>(phases);
    RB_LOAD(spectrum, targetNamed(target));
    const auto r = synthesizeProgram(spectrum, StandLimits{}, o);
    QCOMPARE(r.program.harmonics.size(), o.harmonics);
    QVERIFY(!r.program.fidelity.scaled);
    // Each band's variance within 0.5 dB of the target's (the criterion).
    for (const auto& b : r.prediction.bands)
      QVERIFY2(std::abs(b.error_db) <= 0.5, qPrintable(QString::number(b.error_db)));
    QVERIFY(r.program.fidelity.bandErrorDbMax <= 0.5);
    // Whole cycles over the steady part between the ramps: f T is an integer (to rounding).
    const double steady = r.program.duration_s - 2.0 * r.program.ramp_s;
    double previous = 0.0;
    for (const auto& h : r.program.harmonics) {
      const double cycles = h.frequency_hz * steady;
      QVERIFY(std::abs(cycles - std::round(cycles)) < 1e-9);
      QVERIFY(h.frequency_hz > previous);
      previous = h.frequency_hz;
    }
    // The bands hold all of the target inside the stand's band, and so does the program.
    const double total = dsp::bandArea(spectrum, {0.0, 2.0});
    QVERIFY(std::abs(10.0 * std::log10(totalVariance(r.prediction, false) / total)) < 0.01);
    QVERIFY(std::abs(10.0 * std::log10(totalVariance(r.prediction, true) / total)) < 0.01);
    QVERIFY(std::abs(r.prediction.rms_deg / std::sqrt(total) - 1.0) < 0.002);
    qInfo("%s: crest %.3f, band error max %.3f dB, peaks %.2f deg %.2f dps %.2f dps2",
          qPrintable(target), r.program.fidelity.crestFactor, r.program.fidelity.bandErrorDbMax,
          r.program.fidelity.peakAngle_deg, r.program.fidelity.peakRate_dps,
          r.program.fidelity.peakAcc_dps2);
  }

  void minimumCrestBeatsRandomPhases() {
    const auto target = testing::jonswapRoll();
    SynthesisOptions o;
    o.harmonics = 60;
    o.phases = PhaseMethod::MinimumCrest;
    const auto minimum = synthesizeProgram(target, {}, o).program;
    QCOMPARE(QString::fromStdString(minimum.phases.method), QString("minimum crest"));
    QVERIFY(!minimum.phases.seed);
    const double optimised = minimum.fidelity.crestFactor;
    o.phases = PhaseMethod::Random;
    double worstRandom = 0.0;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      o.seed = seed;
      worstRandom =
          std::max(worstRandom, synthesizeProgram(target, {}, o).program.fidelity.crestFactor);
    }
    // A sine has sqrt(2) = 1.414; random phases give ~3 for 60 harmonics; clipping reaches < 2.
    QVERIFY2(optimised < 2.0, qPrintable(QString::number(optimised)));
    QVERIFY(optimised >= std::sqrt(2.0) * 0.999);
    QVERIFY(worstRandom > optimised);
  }

  // Issue 11: random phases by default, the seed recorded, the crest factor of a Gaussian sea:
  // the peak of a Gaussian record of n independent cycles is about sqrt(2 ln n) times its RMS,
  // about 3 for the 100-200 roll cycles of 900 s (Cartwright & Longuet-Higgins 1956; measured
  // 3.00 over these 8 seeds).
  void randomPhasesByDefaultWithTheSeedRecorded() {
    SynthesisOptions o;
    double crest = 0.0;
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      o.seed = seed;
      const auto p = synthesizeProgram(testing::jonswapRoll(), {}, o).program;
      QCOMPARE(QString::fromStdString(p.phases.method), QString("random"));
      QCOMPARE(p.phases.seed.value_or(0), seed);
      crest += p.fidelity.crestFactor / 8.0;
    }
    qInfo("random phases: mean crest factor %.2f over 8 seeds", crest);
    QVERIFY2(crest > 2.7 && crest < 4.2, qPrintable(QString::number(crest)));
  }

  void randomPhasesAreSeeded() {
    SynthesisOptions o;
    o.phases = PhaseMethod::Random;
    o.seed = 42;
    const auto a = synthesizeProgram(testing::jonswapRoll(), {}, o).program;
    const auto b = synthesizeProgram(testing::jonswapRoll(), {}, o).program;
    o.seed = 43;
    const auto c = synthesizeProgram(testing::jonswapRoll(), {}, o).program;
    QCOMPARE(a.harmonics.front().phase_rad, b.harmonics.front().phase_rad);
    QVERIFY(a.harmonics.front().phase_rad != c.harmonics.front().phase_rad);
  }

  void bindingLimitScalesWithWarning() {
    StandLimits tight;
    tight.maxRate_dps = 2.0;  // the JONSWAP roll needs ~4 deg/s
    const auto r = synthesizeProgram(testing::jonswapRoll(), tight, {});
    QVERIFY(r.program.fidelity.scaled);
    QVERIFY(!r.program.fidelity.warnings.empty());
    QVERIFY(QString::fromStdString(r.program.fidelity.warnings.back()).contains("rate"));
    QVERIFY(r.program.fidelity.peakRate_dps <= 2.0);
    // On an independently sampled trajectory (1 kHz, central differences: error h^2/6 times the
    // third derivative, < 1e-5 deg/s here): the rate within the limit, and the scaling no
    // more than 2 % below it (the whole program is scaled until the rate limit binds).
    const auto e = sampledExtremes(r.program, 1e-3);
    QVERIFY2(e.rate <= 2.0 + 1e-5, qPrintable(QString::number(e.rate)));
    QVERIFY2(e.rate > 0.98 * 2.0, qPrintable(QString::number(e.rate)));
    QVERIFY2(e.angle <= tight.maxAngle_deg && e.acc <= tight.maxAcc_dps2,
             qPrintable(QString("%1 deg, %2 deg/s^2").arg(e.angle).arg(e.acc)));
    // All bands lose the same level: the scaling, reported as the band error.
    QVERIFY(r.program.fidelity.bandErrorDbMax > 0.5);
  }

  void refusals_data() {
    QTest::addColumn<double>("maxAngle");
    QTest::addColumn<bool>("allowScaling");
    QTest::addColumn<QString>("reason");
    QTest::newRow("scaling not allowed") << 1.0 << false << "scaling is not allowed";
    QTest::newRow("beyond the stand") << 0.01 << true << "beyond this stand";
  }
  void refusals() {
    QFETCH(double, maxAngle);
    QFETCH(bool, allowScaling);
    QFETCH(QString, reason);
    StandLimits limits;
    limits.maxAngle_deg = maxAngle;
    SynthesisOptions o;
    o.allowScaling = allowScaling;
    try {
      synthesizeProgram(testing::jonswapRoll(), limits, o);
      QFAIL("expected a refusal");
    } catch (const SynthesisRefused& e) {
      QVERIFY2(QString(e.what()).contains(reason), e.what());
      QVERIFY(QString(e.what()).contains("angle"));
    }
  }

  void targetOutsideTheStandBandIsRefused() {
    StandLimits limits;
    limits.minFrequency_hz = 0.5;
    QVERIFY_THROWS_EXCEPTION(Error, synthesizeProgram(testing::jonswapRoll(), limits, {}));
  }

  void partlyOutsideTheStandBandWarns() {
    StandLimits limits;
    limits.maxFrequency_hz = 0.09;  // cuts the roll spectrum above its resonance
    const auto r = synthesizeProgram(testing::jonswapRoll(), limits, {});
    QVERIFY(QString::fromStdString(r.program.fidelity.warnings.front())
                .contains("outside the stand's band"));
    for (const auto& h : r.program.harmonics) QVERIFY(h.frequency_hz <= 0.09);
  }

  void badOptionsAreRefused() {
    SynthesisOptions o;
    o.duration_s = -1.0;
    QVERIFY_THROWS_EXCEPTION(Error, synthesizeProgram(testing::jonswapRoll(), {}, o));
    o = {};
    o.ramp_s = 500.0;
    QVERIFY_THROWS_EXCEPTION(Error, synthesizeProgram(testing::jonswapRoll(), {}, o));
    o = {};
    o.harmonics = 0;
    QVERIFY_THROWS_EXCEPTION(Error, synthesizeProgram(testing::jonswapRoll(), {}, o));
    QVERIFY_THROWS_EXCEPTION(Error,
                             synthesizeProgram(dsp::Spectrum{{0.0, 0.1}, {0.0, 0.0}}, {}, {}));
    StandLimits broken;
    broken.maxAcc_dps2 = 0.0;
    QVERIFY_THROWS_EXCEPTION(Error, synthesizeProgram(testing::jonswapRoll(), broken, {}));
  }

  void fewGridLinesReduceHarmonicsWithWarning() {
    SynthesisOptions o;
    o.duration_s = 120.0;  // 1/120 Hz grid: only a few lines in a ~0.05 Hz wide band
    o.ramp_s = 5.0;
    o.harmonics = 60;
    const auto r = synthesizeProgram(testing::jonswapRoll(), {}, o);
    QVERIFY(r.program.harmonics.size() < 60);
    QVERIFY(QString::fromStdString(r.program.fidelity.warnings.front()).contains("reduced"));
  }
};

QTEST_APPLESS_MAIN(TestSynthesis)
#include "tst_synthesis.moc"
