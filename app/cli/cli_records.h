#pragma once
// Reading records and writing CSV for the program subcommands (spectrum, synthesize, linearity).
#include <QString>
#include <string>
#include <utility>
#include <vector>

#include "command_line.h"
#include "io/csv_reader.h"

namespace rb::cli {

// The record named by option `fileOption`, with --column (or `columnOption`) and --time-column.
io::AngleRecord loadRecord(const CommandLine& cl, const QString& fileOption,
                           const QString& columnOption = "column");

// What loadRecord reads: the file and its CSV options, taken from the command line.
struct RecordRequest {
  std::string path;
  io::CsvOptions csv;
};
RecordRequest recordRequest(const CommandLine& cl, const QString& fileOption,
                            const QString& columnOption = "column");
// Two records read at once, one on another thread (both cores parse). When both files are
// bad, the first one's error is thrown, as reading them one after the other would.
std::pair<io::AngleRecord, io::AngleRecord> loadRecordPair(const RecordRequest& first,
                                                           const RecordRequest& second);

// Writes a CSV with a header row and columns of equal length; throws CliError naming the file.
void writeColumns(const QString& path, const QStringList& header,
                  const std::vector<std::vector<double>>& columns);

}  // namespace rb::cli
