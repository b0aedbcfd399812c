// The QSerialPort drivers against the emulator over real pseudo-terminals.
#include <QSignalSpy>
#include <QTest>
#include <random>

#include "drivers/serial_sensor.h"
#include "drivers/serial_stand.h"
#include "emulator/device_emulator.h"
#include "program/program_eval.h"
#include "pty_support.h"
#include "stand/stand_wire.h"

using namespace rb::hw;

namespace {

struct Rig {
  DeviceEmulator emulator;
  SerialStand stand;
  SerialSensor sensor;
  std::vector<double> roll;
  std::vector<FeedbackSample> feedback;
  std::uint64_t seqGaps = 0;

  Rig(EmulatorOptions o, double hostRate) : emulator(std::move(o)) {
    emulator.start();
    stand.setSettings({{"port", emulator.standPath()}});
    sensor.setSettings({{"port", emulator.sensorPath()}, {"format", "tss1"}, {"rate", hostRate}});
    QObject::connect(&sensor, &AngleSensor::samplesReady, [this](const SensorBlockPtr& b) {
      for (const auto& s : b->samples) roll.push_back(s.roll_deg);
    });
    QObject::connect(&stand, &Stand::feedbackReady, [this](const FeedbackBlockPtr& b) {
      feedback.insert(feedback.end(), b->samples.begin(), b->samples.end());
      seqGaps += b->seqGaps;
    });
  }
  bool open() {
    QSignalSpy standOpened(&stand, &Stand::opened), sensorOpened(&sensor, &AngleSensor::opened);
    stand.open();
    sensor.open();
    return standOpened.wait(3000) && standOpened.first().first().toBool() &&
           !sensorOpened.isEmpty() && sensorOpened.first().first().toBool();
  }
  // FEED 0 and its reply: every #F line sent before it has arrived.
  void stopFeedback() {
    stand.setFeedbackRate(0);
    QSignalSpy status(&stand, &Stand::statusReceived);
    stand.requestStatus();
    QVERIFY(status.wait(3000));
  }
};

}  // namespace

class TestPtyLink : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void compressedRunLosesNothing();
  void everyFeedbackGapDetected();
  void programsOutsideLimitsAreNeverSent();
  void disconnectReportedOnce();
};

void TestPtyLink::initTestCase() {
  qRegisterMetaType<SensorBlockPtr>();
  qRegisterMetaType<FeedbackBlockPtr>();
  qRegisterMetaType<StandState>();
  qRegisterMetaType<StandStatus>();
}

// 1 kHz TSS1 sensor and 500 Hz feedback, 12 s of program run 4x faster.
void TestPtyLink::compressedRunLosesNothing() {
  EmulatorOptions o;
  o.speed = 4;
  o.sensorRate_hz = 1000;
  o.keepSent = true;
  Rig rig(o, 1000 * o.speed);
  QVERIFY(rig.open());
  QSignalSpy uploaded(&rig.stand, &Stand::programUploaded),
      events(&rig.stand, &Stand::eventReceived);
  rig.stand.uploadProgram(test::rollProgram(12, 2));
  QVERIFY(uploaded.wait(3000));
  QVERIFY2(uploaded.first().first().toBool(), qPrintable(uploaded.first().last().toString()));
  rig.stand.setFeedbackRate(500);
  rig.stand.run();
  QTimer keepAlive;  // the driver has none of its own: its owner feeds the stand's watchdog
  connect(&keepAlive, &QTimer::timeout, &rig.stand, &SerialStand::requestStatus);
  keepAlive.start(250);
  QTRY_VERIFY_WITH_TIMEOUT(
      std::any_of(events.begin(), events.end(),
                  [](const auto& e) { return e.first().toInt() == wire::kRunFinished; }),
      20000);
  rig.stopFeedback();
  const auto& stats = rig.emulator.stats();
  QCOMPARE(stats.overruns, 0u);
  // Sensor: what arrived is one unbroken run of what was sent (values at 0.01 deg identify it).
  QVERIFY(rig.roll.size() > 12000);
  QVERIFY(test::contiguousIn(stats.sensorSent, rig.roll));
  QCOMPARE(rig.sensor.counters().bad, 0u);
  // Feedback: every line sent arrived, in sequence.
  QCOMPARE(rig.feedback.size(), std::size_t(stats.feedbackLines));
  QCOMPARE(rig.seqGaps, 0u);
  for (std::size_t i = 1; i < rig.feedback.size(); ++i)
    QCOMPARE(rig.feedback[i].seq, rig.feedback[i - 1].seq + 1);
  // The stand's clock maps onto the host's at 1/speed (device time runs 4x faster); 5 %.
  const auto &a = rig.feedback[rig.feedback.size() / 10], &b = rig.feedback.back();
  const double slope = (b.t_s - a.t_s) / ((b.t_us - a.t_us) * 1e-6);
  QVERIFY2(std::fabs(slope * o.speed - 1) < 0.05, qPrintable(QString::number(slope)));
}

// Dropped #F lines, garbage, damaged and dropped sensor frames: every seq gap is counted,
// no damaged frame is taken.
void TestPtyLink::everyFeedbackGapDetected() {
  EmulatorOptions o;
  o.speed = 2;
  o.sensorRate_hz = 500;
  o.keepSent = true;
  o.faults.feedbackDropRate = 0.03;
  o.faults.garbageRate = 0.02;
  o.faults.checksumErrorRate = 0.02;
  o.faults.dropRate = 0.01;
  Rig rig(o, 500 * o.speed);
  QVERIFY(rig.open());
  rig.stand.setFeedbackRate(1000);
  QTest::qWait(1500);
  rig.stopFeedback();
  const auto& s = rig.emulator.stats();
  QVERIFY(s.feedbackDropped > 10);
  const std::uint64_t span = *s.lastFeedbackSeq - *s.firstFeedbackSeq + 1;
  QCOMPARE(rig.feedback.size(), std::size_t(s.feedbackLines));
  QCOMPARE(rig.seqGaps + (rig.feedback.front().seq - *s.firstFeedbackSeq), span - s.feedbackLines);
  QVERIFY(rig.sensor.counters().bad > 0);
  // Dropped frames leave holes in `sensorSent` only where they were never sent; damaged ones
  // are not in it: so what was accepted must be an unbroken run of the good frames sent.
  QVERIFY(test::contiguousIn(s.sensorSent, rig.roll));
}

// Random programs, half of them beyond a limit: a refused one sends no PROG line at all, and
// the refusal agrees with peaks computed here by finite differences at 500 Hz.
void TestPtyLink::programsOutsideLimitsAreNeverSent() {
  EmulatorOptions o;
  o.sensorFormat.reset();
  o.limits = {20.0, 25.0, 40.0, 0.0, 1.5};
  Rig rig(o, 1);
  QSignalSpy opened(&rig.stand, &Stand::opened);
  rig.stand.open();
  QVERIFY(opened.wait(3000));
  int progLines = 0, refused = 0, accepted = 0;
  connect(&rig.emulator, &DeviceEmulator::commandReceived, this,
          [&](const QString& l) { progLines += l.startsWith("PROG"); });
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> freq(0.03, 0.8), amp(0.2, 10.0);
  std::uniform_int_distribution<int> count(1, 3);
  for (int trial = 0; trial < 80; ++trial) {
    rb::program::StandProgram p;
    for (int k = count(rng); k > 0; --k) p.harmonics.push_back({freq(rng), amp(rng), 0.3 * k});
    p.duration_s = 40, p.ramp_s = 4;
    double peakA = 0, peakR = 0, peakAcc = 0, prev2 = 0, prev = 0;
    const double h = 1.0 / 500;
    for (int i = 0; i <= 40 * 500; ++i) {
      const double a = rb::program::evaluate(p, i * h).angle_deg;
      peakA = std::max(peakA, std::fabs(a));
      if (i >= 1) peakR = std::max(peakR, std::fabs(a - prev) / h);
      if (i >= 2) peakAcc = std::max(peakAcc, std::fabs(a - 2 * prev + prev2) / (h * h));
      prev2 = prev, prev = a;
    }
    bool inBand = true;
    for (const auto& hm : p.harmonics) inBand &= hm.frequency_hz <= o.limits.maxFrequency_hz;
    const double worst = std::max({peakA / o.limits.maxAngle_deg, peakR / o.limits.maxRate_dps,
                                   peakAcc / o.limits.maxAcc_dps2});
    QSignalSpy uploaded(&rig.stand, &Stand::programUploaded);
    const int before = progLines;
    rig.stand.uploadProgram(p);
    QVERIFY(uploaded.count() == 1 || uploaded.wait(3000));
    const bool ok = uploaded.first().first().toBool();
    if (!ok) {
      QSignalSpy status(&rig.stand, &Stand::statusReceived);
      rig.stand.requestStatus();  // its reply comes after anything sent before it
      QVERIFY(status.wait(3000));
      QCOMPARE(progLines, before);
      ++refused;
    } else {
      ++accepted;
    }
    if (worst > 1.01 || !inBand)
      QVERIFY2(!ok, qPrintable(QString("trial %1 worst %2").arg(trial).arg(worst)));
    if (worst < 0.99 && inBand)
      QVERIFY2(ok, qPrintable(QString("trial %1 worst %2").arg(trial).arg(worst)));
  }
  QVERIFY(refused > 10);
  QVERIFY(accepted > 10);
}

// The pty pitfall: a vanished peer floods ReadError; the driver reports the loss exactly once.
void TestPtyLink::disconnectReportedOnce() {
  EmulatorOptions o;
  o.stand = false;
  o.sensorRate_hz = 200;
  auto emulator = std::make_unique<DeviceEmulator>(o);
  emulator->start();
  SerialSensor sensor;
  sensor.setSettings({{"port", emulator->sensorPath()}, {"rate", 200}});
  QSignalSpy lost(&sensor, &AngleSensor::linkLost), samples(&sensor, &AngleSensor::samplesReady);
  sensor.open();
  QVERIFY(samples.wait(3000));
  emulator.reset();  // closes the pty
  QVERIFY(lost.wait(3000));
  QTest::qWait(300);
  QCOMPARE(lost.count(), 1);
  QCOMPARE(int(sensor.linkState()), int(LinkState::Lost));
}

QTEST_MAIN(TestPtyLink)
#include "tst_pty_link.moc"
