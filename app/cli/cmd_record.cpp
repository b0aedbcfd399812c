// rollbench-cli record: a test end to end -- the stand runs its program, the sensor streams, both
// are recorded into a session (.rbsession) or a journal (.rbj).
#include <QCoreApplication>
#include <QEventLoop>
#include <QFileInfo>
#include <cstdio>

#include "command_line.h"
#include "commands.h"
#include "drivers/driver_factory.h"
#include "drivers/sensor_settings.h"
#include "json/program_json.h"
#include "recorder/journal_sink.h"
#include "recorder/recorder.h"
#include "recorder/stop_signals.h"
#include "recorder/test_lifecycle.h"

namespace rb::cli {
namespace {

const char* kSynopsis =
    "rollbench-cli record --stand PORT|sim --sensor PORT|sim --sensor-format FMT --program "
    "PROGRAM.json "
    "--out SESSION [--speed X] [--sensor-rate HZ] [--feedback HZ] [--preset NAME] [--baud N] "
    "[--json]";

void declareOptions(CommandLine& cl) {
  cl.addValue("stand", "PORT|sim", "the stand's serial port, or sim for the simulated stand");
  cl.addValue("sensor", "PORT|sim", "the sensor's serial port, or sim for the simulated sensor");
  cl.addValue("sensor-format", "FMT", "tss1|phtro|ptnthpr|prdid|pashr|psxn23|xdr|ascii");
  cl.addValue("program", "PROGRAM.json", "the stand program (docs/program-format.md)");
  cl.addValue("out", "SESSION", "the session to create (.rbsession), or a journal (.rbj)");
  cl.addValue("speed", "X",
              "device time per real time: simulators and rollbench-devsim --speed (default 1)");
  cl.addValue("sensor-rate", "HZ", "the sensor's output rate (default 100)");
  cl.addValue("feedback", "HZ", "stand feedback rate (default 100)");
  cl.addValue("preset", "NAME", "simulated sensor: ideal, inclinometer (default), mems-vg, mru");
  cl.addValue("baud", "N", "baud rate of both serial ports (default 115200)");
  cl.addFlag("json", "print the result as JSON");
}

// A journal (.rbj) is its own sink; a session is created by the test's owner, on its thread.
// Both create their file exclusively here, before anything runs: of two recordings started
// onto one path, the second stops with exit 2 and the message, never mid-run.
std::unique_ptr<hw::RecordSink> openOutput(hw::TestLifecycle& test, const QString& path) {
  if (QFileInfo::exists(path))
    throw CliError(path.toStdString() + ": exists; a recording never overwrites");
  if (path.endsWith(".rbj")) return std::make_unique<hw::JournalSink>(path);
  QEventLoop loop;
  QString failure;
  QObject::connect(&test.session(), &hw::SessionStore::created, &loop, &QEventLoop::quit);
  QObject::connect(&test.session(), &hw::SessionStore::failed, &loop, [&](const QString& why) {
    failure = why;
    loop.quit();
  });
  test.session().create(path, {});
  loop.exec();
  if (!failure.isEmpty()) throw CliError(path.toStdString() + ": " + failure.toStdString());
  return nullptr;
}

// Seals the session (on the store's thread) and waits for it.
void closeOutput(hw::TestLifecycle& test) {
  if (!test.session().isOpen()) return;
  QEventLoop loop;
  QObject::connect(&test.session(), &hw::SessionStore::closed, &loop, &QEventLoop::quit);
  test.session().close();
  loop.exec();
}

void printProgress(const hw::RecorderProgress& p) {
  std::fprintf(stderr, "\r%-9s %7.1f / %.1f s  ref %llu  dev %llu  bad %llu  gaps %llu   ",
               qPrintable(p.phase), p.runTime_s, p.duration_s,
               static_cast<unsigned long long>(p.referenceSamples),
               static_cast<unsigned long long>(p.deviceSamples),
               static_cast<unsigned long long>(p.sensor.bad),
               static_cast<unsigned long long>(p.feedbackGaps));
}

QJsonObject resultJson(const hw::RecorderResult& r) {
  const auto& p = r.progress;
  return {{"outcome", hw::runOutcomeName(r.outcome)},
          {"reason", r.reason},
          {"out", r.location},
          {"reference_samples", static_cast<qint64>(p.referenceSamples)},
          {"device_samples", static_cast<qint64>(p.deviceSamples)},
          {"bad_frames", static_cast<qint64>(p.sensor.bad)},
          {"missing_frames", static_cast<qint64>(p.sensor.missing)},
          {"feedback_gaps", static_cast<qint64>(p.feedbackGaps)},
          {"run_time_s", p.runTime_s}};
}

}  // namespace

int runRecord(const QStringList& args) {
  CommandLine cl("record", kSynopsis);
  declareOptions(cl);
  if (!cl.parse(args)) return kOk;
  const QString format = cl.required("sensor-format");
  if (!hw::formatChoices().contains(format))
    throw CliError("--sensor-format '" + format.toStdString() + "': unknown");
  hw::RecorderConfig config;
  config.program = json::loadProgramFile(cl.required("program"));
  config.speed = cl.number("speed").value_or(1.0);
  config.feedbackRate_hz = cl.number("feedback").value_or(100.0);
  if (!(config.speed > 0) || !(config.feedbackRate_hz > 0))
    throw CliError("--speed and --feedback must be positive");
  const QString standAt = cl.required("stand"), sensorAt = cl.required("sensor");
  const QString baud = cl.isSet("baud") ? cl.value("baud") : "115200";
  QVariantMap standSettings, sensorSettings{{"rate", cl.number("sensor-rate").value_or(100.0)}};
  if (standAt == "sim")
    standSettings["speed"] = config.speed;
  else
    standSettings["baud"] = baud;
  if (sensorAt == "sim")
    sensorSettings["speed"] = config.speed,
    sensorSettings["preset"] = cl.isSet("preset") ? cl.value("preset") : "inclinometer";
  else
    sensorSettings["baud"] = baud,
    sensorSettings["rate"] = sensorSettings["rate"].toDouble() * config.speed;
  hw::TestLifecycle test;
  hw::RunRequest run;
  run.name = "dynamic";
  run.config = config;
  run.stand = hw::makeStand(standAt, standSettings);
  run.sensor = hw::makeSensor(sensorAt, format, sensorSettings);
  hw::attachSimSensor(*run.sensor, *run.stand);
  run.sink = openOutput(test, cl.required("out"));
  const bool journal = run.sink != nullptr;
  hw::RecorderResult result;
  QObject::connect(&test, &hw::TestLifecycle::progress,
                   [&, last = 0.0](const hw::RecorderProgress& p) mutable {
                     if (p.runTime_s - last >= 1.0 || p.phase == "done")
                       printProgress(p), last = p.runTime_s;
                   });
  QObject::connect(&test, &hw::TestLifecycle::healthEvent, [](const hw::RunEvent& e) {
    if (e.kind != "open")
      std::fprintf(stderr, "\n%8.3f s  %s: %s\n", e.t_s, qPrintable(e.kind), qPrintable(e.text));
  });
  QEventLoop loop;
  QObject::connect(&test, &hw::TestLifecycle::runFinished, &loop, [&](const hw::RecorderResult& r) {
    result = r;
    loop.quit();
  });
  // Ctrl-C, SIGTERM, SIGHUP: the operator's stop (escalating to ESTOP), the session closed
  // interrupted with the signal as the reason, then exit 128 + the signal.
  hw::StopSignals stopSignals;
  QObject::connect(&stopSignals, &hw::StopSignals::stopRequested, &test,
                   [&](int, const QString& reason) { test.stopRun(reason); });
  QString refused;
  if (!test.startRun(std::move(run), &refused)) throw CliError(refused.toStdString());
  loop.exec();
  closeOutput(test);
  // The session was made before the devices opened: when nothing reached it, it is not a record.
  if (!journal && !test.lastRun().runId) QFile::remove(cl.required("out"));
  std::fprintf(stderr, "\n");
  if (cl.isSet("json"))
    printJson(resultJson(result));
  else
    std::printf("%s: %s%s\n", qPrintable(hw::runOutcomeName(result.outcome)),
                qPrintable(result.location),
                result.reason.isEmpty() ? "" : qPrintable(" (" + result.reason + ")"));
  if (stopSignals.received()) return hw::StopSignals::exitCode(stopSignals.received());
  return result.outcome == hw::RunOutcome::Completed ? kOk : kFailed;
}

}  // namespace rb::cli
