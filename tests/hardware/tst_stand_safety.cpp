// The stand link's safety over real pseudo-terminals, with the emulator's faults (issue 12,
// items 1-7): the stop escalation, one command in flight with tagged replies, STOP flushed
// before close, a silent or wrong-format sensor, silent feedback, the keep-alive, the command log.
#include <pty.h>
#include <unistd.h>

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include "drivers/driver_factory.h"
#include "drivers/serial_stand.h"
#include "emulator/device_emulator.h"
#include "pty_support.h"
#include "recorder/journal_sink.h"
#include "recorder/recorder.h"
#include "timing/host_clock.h"

using namespace rb::hw;

namespace {

struct Rig {
  EmulatorOptions options;
  QTemporaryDir dir;
  QString log() const { return dir.filePath("commands.log"); }
  QString journal() const { return dir.filePath("run.rbj"); }
  std::unique_ptr<DeviceEmulator> emulator;
  explicit Rig(SensorFormat format = SensorFormat::Psxn23) {
    options.sensorFormat = format;
    options.commandLogPath = log();
  }
  DeviceEmulator& start() {
    emulator = std::make_unique<DeviceEmulator>(options);
    emulator->start();
    return *emulator;
  }
};

// Empty when the run ended interrupted with every part in its reason, else what is wrong.
QString unlessInterruptedWith(const RecorderResult& r, const QStringList& parts) {
  if (r.outcome != RunOutcome::Interrupted)
    return "outcome " + runOutcomeName(r.outcome) + ": " + r.reason;
  for (const auto& p : parts)
    if (!r.reason.contains(p)) return "no '" + p + "' in: " + r.reason;
  return {};
}

// The streams' silence timeout is 0.5 s here, not 0.15 s: the emulator shares this loaded
// host, and a 150 ms scheduling gap of its thread is a silence the tests do not inject.
constexpr double kSilence_s = 0.5;

RecorderConfig shortRun() {
  RecorderConfig c;
  c.program = test::rollProgram(20, 1);
  c.preRoll_s = 0.3;
  c.sensorTimeout_s = kSilence_s;
  return c;
}

RecorderResult record(const DeviceEmulator& emulator, const QString& sensorFormat,
                      const QString& path, const RecorderConfig& config,
                      const QString& sensorPort = {}) {
  const QString sensorAt = sensorPort.isEmpty() ? emulator.sensorPath() : sensorPort;
  Recorder recorder(makeStand(emulator.standPath()),
                    makeSensor(sensorAt, sensorFormat, {{"rate", 100}}),
                    std::make_unique<JournalSink>(path));
  QSignalSpy finished(&recorder, &Recorder::finished);
  recorder.start(config);
  if (!finished.wait(30000)) return {RunOutcome::Failed, "timeout", {}, {}};
  return finished.first().first().value<RecorderResult>();
}

// The first line of `command` in the log (after `from`), or nullptr.
const test::LoggedCommand* find(const std::vector<test::LoggedCommand>& log, const QString& command,
                                double from = -1) {
  for (const auto& c : log)
    if (c.command == command && c.real_s > from) return &c;
  return nullptr;
}

// Opens the stand, uploads a 20 s program and runs it: true once the stand is RUNNING.
bool startRunning(SerialStand& stand) {
  QSignalSpy opened(&stand, &Stand::opened), uploaded(&stand, &Stand::programUploaded);
  stand.open();
  if (!opened.wait(3000) || !opened.first().first().toBool()) return false;
  stand.uploadProgram(test::rollProgram(20, 1));
  if (!uploaded.wait(3000) || !uploaded.first().first().toBool()) return false;
  stand.run();
  return QTest::qWaitFor([&] { return stand.state() == StandState::Running; }, 3000);
}

// Seconds from the first STOP to the ESTOP after it, on the emulator's clock; < 0: none.
double stopToEstop(const std::vector<test::LoggedCommand>& log) {
  const auto* stop = find(log, "STOP");
  const auto* estop = stop ? find(log, "ESTOP", stop->real_s) : nullptr;
  return estop ? estop->real_s - stop->real_s : -1.0;
}

}  // namespace

class TestStandSafety : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void ignoredStopEscalatesToEstop();
  void stopObeyedNeedsNoEstop();
  void lateReplyNeverAnswersAnotherCommand();
  void unansweredStopEscalates();
  void stopIsNotLostOnClose();
  void closingAMovingStandHoldsIt();
  void wrongSentenceTypeIsInterrupted();
  void silentPtyIsInterrupted();
  void silentFeedbackStopsTheRun();
  void keepAliveOnlyWhileHealthy();
  void commandLogFormat();
};

void TestStandSafety::initTestCase() {
  qRegisterMetaType<StandState>();
  qRegisterMetaType<StandStatus>();
}

// A stand that acknowledges STOP and keeps RUNNING: ESTOP follows STOP after 0.5 s (the
// escalation's deadline; not earlier) and the stand is held (FAULT). Measured on the command log.
void TestStandSafety::ignoredStopEscalatesToEstop() {
  Rig rig;
  rig.options.faults.ignoreStop = true;
  rig.options.faults.disconnectSensorAt_s = 2.0;
  auto& emulator = rig.start();
  const auto result = record(emulator, "psxn23", rig.journal(), shortRun());
  const QString why = unlessInterruptedWith(
      result, {"sensor link lost", "did not report STOPPING within 0.5 s", "emergency stop"});
  QVERIFY2(why.isEmpty(), qPrintable(why));
  const auto log = test::readCommandLog(rig.log());
  const auto* stop = find(log, "STOP");
  QVERIFY(stop);
  const auto* estop = find(log, "ESTOP", stop->real_s);
  QVERIFY(estop);
  const double stopToEstop = estop->real_s - stop->real_s;
  qInfo("fault to STOP %.3f s (device), STOP to ESTOP %.3f s (real)",
        *emulator.stats().stopAfterDisconnect_s, stopToEstop);
  // The log has the emulator's arrival times: its reads may lag by a scheduling slice (50 ms).
  QVERIFY2(stopToEstop >= 0.5 - 0.05 && stopToEstop < 0.5 + 0.25,
           qPrintable(QString::number(stopToEstop)));
  QVERIFY(*emulator.stats().stopAfterDisconnect_s <= 0.2);
  // The emulator acts on ESTOP on its own thread: wait for it, it may lag a loaded machine.
  QTRY_COMPARE_WITH_TIMEOUT(QString::fromStdString(emulator.stats().lastState), QString("FAULT"),
                            3000);
  const auto journal = readJournal(rig.journal());
  QCOMPARE(int(journal.outcome.value_or(RunOutcome::Completed)), int(RunOutcome::Interrupted));
}

// The normal stop: STOPPING reported, rest within the ramp: no ESTOP at all.
void TestStandSafety::stopObeyedNeedsNoEstop() {
  Rig rig;
  rig.options.faults.disconnectSensorAt_s = 1.5;
  auto& emulator = rig.start();
  const auto result = record(emulator, "psxn23", rig.journal(), shortRun());
  QCOMPARE(int(result.outcome), int(RunOutcome::Interrupted));
  QVERIFY2(!result.reason.contains("emergency"), qPrintable(result.reason));
  const auto log = test::readCommandLog(rig.log());
  QVERIFY(find(log, "STOP"));
  QVERIFY(!find(log, "ESTOP"));
  QCOMPARE(QString::fromStdString(emulator.stats().lastState), QString("READY"));
}

// Every reply 1.5 s late from 0.3 s into the run, the timeout 1 s: STAT? times out, STOP is
// sent, and the late STAT? reply ("RUNNING,...") is recognised by its tag and dropped, never
// taken for STOP's reply; STOP's own late "OK" is recognised as STOP's.
void TestStandSafety::lateReplyNeverAnswersAnotherCommand() {
  Rig rig;
  rig.options.sensorFormat.reset();
  rig.options.faults.replyDelayAt_s = 0.3;
  rig.options.faults.replyDelay_ms = 1500;
  auto& emulator = rig.start();
  SerialStand stand;
  stand.setSettings({{"port", emulator.standPath()}, {"command_timeout_ms", 1000}});
  QSignalSpy failed(&stand, &Stand::commandFailed), answered(&stand, &Stand::commandAnswered),
      late(&stand, &Stand::lateReply);
  QVERIFY(startRunning(stand));
  QTest::qWait(400);  // replies are late from now on
  answered.clear();
  stand.requestStatus();
  QVERIFY(failed.wait(3000));
  QCOMPARE(failed.first().first().toString(), QString("no reply to STAT?"));
  stand.stop();
  QTRY_VERIFY_WITH_TIMEOUT(late.count() >= 2, 4000);
  QCOMPARE(late.at(0).at(0).toString(), QString("STAT?"));
  QVERIFY(late.at(0).at(1).toString().startsWith("RUNNING,"));
  QCOMPARE(late.at(1).at(0).toString(), QString("STOP"));
  QCOMPARE(late.at(1).at(1).toString(), QString("OK"));
  QVERIFY(answered.isEmpty());  // nothing was taken for another command's reply
  QCOMPARE(failed.count(), 2);  // STAT? and STOP, each reported once
  QVERIFY(emulator.stats().lastState == "STOPPING" || emulator.stats().lastState == "READY");
  stand.close();
}

// The recorder over the same fault: the STAT? timeout (0.5 s, inside the stand's 1 s watchdog)
// is a fault; STOP's confirmation comes too late (replies 1.5 s late): ESTOP 0.5 s after STOP.
void TestStandSafety::unansweredStopEscalates() {
  Rig rig;
  rig.options.faults.replyDelayAt_s = 1.0;
  rig.options.faults.replyDelay_ms = 1500;
  auto& emulator = rig.start();
  const auto result = record(emulator, "psxn23", rig.journal(), shortRun());
  const QString why = unlessInterruptedWith(result, {"no reply to STAT?", "emergency stop"});
  QVERIFY2(why.isEmpty(), qPrintable(why));
  const double escalation = stopToEstop(test::readCommandLog(rig.log()));
  QVERIFY2(escalation >= 0.5 - 0.05, qPrintable(QString::number(escalation)));  // -1: no ESTOP
}

// STOP written and the port closed in the same call: the bytes leave before the close.
void TestStandSafety::stopIsNotLostOnClose() {
  Rig rig;
  rig.options.sensorFormat.reset();
  auto& emulator = rig.start();
  SerialStand stand;
  stand.setSettings({{"port", emulator.standPath()}});
  QVERIFY(startRunning(stand));
  QSignalSpy received(&emulator, &DeviceEmulator::commandReceived);
  stand.stop();
  stand.close();
  QTRY_VERIFY_WITH_TIMEOUT(received.count() >= 1, 2000);
  QCOMPARE(received.first().first().toString(), QString("STOP"));
}

// Closing the port while the stand runs (no STOP at all): ESTOP goes out first, the stand holds.
void TestStandSafety::closingAMovingStandHoldsIt() {
  Rig rig;
  rig.options.sensorFormat.reset();
  auto& emulator = rig.start();
  auto stand = std::make_unique<SerialStand>();
  stand->setSettings({{"port", emulator.standPath()}});
  QVERIFY(startRunning(*stand));
  QSignalSpy received(&emulator, &DeviceEmulator::commandReceived);
  stand.reset();  // the destructor closes
  QTRY_VERIFY_WITH_TIMEOUT(received.count() >= 1, 2000);
  QCOMPARE(received.first().first().toString(), QString("ESTOP"));
  QTRY_COMPARE_WITH_TIMEOUT(QString::fromStdString(emulator.stats().lastState), QString("FAULT"),
                            2000);
}

// The case: the sensor sends $PHTRO, the recorder expects $PSXN,23. Interrupted within
// the start-up timeout (2 s), the reason says what arrived, and RUN was never sent.
void TestStandSafety::wrongSentenceTypeIsInterrupted() {
  Rig rig(SensorFormat::Phtro);
  auto& emulator = rig.start();
  const double t0 = hostNow_s();
  const auto result = record(emulator, "psxn23", rig.journal(), shortRun());
  const double took = hostNow_s() - t0;
  const QString why = unlessInterruptedWith(result, {"no accepted sensor frame within 2.0 s"});
  QVERIFY2(why.isEmpty(), qPrintable(why));
  QVERIFY2(result.reason.contains(
               QRegularExpression("expected \\$PSXN,23; received \\d+ \\$PHTRO sentences")),
           qPrintable(result.reason));
  QVERIFY2(took < 2.0 + 1.0, qPrintable(QString::number(took)));  // 2 s, opening and closing
  QVERIFY(!find(test::readCommandLog(rig.log()), "RUN"));
  QCOMPARE(result.progress.deviceSamples, 0u);
  const auto journal = readJournal(rig.journal());
  QCOMPARE(int(journal.outcome.value_or(RunOutcome::Completed)), int(RunOutcome::Interrupted));
}

// A pty nobody writes to: "received nothing", and the stand never moves.
void TestStandSafety::silentPtyIsInterrupted() {
  Rig rig;
  rig.options.sensorFormat.reset();
  auto& emulator = rig.start();
  int master = -1, slave = -1;
  char name[256] = {};
  QCOMPARE(openpty(&master, &slave, name, nullptr, nullptr), 0);
  const auto result =
      record(emulator, "psxn23", rig.journal(), shortRun(), QString::fromLocal8Bit(name));
  ::close(master);
  ::close(slave);
  const QString why = unlessInterruptedWith(result, {"expected $PSXN,23; received nothing"});
  QVERIFY2(why.isEmpty(), qPrintable(why));
  QVERIFY(!find(test::readCommandLog(rig.log()), "RUN"));
}

// #F lines stop 2 s into the run while replies go on: detected like a silent sensor, STOP
// once the silence timeout has passed (and within a health tick and a read, 0.25 s), and the
// stand comes to rest.
void TestStandSafety::silentFeedbackStopsTheRun() {
  Rig rig;
  rig.options.faults.feedbackSilentAt_s = 2.0;
  auto& emulator = rig.start();
  const auto result = record(emulator, "psxn23", rig.journal(), shortRun());
  const QString why = unlessInterruptedWith(result, {"no stand feedback for"});
  QVERIFY2(why.isEmpty(), qPrintable(why));
  const auto log = test::readCommandLog(rig.log());
  const auto *run = find(log, "RUN"), *stop = find(log, "STOP");
  QVERIFY(run && stop);
  const double faultToStop = stop->device_s - run->device_s - 2.0;
  qInfo("feedback silent to STOP %.3f s", faultToStop);
  QVERIFY2(faultToStop > kSilence_s && faultToStop < kSilence_s + 0.25,
           qPrintable(QString::number(faultToStop)));
  QVERIFY(!find(log, "ESTOP"));
  QCOMPARE(QString::fromStdString(emulator.stats().lastState), QString("READY"));
}

// STAT? about every 250 ms while the run is healthy; none once the recorder has finished, though
// the recorder and its drivers live on; and a worker that stops ticking (a stuck sink) leaves
// the stand's watchdog to act.
void TestStandSafety::keepAliveOnlyWhileHealthy() {
  Rig rig;
  auto& emulator = rig.start();
  RecorderConfig config = shortRun();
  config.program = test::rollProgram(4, 1);
  Recorder recorder(makeStand(emulator.standPath()),
                    makeSensor(emulator.sensorPath(), "psxn23", {{"rate", 100}}),
                    std::make_unique<JournalSink>(rig.journal()));
  QSignalSpy finished(&recorder, &Recorder::finished);
  recorder.start(config);
  QVERIFY(finished.wait(20000));
  QCOMPARE(int(finished.first().first().value<RecorderResult>().outcome),
           int(RunOutcome::Completed));
  auto log = test::readCommandLog(rig.log());
  const double finishedAt = log.back().real_s;  // FEED 0, the last command of the run
  QTest::qWait(1500);
  log = test::readCommandLog(rig.log());
  const auto* run = find(log, "RUN");
  QVERIFY(run);
  int during = 0, after = 0;
  for (const auto& c : log) {
    if (c.command != "STAT?") continue;
    during += c.real_s > run->real_s && c.real_s < run->real_s + 3.0;
    after += c.real_s > finishedAt;
  }
  QVERIFY2(during >= 3.0 / 0.25 - 2, qPrintable(QString::number(during)));  // 12; a tick may slip
  QCOMPARE(after, 0);
}

// One line per command: REAL_S DEVICE_S COMMAND, both clocks increasing, the command as sent
// without its tag.
void TestStandSafety::commandLogFormat() {
  Rig rig;
  rig.options.sensorFormat.reset();
  rig.options.speed = 4;
  auto& emulator = rig.start();
  SerialStand stand;
  stand.setSettings({{"port", emulator.standPath()}});
  QSignalSpy opened(&stand, &Stand::opened), status(&stand, &Stand::statusReceived);
  stand.open();
  QVERIFY(opened.wait(3000));
  QTest::qWait(100);
  stand.requestStatus();
  QVERIFY(status.wait(3000));
  stand.close();
  const auto log = test::readCommandLog(rig.log());
  QCOMPARE(int(log.size()), 3);
  QCOMPARE(log[0].command, QString("*IDN?"));
  QCOMPARE(log[1].command, QString("LIM?"));
  QCOMPARE(log[2].command, QString("STAT?"));
  for (std::size_t i = 1; i < log.size(); ++i) {
    QVERIFY(log[i].real_s >= log[i - 1].real_s);
    QVERIFY(log[i].device_s >= log[i - 1].device_s);
  }
}

QTEST_MAIN(TestStandSafety)
#include "tst_stand_safety.moc"
