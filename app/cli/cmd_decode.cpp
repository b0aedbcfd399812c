// rollbench-cli decode: a sensor log (any format of docs/sensor-formats.md) to CSV.
#include <QFile>
#include <QSaveFile>
#include <QTextStream>
#include <cmath>
#include <cstdio>

#include "command_line.h"
#include "commands.h"
#include "drivers/sensor_settings.h"
#include "frames/frame_reader.h"
#include "frames/hrm.h"

namespace rb::cli {
namespace {

const char* kSynopsis =
    "rollbench-cli decode --format tss1|phtro|ptnthpr|prdid|pashr|psxn23|xdr|ascii|hrm --input LOG "
    "--out FILE.csv "
    "[--json] [--rate HZ] [--no-checksum] [--ascii-separator C] [--ascii-roll-column N] "
    "[--ascii-pitch-column N] "
    "[--ascii-scale K] [--xdr-roll NAMES] [--xdr-pitch NAMES]";

hw::ParserOptions parserOptions(const CommandLine& cl) {
  QVariantMap s{{"format", cl.required("format")}};
  const auto format = hw::parseFormatName(s["format"].toString().toStdString());
  if (!format)
    throw CliError("--format '" + s["format"].toString().toStdString() + "': expected " +
                   hw::formatChoices().join("|").toStdString());
  s["require_checksum"] = !cl.isSet("no-checksum");
  const std::pair<const char*, const char*> map[] = {{"ascii-separator", "ascii_separator"},
                                                     {"ascii-roll-column", "ascii_roll_column"},
                                                     {"ascii-pitch-column", "ascii_pitch_column"},
                                                     {"ascii-scale", "ascii_scale"},
                                                     {"xdr-roll", "xdr_roll_name"},
                                                     {"xdr-pitch", "xdr_pitch_name"}};
  for (const auto& [option, key] : map)
    if (cl.isSet(option)) s[key] = cl.value(option);
  return hw::parserOptionsFrom(hw::resolveSettings(hw::formatSettings("tss1"), s));
}

// Which optional columns a format carries.
bool hasHeading(hw::SensorFormat f) {
  using F = hw::SensorFormat;
  return f == F::Ptnthpr || f == F::Prdid || f == F::Pashr || f == F::Psxn23;
}
bool hasHeave(hw::SensorFormat f) {
  using F = hw::SensorFormat;
  return f == F::Tss1 || f == F::Pashr || f == F::Psxn23;
}

// Logger stamps when every frame has one, else the sentence's own time of day, else frame order.
QString assignTimes(const std::vector<hw::SensorFrame>& frames, double rate,
                    std::vector<double>& t) {
  const bool logger = std::all_of(frames.begin(), frames.end(),
                                  [](const auto& f) { return f.loggerTime_s.has_value(); });
  const bool device = std::all_of(frames.begin(), frames.end(),
                                  [](const auto& f) { return f.deviceTime_s.has_value(); });
  double dayOffset = 0.0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (logger)
      t.push_back(*frames[i].loggerTime_s - *frames[0].loggerTime_s);
    else if (device) {
      if (i &&
          *frames[i].deviceTime_s + dayOffset < *frames[i - 1].deviceTime_s + dayOffset - 43200)
        dayOffset += 86400;  // midnight
      t.push_back(*frames[i].deviceTime_s + dayOffset - *frames[0].deviceTime_s);
    } else
      t.push_back(static_cast<double>(i) / rate);
  }
  return logger ? "logger" : device ? "sentence" : "frame order";
}

void writeCsv(const QString& path, hw::SensorFormat format,
              const std::vector<hw::SensorFrame>& frames, const std::vector<double>& t) {
  QSaveFile file(path);  // the file appears complete or not at all
  if (!file.open(QIODevice::WriteOnly | QIODevice::Text))
    throw CliError(path.toStdString() + ": cannot write (" + file.errorString().toStdString() +
                   ")");
  QTextStream out(&file);
  out.setRealNumberPrecision(10);
  out << "time_s,roll_deg,pitch_deg" << (hasHeading(format) ? ",heading_deg" : "")
      << (hasHeave(format) ? ",heave_m" : "") << '\n';
  auto value = [](double v) { return std::isnan(v) ? QString() : QString::number(v, 'g', 10); };
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const auto& f = frames[i];
    out << QString::number(t[i], 'f', 6) << ',' << value(f.roll_deg) << ',' << value(f.pitch_deg);
    if (hasHeading(format)) out << ',' << value(f.heading_deg);
    if (hasHeave(format)) out << ',' << value(f.heave_m);
    out << '\n';
  }
  out.flush();
  if (file.error() != QFileDevice::NoError || !file.commit())
    throw CliError(path.toStdString() + ": write failed");
}

// HRM: heel, roll period and amplitudes (IEC 61162-1), one row per sentence, status V kept
// (counted as invalid) so that a reviewer sees when the instrument said it could not tell.
int decodeHrm(const CommandLine& cl, double rate) {
  QFile input(cl.required("input"));
  if (!input.open(QIODevice::ReadOnly))
    throw CliError(input.fileName().toStdString() + ": cannot open (" +
                   input.errorString().toStdString() + ")");
  std::vector<hw::HrmFrame> frames;
  std::uint64_t bad = 0, ignored = 0, invalid = 0;
  QString firstBad;
  for (long number = 1; !input.atEnd(); ++number) {
    const QByteArray line = input.readLine().trimmed();
    if (line.isEmpty()) continue;
    const auto r =
        hw::parseHrmLine(std::string_view(line.constData(), line.size()), !cl.isSet("no-checksum"));
    if (r.status == hw::ParseStatus::Ignored)
      ++ignored;
    else if (r.status == hw::ParseStatus::Bad) {
      if (!bad++)
        firstBad = QStringLiteral("%1:%2: %3")
                       .arg(input.fileName())
                       .arg(number)
                       .arg(QString::fromStdString(r.reason));
    } else {
      invalid += r.frame.status != 'A';
      frames.push_back(r.frame);
    }
  }
  const bool logger =
      !frames.empty() && std::all_of(frames.begin(), frames.end(),
                                     [](const auto& f) { return f.loggerTime_s.has_value(); });
  QFile out(cl.required("out"));
  if (!out.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text))
    throw CliError(out.fileName().toStdString() + ": cannot write (" +
                   out.errorString().toStdString() + ")");
  QTextStream text(&out);
  text << "time_s,heel_deg,roll_period_s,roll_amp_port_deg,roll_amp_stbd_deg,status\n";
  auto value = [](double v) { return std::isnan(v) ? QString() : QString::number(v, 'g', 10); };
  std::vector<double> t;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const auto& f = frames[i];
    t.push_back(logger ? *f.loggerTime_s - *frames[0].loggerTime_s : static_cast<double>(i) / rate);
    text << QString::number(t.back(), 'f', 6) << ',' << value(f.heel_deg) << ','
         << value(f.rollPeriod_s) << ',' << value(f.rollAmplitudePort_deg) << ','
         << value(f.rollAmplitudeStarboard_deg) << ',' << f.status << '\n';
  }
  text.flush();
  if (out.error() != QFileDevice::NoError)
    throw CliError(out.fileName().toStdString() + ": write failed");
  const double duration = t.empty() ? 0.0 : t.back() - t.front();
  if (bad)
    std::fprintf(stderr, "decode: %llu bad sentences, the first at %s\n",
                 static_cast<unsigned long long>(bad), qPrintable(firstBad));
  if (cl.isSet("json"))
    printJson({{"frames", static_cast<qint64>(frames.size())},
               {"bad_frames", static_cast<qint64>(bad)},
               {"invalid_frames", static_cast<qint64>(invalid)},
               {"duration_s", duration},
               {"ignored_lines", static_cast<qint64>(ignored)},
               {"format", "hrm"},
               {"time_source", logger ? "logger" : "frame order"}});
  else
    std::printf(
        "%zu HRM sentences (%llu with status V), %llu bad, %llu other lines, %.3f s -> %s\n",
        frames.size(), static_cast<unsigned long long>(invalid),
        static_cast<unsigned long long>(bad), static_cast<unsigned long long>(ignored), duration,
        qPrintable(out.fileName()));
  return frames.empty() ? kFailed : kOk;
}

}  // namespace

int runDecode(const QStringList& args) {
  CommandLine cl("decode", kSynopsis);
  cl.addValue("format", "FMT", "the log's sentence format");
  cl.addValue("input", "LOG", "the log (raw lines, optionally with logger timestamps)");
  cl.addValue("out", "FILE.csv", "CSV to write");
  cl.addFlag("json", "print frames, bad_frames and duration_s as JSON");
  cl.addValue("rate", "HZ", "nominal rate for times by frame order (default 1)");
  cl.addFlag("no-checksum", "accept NMEA sentences without a checksum");
  cl.addValue("ascii-separator", "C", "ascii: column separator (default ,)");
  cl.addValue("ascii-roll-column", "N", "ascii: roll column, 0-based (default 0)");
  cl.addValue("ascii-pitch-column", "N", "ascii: pitch column, -1 for none (default 1)");
  cl.addValue("ascii-scale", "K", "ascii: value * K = degrees (default 1)");
  cl.addValue("xdr-roll", "NAMES", "xdr: roll transducer names (default ROLL|HEEL)");
  cl.addValue("xdr-pitch", "NAMES", "xdr: pitch transducer names (default PITCH|TRIM)");
  if (!cl.parse(args)) return kOk;
  const double rate = cl.number("rate").value_or(1.0);
  if (!(rate > 0)) throw CliError("--rate must be positive");
  if (cl.required("format") == "hrm") return decodeHrm(cl, rate);
  const auto options = parserOptions(cl);
  QFile input(cl.required("input"));
  if (!input.open(QIODevice::ReadOnly))
    throw CliError(input.fileName().toStdString() + ": cannot open (" +
                   input.errorString().toStdString() + ")");
  const QByteArray bytes = input.readAll();
  hw::FrameReader reader(options);
  std::vector<hw::SensorFrame> frames;
  reader.feed(std::string_view(bytes.constData(), bytes.size()),
              [&](const hw::SensorFrame& f, std::size_t) { frames.push_back(f); });
  reader.feed("\n", [&](const hw::SensorFrame& f, std::size_t) {
    frames.push_back(f);
  });  // a last line without LF
  std::vector<double> t;
  const QString timeSource = assignTimes(frames, rate, t);
  writeCsv(cl.required("out"), options.format, frames, t);
  const double duration = t.empty() ? 0.0 : t.back() - t.front();
  const auto& c = reader.counters();
  if (cl.isSet("json"))
    printJson({{"frames", static_cast<qint64>(frames.size())},
               {"bad_frames", static_cast<qint64>(c.bad)},
               {"duration_s", duration},
               {"ignored_lines", static_cast<qint64>(c.ignored)},
               {"format", QString::fromStdString(hw::formatName(options.format))},
               {"time_source", timeSource}});
  else
    std::printf("%zu frames, %llu bad, %llu other lines, %.3f s (times from %s) -> %s\n",
                frames.size(), static_cast<unsigned long long>(c.bad),
                static_cast<unsigned long long>(c.ignored), duration, qPrintable(timeSource),
                qPrintable(cl.value("out")));
  return frames.empty() ? kFailed : kOk;
}

}  // namespace rb::cli
