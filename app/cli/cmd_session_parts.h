#pragma once
// The parts of `rollbench-cli session` (cmd_session.cpp, cmd_session_edit.cpp,
// cmd_session_info.cpp, cmd_session_sign.cpp).
#include <QJsonArray>
#include <QJsonObject>

#include "command_line.h"
#include "session/session_reader.h"

namespace rb::cli {

void declareSessionOptions(CommandLine& cl);
// With a report that found damage, the stream counts are those of the chunks that can be read.
QJsonObject sessionInfoJson(const session::SessionReader& reader,
                            const session::IntegrityReport& report);
void printSessionInfo(const QJsonObject& info);
int runExport(const CommandLine& cl, const QString& path);
int runReanalyze(const CommandLine& cl, const QString& path);
int runImport(const CommandLine& cl);
// cmd_session_sign.cpp
void declareSignOptions(CommandLine& cl);
int runSign(const CommandLine& cl, const QString& path);
// Every signature of the session checked; `ok` becomes false when one fails (or, with
// --require-signature, when there is none).
QJsonArray verifySignatures(const CommandLine& cl, const session::SessionReader& reader, bool& ok);
void printSignatures(const QJsonArray& signatures, bool required);

}  // namespace rb::cli
