// rollbench-cli analyze: the dynamic error of a device record against a reference record.
#include <QJsonArray>
#include <cmath>
#include <cstdio>

#include "cli_records.h"
#include "command_line.h"
#include "commands.h"
#include "dsp/clock_skew.h"
#include "dsp/record_analysis.h"
#include "dsp/uncertainty.h"
#include "io/csv_reader.h"
#include "json/analysis_json.h"

namespace rb::cli {
namespace {

const char* kSynopsis =
    "rollbench-cli analyze --reference REF.csv --device DEV.csv [--column NAME] "
    "[--reference-column NAME] [--device-column NAME] [--time-column NAME] [--band LO:HI] "
    "[--max-lag SECONDS] [--window tukey|parzen|bartlett|none] [--json [--detail] [--no-psd]] "
    "[--psd-out FILE.csv] [--reference-uncertainty DEG] [--time-uncertainty S] [--skew] "
    "[--tolerance DEG] [--decision-rule guarded|simple]";

void declareOptions(CommandLine& cl) {
  cl.addValue("reference", "REF.csv", "reference record: the stand's angle (CSV with time)");
  cl.addValue("device", "DEV.csv", "device record: the sensor's output (CSV with time)");
  cl.addValue("column", "NAME", "angle column in both files");
  cl.addValue("reference-column", "NAME", "angle column in the reference file");
  cl.addValue("device-column", "NAME", "angle column in the device file");
  cl.addValue("time-column", "NAME", "time column in both files (seconds or ISO-8601)");
  cl.addValue("band", "LO:HI", "the sensor's working band in Hz");
  cl.addValue("max-lag", "SECONDS", "correlation interval M, overriding the rule");
  cl.addValue("window", "NAME", "lag window: tukey (default), parzen, bartlett, none");
  cl.addValue("rate", "HZ", "rate of the common grid (default: the lower record rate)");
  cl.addValue("lowest-frequency", "HZ",
              "slowest motion of interest for the rule of M (default 1/30)");
  cl.addValue("cal-offset", "DEG", "static calibration: offset removed from the device");
  cl.addValue("cal-scale", "K", "static calibration: scale removed from the device");
  cl.addFlag("json", "print one JSON object");
  cl.addFlag("detail", "with --json: also the Welch PSD, transfer function and R_e");
  cl.addFlag("no-psd", "with --json: leave the error PSD out (--psd-out writes it)");
  cl.addValue("psd-out", "FILE.csv", "write the error PSD as CSV");
  cl.addValue("reference-uncertainty", "DEG",
              "standard uncertainty of the reference angle (Type B, default 0)");
  cl.addValue("time-uncertainty", "S",
              "standard uncertainty of the timing between the records (Type B, default 0)");
  cl.addFlag("skew", "correct the estimated linear clock skew of the device record");
  cl.addValue("tolerance", "DEG",
              "limit on sigma: state pass / fail / no statement (exit 1 on fail)");
  cl.addValue("decision-rule", "NAME", "guarded (default, guard band w = U) or simple (w = 0)");
}

double nonNegative(const CommandLine& cl, const QString& name) {
  const double v = cl.number(name).value_or(0.0);
  if (!(v >= 0.0) || !std::isfinite(v))
    throw CliError("--" + name.toStdString() + " must be a non-negative number");
  return v;
}

dsp::AnalysisOptions analysisOptions(const CommandLine& cl) {
  dsp::AnalysisOptions o;
  if (cl.isSet("window")) {
    const auto w = dsp::parseLagWindow(cl.value("window").toStdString());
    if (!w)
      throw CliError("--window '" + cl.value("window").toStdString() +
                     "': expected tukey, parzen, bartlett or none");
    o.window = *w;
  }
  if (cl.isSet("band")) {
    const auto [lo, hi] = parseRange("band", cl.value("band"));
    o.workingBand = dsp::Band{lo, hi};
  }
  o.maxLag_s = cl.number("max-lag");
  if (auto f = cl.number("lowest-frequency")) o.lowestFrequency_hz = *f;
  if (cl.isSet("cal-offset") || cl.isSet("cal-scale"))
    o.calibration = dsp::StaticCalibration{cl.number("cal-offset").value_or(0.0),
                                           cl.number("cal-scale").value_or(1.0)};
  o.referenceUncertainty_deg = nonNegative(cl, "reference-uncertainty");
  o.timeUncertainty_s = nonNegative(cl, "time-uncertainty");
  return o;
}

// The decision on sigma when a tolerance is given (ILAC-G8:09/2019).
struct Verdict {
  double tolerance_deg = 0.0;
  dsp::DecisionRule rule = dsp::DecisionRule::Guarded;
  dsp::Decision decision = dsp::Decision::NoStatement;
};

std::optional<Verdict> verdictOf(const CommandLine& cl, const dsp::AnalysisResult& r) {
  if (!cl.isSet("tolerance")) return std::nullopt;
  Verdict v;
  v.tolerance_deg = *cl.number("tolerance");
  if (!(v.tolerance_deg > 0.0)) throw CliError("--tolerance must be positive");
  if (cl.isSet("decision-rule")) {
    const auto rule = dsp::parseDecisionRule(cl.value("decision-rule").toStdString());
    if (!rule)
      throw CliError("--decision-rule '" + cl.value("decision-rule").toStdString() +
                     "': expected guarded or simple");
    v.rule = *rule;
  }
  v.decision = dsp::decide(r.errorRms_deg, r.uncertainty.expanded_deg, v.tolerance_deg, v.rule);
  return v;
}

QJsonObject skewJson(const std::optional<dsp::ClockSkew>& s, bool corrected) {
  if (!s) return {{"estimated", false}};
  return {{"estimated", true},
          {"skew_ppm", 1e6 * s->skew},
          {"standard_error_ppm", 1e6 * s->standardError},
          {"corrected", corrected}};
}

QJsonObject recordJson(const io::AngleRecord& r) {
  return {{"file", QString::fromStdString(r.source)},
          {"time_column", QString::fromStdString(r.timeColumn)},
          {"angle_column", QString::fromStdString(r.valueColumn)},
          {"rows", static_cast<qint64>(r.rows)},
          {"iso_time", r.isoTime}};
}

QJsonArray gapsJson(const std::vector<dsp::Gap>& gaps) {
  QJsonArray a;
  for (const auto& g : gaps)
    a.append(QJsonObject{{"record", QString::fromStdString(g.record)},
                         {"sample", static_cast<qint64>(g.index)},
                         {"length_s", g.length_s}});
  return a;
}

void printSummary(const dsp::RecordAnalysis& a, const dsp::AnalysisOptions& o,
                  const io::AngleRecord& ref, const io::AngleRecord& dev) {
  const auto& r = a.result;
  std::printf("Reference  %s  (column %s, %zu rows)\n", ref.source.c_str(), ref.valueColumn.c_str(),
              ref.rows);
  std::printf("Device     %s  (column %s, %zu rows)\n", dev.source.c_str(), dev.valueColumn.c_str(),
              dev.rows);
  std::printf("Grid       %zu samples at %.6g Hz over %.1f s\n", r.samples, r.sampleRate_hz,
              r.duration_s);
  for (const auto& g : a.aligned.gaps)
    std::printf("Gap        %s record: %.3f s before sample %zu\n", g.record.c_str(), g.length_s,
                g.index);
  std::printf("Bias       %+.4f deg (removed)\n", r.bias_deg);
  if (r.staticOffset)
    std::printf("At rest    %+.4f deg +- %.4f deg over %.1f s (%zu samples)\n",
                r.staticOffset->offset_deg, r.staticOffset->uncertainty_deg,
                r.staticOffset->duration_s, r.staticOffset->samples);
  std::printf(
      "Dynamic    bias %+.4f deg (u %.4f; %s), total error sqrt(b^2 + sigma^2) %.4f deg "
      "(u %.4f)\n",
      r.dynamicBias_deg, r.dynamicBiasUncertainty_deg,
      r.staticOffset ? "in motion minus at rest" : "no rest span: the mean error", r.totalError_deg,
      r.totalErrorUncertainty_deg);
  std::printf("Error RMS  %.4f deg   95%% CI [%.4f, %.4f] deg   (nu = %.0f)\n", r.errorRms_deg,
              r.ciLow_deg, r.ciHigh_deg, r.degreesOfFreedom);
  const auto& u = r.uncertainty;
  std::printf("Uncertainty u_c %.5f deg, nu_eff %.0f, k %.3f, U(95 %%) %.5f deg\n", u.combined_deg,
              u.effectiveDof, u.coverageFactor, u.expanded_deg);
  for (const auto& c : u.budget)
    std::printf("  %-26s %c  u %.5f deg  (nu %.0f)\n", c.source.c_str(), c.type, c.u_deg, c.dof);
  std::printf("Checks     sample RMS %.4f deg, Welch RMS %.4f deg\n", r.sampleRms_deg,
              r.welchRms_deg);
  if (r.band)
    std::printf("Band       %.4g-%.4g Hz: RMS %.4f deg; below %.1f %%, above %.1f %%\n",
                r.band->low_hz, r.band->high_hz, r.bandRms_deg, 100 * r.shareBelowBand,
                100 * r.shareAboveBand);
  std::printf("Motion     %.1f %% of the variance explained by the motion; latency %.4f s\n",
              100 * r.motionShare, r.latency_s);
  std::printf("Lag        M = %zu samples (%.1f s), %s window\n", r.maxLag, r.maxLag_s,
              dsp::lagWindowName(r.window).c_str());
  std::printf("Drift      %.1f %% below %.3g Hz;  HF noise %.1f %%\n",
              100 * r.diagnostics.driftShare, o.driftCutoff_hz, 100 * r.diagnostics.hfNoiseShare);
  for (const auto& p : r.diagnostics.peaks)
    std::printf("Peak       %.4f Hz (T = %.2f s): %.1f %% of the variance\n", p.frequency_hz,
                1.0 / p.frequency_hz, 100 * p.share);
  for (const auto& f : r.diagnostics.flags) std::printf("Flag       %s\n", f.c_str());
}

// Takes the records' samples over: they are freed once aligned (see analyzeRecords), unless
// `keep` (a second alignment, with the clock skew corrected, follows).
dsp::RecordAnalysis analyzeNamingFiles(io::AngleRecord& ref, io::AngleRecord& dev,
                                       const dsp::AlignOptions& align,
                                       const dsp::AnalysisOptions& o, bool keep = false) {
  try {
    if (keep) return dsp::analyzeRecords(ref.series, dev.series, align, o);
    return dsp::analyzeRecords(std::move(ref.series), std::move(dev.series), align, o);
  } catch (const rb::Error& e) {
    throw CliError(std::string(e.what()) + " (reference " + ref.source + ", device " + dev.source +
                   ")");
  }
}

}  // namespace

int runAnalyze(const QStringList& args) {
  CommandLine cl("analyze", kSynopsis);
  declareOptions(cl);
  if (!cl.parse(args)) return kOk;
  cl.required("reference");
  cl.required("device");
  const dsp::AnalysisOptions options = analysisOptions(cl);
  auto [ref, dev] = loadRecordPair(recordRequest(cl, "reference", "reference-column"),
                                   recordRequest(cl, "device", "device-column"));
  if (ref.isoTime != dev.isoTime)
    throw CliError("cannot align " + ref.source + " and " + dev.source +
                   ": one has ISO-8601 timestamps, the other seconds; name a common --time-column");
  dsp::AlignOptions align;
  align.rateHz = cl.number("rate");
  auto analysis = analyzeNamingFiles(ref, dev, align, options, cl.isSet("skew"));
  // Two loggers' clocks: the skew is estimated always, corrected on request.
  std::optional<dsp::ClockSkew> skew;
  try {
    skew = dsp::estimateClockSkew(analysis.aligned);
  } catch (const rb::Error&) {  // too little motion to tell: nothing to report
  }
  if (cl.isSet("skew") && skew) {
    align.deviceClockSkew = skew->skew;
    analysis = analyzeNamingFiles(ref, dev, align, options);
  }
  const auto verdict = verdictOf(cl, analysis.result);
  if (cl.isSet("psd-out"))
    writeColumns(cl.value("psd-out"), {"frequency_hz", "density_deg2_per_hz"},
                 {analysis.result.psd.frequency_hz, analysis.result.psd.density});
  if (cl.isSet("json")) {
    // The arrays are written as text directly: through QJsonArray they cost more than the analysis.
    QJsonObject o = json::analysisScalarsToJson(analysis.result);
    o["reference"] = recordJson(ref);
    o["device"] = recordJson(dev);
    o["gaps"] = gapsJson(analysis.aligned.gaps);
    o["clock_skew"] = skewJson(skew, cl.isSet("skew"));
    o["alignment"] =
        QJsonObject{{"grid_record", QString::fromStdString(analysis.aligned.gridRecord)},
                    {"interpolation_passband_hz", analysis.aligned.interpolationPassbandHz}};
    if (verdict)
      o["decision"] =
          QJsonObject{{"tolerance_deg", verdict->tolerance_deg},
                      {"rule", QString::fromStdString(dsp::decisionRuleName(verdict->rule))},
                      {"guard_band_deg", verdict->rule == dsp::DecisionRule::Guarded
                                             ? analysis.result.uncertainty.expanded_deg
                                             : 0.0},
                      {"verdict", QString::fromStdString(dsp::decisionName(verdict->decision))}};
    if (!json::writeCompactWith(
            stdout, o,
            json::analysisArraysText(analysis.result, !cl.isSet("no-psd"), cl.isSet("detail"))) ||
        std::fputc('\n', stdout) == EOF || std::fflush(stdout) != 0)
      throw CliError("cannot write the JSON to the standard output");
  } else {
    printSummary(analysis, options, ref, dev);
    if (skew)
      std::printf("Clock skew %+.1f ppm +- %.1f ppm of the device against the reference%s\n",
                  1e6 * skew->skew, 1e6 * skew->standardError,
                  cl.isSet("skew") ? " (corrected)" : "");
    if (verdict)
      std::printf(
          "Verdict    %s (sigma %.4f deg, U %.4f deg, k %.2f, tolerance %.4g deg, %s acceptance)\n",
          dsp::decisionName(verdict->decision).c_str(), analysis.result.errorRms_deg,
          analysis.result.uncertainty.expanded_deg, analysis.result.uncertainty.coverageFactor,
          verdict->tolerance_deg, dsp::decisionRuleName(verdict->rule).c_str());
  }
  return verdict && verdict->decision == dsp::Decision::Fail ? kFailed : kOk;
}

}  // namespace rb::cli
