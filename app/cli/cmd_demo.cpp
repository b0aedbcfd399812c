// rollbench-cli demo: the complete simulated test from one command.
#include <QCoreApplication>
#include <QJsonArray>
#include <cstdio>

#include "command_line.h"
#include "commands.h"
#include "demo/demo_imo.h"
#include "demo/demo_recording.h"
#include "demo/demo_scenario.h"
#include "json/imo_profile_json.h"
#include "recorder/stop_signals.h"

namespace rb::cli {
namespace {

const char* kSynopsis =
    "rollbench-cli demo --out DIR [--plan quick|paper] [--speed X] [--json] [--language en|ru] "
    "[--compression DEG] [--profile imo-msc363 [--preset NAME]]";

QJsonArray linearityJson(const program::LinearityTable& table) {
  QJsonArray points;
  for (const auto& p : table.points)
    points.append(QJsonObject{{"period_s", p.period_s},
                              {"amplitude_deg", p.amplitude_deg},
                              {"gain", p.gain},
                              {"phase_deg", p.phase_deg},
                              {"u_gain", p.uGain},
                              {"u_phase_deg", p.uPhase_deg},
                              {"pass", p.pass}});
  return points;
}

QJsonObject outcomeJson(const DemoOutcome& o) {
  const auto& d = o.dynamic;
  return {{"error_rms_deg", d["error_rms_deg"]},
          {"error_rms_ci95_deg", d["error_rms_ci95_deg"]},
          {"bias_deg", d["bias_deg"]},
          {"latency_s", d["latency_s"]},
          {"motion_correlated_share", d["motion_correlated_share"]},
          {"band_rms_deg", d["band_rms_deg"]},
          {"linearity", linearityJson(o.linearity)},
          {"linearity_pass", o.linearity.pass},
          {"gain_mean", o.linearity.gainMean},
          {"verdict", o.verdict},
          {"session", o.sessionPath},
          {"session_id", o.sessionId},
          {"protocol", o.protocolPath},
          {"self_signed_certificate", o.selfSignedCertificate},
          {"field_significant_amplitude_deg", o.field.significantAmplitude_deg},
          {"field_peak_period_s", o.field.peakPeriod_s},
          {"program_harmonics", static_cast<int>(o.program.program.harmonics.size())},
          {"program_band_error_db_max", o.program.program.fidelity.bandErrorDbMax},
          {"wall_time_s", o.wallTime_s},
          {"plan", demoPlanName(o.plan)},
          {"stand_time_s", o.totalStandTime_s()},
          {"stand_time_test_s", o.testStandTime_s},
          {"stand_time_validation_s", o.validationStandTime_s},
          {"uncertainty", d["uncertainty"]},
          {"dynamic_period_s", o.stage2.period_s},
          {"dynamic_periods_planned", static_cast<int>(o.stage2.periods)},
          {"dynamic_periods_analysed", static_cast<int>(o.stage2.analysedPeriods)},
          {"adaptive_stop", o.stage2.stopReason},
          {"validation", o.validation.isEmpty() ? QJsonValue() : QJsonValue(o.validation)}};
}

void printOutcome(const DemoOutcome& o) {
  const auto& d = o.dynamic;
  const auto ci = d["error_rms_ci95_deg"].toArray();
  std::printf("\nDynamic error RMS  %.4f deg   95%% CI [%.4f, %.4f] deg\n",
              d["error_rms_deg"].toDouble(), ci.at(0).toDouble(), ci.at(1).toDouble());
  const auto u = d["uncertainty"].toObject();
  std::printf(
      "%s\n",
      qPrintable(
          QCoreApplication::translate("rb::cli::Demo",
                                      "U(sigma)           %1 deg (k = %2), %3 % of sigma")
              .arg(u["expanded_deg"].toDouble(), 0, 'f', 4)
              .arg(u["coverage_factor"].toDouble(), 0, 'f', 2)
              .arg(100 * u["expanded_deg"].toDouble() / d["error_rms_deg"].toDouble(), 0, 'f', 1)));
  std::printf("Bias               %+.4f deg   latency %.4f s   motion-correlated %.0f %%\n",
              d["bias_deg"].toDouble(), d["latency_s"].toDouble(),
              100 * d["motion_correlated_share"].toDouble());
  std::printf("Linearity          K = %.4f +- %.4f over %zu points: %s\n", o.linearity.gainMean,
              o.linearity.gainStd, o.linearity.points.size(), o.linearity.pass ? "pass" : "fail");
  std::printf("Verdict            %s\n", qPrintable(o.verdict));
  std::printf("Session            %s\n", qPrintable(o.sessionPath));
  std::printf("Protocol           %s%s\n", qPrintable(o.protocolPath),
              o.selfSignedCertificate ? "  (signed with a self-signed TEST certificate)" : "");
  std::printf("%s\n",
              qPrintable(QCoreApplication::translate(
                             "rb::cli::Demo", "Plan               %1: stand time %2 s (%3 min)")
                             .arg(demoPlanName(o.plan))
                             .arg(o.totalStandTime_s(), 0, 'f', 0)
                             .arg(o.totalStandTime_s() / 60.0, 0, 'f', 1)));
  std::printf("%s\n", qPrintable(QCoreApplication::translate(
                                     "rb::cli::Demo",
                                     "                   the sensor's test %1 s (%2 min), the "
                                     "stand's check against the field record %3 s")
                                     .arg(o.testStandTime_s, 0, 'f', 0)
                                     .arg(o.testStandTime_s / 60.0, 0, 'f', 1)
                                     .arg(o.validationStandTime_s, 0, 'f', 0)));
  std::printf("Wall time          %.1f s\n", o.wallTime_s);
}

// The profile's result: its criteria, the paper's sigma beside them, the files.
QJsonObject imoJson(const ImoDemoOutcome& o, const QString& preset) {
  QJsonObject j = imoResultJson(o.result);
  j["preset"] = preset;
  j["session"] = o.sessionPath;
  j["session_id"] = o.sessionId;
  j["protocol"] = o.protocolPath;
  j["verdict"] = o.verdict;
  j["self_signed_certificate"] = o.selfSignedCertificate;
  j["stand_time_s"] = o.standTime_s;
  j["wall_time_s"] = o.wallTime_s;
  return j;
}

// Progress lines: on stdout, or on stderr when stdout carries the JSON.
DemoLog progressLog(bool json) {
  return [json](const QString& line) {
    std::fprintf(json ? stderr : stdout, "%s\n", qPrintable(line));
    std::fflush(json ? stderr : stdout);
  };
}

// Runs a demo; a stop signal during it (the stand ramped down) gives that signal's exit code.
template <class Run>
int unlessStopped(Run&& run) {
  try {
    run();
  } catch (const DemoStopped& stopped) {
    std::fprintf(stderr, "rollbench-cli demo: %s\n", stopped.what());
    return hw::StopSignals::exitCode(stopped.signo);
  }
  return kOk;
}

int runImoProfileDemo(const CommandLine& cl, const QString& outDir, double speed,
                      const QString& language) {
  ImoDemoOptions o;
  o.outDir = outDir;
  o.speed = speed;
  o.language = language;
  o.preset = cl.isSet("preset") ? cl.value("preset") : "paper-inclinometer";
  if (o.preset != "paper-inclinometer" && o.preset != "hrm-period-3pct" &&
      o.preset != "hrm-amplitude-15pct")
    throw CliError("--preset must be paper-inclinometer, hrm-period-3pct or hrm-amplitude-15pct");
  const bool json = cl.isSet("json");
  ImoDemoOutcome outcome;
  if (const int stopped = unlessStopped([&] { outcome = runImoDemo(o, progressLog(json)); }))
    return stopped;
  if (json)
    printJson(imoJson(outcome, o.preset));
  else
    printImoResult(outcome.result);
  if (!json)
    std::printf("Session            %s\nProtocol           %s\nWall time          %.1f s\n",
                qPrintable(outcome.sessionPath), qPrintable(outcome.protocolPath),
                outcome.wallTime_s);
  return kOk;
}

}  // namespace

int runDemo(const QStringList& args) {
  CommandLine cl("demo", kSynopsis);
  cl.addValue("out", "DIR", "folder for the session and the protocol");
  cl.addValue("speed", "X", "time acceleration (default 20; 1 = real time)");
  cl.addValue("language", "en|ru", "language of the protocol (default en)");
  cl.addValue("plan", "quick|paper",
              "test plan: quick (default; linearity multisines, whole-period dynamic run with an "
              "adaptive stop on U) or paper (12 harmonic runs and a 15-min dynamic run)");
  cl.addValue("compression", "DEG",
              "the emulated sensor's gain compression X tanh(x / X) (default: none)");
  cl.addValue("profile", "NAME",
              "a type-test profile instead of the paper's test: imo-msc363 (IMO MSC.363(92))");
  cl.addValue("preset", "NAME",
              "the profile's simulated inclinometer: paper-inclinometer (default), "
              "hrm-period-3pct, hrm-amplitude-15pct");
  cl.addFlag("json", "print one JSON object");
  if (!cl.parse(args)) return kOk;
  DemoOptions options;
  options.outDir = cl.required("out");
  options.speed = cl.number("speed").value_or(options.speed);
  if (!(options.speed >= 1.0 && options.speed <= 200.0))
    throw CliError("--speed must be between 1 (real time) and 200");
  options.language = cl.isSet("language") ? cl.value("language") : "en";
  if (options.language != "en" && options.language != "ru")
    throw CliError("--language must be en or ru");
  if (cl.isSet("profile")) {
    if (cl.value("profile") != program::kImoProfileName)
      throw CliError("--profile must be imo-msc363");
    // The profile's default pace: about 25 min of stand time in a minute of wall time.
    return runImoProfileDemo(cl, options.outDir, cl.number("speed").value_or(40.0),
                             options.language);
  }
  if (cl.isSet("preset")) throw CliError("--preset goes with --profile");
  const auto plan = parseDemoPlan(cl.isSet("plan") ? cl.value("plan") : "quick");
  if (!plan) throw CliError("--plan must be quick or paper");
  options.plan = *plan;
  options.sensorCompression_deg = cl.number("compression").value_or(0.0);
  if (!(options.sensorCompression_deg >= 0.0)) throw CliError("--compression must not be negative");
  const bool json = cl.isSet("json");
  DemoOutcome outcome;
  if (const int stopped =
          unlessStopped([&] { outcome = runDemoScenario(options, progressLog(json)); }))
    return stopped;
  if (json)
    printJson(outcomeJson(outcome));
  else
    printOutcome(outcome);
  return kOk;  // a failing item is a result, not an error of the tool
}

}  // namespace rb::cli
