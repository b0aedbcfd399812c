#pragma once
// The parts of `rollbench-cli archive` (cmd_archive.cpp, cmd_archive_query.cpp).
#include <memory>

#include "archive/archive_connection.h"
#include "command_line.h"

namespace rb::cli {

extern const char* const kArchiveSynopsis;

// The connection named by --db; a URL libpq cannot parse, or one with a password, is bad input
// (CliError, exit 2); a server that cannot be reached is an ArchiveError (exit 1).
std::unique_ptr<archive::ArchiveConnection> connectArchive(const CommandLine& cl);
qint64 archiveId(const QString& text);  // throws CliError

int runArchiveList(const CommandLine& cl);
int runArchiveTrend(const CommandLine& cl);

}  // namespace rb::cli
