// The flat-line detector (issue 13): a sensor whose output stays within one quantum for the
// window while the stand moves is caught, with when it froze and at what; a sensor that follows
// the stand, or a still sensor on a still stand, never is.
#include <QtTest>
#include <cmath>
#include <numbers>
#include <random>

#include "recorder/flat_line.h"

using namespace rb::hw;

namespace {

constexpr double kRate_hz = 100.0;

double standAngle(double t_s) {  // 5° at 0.1 Hz: a roll of 10 s
  return 5.0 * std::sin(2 * std::numbers::pi * 0.1 * t_s);
}

double quantised(double v, double step) {
  return std::round(v / step) * step;
}

// Feeds `seconds` of both streams; the sensor's output comes from `sensor(t, x)`. Returns the
// first detection and the time it came at.
template <typename Sensor>
std::optional<std::pair<double, FlatLine>> feed(FlatLineDetector& d, double seconds, Sensor sensor,
                                                double (*stand)(double) = standAngle) {
  for (int i = 0; i < static_cast<int>(seconds * kRate_hz); ++i) {
    const double t = i / kRate_hz;
    d.addReference(t, stand(t));
    d.addDevice(t, sensor(t, stand(t)));
    if (auto flat = d.check()) return std::make_pair(t, *flat);
  }
  return std::nullopt;
}

double still(double) {
  return 0.0;
}

}  // namespace

class TestFlatLine : public QObject {
  Q_OBJECT
 private slots:
  void stuckSensorIsCaughtAfterTheWindow();
  void sensorFrozenMidRunIsCaughtFromWhereItFroze();
  void oneQuantumOfFlickerIsStillFlat();
  void aFollowingSensorIsNeverFlat();
  void aStillSensorOnAStillStandIsNotFlat();
  void resetForgetsTheStretch();
};

void TestFlatLine::stuckSensorIsCaughtAfterTheWindow() {
  FlatLineDetector d;
  const auto hit = feed(d, 10.0, [](double, double) { return 1.23; });
  QVERIFY(hit);
  // The window is 3 s of record time: the first check at or after 3 s flags it, none before.
  QCOMPARE(hit->first, 3.0);
  QCOMPARE(hit->second.since_s, 0.0);
  QCOMPARE(hit->second.duration_s, 3.0);
  QCOMPARE(hit->second.value_deg, 1.23);
  // The stand covered 0 .. 5° in those 3 s (its peak at 2.5 s).
  QVERIFY(std::abs(hit->second.standTravel_deg - 5.0) < 1e-9);
}

void TestFlatLine::sensorFrozenMidRunIsCaughtFromWhereItFroze() {
  FlatLineDetector d;
  const double frozen = quantised(0.996 * standAngle(4.0), 0.01);
  const auto hit = feed(
      d, 20.0, [&](double t, double x) { return t < 4.0 ? quantised(0.996 * x, 0.01) : frozen; });
  QVERIFY(hit);
  // The last change is the sample before 4.0 s or at it; flagged 3 s later.
  QVERIFY(hit->second.since_s >= 3.98 && hit->second.since_s <= 4.0);
  QVERIFY(hit->first >= 6.98 && hit->first <= 7.0 + 1e-9);
  QCOMPARE(hit->second.value_deg, frozen);
}

void TestFlatLine::oneQuantumOfFlickerIsStillFlat() {
  FlatLineDetector d;  // quantum 0.01°: a stuck value with its last digit flickering
  const auto hit = feed(
      d, 10.0, [](double t, double) { return (static_cast<int>(t * kRate_hz) % 2) ? 0.51 : 0.50; });
  QVERIFY(hit);
  QCOMPARE(hit->first, 3.0);
  QVERIFY(std::abs(hit->second.value_deg - 0.505) < 1e-12);
}

void TestFlatLine::aFollowingSensorIsNeverFlat() {
  FlatLineDetector d;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.05);
  QVERIFY(
      !feed(d, 120.0, [&](double, double x) { return quantised(0.996 * x + noise(rng), 0.01); }));
  // Nor one without noise, through the turning points where it changes slowest.
  FlatLineDetector clean;
  QVERIFY(!feed(clean, 120.0, [](double, double x) { return quantised(x, 0.01); }));
}

void TestFlatLine::aStillSensorOnAStillStandIsNotFlat() {
  FlatLineDetector d;
  QVERIFY(!feed(
      d, 30.0, [](double, double) { return 0.0; }, still));
}

void TestFlatLine::resetForgetsTheStretch() {
  FlatLineDetector d;
  QVERIFY(feed(d, 5.0, [](double, double) { return 2.0; }));
  d.reset();
  QVERIFY(!d.check());
}

QTEST_APPLESS_MAIN(TestFlatLine)
#include "tst_flat_line.moc"
