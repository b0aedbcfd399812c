// rollbench-cli devices: the serial ports of this machine.
#include <QJsonArray>
#include <QSerialPortInfo>
#include <cstdio>

#include "command_line.h"
#include "commands.h"

namespace rb::cli {

int runDevices(const QStringList& args) {
  CommandLine cl("devices", "rollbench-cli devices [--json]");
  cl.addFlag("json", "print one JSON object");
  if (!cl.parse(args)) return kOk;
  const auto ports = QSerialPortInfo::availablePorts();
  if (cl.isSet("json")) {
    QJsonArray list;
    for (const auto& p : ports)
      list.append(QJsonObject{{"port", p.systemLocation()},
                              {"description", p.description()},
                              {"manufacturer", p.manufacturer()},
                              {"serial", p.serialNumber()}});
    printJson({{"ports", list}});
    return kOk;
  }
  if (ports.isEmpty()) std::printf("no serial ports (rollbench-devsim makes emulated ones)\n");
  for (const auto& p : ports)
    std::printf("%-20s %s %s\n", qPrintable(p.systemLocation()), qPrintable(p.description()),
                qPrintable(p.manufacturer()));
  return kOk;
}

}  // namespace rb::cli
