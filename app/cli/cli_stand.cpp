#include "cli_stand.h"

#include <QFile>
#include <QRegularExpression>
#include <QTextStream>
#include <cmath>

#include "cli_records.h"
#include "dsp/error.h"
#include "program/roll_response.h"
#include "session/session_reader.h"

namespace rb::cli {
namespace {

double requiredNumber(const CommandLine& cl, const QString& name) {
  cl.required(name);
  return *cl.number(name);
}

// frequency_hz,density_deg2_per_hz with a header row; '#' comments and blank lines skipped.
program::ConditionSpectrum readSpectrumCsv(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly | QIODevice::Text))
    throw CliError(path.toStdString() + ": cannot read (" + file.errorString().toStdString() + ")");
  QTextStream in(&file);
  const QRegularExpression split("[,;\t]");
  int line = 0, fCol = -1, dCol = -1;
  program::ConditionSpectrum c;
  auto fail = [&](const std::string& what) {
    throw CliError(path.toStdString() + ":" + std::to_string(line) + ": " + what);
  };
  while (!in.atEnd()) {
    const QString text = in.readLine().trimmed();
    ++line;
    if (text.isEmpty() || text.startsWith('#')) continue;
    const QStringList fields = text.split(split);
    if (fCol < 0) {
      for (int i = 0; i < fields.size(); ++i) {
        if (fields[i].trimmed() == "frequency_hz") fCol = i;
        if (fields[i].trimmed() == "density_deg2_per_hz") dCol = i;
      }
      if (fCol < 0 || dCol < 0)
        fail("the header must name the columns frequency_hz and density_deg2_per_hz");
      continue;
    }
    if (fields.size() <= std::max(fCol, dCol)) fail("too few fields");
    bool okF = false, okD = false;
    const double f = fields[fCol].trimmed().toDouble(&okF);
    const double d = fields[dCol].trimmed().toDouble(&okD);
    if (!okF || !std::isfinite(f) || f < 0) fail("frequency_hz must be a non-negative number");
    if (!okD || !std::isfinite(d) || d < 0)
      fail("density_deg2_per_hz must be a non-negative number");
    if (!c.psd.frequency_hz.empty() && !(f > c.psd.frequency_hz.back()))
      fail("frequency_hz must increase");
    c.psd.frequency_hz.push_back(f);
    c.psd.density.push_back(d);
  }
  if (fCol < 0) throw CliError(path.toStdString() + ": no header row");
  if (c.psd.frequency_hz.size() < 2)
    throw CliError(path.toStdString() + ": fewer than two rows of spectrum");
  return c;
}

Condition modelCondition(const CommandLine& cl) {
  const QString model = cl.value("model");
  program::SeaState sea;
  if (model == "pm")
    sea.model = program::SeaModel::PiersonMoskowitz;
  else if (model == "jonswap")
    sea.model = program::SeaModel::Jonswap, sea.gamma = cl.number("gamma").value_or(3.3);
  else
    throw CliError("--model '" + model.toStdString() + "': expected pm or jonswap");
  sea.significantHeight_m = requiredNumber(cl, "hs");
  sea.peakPeriod_s = requiredNumber(cl, "tp");
  const program::RollModel roll{requiredNumber(cl, "roll-period"),
                                requiredNumber(cl, "roll-damping"), 1.0};
  Condition c;
  c.kind = "model";
  c.source = QString("%1 Hs %2 m Tp %3 s, roll period %4 s damping %5")
                 .arg(model)
                 .arg(sea.significantHeight_m)
                 .arg(sea.peakPeriod_s)
                 .arg(roll.naturalPeriod_s)
                 .arg(roll.dampingRatio);
  c.spectrum.psd = program::rollSpectrum(program::SeaSpectrum(sea), roll, 1.0, 0.0005);
  return c;
}

}  // namespace

StandRun standFromFiles(const CommandLine& cl) {
  RecordRequest ref, dev;
  ref.path = cl.required("reference").toStdString();
  dev.path = cl.required("device").toStdString();
  ref.csv.valueColumn = cl.value("reference-column").toStdString();
  dev.csv.valueColumn = cl.value("device-column").toStdString();
  auto [r, d] = loadRecordPair(ref, dev);
  if (r.isoTime != d.isoTime)
    throw CliError("cannot align " + r.source + " and " + d.source +
                   ": one has ISO-8601 timestamps, the other seconds");
  StandRun run;
  run.source = r.source + " / " + d.source;
  try {
    run.aligned = dsp::alignRecords(r.series, d.series);
  } catch (const rb::Error& e) {
    throw CliError(std::string(e.what()) + " (reference " + r.source + ", device " + d.source +
                   ")");
  }
  return run;
}

StandRun standFromSession(const QString& path, std::optional<qint64> runId) {
  return session::standRunOf(session::SessionReader(path), runId);
}

program::StandResponse responseOf(const StandRun& run) {
  return session::standResponseOf(run);
}

Condition fieldCondition(const std::string& path, const std::string& column,
                         const std::string& timeColumn) {
  io::CsvOptions csv;
  csv.valueColumn = column;
  csv.timeColumn = timeColumn;
  const auto record = io::readAngleRecord(path, csv);
  Condition c;
  c.kind = "field";
  c.source = QString::fromStdString(record.source + " (column " + record.valueColumn + ")");
  try {
    c.spectrum = program::recordCondition(record.series);
  } catch (const rb::Error& e) {
    throw CliError(record.source + ": " + e.what());
  }
  return c;
}

Condition conditionFrom(const CommandLine& cl) {
  const int given = int(cl.isSet("field")) + int(cl.isSet("spectrum")) + int(cl.isSet("model"));
  if (given != 1) throw CliError("name exactly one condition: --field, --spectrum or --model");
  if (cl.isSet("field"))
    return fieldCondition(cl.value("field").toStdString(), cl.value("column").toStdString(),
                          cl.value("time-column").toStdString());
  if (cl.isSet("spectrum")) {
    Condition c;
    c.kind = "spectrum";
    c.source = cl.value("spectrum");
    c.spectrum = readSpectrumCsv(cl.value("spectrum"));
    return c;
  }
  return modelCondition(cl);
}

}  // namespace rb::cli
