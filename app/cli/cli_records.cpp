#include "cli_records.h"

#include <QSaveFile>
#include <QTextStream>

namespace rb::cli {

io::AngleRecord loadRecord(const CommandLine& cl, const QString& fileOption,
                           const QString& columnOption) {
  io::CsvOptions csv;
  csv.timeColumn = cl.value("time-column").toStdString();
  csv.valueColumn =
      (cl.isSet(columnOption) ? cl.value(columnOption) : cl.value("column")).toStdString();
  return io::readAngleRecord(cl.required(fileOption).toStdString(), csv);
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
