// The imo-msc363 profile: its programs, and its evaluation on an analytic instrument whose HRM
// reports are the true values (a sine's period and amplitude, a held heel) times known errors,
// delayed by 0.2 s. Each reading's error, limit and decision are known in closed form.
#include <QJsonDocument>
#include <QTest>
#include <cmath>
#include <numbers>

#include "dsp/error.h"
#include "json/imo_profile_json.h"
#include "program/imo_profile.h"
#include "program/program_eval.h"

using namespace rb::program;

namespace {

constexpr double kDelay_s = 0.2, kRate_hz = 50.0;

// The encoder record of a program from t0 (50 Hz, from 70 s of rest before), and the instrument's
// angle: the same, kDelay_s later.
ImoRunData runOf(const StandProgram& program, ImoPartKind kind, double t0) {
  ImoRunData d;
  d.kind = kind;
  d.runStart_s = t0;
  d.runEnd_s = t0 + program.duration_s;
  const auto last = static_cast<int>((program.duration_s + 5) * kRate_hz);
  for (int i = static_cast<int>(-70 * kRate_hz); i <= last; ++i) {  // a window of rest before
    const double t = i / kRate_hz, x = evaluate(program, t).angle_deg;
    d.reference.time_s.push_back(t0 + t), d.reference.value.push_back(x);
    d.device.time_s.push_back(t0 + t + kDelay_s), d.device.value.push_back(x);
  }
  return d;
}

// Reports at the peaks of every steady cycle from the third on (the window then holds only that
// run's steady cycles as its latest), with the true period x ps and amplitude x as.
void addRollReports(ImoRunData& d, const ImoProfileParams& p, double ps, double as) {
  double start = d.runStart_s;
  for (double a : p.rollAmplitudes_deg)
    for (double period : p.rollPeriods_s) {
      for (int k = 3; k < p.rollCycles; ++k)
        for (double quarter : {0.25, 0.75}) {
          const double t = start + period * (1 + k + quarter) + kDelay_s;
          d.hrm.push_back({t, NAN, period * ps, a * as, a * as});
        }
      start += (p.rollCycles + 2) * period + p.rollRest_s;
    }
}

const ImoCriterion& criterion(const ImoEvaluation& e, const char* name) {
  for (const auto& c : e.criteria)
    if (c.name == name) return c;
  throw rb::Error(name);
}

}  // namespace

class TestImoProfile : public QObject {
  Q_OBJECT
 private slots:
  void programsStayInsideTheLimits();
  void amplitudeScaleFailsAboveSevenDegrees();
  void periodBiasOfThreePercentPasses();
  void heelLimitAtEachReading();
  void parametersRoundTripAndBadOnesAreNamed();
};

void TestImoProfile::programsStayInsideTheLimits() {
  const ImoProfileParams p;
  const StandLimits limits;  // 30 deg, 30 deg/s, 60 deg/s^2
  const auto regular = imoRegularProgram(p, limits);
  // Each run: a cycle of ramp in, 5 steady cycles, one out, 2 s at rest.
  double expected = 0;
  for (double period : p.rollPeriods_s) expected += 7 * period + 2;
  QCOMPARE(regular.program.duration_s, expected * 4);
  const auto peaks = programPeaks(regular.program);
  QVERIFY(std::fabs(peaks.angle_deg - 15.0) < 1e-9);
  // The steady part is A sin(2 pi t / P): at 2.25 cycles of the first run, 2 deg.
  QVERIFY(std::fabs(evaluate(regular.program, 4 * 2.25).angle_deg - 2.0) < 1e-9);
  const auto stat = imoStaticProgram(p, limits);
  QCOMPARE(stat.readingWindows.size(), p.heelSteps_deg.size());
  for (std::size_t i = 0; i < p.heelSteps_deg.size(); ++i) {
    const auto& w = stat.readingWindows[i];
    QCOMPARE(w[1] - w[0], p.heelHold_s);
    for (double t = w[0]; t <= w[1]; t += 0.5)
      QVERIFY(std::fabs(evaluate(stat.program, t).angle_deg - p.heelSteps_deg[i]) < 1e-9);
  }
  StandLimits slow = limits;
  slow.maxRate_dps = 10;  // 15 deg at 4 s needs 23.6 deg/s
  QVERIFY_THROWS_EXCEPTION(rb::Error, imoRegularProgram(p, slow));
}

// 15 % amplitude error: 0.15 A against max(5 % of 1.15 A, 1 deg): fails at 10 and 15 deg
// (1.5, 2.25 deg > 1 deg), passes at 2 and 5 deg (0.3, 0.75 deg); the period is exact.
void TestImoProfile::amplitudeScaleFailsAboveSevenDegrees() {
  const ImoProfileParams p;
  auto run = runOf(imoRegularProgram(p, StandLimits{}).program, ImoPartKind::RegularRoll, 100.0);
  addRollReports(run, p, 1.0, 1.15);
  const auto e = evaluateImoProfile(p, {run}, {0.005});
  QVERIFY(std::fabs(e.delays_s[0] - kDelay_s) < 0.006);
  for (const char* name : {"roll_amplitude_port", "roll_amplitude_starboard"}) {
    const auto& c = criterion(e, name);
    QCOMPARE(c.readings.size(), run.hrm.size());
    QCOMPARE(c.ambiguous, 0u);
    QCOMPARE(c.decision, rb::dsp::Decision::Fail);
    for (const auto& r : c.readings) {
      const double a = r.measured / 1.15;
      // The reference samples the 20 Hz program linearly interpolated: its chords sag by up to
      // A w^2 dt^2 / 8 below the sine (7.7e-4 A at 4 s), and the crest fit averages over them.
      const double sag = a * std::pow(2 * std::numbers::pi / 4 / 20, 2) / 8 + 1e-4;
      QVERIFY2(std::fabs(r.reference - a) < sag, qPrintable(QString::number(r.reference)));
      QVERIFY(std::fabs(r.error - 0.15 * a) < sag);
      QCOMPARE(r.limit, std::max(0.05 * r.measured, 1.0));
      QVERIFY(std::fabs(r.expanded - 0.01) < 1e-9);  // 2 x 0.005: nothing quantised here
      QCOMPARE(r.decision, a > 7 ? rb::dsp::Decision::Fail : rb::dsp::Decision::Pass);
    }
    QVERIFY(std::fabs(c.maxError - 0.15 * 15) <
            15 * std::pow(2 * std::numbers::pi / 4 / 20, 2) / 8 + 1e-4);
  }
  const auto& period = criterion(e, "roll_period");
  QCOMPARE(period.decision, rb::dsp::Decision::Pass);
  QVERIFY(period.maxError < 1e-3);
}

// 3 % period bias: 0.03 P (0.12, 0.24, 0.36 s) against max(5 % of 1.03 P, 1 s) = 1 s.
void TestImoProfile::periodBiasOfThreePercentPasses() {
  const ImoProfileParams p;
  auto run = runOf(imoRegularProgram(p, StandLimits{}).program, ImoPartKind::RegularRoll, 0.0);
  addRollReports(run, p, 1.03, 1.0);
  const auto e = evaluateImoProfile(p, {run}, {0.005});
  const auto& c = criterion(e, "roll_period");
  QCOMPARE(c.readings.size(), run.hrm.size());
  QCOMPARE(c.decision, rb::dsp::Decision::Pass);
  double rms = 0;
  for (const auto& r : c.readings) {
    QVERIFY(std::fabs(r.error - 0.03 * r.reference) < 1e-3);
    QCOMPARE(r.limit, 1.0);
    rms += r.error * r.error;
  }
  QVERIFY(std::fabs(c.maxError - 0.36) < 1e-3);
  QVERIFY(std::fabs(c.rmsError - std::sqrt(rms / c.readings.size())) < 1e-12);
  // RMS over equal numbers of readings at 4, 8 and 12 s: 0.03 sqrt((16 + 64 + 144) / 3).
  QVERIFY(std::fabs(c.rmsError - 0.03 * std::sqrt(224.0 / 3)) < 1e-3);
  QCOMPARE(criterion(e, "roll_amplitude_port").decision, rb::dsp::Decision::Pass);
}

// A heel bias of 1.02 deg against max(5 % of the reading, 1 deg): at +20 deg the reading 21.02
// has the limit 1.051 deg and passes; at 5, -20 (reading -18.98) and 0 deg the limit is 1 deg.
void TestImoProfile::heelLimitAtEachReading() {
  ImoProfileParams p;
  p.heelSteps_deg = {5, 20, -20, 0};
  const auto part = imoStaticProgram(p, StandLimits{});
  auto run = runOf(part.program, ImoPartKind::StaticHeel, 50.0);
  run.readingWindows = part.readingWindows;
  for (std::size_t i = 0; i < part.readingWindows.size(); ++i)
    for (int k = 0; k < 8; ++k)
      run.hrm.push_back({50.0 + part.readingWindows[i][0] + 1.5 + k + kDelay_s,
                         p.heelSteps_deg[i] + 1.02, NAN, NAN, NAN});
  const auto e = evaluateImoProfile(p, {run}, {0.005});
  const auto& c = criterion(e, "heel_angle");
  QCOMPARE(c.readings.size(), run.hrm.size());
  for (const auto& r : c.readings) {
    QVERIFY(std::fabs(r.error - 1.02) < 1e-9);
    QCOMPARE(r.limit, std::max(0.05 * std::fabs(r.measured), 1.0));
    const bool passes = 1.02 + r.expanded <= r.limit;
    QCOMPARE(r.decision, passes ? rb::dsp::Decision::Pass : rb::dsp::Decision::Fail);
    QCOMPARE(passes, r.reference == 20.0);  // 21.02 x 5 % = 1.051 deg
  }
  QCOMPARE(c.decision, rb::dsp::Decision::Fail);
}

void TestImoProfile::parametersRoundTripAndBadOnesAreNamed() {
  ImoProfileParams p;
  p.rollPeriods_s = {6, 9};
  p.rollCycles = 7;
  p.rule = rb::dsp::DecisionRule::Simple;
  const auto back = rb::json::imoParamsFromJson(rb::json::imoParamsToJson(p), "test");
  QCOMPARE(back.rollPeriods_s, p.rollPeriods_s);
  QCOMPARE(back.rollCycles, 7);
  QCOMPARE(back.rule, rb::dsp::DecisionRule::Simple);
  QCOMPARE(back.heelSteps_deg, p.heelSteps_deg);
  auto bad = rb::json::imoParamsToJson(p);
  bad["roll_cycles"] = 2.5;
  try {
    rb::json::imoParamsFromJson(bad, "S.rbsession: profile.json");
    QFAIL("accepted");
  } catch (const rb::Error& e) {
    QVERIFY2(QString(e.what()).contains("roll_cycles"), e.what());
  }
  bad = rb::json::imoParamsToJson(p);
  bad["time_floor_s"] = 0;
  QVERIFY_THROWS_EXCEPTION(rb::Error, rb::json::imoParamsFromJson(bad, "x"));
}

QTEST_APPLESS_MAIN(TestImoProfile)
#include "tst_imo_profile.moc"
