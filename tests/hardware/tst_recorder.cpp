// The recorder end to end: a link lost mid-run over pseudo-terminals, and a simulated test.
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <complex>
#include <numbers>

#include "drivers/driver_factory.h"
#include "dsp/record_analysis.h"
#include "emulator/device_emulator.h"
#include "pty_support.h"
#include "recorder/journal_sink.h"
#include "recorder/recorder.h"
#include "recorder/test_lifecycle.h"
#include "session/session_reader.h"
#include "sim/sensor_model.h"

using namespace rb::hw;

namespace {

RecorderResult record(std::unique_ptr<Stand> stand, std::unique_ptr<AngleSensor> sensor,
                      const QString& path, const RecorderConfig& config, int timeout_ms) {
  Recorder recorder(std::move(stand), std::move(sensor), std::make_unique<JournalSink>(path));
  QSignalSpy finished(&recorder, &Recorder::finished);
  QSignalSpy live(&recorder, &Recorder::liveData);
  recorder.start(config);
  if (!finished.wait(timeout_ms)) return {RunOutcome::Failed, "timeout", {}, {}};
  // Live blocks: immutable snapshots at <= 25 Hz (>= 40 ms apart on the host clock).
  for (qsizetype i = 1; i < live.size(); ++i) {
    const auto a = live[i - 1].first().value<LiveBlockPtr>(),
               b = live[i].first().value<LiveBlockPtr>();
    if (b->progress.phase != "done" && b->created_s - a->created_s < 0.040)
      return {RunOutcome::Failed, "live too fast", {}, {}};
  }
  return finished.first().first().value<RecorderResult>();
}

}  // namespace

class TestRecorder : public QObject {
  Q_OBJECT
 private slots:
  void sensorLinkLossStopsTheStand();
  void simulatedInclinometerTest();
  void abortedRunIsAnInterruptedSession();
  void gainCompressionLowersKWithAmplitude();
  void plannedEarlyEndIsACompletedRun();
};

// The sensor model's gain compression X tanh(x / X): the fundamental of a sine of amplitude A
// reads K = 1 - A^2 / (4 X^2) + (A / X)^4 / 12 - ... (tanh's describing function: u - u^3 / 3 +
// 2 u^5 / 15, times 3/4 and 5/8 on the fundamental). X = 50 deg: 0.99960 at 2 deg, 0.99013 at
// 10 deg; without compression exactly 1.
void TestRecorder::gainCompressionLowersKWithAmplitude() {
  for (const double x : {0.0, 50.0}) {
    for (const double a : {2.0, 10.0}) {
      SensorModelParams p;  // no lag, latency, noise or quantisation
      p.compression_deg = x;
      SensorModel model(p);
      const double f = 0.1, dt = 1e-3;
      double re = 0.0, im = 0.0;
      const int steps = 100'000;  // 10 whole cycles
      for (int k = 1; k <= steps; ++k) {
        const double t = k * dt, phase = 2.0 * std::numbers::pi * f * t;
        model.advance(a * std::sin(phase), dt);
        const double y = model.output();
        re += y * std::sin(phase), im += y * std::cos(phase);
      }
      const double k = 2.0 * std::hypot(re, im) / steps / a;
      const double u = x > 0.0 ? a / x : 0.0;
      const double expected = 1.0 - u * u / 4.0 + u * u * u * u / 12.0;
      QVERIFY2(std::abs(k - expected) < 1e-5, qPrintable(QString("X %1 A %2: K %3, expected %4")
                                                             .arg(x)
                                                             .arg(a)
                                                             .arg(k, 0, 'f', 6)
                                                             .arg(expected, 0, 'f', 6)));
    }
  }
}

// The sensor's pty closes 2 s into the run: the stand gets STOP within 200 ms of the loss
// (measured on the emulator's device clock), the journal keeps both streams and says interrupted.
void TestRecorder::sensorLinkLossStopsTheStand() {
  EmulatorOptions o;
  o.sensorFormat = SensorFormat::Psxn23;
  o.sensorRate_hz = 100;
  o.faults.disconnectSensorAt_s = 2.0;
  DeviceEmulator emulator(o);
  emulator.start();
  QTemporaryDir dir;
  const QString path = dir.filePath("loss.rbj");
  RecorderConfig config;
  config.program = test::rollProgram(8, 1);
  config.preRoll_s = 0.3;
  const auto result =
      record(makeStand(emulator.standPath()),
             makeSensor(emulator.sensorPath(), "psxn23", {{"rate", 100}}), path, config, 20000);
  QVERIFY2(result.outcome == RunOutcome::Interrupted, qPrintable(result.reason));
  QVERIFY2(result.reason.contains("sensor link lost"), qPrintable(result.reason));
  const auto& s = emulator.stats();
  QVERIFY(s.stopAfterDisconnect_s.has_value());
  QVERIFY2(*s.stopAfterDisconnect_s <= 0.2, qPrintable(QString::number(*s.stopAfterDisconnect_s)));
  const auto journal = readJournal(path);
  QVERIFY(journal.damage.isEmpty());
  QCOMPARE(int(journal.outcome.value_or(RunOutcome::Completed)), int(RunOutcome::Interrupted));
  QVERIFY(journal.device.size() >= 200);     // 2.3 s at 100 Hz before the loss
  QVERIFY(journal.reference.size() >= 230);  // feedback goes on until the stand is at rest
  QVERIFY(journal.reference.back().t_s > journal.device.back().t_s);
  QCOMPARE(journal.header["program"].toObject()["duration_s"].toDouble(), 8.0);
}

// SimStand + SimSensor ("inclinometer" preset) through the recorder at 20x; the journal's two
// streams analysed. The sensor sees the stand's true angle, the reference is its encoder, so the
// error is the preset's own: e = (H - 1) x + noise with H = K exp(-i w d) / (1 + i w tau),
// K = 0.995, tau = 1 / (2 pi 1.2 Hz), d = 20 ms, white noise 0.05 deg and 0.01 deg steps.
// Over the program's three harmonics sigma^2 = sum A^2/2 |H - 1|^2 w2 + 0.05^2 + 0.01^2/12,
// where w2 is the mean square of the ramp envelope over the record (measured from the reference
// itself: var(x) / sum A^2/2). sigma ~ 0.49 deg.
void TestRecorder::simulatedInclinometerTest() {
  QTemporaryDir dir;
  const QString path = dir.filePath("sim.rbj");
  RecorderConfig config;
  config.program = test::rollProgram(120, 5);
  config.speed = 20;
  config.feedbackRate_hz = 100;
  auto stand = makeStand("sim", {{"speed", 20}});
  auto sensor = makeSensor("sim", "tss1", {{"speed", 20}, {"preset", "inclinometer"}});
  attachSimSensor(*sensor, *stand);
  const auto result = record(std::move(stand), std::move(sensor), path, config, 30000);
  QVERIFY2(result.outcome == RunOutcome::Completed, qPrintable(result.reason));
  const auto journal = readJournal(path);
  rb::dsp::TimedSeries ref, dev;
  for (const auto& r : journal.reference)
    ref.time_s.push_back(r.t_s), ref.value.push_back(r.angle_deg);
  for (const auto& d : journal.device) dev.time_s.push_back(d.t_s), dev.value.push_back(d.roll_deg);
  QVERIFY(dev.size() > 11000);  // 120.5 s at 100 Hz
  const auto a = rb::dsp::analyzeRecords(ref, dev, {}, {});
  const auto preset = sensorPreset("inclinometer");
  const double tau = 1.0 / (2.0 * std::numbers::pi * preset.bandwidth_hz);
  double power = 0.0, errorPower = 0.0;
  for (const auto& h : config.program.harmonics) {
    const double w = 2.0 * std::numbers::pi * h.frequency_hz;
    const auto response = preset.gain * std::exp(std::complex<double>(0.0, -w * preset.latency_s)) /
                          std::complex<double>(1.0, w * tau);
    power += h.amplitude_deg * h.amplitude_deg / 2.0;
    errorPower += h.amplitude_deg * h.amplitude_deg / 2.0 * std::norm(response - 1.0);
  }
  double mean = 0.0, square = 0.0;
  for (double x : ref.value) mean += x / static_cast<double>(ref.size());
  for (double x : ref.value) square += (x - mean) * (x - mean) / static_cast<double>(ref.size());
  const double noise2 =
      preset.noise_deg * preset.noise_deg + preset.resolution_deg * preset.resolution_deg / 12.0;
  const double expected = std::sqrt(errorPower * square / power + noise2);
  // 3 %: the estimate's own scatter (its 95 % interval is about +-2 % here), the bias random
  // walk (0.002 deg/sqrt(s) over 120 s: < 0.1 % of sigma^2) and the servo's 8 Hz loop, which
  // the encoder and the sensor share.
  QVERIFY2(std::fabs(a.result.errorRms_deg / expected - 1.0) < 0.03,
           qPrintable(QString("sigma %1, expected %2, 95 % CI %3 .. %4")
                          .arg(a.result.errorRms_deg)
                          .arg(expected)
                          .arg(a.result.ciLow_deg)
                          .arg(a.result.ciHigh_deg)));
}

// Into a .rbsession: stopped by the operator 3 s into the run, the session keeps both streams
// and reads back as interrupted with the reason.
void TestRecorder::abortedRunIsAnInterruptedSession() {
  QTemporaryDir dir;
  const QString path = dir.filePath("abort.rbsession");
  RecorderConfig config;
  config.program = test::rollProgram(60, 3);
  config.speed = 10;
  auto stand = makeStand("sim", {{"speed", 10}});
  auto sensor = makeSensor("sim", "psxn23", {{"speed", 10}, {"rate", 100}});
  attachSimSensor(*sensor, *stand);
  {
    TestLifecycle test;
    QSignalSpy created(&test.session(), &SessionStore::created);
    test.session().create(path, {});
    QVERIFY(created.wait(5000));
    QSignalSpy finished(&test, &TestLifecycle::runFinished);
    connect(&test, &TestLifecycle::progress, &test, [&](const RecorderProgress& p) {
      if (p.runTime_s > 3.0 && p.phase == "running") test.stopRun("operator stop");
    });
    RunRequest run;
    run.config = config;
    run.stand = std::move(stand);
    run.sensor = std::move(sensor);
    QVERIFY(test.startRun(std::move(run)));
    // Room for the whole run (0.5 s pre-roll, 60 s program, 2 s stop ramp at 100 Hz) is made at
    // the start: the record never reallocates (a copy of it on the GUI thread stalled frames).
    QVERIFY(test.lastRun().reference.capacity() >= 6250);
    QVERIFY(test.lastRun().device.capacity() >= 6250);
    const auto* reference = test.lastRun().reference.data();
    const auto* device = test.lastRun().device.data();
    QVERIFY(finished.wait(20000));
    QCOMPARE(int(finished.first().first().value<RecorderResult>().outcome),
             int(RunOutcome::Interrupted));
    QVERIFY(test.lastRun().reference.size() >= 300);
    QCOMPARE(test.lastRun().reference.data(), reference);
    QCOMPARE(test.lastRun().device.data(), device);
    QVERIFY(test.lastRun().runId.has_value());
    QSignalSpy closed(&test.session(), &SessionStore::closed);
    test.session().close();
    QVERIFY(closed.wait(5000));
  }
  rb::session::SessionReader reader(path);
  const auto run = reader.lastRun(rb::session::RunKind::Dynamic);
  QVERIFY(run.has_value());
  QCOMPARE(int(run->status), int(rb::session::RunStatus::Interrupted));
  const auto ref = reader.readStream(reader.streamByRole(rb::session::StreamRole::Reference)->id);
  const auto dev = reader.readStream(reader.streamByRole(rb::session::StreamRole::Device)->id);
  QVERIFY(ref.size() >= 300);  // 0.5 s pre-roll + 3 s run at 100 Hz, then the stop ramp
  QVERIFY(dev.size() >= 300);
}

// An adaptive stop ends the program early as planned (TestLifecycle::endRunEarly): the stand
// stops under control, the run is completed with the reason as its status detail, and the stand
// is at rest well before the 60 s program's end.
void TestRecorder::plannedEarlyEndIsACompletedRun() {
  QTemporaryDir dir;
  const QString path = dir.filePath("planned.rbsession");
  RecorderConfig config;
  config.program = test::rollProgram(60, 3);
  config.speed = 10;
  auto stand = makeStand("sim", {{"speed", 10}});
  auto sensor = makeSensor("sim", "psxn23", {{"speed", 10}, {"rate", 100}});
  attachSimSensor(*sensor, *stand);
  const QString reason = "adaptive stop at a period boundary";
  {
    TestLifecycle test;
    QSignalSpy created(&test.session(), &SessionStore::created);
    test.session().create(path, {});
    QVERIFY(created.wait(5000));
    QSignalSpy finished(&test, &TestLifecycle::runFinished);
    connect(&test, &TestLifecycle::progress, &test, [&](const RecorderProgress& p) {
      if (p.runTime_s > 3.0 && p.phase == "running") test.endRunEarly(reason);
    });
    RunRequest run;
    run.config = config;
    run.stand = std::move(stand);
    run.sensor = std::move(sensor);
    QVERIFY(test.startRun(std::move(run)));
    QVERIFY(finished.wait(20000));
    const auto result = finished.first().first().value<RecorderResult>();
    QCOMPARE(int(result.outcome), int(RunOutcome::Completed));
    QCOMPARE(result.reason, reason);
    QVERIFY2(result.progress.runTime_s < 30.0,
             qPrintable(QString::number(result.progress.runTime_s)));
    QSignalSpy closed(&test.session(), &SessionStore::closed);
    test.session().close();
    QVERIFY(closed.wait(5000));
  }
  rb::session::SessionReader reader(path);
  const auto run = reader.lastRun(rb::session::RunKind::Dynamic);
  QVERIFY(run.has_value());
  QCOMPARE(int(run->status), int(rb::session::RunStatus::Completed));
  QCOMPARE(run->statusDetail, reason);
}

QTEST_MAIN(TestRecorder)
#include "tst_recorder.moc"
