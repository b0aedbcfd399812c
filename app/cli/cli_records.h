#pragma once
// Reading records and writing CSV for the program subcommands (spectrum, synthesize, linearity).
#include <QString>
#include <vector>

#include "command_line.h"
#include "io/csv_reader.h"

namespace rb::cli {

// The record named by option `fileOption`, with --column (or `columnOption`) and --time-column.
io::AngleRecord loadRecord(const CommandLine& cl, const QString& fileOption,
                           const QString& columnOption = "column");

// Writes a CSV with a header row and columns of equal length; throws CliError naming the file.
void writeColumns(const QString& path, const QStringList& header,
                  const std::vector<std::vector<double>>& columns);

}  // namespace rb::cli
