// rollbench-devsim: the RollBench stand and/or a sensor on pseudo-terminals (or given ports), so
// RollBench can be tried without hardware. Prints the device paths, then runs until killed or
// --duration has passed.
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QTimer>
#include <cstdio>

#include "dsp/error.h"
#include "emulator/device_emulator.h"
#include "version/version.h"

namespace {

using rb::hw::EmulatorOptions;

void declare(QCommandLineParser& p) {
  p.setApplicationDescription(
      "RollBench device emulator: stand protocol and sensor formats on pseudo-terminals");
  p.addHelpOption();
  p.addVersionOption();
  const QList<QCommandLineOption> options{
      {"no-stand", "no stand link"},
      {"sensor", "sensor format (tss1 phtro ptnthpr prdid pashr psxn23 xdr ascii) or none", "FMT",
       "tss1"},
      {"stand-port", "serial port for the stand instead of a pty", "PATH"},
      {"sensor-port", "serial port for the sensor instead of a pty", "PATH"},
      {"speed", "device seconds per real second", "X", "1"},
      {"rate", "sensor output rate", "HZ", "100"},
      {"preset", "sensor model: ideal, inclinometer, mems-vg, mru", "NAME", "inclinometer"},
      {"compression", "sensor gain compression X tanh(x / X), X in deg (0: none)", "DEG", "0"},
      {"max-angle", "stand angle limit", "DEG", "30"},
      {"max-rate", "stand rate limit", "DEG/S", "30"},
      {"max-acc", "stand acceleration limit", "DEG/S2", "60"},
      {"max-frequency", "stand band top", "HZ", "2"},
      {"garbage", "probability of a garbage burst before a sensor frame", "P", "0"},
      {"drop", "probability of a dropped sensor frame", "P", "0"},
      {"checksum-errors", "probability of a sensor frame with a bad checksum", "P", "0"},
      {"feedback-drop", "probability of a dropped #F line", "P", "0"},
      {"stall-at", "run time at which the sensor falls silent", "S", "-1"},
      {"stall", "length of the silence", "S", "0"},
      {"disconnect-sensor-at", "run time at which the sensor link closes", "S", "-1"},
      {"disconnect-stand-at", "run time at which the stand link closes", "S", "-1"},
      {"fault-at", "run time of a drive fault", "S", "-1"},
      {"ignore-stop", "answer STOP with OK and keep moving (ESTOP is obeyed)"},
      {"reply-delay-at", "run time from which every reply comes late", "S", "-1"},
      {"reply-delay", "how late the replies come", "MS", "0"},
      {"feedback-silent-at", "run time at which the #F feedback stops (replies go on)", "S", "-1"},
      {"command-log", "write every command received: REAL_S DEVICE_S COMMAND per line", "FILE"},
      {"seed", "random seed of the faults", "N", "7"},
      {"duration", "exit after this many real seconds (default: run until killed)", "S", "0"},
  };
  p.addOptions(options);
}

double number(const QCommandLineParser& p, const QString& name) {
  bool ok = false;
  const double v = p.value(name).toDouble(&ok);
  if (!ok)
    throw rb::Error("--" + name.toStdString() + ": '" + p.value(name).toStdString() +
                    "' is not a number");
  return v;
}

EmulatorOptions optionsFrom(const QCommandLineParser& p) {
  EmulatorOptions o;
  o.stand = !p.isSet("no-stand");
  if (p.value("sensor") == "none") {
    o.sensorFormat.reset();
  } else {
    o.sensorFormat = rb::hw::parseFormatName(p.value("sensor").toStdString());
    if (!o.sensorFormat)
      throw rb::Error("--sensor: unknown format '" + p.value("sensor").toStdString() + "'");
  }
  o.standPort = p.value("stand-port");
  o.sensorPort = p.value("sensor-port");
  o.speed = number(p, "speed");
  o.sensorRate_hz = number(p, "rate");
  if (!(o.speed > 0) || !(o.sensorRate_hz > 0))
    throw rb::Error("--speed and --rate must be positive");
  o.sensorPreset = p.value("preset").toStdString();
  o.sensorCompression_deg = number(p, "compression");
  if (o.sensorCompression_deg < 0) throw rb::Error("--compression must not be negative");
  o.limits = {number(p, "max-angle"), number(p, "max-rate"), number(p, "max-acc"), 0.0,
              number(p, "max-frequency")};
  auto& f = o.faults;
  f.garbageRate = number(p, "garbage"), f.dropRate = number(p, "drop"),
  f.checksumErrorRate = number(p, "checksum-errors");
  f.feedbackDropRate = number(p, "feedback-drop"), f.stallAt_s = number(p, "stall-at"),
  f.stall_s = number(p, "stall");
  f.disconnectSensorAt_s = number(p, "disconnect-sensor-at"),
  f.disconnectStandAt_s = number(p, "disconnect-stand-at");
  f.driveFaultAt_s = number(p, "fault-at");
  f.ignoreStop = p.isSet("ignore-stop");
  f.replyDelayAt_s = number(p, "reply-delay-at"), f.replyDelay_ms = number(p, "reply-delay");
  f.feedbackSilentAt_s = number(p, "feedback-silent-at");
  if (f.replyDelay_ms < 0) throw rb::Error("--reply-delay must not be negative");
  o.commandLogPath = p.value("command-log");
  f.seed = static_cast<std::uint32_t>(number(p, "seed"));
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  QCoreApplication::setApplicationName("rollbench-devsim");
  QCoreApplication::setApplicationVersion(rb::kVersion);
  QCommandLineParser parser;
  declare(parser);
  parser.process(app);
  try {
    rb::hw::DeviceEmulator emulator(optionsFrom(parser));
    emulator.start();
    if (!emulator.standPath().isEmpty())
      std::printf("stand: %s\n", qPrintable(emulator.standPath()));
    if (!emulator.sensorPath().isEmpty())
      std::printf("sensor: %s\n", qPrintable(emulator.sensorPath()));
    std::fflush(stdout);
    if (const double d = number(parser, "duration"); d > 0)
      QTimer::singleShot(static_cast<int>(d * 1000), &app, &QCoreApplication::quit);
    return app.exec();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rollbench-devsim: %s\n", e.what());
    return 2;
  }
}
