// rollbench-cli allan: a sensor's noise at rest — Allan and related deviations with Stable32's
// noise identification and 68.3 % intervals, and the IEEE Std 952 noise model.
#include <QFile>
#include <QRegularExpression>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "cli_records.h"
#include "commands.h"
#include "io/column_text.h"
#include "json/noise_json.h"
#include "noise/stability.h"

namespace rb::cli {
namespace {

const char* kSynopsis =
    "rollbench-cli allan --input FILE [--column NAME] [--time-column NAME] [--rate HZ] "
    "[--data frequency|phase] [--deviation adev|oadev|mdev|tdev|hdev|ohdev|totdev] "
    "[--taus octave|decade|all] [--alpha A] [--unit NAME] [--json]";

void declareOptions(CommandLine& cl) {
  cl.addValue("input", "FILE",
              "one value a line with '#' comments (Stable32, AllanTools), or a CSV with a header");
  cl.addValue("column", "NAME",
              "the CSV's value column (a CSV is read when this is given or "
              "the file has a header row)");
  cl.addValue("time-column", "NAME", "the CSV's time column (default: detected)");
  cl.addValue("rate", "HZ", "sample rate (default: from the CSV's time column, else 1 Hz)");
  cl.addValue("data", "KIND", "frequency (default: an angle at rest is frequency-like) or phase");
  cl.addValue("deviation", "NAME", "adev, oadev (default), mdev, tdev, hdev, ohdev, totdev");
  cl.addValue("taus", "SET", "octave (default), decade or all");
  cl.addValue("alpha", "A", "the noise type when known, +2..-4 (default: identified per tau)");
  cl.addValue("unit", "NAME", "unit of the values, for the noise model (default deg)");
  cl.addFlag("json", "print one JSON object");
}

struct Input {
  std::vector<double> values;
  double rate_hz = 1.0;
  std::string source, column;
};

bool looksLikeCsv(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly | QIODevice::Text)) return false;
  while (!f.atEnd()) {
    const QString line = QString::fromUtf8(f.readLine()).trimmed();
    if (line.isEmpty() || line.startsWith('#')) continue;
    bool numeric = false;
    line.section(QRegularExpression("[,;\\t ]"), 0, 0).toDouble(&numeric);
    return !numeric;  // a header row
  }
  return false;
}

// The CSV's sample rate from its time column; refuses a record that is not uniformly sampled.
double uniformRate(const dsp::TimedSeries& s, const std::string& source) {
  std::vector<double> steps;
  for (std::size_t i = 1; i < s.size(); ++i) steps.push_back(s.time_s[i] - s.time_s[i - 1]);
  auto sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  if (!(median > 0)) throw CliError(source + ": the time column does not increase");
  for (std::size_t i = 0; i < steps.size(); ++i)
    if (std::fabs(steps[i] - median) > 0.5 * median)
      throw CliError(source + ": row " + std::to_string(i + 2) + ": a time step of " +
                     std::to_string(steps[i]) + " s against the median " + std::to_string(median) +
                     " s; the deviations need uniformly sampled data");
  return 1.0 / median;
}

Input loadInput(const CommandLine& cl) {
  Input in;
  const QString path = cl.required("input");
  in.source = path.toStdString();
  if (cl.isSet("column") || looksLikeCsv(path)) {
    io::CsvOptions csv;
    csv.timeColumn = cl.value("time-column").toStdString();
    csv.valueColumn = cl.value("column").toStdString();
    csv.maxAbsValue = std::numeric_limits<double>::infinity();
    auto record = io::readAngleRecord(in.source, csv);
    if (!cl.isSet("rate") && record.series.size() > 1)
      in.rate_hz = uniformRate(record.series, in.source);
    in.values = std::move(record.series.value);
    in.column = record.valueColumn;
  } else {
    in.values = io::readColumnText(in.source);
  }
  if (auto r = cl.number("rate")) {
    if (!(*r > 0) || !std::isfinite(*r)) throw CliError("allan: --rate must be a positive number");
    in.rate_hz = *r;
  }
  return in;
}

noise::StabilityOptions parseOptions(const CommandLine& cl, double rate_hz) {
  noise::StabilityOptions o;
  o.tau0_s = 1.0 / rate_hz;
  const QString data = cl.isSet("data") ? cl.value("data") : "frequency";
  if (data != "frequency" && data != "phase")
    throw CliError("allan: --data must be frequency or phase, not '" + data.toStdString() + "'");
  o.data = data == "phase" ? noise::DataKind::Phase : noise::DataKind::Frequency;
  try {
    o.deviation = noise::deviationFromName(
        (cl.isSet("deviation") ? cl.value("deviation") : QString("oadev")).toStdString());
  } catch (const rb::Error& e) {
    throw CliError(std::string("allan: --deviation: ") + e.what());
  }
  const QString taus = cl.isSet("taus") ? cl.value("taus") : "octave";
  if (taus == "octave")
    o.taus = noise::TauSet::Octave;
  else if (taus == "decade")
    o.taus = noise::TauSet::Decade;
  else if (taus == "all")
    o.taus = noise::TauSet::All;
  else
    throw CliError("allan: --taus must be octave, decade or all, not '" + taus.toStdString() + "'");
  if (auto a = cl.number("alpha")) {
    if (*a != std::floor(*a) || *a > 2 || *a < -4)
      throw CliError("allan: --alpha must be a whole number from +2 to -4");
    o.fixedAlpha = static_cast<int>(*a);
  }
  return o;
}

void printTable(const noise::StabilityResult& r, const noise::StabilityOptions& o, const Input& in,
                const QString& unit) {
  std::printf("Record     %s (%zu samples at %.6g Hz, %s data)\n", in.source.c_str(), r.samples,
              in.rate_hz, o.data == noise::DataKind::Phase ? "phase" : "frequency-like");
  std::printf("%10s %12s %8s %6s %8s %12s %12s\n", "tau [s]", noise::deviationName(o.deviation),
              "n", "alpha", "id", "min 68%", "max 68%");
  for (const auto& p : r.points)
    std::printf("%10.4g %12.5g %8ld %6d %8s %12.5g %12.5g\n", p.tau_s, p.sigma, p.n, p.alpha,
                noise::noiseIdMethodName(p.noiseId), p.lower, p.upper);
  const auto& m = r.model;
  const QByteArray u = unit.toUtf8();
  if (m.white) std::printf("White noise       N = %.4g %s*s^0.5\n", *m.white, u.constData());
  if (m.biasInstability)
    std::printf("Bias instability  B = %.4g %s (lowest deviation at tau = %.4g s)\n",
                *m.biasInstability, u.constData(), m.biasInstabilityTau_s);
  if (m.randomWalk)
    std::printf("Random walk       K = %.4g %s/s^0.5\n", *m.randomWalk, u.constData());
}

}  // namespace

int runAllan(const QStringList& args) {
  CommandLine cl("allan", kSynopsis);
  declareOptions(cl);
  if (!cl.parse(args)) return kOk;
  const Input in = loadInput(cl);
  const auto options = parseOptions(cl, in.rate_hz);
  const QString unit = cl.isSet("unit") ? cl.value("unit") : "deg";
  noise::StabilityResult r;
  try {
    r = noise::analyzeStability(in.values, options);
  } catch (const rb::Error& e) {
    throw CliError(in.source + ": " + e.what());
  }
  if (cl.isSet("json"))
    printJson(json::stabilityToJson(r, options, {in.source, in.column, in.rate_hz, unit}));
  else
    printTable(r, options, in, unit);
  return kOk;
}

}  // namespace rb::cli
