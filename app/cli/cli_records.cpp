#include "cli_records.h"

#include <QSaveFile>
#include <QTextStream>
#include <future>

namespace rb::cli {

RecordRequest recordRequest(const CommandLine& cl, const QString& fileOption,
                            const QString& columnOption) {
  RecordRequest r;
  r.path = cl.required(fileOption).toStdString();
  r.csv.timeColumn = cl.value("time-column").toStdString();
  r.csv.valueColumn =
      (cl.isSet(columnOption) ? cl.value(columnOption) : cl.value("column")).toStdString();
  return r;
}

io::AngleRecord loadRecord(const CommandLine& cl, const QString& fileOption,
                           const QString& columnOption) {
  const RecordRequest r = recordRequest(cl, fileOption, columnOption);
  return io::readAngleRecord(r.path, r.csv);
}

std::pair<io::AngleRecord, io::AngleRecord> loadRecordPair(const RecordRequest& first,
                                                           const RecordRequest& second) {
  auto other = std::async(std::launch::async,
                          [&second] { return io::readAngleRecord(second.path, second.csv); });
  io::AngleRecord a;
  try {
    a = io::readAngleRecord(first.path, first.csv);
  } catch (...) {
    other.wait();  // the second file's outcome no longer matters, but its thread must end
    throw;
  }
  return {std::move(a), other.get()};
}

void writeColumns(const QString& path, const QStringList& header,
                  const std::vector<std::vector<double>>& columns) {
  QSaveFile file(path);  // the file appears complete or not at all
  if (!file.open(QIODevice::WriteOnly | QIODevice::Text))
    throw CliError(path.toStdString() + ": cannot write (" + file.errorString().toStdString() +
                   ")");
  QTextStream out(&file);
  out.setRealNumberPrecision(12);
  out << header.join(',') << '\n';
  const std::size_t rows = columns.empty() ? 0 : columns.front().size();
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::size_t c = 0; c < columns.size(); ++c) out << (c ? "," : "") << columns[c][i];
    out << '\n';
  }
  out.flush();
  if (file.error() != QFileDevice::NoError || !file.commit())
    throw CliError(path.toStdString() + ": write failed (" + file.errorString().toStdString() +
                   ")");
}

}  // namespace rb::cli
