// rollbench-cli demo: the complete simulated test from one command.
#include <QJsonArray>
#include <cstdio>

#include "command_line.h"
#include "commands.h"
#include "demo/demo_recording.h"
#include "demo/demo_scenario.h"
#include "recorder/stop_signals.h"

namespace rb::cli {
namespace {

const char* kSynopsis = "rollbench-cli demo --out DIR [--speed X] [--json] [--language en|ru]";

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
          {"wall_time_s", o.wallTime_s}};
}

void printOutcome(const DemoOutcome& o) {
  const auto& d = o.dynamic;
  const auto ci = d["error_rms_ci95_deg"].toArray();
  std::printf("\nDynamic error RMS  %.4f deg   95%% CI [%.4f, %.4f] deg\n",
              d["error_rms_deg"].toDouble(), ci.at(0).toDouble(), ci.at(1).toDouble());
  std::printf("Bias               %+.4f deg   latency %.4f s   motion-correlated %.0f %%\n",
              d["bias_deg"].toDouble(), d["latency_s"].toDouble(),
              100 * d["motion_correlated_share"].toDouble());
  std::printf("Linearity          K = %.4f +- %.4f over %zu points: %s\n", o.linearity.gainMean,
              o.linearity.gainStd, o.linearity.points.size(), o.linearity.pass ? "pass" : "fail");
  std::printf("Verdict            %s\n", qPrintable(o.verdict));
  std::printf("Session            %s\n", qPrintable(o.sessionPath));
  std::printf("Protocol           %s%s\n", qPrintable(o.protocolPath),
              o.selfSignedCertificate ? "  (signed with a self-signed TEST certificate)" : "");
  std::printf("Wall time          %.1f s\n", o.wallTime_s);
}

}  // namespace

int runDemo(const QStringList& args) {
  CommandLine cl("demo", kSynopsis);
  cl.addValue("out", "DIR", "folder for the session and the protocol");
  cl.addValue("speed", "X", "time acceleration (default 20; 1 = real time)");
  cl.addValue("language", "en|ru", "language of the protocol (default en)");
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
  const bool json = cl.isSet("json");
  DemoOutcome outcome;
  try {
    outcome = runDemoScenario(options, [&](const QString& line) {
      std::fprintf(json ? stderr : stdout, "%s\n", qPrintable(line));
      std::fflush(json ? stderr : stdout);
    });
  } catch (const DemoStopped& stopped) {
    std::fprintf(stderr, "rollbench-cli demo: %s\n", stopped.what());
    return hw::StopSignals::exitCode(stopped.signo);
  }
  if (json)
    printJson(outcomeJson(outcome));
  else
    printOutcome(outcome);
  return kOk;  // a failing item is a result, not an error of the tool
}

}  // namespace rb::cli
