// rollbench-cli synthesize: a stand program from a field record or a sea model, within limits.
#include <QJsonArray>
#include <cmath>
#include <cstdio>
#include <random>

#include "cli_records.h"
#include "commands.h"
#include "json/program_json.h"
#include "program/record_spectrum.h"
#include "program/roll_response.h"
#include "program/synthesis.h"
#include "program/waveform_program.h"

namespace rb::cli {
namespace {

const char* kSynopsis =
    "rollbench-cli synthesize (--target FILE.csv [--column NAME] [--time-column NAME] [--replay]\n"
    "      | --model pm|jonswap --hs M --tp S [--gamma G] --roll-period S --roll-damping Z)\n"
    "    [--harmonics N] [--duration S] [--ramp S] [--max-angle DEG] [--max-rate DEG_PER_S]\n"
    "    [--max-acc DEG_PER_S2] [--min-frequency HZ] [--max-frequency HZ]\n"
    "    [--phases random|minimum-crest] [--seed N]"
    "    [--no-scaling]"
    " --out PROGRAM.json [--waveform-out FILE.csv --rate HZ] [--json]";

void declareOptions(CommandLine& cl) {
  cl.addValue("target", "FILE.csv", "field record whose spectrum is the target");
  cl.addValue("column", "NAME", "angle column of the record");
  cl.addValue("time-column", "NAME", "time column of the record");
  cl.addFlag("replay", "with --target: a waveform program replaying the record itself");
  cl.addValue("model", "pm|jonswap", "sea spectrum model of the target");
  cl.addValue("hs", "M", "significant wave height");
  cl.addValue("tp", "S", "peak period (pm also accepts --tz)");
  cl.addValue("tz", "S", "zero-crossing period, pm only");
  cl.addValue("gamma", "G", "JONSWAP peak enhancement (default 3.3)");
  cl.addValue("roll-period", "S", "the ship's natural roll period");
  cl.addValue("roll-damping", "Z", "the ship's roll damping ratio, 0 < Z < 1");
  cl.addValue("slope-coefficient", "MU", "effective wave slope coefficient (default 1)");
  cl.addValue("harmonics", "N", "number of harmonics (default 48)");
  cl.addValue("duration", "S", "program duration including ramps (default 900)");
  cl.addValue("ramp", "S", "cosine ramp in and out (default 10)");
  cl.addValue("max-angle", "DEG", "stand limit on angle (default 30)");
  cl.addValue("max-rate", "DEG_PER_S", "stand limit on rate (default 30)");
  cl.addValue("max-acc", "DEG_PER_S2", "stand limit on acceleration (default 60)");
  cl.addValue("min-frequency", "HZ", "lowest frequency the stand reproduces (default 0)");
  cl.addValue("max-frequency", "HZ", "highest frequency the stand reproduces (default 2)");
  cl.addValue("phases", "random|minimum-crest",
              "random phases (default: a Gaussian sea's crest factor) or Schroeder's phases "
              "clipped to the lowest crest factor");
  cl.addValue("seed", "N", "seed of the random phases (default: drawn, and recorded)");
  cl.addFlag("no-scaling", "refuse rather than scale down when a limit binds");
  cl.addValue("out", "PROGRAM.json", "the program file to write");
  cl.addValue("waveform-out", "FILE.csv", "also write the program sampled at --rate");
  cl.addValue("rate", "HZ", "sample rate of --waveform-out");
  cl.addFlag("json", "print the report as one JSON object");
}

double requiredNumber(const CommandLine& cl, const QString& name) {
  cl.required(name);
  return *cl.number(name);
}

dsp::Spectrum modelTarget(const CommandLine& cl, double maxFrequency) {
  const QString model = cl.value("model");
  program::SeaState sea;
  if (model == "pm") {
    sea.model = program::SeaModel::PiersonMoskowitz;
    sea.peakPeriod_s = cl.isSet("tz") ? program::pmPeakPeriodFromZeroCrossing(*cl.number("tz"))
                                      : requiredNumber(cl, "tp");
  } else if (model == "jonswap") {
    sea.model = program::SeaModel::Jonswap;
    sea.peakPeriod_s = requiredNumber(cl, "tp");
    sea.gamma = cl.number("gamma").value_or(3.3);
  } else {
    throw CliError("synthesize: --model '" + model.toStdString() + "': expected pm or jonswap");
  }
  sea.significantHeight_m = requiredNumber(cl, "hs");
  const program::RollModel roll{requiredNumber(cl, "roll-period"),
                                requiredNumber(cl, "roll-damping"),
                                cl.number("slope-coefficient").value_or(1.0)};
  return program::rollSpectrum(program::SeaSpectrum(sea), roll, std::max(1.0, maxFrequency),
                               0.0005);
}

program::StandLimits limitsFrom(const CommandLine& cl) {
  program::StandLimits l;
  l.maxAngle_deg = cl.number("max-angle").value_or(l.maxAngle_deg);
  l.maxRate_dps = cl.number("max-rate").value_or(l.maxRate_dps);
  l.maxAcc_dps2 = cl.number("max-acc").value_or(l.maxAcc_dps2);
  l.minFrequency_hz = cl.number("min-frequency").value_or(l.minFrequency_hz);
  l.maxFrequency_hz = cl.number("max-frequency").value_or(l.maxFrequency_hz);
  return l;
}

std::size_t wholeNumber(const CommandLine& cl, const QString& name, std::size_t fallback) {
  const auto v = cl.number(name);
  if (!v) return fallback;
  if (*v < 0 || *v != std::floor(*v) || *v > 1e15)
    throw CliError("synthesize: --" + name.toStdString() + " must be a whole number");
  return static_cast<std::size_t>(*v);
}

// A stand program of more than a day is a typing error, and its grids would not fit in memory.
constexpr double kMaxDuration_s = 86400.0;

std::optional<double> durationOption(const CommandLine& cl) {
  const auto d = cl.number("duration");
  if (d && !(*d > 0.0 && *d <= kMaxDuration_s))
    throw CliError("--duration " + cl.value("duration").toStdString() +
                   ": a program lasts more than 0 and at most 86400 s (24 h)");
  return d;
}

program::SynthesisOptions synthesisOptions(const CommandLine& cl) {
  program::SynthesisOptions o;
  o.harmonics = wholeNumber(cl, "harmonics", o.harmonics);
  o.duration_s = durationOption(cl).value_or(o.duration_s);
  o.ramp_s = cl.number("ramp").value_or(o.ramp_s);
  const QString phases = cl.isSet("phases") ? cl.value("phases") : QStringLiteral("random");
  if (phases == "minimum-crest" || phases == "schroeder") {
    o.phases = program::PhaseMethod::MinimumCrest;
    if (cl.isSet("seed")) throw CliError("synthesize: --seed is for random phases only");
  } else if (phases == "random") {
    o.phases = program::PhaseMethod::Random;
    // Drawn when not given; the program and the report record it, so the motion can be made
    // again with --seed.
    o.seed = cl.isSet("seed") ? wholeNumber(cl, "seed", 1) : std::random_device{}();
    if (o.seed >= (std::uint64_t{1} << 53)) throw CliError("synthesize: --seed must be below 2^53");
  } else {
    throw CliError("synthesize: --phases '" + phases.toStdString() +
                   "': expected random or minimum-crest");
  }
  o.allowScaling = !cl.isSet("no-scaling");
  return o;
}

void writeWaveform(const CommandLine& cl, const program::StandProgram& p) {
  const double rate = requiredNumber(cl, "rate");
  if (!(rate > 0.0)) throw CliError("synthesize: --rate must be positive");
  const auto m = program::sampleMotion(p, rate);
  std::vector<double> t(m.size());
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = static_cast<double>(i) / rate;
  writeColumns(cl.value("waveform-out"), {"time_s", "angle_deg", "rate_dps", "acc_dps2"},
               {t, m.angle_deg, m.rate_dps, m.acc_dps2});
}

void printSummary(const QJsonObject& report, const QString& out) {
  std::printf("Program      %s: %d harmonics, %.0f s\n", qPrintable(out),
              report["harmonics"].toInt(), report["duration_s"].toDouble());
  std::printf("Fidelity     band error max %.3f dB; crest factor %.3f\n",
              report["band_error_db_max"].toDouble(), report["crest_factor"].toDouble());
  std::printf("Peaks        %.3f deg, %.3f deg/s, %.3f deg/s^2%s\n",
              report["peak_angle_deg"].toDouble(), report["peak_rate_dps"].toDouble(),
              report["peak_acc_dps2"].toDouble(),
              report["scaled"].toBool() ? "  (scaled to the limits)" : "");
  const QJsonObject phases = report["phases"].toObject();
  if (!phases.isEmpty())
    std::printf("Phases       %s%s\n", qPrintable(phases["method"].toString()),
                phases.contains("seed")
                    ? qPrintable(QString(", seed %1").arg(phases["seed"].toInteger()))
                    : "");
  for (const auto& w : report["warnings"].toArray())
    std::printf("Warning      %s\n", qPrintable(w.toString()));
}

QJsonObject waveformReport(const program::StandProgram& p) {
  program::SynthesisResult r;
  r.program = p;
  QJsonObject o = json::synthesisReportToJson(r);
  o["harmonics"] = 0;
  o.remove("rms_deg");
  o["samples"] = static_cast<qint64>(p.waveform->angle_deg.size());
  return o;
}

}  // namespace

int runSynthesize(const QStringList& args) {
  CommandLine cl("synthesize", kSynopsis);
  declareOptions(cl);
  if (!cl.parse(args)) return kOk;
  if (cl.isSet("target") == cl.isSet("model"))
    throw CliError("synthesize: give either --target FILE.csv or --model pm|jonswap\nusage: " +
                   std::string(kSynopsis));
  if (cl.isSet("replay") && !cl.isSet("target"))
    throw CliError("synthesize: --replay needs --target");
  const QString out = cl.required("out");
  const program::StandLimits limits = limitsFrom(cl);
  program::validateLimits(limits);
  QJsonObject report;
  program::StandProgram programMade;
  try {
    if (cl.isSet("replay")) {
      program::WaveformOptions w;
      w.duration_s = durationOption(cl);
      w.ramp_s = cl.number("ramp").value_or(w.ramp_s);
      w.rate_hz = std::max(w.rate_hz, 5.0 * limits.maxFrequency_hz);
      programMade = program::makeWaveformProgram(loadRecord(cl, "target").series, limits, w);
      report = waveformReport(programMade);
    } else {
      const dsp::Spectrum target =
          cl.isSet("target") ? program::analyzeRecordSpectrum(loadRecord(cl, "target").series).psd
                             : modelTarget(cl, limits.maxFrequency_hz);
      const auto result = program::synthesizeProgram(target, limits, synthesisOptions(cl));
      programMade = result.program;
      report = json::synthesisReportToJson(result);
    }
  } catch (const program::SynthesisRefused& e) {
    std::fprintf(stderr, "rollbench-cli synthesize: refused: %s\n", e.what());
    return kFailed;
  }
  json::saveProgramFile(programMade, out);
  if (cl.isSet("waveform-out")) writeWaveform(cl, programMade);
  report["out"] = out;
  if (cl.isSet("json")) {
    printJson(report);
  } else {
    printSummary(report, out);
  }
  return kOk;
}

}  // namespace rb::cli
