#pragma once
// Options of one subcommand, on QCommandLineParser, with errors as exceptions so that every
// command reports bad usage the same way: a message on stderr and exit code 2.
#include <QCommandLineParser>
#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <optional>
#include <stdexcept>
#include <string>

namespace rb::cli {

// Exit codes shared by all subcommands.
enum ExitCode { kOk = 0, kFailed = 1, kBadInput = 2 };

// Bad usage or unusable input; what() is the message for stderr.
class CliError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CommandLine {
 public:
  CommandLine(const QString& command, const QString& synopsis);
  void addValue(const QString& name, const QString& valueName, const QString& help);
  void addFlag(const QString& name, const QString& help);
  // args: the words after the subcommand. Throws CliError; prints help and returns false on --help.
  bool parse(const QStringList& args);

  bool isSet(const QString& name) const { return parser_.isSet(name); }
  QString value(const QString& name) const { return parser_.value(name); }
  QString required(const QString& name) const;
  std::optional<double> number(const QString& name) const;
  QStringList positional() const { return parser_.positionalArguments(); }
  QString usage() const;

 private:
  QString command_, synopsis_;
  QCommandLineParser parser_;
};

void printJson(const QJsonObject& object);
// "a:b" -> {a, b}; throws CliError naming the option.
std::pair<double, double> parseRange(const QString& option, const QString& text);

}  // namespace rb::cli
