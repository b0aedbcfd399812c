#pragma once
// Passwords for the CLI: from a file or a pipe named by an option (e.g. --password-file
// /dev/fd/3), or typed at the terminal with echo off. Never an argument's value, so no password
// appears in a process listing.
#include "command_line.h"
#include "report/signing.h"

namespace rb::cli {

// --password-file FILE and --ask-password: the NSS database's password.
void declarePasswordOptions(CommandLine& cl);
report::Password databasePassword(const CommandLine& cl);
// From the file named by option `fileOption`, else typed after `prompt` if `ask`, else none.
// Throws CliError when the file cannot be read or there is no terminal to ask.
report::Password readPassword(const CommandLine& cl, const QString& fileOption, bool ask,
                              const char* prompt);

}  // namespace rb::cli
