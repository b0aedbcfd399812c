#include "command_line.h"

#include <QJsonDocument>
#include <QRegularExpression>
#include <cstdio>

namespace rb::cli {

CommandLine::CommandLine(const QString& command, const QString& synopsis)
    : command_(command), synopsis_(synopsis) {
  parser_.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
  parser_.addHelpOption();
}

void CommandLine::addValue(const QString& name, const QString& valueName, const QString& help) {
  parser_.addOption(QCommandLineOption(name, help, valueName));
}

void CommandLine::addFlag(const QString& name, const QString& help) {
  parser_.addOption(QCommandLineOption(name, help));
}

bool CommandLine::parse(const QStringList& args) {
  if (!parser_.parse(QStringList{"rollbench-cli " + command_} + args))
    throw CliError(
        QString("%1: %2\nusage: %3").arg(command_, parser_.errorText(), synopsis_).toStdString());
  if (parser_.isSet("help")) {
    std::fputs(qPrintable(usage()), stdout);
    return false;
  }
  return true;
}

QString CommandLine::required(const QString& name) const {
  if (!parser_.isSet(name))
    throw CliError(
        QString("%1: --%2 is required\nusage: %3").arg(command_, name, synopsis_).toStdString());
  return parser_.value(name);
}

std::optional<double> CommandLine::number(const QString& name) const {
  if (!parser_.isSet(name)) return std::nullopt;
  bool ok = false;
  const double v = parser_.value(name).toDouble(&ok);
  if (!ok || !qIsFinite(v))
    throw CliError(QString("%1: --%2 '%3' is not a number")
                       .arg(command_, name, parser_.value(name))
                       .toStdString());
  return v;
}

QString CommandLine::usage() const {
  QString help = parser_.helpText();
  help.replace(QRegularExpression("^Usage: [^\\n]*\\n"), QString());
  return "usage: " + synopsis_ + "\n" + help;
}

void printJson(const QJsonObject& object) {
  const QByteArray text = QJsonDocument(object).toJson(QJsonDocument::Compact);
  std::fwrite(text.constData(), 1, static_cast<size_t>(text.size()), stdout);
  std::fputc('\n', stdout);
}

std::pair<double, double> parseRange(const QString& option, const QString& text) {
  const QStringList parts = text.split(':');
  bool okLo = false, okHi = false;
  const double lo = parts.value(0).toDouble(&okLo), hi = parts.value(1).toDouble(&okHi);
  if (parts.size() != 2 || !okLo || !okHi || !(hi > lo) || lo < 0)
    throw CliError(
        QString("--%1 '%2': expected LO:HI with 0 <= LO < HI").arg(option, text).toStdString());
  return {lo, hi};
}

}  // namespace rb::cli
