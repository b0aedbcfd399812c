// rollbench-cli linearity: gain and phase of a harmonic run (stage 1), reference vs device.
#include <cmath>
#include <cstdio>

#include "cli_records.h"
#include "commands.h"
#include "dsp/resample.h"
#include "json/linearity_json.h"
#include "program/linearity.h"

namespace rb::cli {
namespace {

const char* kSynopsis =
    "rollbench-cli linearity --reference REF.csv --device DEV.csv --period S [--column NAME]\n"
    "    [--reference-column NAME] [--device-column NAME] [--time-column NAME] [--settling S]\n"
    "    [--until S] [--no-drift] [--amplitude DEG] [--tolerance K] [--json]";

void declareOptions(CommandLine& cl) {
  cl.addValue("reference", "REF.csv", "reference record: the stand's angle (CSV with time)");
  cl.addValue("device", "DEV.csv", "device record: the sensor's output (CSV with time)");
  cl.addValue("period", "S", "period of the harmonic run");
  cl.addValue("column", "NAME", "angle column in both files");
  cl.addValue("reference-column", "NAME", "angle column in the reference file");
  cl.addValue("device-column", "NAME", "angle column in the device file");
  cl.addValue("time-column", "NAME", "time column in both files (seconds or ISO-8601)");
  cl.addValue("settling", "S", "skipped at the start of the common span (default: one period)");
  cl.addValue("until", "S", "fit only before this time from the start of the common span");
  cl.addFlag("drift", "fit a linear drift with the sine (the default; kept for old scripts)");
  cl.addFlag("no-drift", "do not fit a linear drift");
  cl.addValue("amplitude", "DEG", "nominal amplitude of the run (default: the fitted reference)");
  cl.addValue("tolerance", "K", "pass when |gain - 1| <= K (default 0.01); exit code 1 otherwise");
  cl.addFlag("json", "print one JSON object");
}

void printSummary(const program::LinearityPoint& p, double tolerance) {
  std::printf("Period       %.4g s\n", p.period_s);
  std::printf("Amplitude    reference %.4f deg, device %.4f deg\n", p.amplitudeReference_deg,
              p.amplitudeDevice_deg);
  std::printf("Gain K       %.5f  (%s, tolerance %.4g)\n", p.gain, p.pass ? "pass" : "FAIL",
              tolerance);
  std::printf("u(K)         %.5f; decision with U = %.0f u: %s\n", p.uGain,
              program::kLinearityCoverageFactor, dsp::decisionName(p.decision).c_str());
  std::printf("Phase        %+.3f deg (negative: the device lags), u %.3f deg\n", p.phase_deg,
              p.uPhase_deg);
  std::printf("Residual     %.4f deg RMS; THD %.3f %%\n", p.residual_deg, 100.0 * p.thd);
}

}  // namespace

int runLinearity(const QStringList& args) {
  CommandLine cl("linearity", kSynopsis);
  declareOptions(cl);
  if (!cl.parse(args)) return kOk;
  cl.required("period");
  const double period = *cl.number("period");
  if (!(period > 0.0)) throw CliError("linearity: --period must be positive");
  const double tolerance = cl.number("tolerance").value_or(0.01);
  if (!(tolerance > 0.0)) throw CliError("linearity: --tolerance must be positive");
  if (cl.isSet("drift") && cl.isSet("no-drift"))
    throw CliError("linearity: --drift and --no-drift exclude each other");
  const auto until = cl.number("until");
  if (until && !(*until > 0.0))
    throw CliError("linearity: --until " + cl.value("until").toStdString() +
                   ": must be a time after the start (> 0 s)");
  const auto ref = loadRecord(cl, "reference", "reference-column");
  const auto dev = loadRecord(cl, "device", "device-column");
  if (ref.isoTime != dev.isoTime)
    throw CliError("cannot align " + ref.source + " and " + dev.source +
                   ": one has ISO-8601 timestamps, the other seconds; name a common --time-column");
  const auto aligned = dsp::alignRecords(ref.series, dev.series);
  if (!aligned.valid.empty()) {
    const auto& g = aligned.gaps.front();
    throw CliError("linearity: the " + g.record + " record " +
                   (g.record == "reference" ? ref.source : dev.source) + " has a gap of " +
                   std::to_string(g.length_s) + " s at t = " + std::to_string(g.start_s) +
                   " s; a harmonic run is fitted only without gaps");
  }
  program::SineFitOptions fit;
  fit.settling_s = cl.number("settling").value_or(period);
  fit.until_s = until.value_or(0.0);  // 0: the whole common span
  fit.fitDrift = !cl.isSet("no-drift");
  auto point =
      program::measureLinearity(aligned.reference, aligned.device, period, 0.0, fit, tolerance);
  point.amplitude_deg = cl.number("amplitude").value_or(point.amplitudeReference_deg);
  if (cl.isSet("json")) {
    printJson(json::linearityResultToJson(point, tolerance));
  } else {
    printSummary(point, tolerance);
  }
  return point.pass ? kOk : kFailed;
}

}  // namespace rb::cli
