// Alignment of two records onto one grid: linear functions are interpolated exactly.
#include <QtTest>

#include "dsp/error.h"
#include "dsp/resample.h"

using namespace rb;

namespace {

dsp::TimedSeries line(double t0, double dt, std::size_t n, double slope, double offset) {
  dsp::TimedSeries s;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = t0 + dt * static_cast<double>(i);
    s.time_s.push_back(t);
    s.value.push_back(offset + slope * t);
  }
  return s;
}

}  // namespace

class TestResample : public QObject {
  Q_OBJECT
 private slots:
  void alignsOverTheOverlapAtTheLowerRate() {
    const auto ref = line(10.0, 0.01, 5000, 0.5, 1.0);    // 100 Hz, 10 .. 59.99 s
    const auto dev = line(12.345, 0.04, 1000, 0.5, 2.0);  // 25 Hz, 12.345 .. 52.305 s
    const auto a = dsp::alignRecords(ref, dev);
    QVERIFY(std::fabs(a.reference.rate_hz - 25.0) < 1e-9);
    QCOMPARE(a.reference.start_s, 12.345);
    QCOMPARE(a.reference.size(), a.device.size());
    QCOMPARE(a.reference.size(), std::size_t(1000));
    for (std::size_t k = 0; k < a.reference.size(); ++k) {
      const double t = a.reference.start_s + static_cast<double>(k) / a.reference.rate_hz;
      QVERIFY(std::fabs(a.reference.value[k] - (1.0 + 0.5 * t)) < 1e-9);
      QVERIFY(std::fabs(a.device.value[k] - (2.0 + 0.5 * t)) < 1e-9);
    }
    QVERIFY(a.gaps.empty());
  }

  void reportsGaps() {
    auto ref = line(0.0, 1.0, 100, 0.0, 0.0);
    for (std::size_t i = 50; i < ref.size(); ++i) ref.time_s[i] += 7.0;  // 8 s step at sample 50
    const auto dev = line(0.0, 1.0, 120, 0.0, 0.0);
    const auto a = dsp::alignRecords(ref, dev);
    QCOMPARE(a.gaps.size(), std::size_t(1));
    QCOMPARE(a.gaps[0].record, std::string("reference"));
    QCOMPARE(a.gaps[0].index, std::size_t(50));
    QCOMPARE(a.gaps[0].length_s, 8.0);
  }

  void rejectsUnusableRecords_data() {
    QTest::addColumn<int>("defect");
    QTest::addColumn<QString>("message");
    QTest::newRow("non-monotonic time") << 0 << "not increasing at sample 5";
    QTest::newRow("repeated time") << 1 << "not increasing at sample 3";
    QTest::newRow("no overlap") << 2 << "do not overlap";
    QTest::newRow("one sample") << 3 << "fewer than 2 samples";
    QTest::newRow("NaN value") << 4 << "non-finite value at sample 2";
  }
  void rejectsUnusableRecords() {
    QFETCH(int, defect);
    QFETCH(QString, message);
    auto ref = line(0.0, 1.0, 10, 1.0, 0.0);
    auto dev = line(0.0, 1.0, 10, 1.0, 0.0);
    switch (defect) {
      case 0:
        dev.time_s[5] = 3.5;
        break;
      case 1:
        dev.time_s[3] = dev.time_s[2];
        break;
      case 2:
        dev = line(100.0, 1.0, 10, 1.0, 0.0);
        break;
      case 3:
        dev = line(0.0, 1.0, 1, 1.0, 0.0);
        break;
      case 4:
        ref.value[2] = std::nan("");
        break;
    }
    try {
      dsp::alignRecords(ref, dev);
      QFAIL("no exception");
    } catch (const rb::Error& e) {
      QVERIFY2(QString(e.what()).contains(message), e.what());
    }
  }
};

QTEST_APPLESS_MAIN(TestResample)
#include "tst_resample.moc"
