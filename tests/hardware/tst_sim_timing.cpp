// SimSensor on SimStand in compressed time with scheduler stalls injected between the two
// drivers' ticks: every sensor sample must be the stand's angle at the sample's own time stamp.
// A sensor that sampled past the newest simulated motion read the held last angle, and each
// stall became a flat stretch of output (seen as a gain error in the wizard's linearity test).
#include <QSignalSpy>
#include <QTest>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "drivers/driver_factory.h"
#include "pty_support.h"
#include "stand/stand_wire.h"
#include "timing/host_clock.h"

using namespace rb::hw;

namespace {

constexpr double kSpeed = 40.0;    // the wizard test's compression: a 60 s program in 1.5 s
constexpr double kStall_s = 0.06;  // 2.4 s of device time at 40x, about a quarter roll period

// The encoder angle at host time t, linear between the 1 kHz feedback points.
double feedbackAt(const std::vector<FeedbackSample>& f, double t) {
  const auto hi = std::lower_bound(f.begin(), f.end(), t,
                                   [](const FeedbackSample& s, double v) { return s.t_s < v; });
  if (hi == f.begin() || hi == f.end()) return std::nan("");
  const auto lo = hi - 1;
  return lo->angle_deg + (hi->angle_deg - lo->angle_deg) * (t - lo->t_s) / (hi->t_s - lo->t_s);
}

}  // namespace

class TestSimTiming : public QObject {
  Q_OBJECT
 private slots:
  void stallsBetweenTicksLeaveTheSensorOnTheMotion();
};

void TestSimTiming::stallsBetweenTicksLeaveTheSensorOnTheMotion() {
  auto stand = makeStand("sim", {{"speed", kSpeed}});
  // The ideal sensor: gain 1, no lag, latency or noise; only TSS1's 0.01 deg resolution.
  auto sensor = makeSensor("sim", "tss1", {{"speed", kSpeed}, {"preset", "ideal"}});
  attachSimSensor(*sensor, *stand);
  std::vector<FeedbackSample> feedback;
  std::vector<SensorSample> samples;
  int stalls = 0;
  double lastStall = hostNow_s();
  // The stall: the thread sleeps inside the stand's tick, so the sensor steps next (caught up
  // at the tick's end, or by its overdue timer) before the stand has simulated the stalled time.
  connect(stand.get(), &Stand::feedbackReady, this, [&](const FeedbackBlockPtr& b) {
    feedback.insert(feedback.end(), b->samples.begin(), b->samples.end());
    if (hostNow_s() - lastStall < 0.2) return;
    std::this_thread::sleep_for(std::chrono::duration<double>(kStall_s));
    lastStall = hostNow_s();
    ++stalls;
  });
  connect(sensor.get(), &AngleSensor::samplesReady, this, [&](const SensorBlockPtr& b) {
    samples.insert(samples.end(), b->samples.begin(), b->samples.end());
  });
  QSignalSpy events(stand.get(), &Stand::eventReceived);
  stand->open();
  sensor->open();
  stand->setFeedbackRate(1000);  // every servo step
  stand->uploadProgram(test::rollProgram(60, 1));
  stand->run();
  QTRY_VERIFY_WITH_TIMEOUT(
      std::any_of(events.begin(), events.end(),
                  [](const QList<QVariant>& e) { return e.at(0).toInt() == wire::kRunFinished; }),
      60000);
  sensor->close();
  stand->close();
  QVERIFY2(stalls >= 3, qPrintable(QString::number(stalls)));

  // Tolerance 0.006 deg: TSS1 rounds to 0.01 deg (0.005), the encoder to 0.001 deg (0.0005);
  // linear interpolation of the 1 kHz feedback adds < 2e-5 deg for this motion. A flat stretch
  // of 2.4 s in a 5 deg, 10 s roll is off by degrees.
  std::size_t checked = 0;
  for (const auto& s : samples) {
    const double truth = feedbackAt(feedback, s.t_s);
    if (std::isnan(truth)) continue;
    ++checked;
    QVERIFY2(std::fabs(s.roll_deg - truth) < 0.006,
             qPrintable(QString("sample %1 at %2 s device time: %3 deg, stand %4 deg (%5 stalls)")
                            .arg(s.index)
                            .arg((s.t_s - feedback.front().t_s) * kSpeed)
                            .arg(s.roll_deg)
                            .arg(truth)
                            .arg(stalls)));
  }
  QVERIFY2(checked > 5000, qPrintable(QString::number(checked)));  // ~60 s at 100 Hz
}

QTEST_MAIN(TestSimTiming)
#include "tst_sim_timing.moc"
