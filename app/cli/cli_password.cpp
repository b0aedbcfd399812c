#include "cli_password.h"

#include <termios.h>
#include <unistd.h>
#include <QFile>
#include <cstdio>

#include "dsp/error.h"

namespace rb::cli {
namespace {

// Reads one line from the controlling terminal with echo off (restored afterwards).
QString readFromTerminal(const char* prompt) {
  QFile tty(QStringLiteral("/dev/tty"));
  if (!tty.open(QIODevice::ReadWrite | QIODevice::Unbuffered))
    throw CliError("no terminal to ask the password on: give --password-file FILE");
  const int fd = tty.handle();
  termios saved{};
  const bool isTerminal = tcgetattr(fd, &saved) == 0;
  termios silent = saved;
  silent.c_lflag &= ~static_cast<tcflag_t>(ECHO);
  if (isTerminal) tcsetattr(fd, TCSAFLUSH, &silent);
  tty.write(prompt);
  QByteArray line = tty.readLine();
  if (isTerminal) tcsetattr(fd, TCSAFLUSH, &saved);
  tty.write("\n");
  while (line.endsWith('\n') || line.endsWith('\r')) line.chop(1);
  return QString::fromUtf8(line);
}

}  // namespace

void declarePasswordOptions(CommandLine& cl) {
  cl.addValue(
      "password-file", "FILE",
      "the NSS database's password: the first line of FILE (a file or a pipe, e.g. /dev/fd/3)");
  cl.addFlag("ask-password", "type the NSS database's password at the terminal");
}

report::Password databasePassword(const CommandLine& cl) {
  return readPassword(cl, QStringLiteral("password-file"), cl.isSet("ask-password"),
                      "Password of the NSS database: ");
}

report::Password readPassword(const CommandLine& cl, const QString& fileOption, bool ask,
                              const char* prompt) {
  if (cl.isSet(fileOption)) {
    try {
      return report::Password::fromFile(cl.value(fileOption));
    } catch (const rb::Error& e) {
      throw CliError(std::string("--") + fileOption.toStdString() + ": " + e.what());
    }
  }
  return ask ? report::Password::fromText(readFromTerminal(prompt)) : report::Password();
}

}  // namespace rb::cli
