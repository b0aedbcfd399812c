// Edge cases of the dynamic-error engine and the CSV import found in review: degenerate errors
// (pure bias, identical records), negative Blackman-Tukey ordinates, options outside their
// domain, absurd time spans, and planning FFTW from several threads at once.
#include <QtTest>

#include <cmath>
#include <limits>
#include <thread>

#include "dsp/dynamic_error.h"
#include "dsp/error.h"
#include "dsp/record_analysis.h"
#include "dsp/resample.h"
#include "io/csv_reader.h"
#include "signals.h"

using namespace rb;

namespace {

constexpr double kFs = 10.0;
constexpr std::size_t kSamples = 6000;  // 10 min at 10 Hz

std::vector<double> rollMotion() {
  return test::multisine({{0.1, 5.0, 0.3}, {0.0625, 2.0, 1.1}, {0.125, 1.0, 2.0}}, kFs, kSamples);
}

bool isFiniteResult(const dsp::AnalysisResult& r) {
  for (double v : {r.errorVariance_deg2, r.errorRms_deg, r.ciLow_deg, r.ciHigh_deg, r.sampleRms_deg,
                   r.welchRms_deg, r.latency_s, r.motionShare, r.diagnostics.driftShare,
                   r.diagnostics.hfNoiseShare})
    if (!std::isfinite(v)) return false;
  return true;
}

}  // namespace

class TestEngineEdgeCases : public QObject {
  Q_OBJECT
 private slots:
  // A device that only adds a constant offset has no dynamic error: eq. (2) cancels to
  // rounding, which must give sigma ~ 0 with a finite interval and no diagnostic flags.
  void pureBiasHasZeroDynamicError_data() {
    QTest::addColumn<double>("offset");
    QTest::newRow("identical records") << 0.0;
    QTest::newRow("offset 0.23 deg") << 0.23;
    QTest::newRow("offset -1.7 deg") << -1.7;
  }
  void pureBiasHasZeroDynamicError() {
    QFETCH(double, offset);
    const auto x = rollMotion();
    auto y = x;
    for (double& v : y) v += offset;
    const auto r = dsp::analyzeDynamicError(x, y, kFs);
    QVERIFY2(isFiniteResult(r), "every figure of a pure-bias device is finite");
    QVERIFY(std::fabs(r.bias_deg - offset) < 1e-12);  // rounding of a mean of 6000 values
    // Independently of the spectrum: e - mean(e) itself is rounding, ~1e-15 deg for 5 deg.
    QVERIFY2(r.sampleRms_deg < 1e-12, qPrintable(QString::number(r.sampleRms_deg)));
    QVERIFY(r.errorRms_deg < 1e-6);  // 5 deg motion: rounding of eq. (2) is ~1e-15 deg^2
    QVERIFY(r.ciLow_deg <= r.errorRms_deg && r.errorRms_deg <= r.ciHigh_deg);
    QVERIFY(r.ciHigh_deg < 1e-6);
    QVERIFY2(r.diagnostics.flags.empty(), "rounding noise raises no flag");
    QVERIFY(r.diagnostics.peaks.empty());
  }

  // Two constant records: zero motion and zero dynamic error.
  void constantRecordsGiveFiniteZeroError() {
    const std::vector<double> x(500, 12.3), y(500, 12.8);
    const auto r = dsp::analyzeDynamicError(x, y, kFs);
    QVERIFY(isFiniteResult(r));
    QVERIFY(std::fabs(r.bias_deg - 0.5) < 1e-12);
    QVERIFY(r.errorRms_deg < 1e-9);
    QVERIFY(r.diagnostics.flags.empty());
  }

  // The Tukey-Hanning spectral window has negative side lobes, so G(f) may dip below zero
  // next to a strong line. A variance (band, share) is never negative, and its root is finite.
  void bandOverNegativeOrdinateIsNotNegative() {
    const auto x = rollMotion();
    auto y = x;
    for (double& v : y) v *= 1.05;  // a gain error: the error is three clean lines
    const auto full = dsp::analyzeDynamicError(x, y, kFs);
    const auto& g = full.psd.density;
    const auto lowest = std::min_element(g.begin(), g.end());
    QVERIFY2(*lowest < 0.0, "premise: the Tukey window leaves negative ordinates here");
    const double f = full.psd.frequency_hz[static_cast<std::size_t>(lowest - g.begin())];
    const double quarter = 0.25 * full.psd.step_hz();
    dsp::AnalysisOptions o;
    o.workingBand = dsp::Band{f - quarter, f + quarter};
    const auto r = dsp::analyzeDynamicError(x, y, kFs, o);
    QVERIFY(std::isfinite(r.bandRms_deg));
    QVERIFY(r.bandVariance_deg2 >= 0.0);
    QVERIFY(r.shareBelowBand >= 0.0 && r.shareBelowBand <= 1.0);
    QVERIFY(r.shareAboveBand >= 0.0 && r.shareAboveBand <= 1.0);
    QVERIFY(r.diagnostics.hfNoiseShare >= 0.0 && r.diagnostics.hfNoiseShare <= 1.0);
    QVERIFY(r.diagnostics.driftShare >= 0.0 && r.diagnostics.driftShare <= 1.0);
  }

  // A band above fs/2 cannot be measured with this record: refusing it beats "band RMS 0".
  void bandAboveNyquistIsRefused() {
    const auto x = rollMotion();
    dsp::AnalysisOptions o;
    o.workingBand = dsp::Band{6.0, 8.0};  // fs/2 = 5 Hz
    QVERIFY_THROWS_EXCEPTION(rb::Error, dsp::analyzeDynamicError(x, x, kFs, o));
    o.workingBand = dsp::Band{0.05, 8.0};  // overlapping the range: clipped to 0.05..5 Hz
    QVERIFY(std::isfinite(dsp::analyzeDynamicError(x, x, kFs, o).bandRms_deg));
  }

  void optionsOutsideTheirDomainAreRefused_data() {
    QTest::addColumn<double>("maxLag");
    QTest::addColumn<double>("lowestFrequency");
    QTest::addColumn<double>("calOffset");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    QTest::newRow("max lag +inf") << inf << 1.0 / 30 << 0.0;
    QTest::newRow("lowest frequency NaN") << 0.0 << nan << 0.0;
    QTest::newRow("lowest frequency 0") << 0.0 << 0.0 << 0.0;
    QTest::newRow("calibration offset NaN") << 0.0 << 1.0 / 30 << nan;
    QTest::newRow("calibration offset +inf") << 0.0 << 1.0 / 30 << inf;
  }
  void optionsOutsideTheirDomainAreRefused() {
    QFETCH(double, maxLag);
    QFETCH(double, lowestFrequency);
    QFETCH(double, calOffset);
    const auto x = rollMotion();
    dsp::AnalysisOptions o;
    if (maxLag != 0.0) o.maxLag_s = maxLag;
    o.lowestFrequency_hz = lowestFrequency;
    if (calOffset != 0.0) o.calibration = dsp::StaticCalibration{calOffset, 1.0};
    QVERIFY_THROWS_EXCEPTION(rb::Error, dsp::analyzeDynamicError(x, x, kFs, o));
  }

  // A lag override longer than the record is clipped to N - 1, also for the shortest record.
  void hugeMaxLagIsClippedToRecord() {
    const auto x = test::multisine({{0.5, 1.0, 0.0}}, kFs, 32);
    auto y = x;
    for (double& v : y) v *= 1.1;
    dsp::AnalysisOptions o;
    o.maxLag_s = 1e30;  // 1e31 samples: beyond every integer type
    const auto r = dsp::analyzeDynamicError(x, y, kFs, o);
    QCOMPARE(r.maxLag, std::size_t(31));
    QVERIFY(isFiniteResult(r));
  }

  // Records whose overlap would need an absurd grid are refused, not allocated.
  void absurdTimeSpanIsRefused_data() {
    QTest::addColumn<double>("lastTime");
    QTest::newRow("1e15 s") << 1e15;
    QTest::newRow("1e300 s") << 1e300;
  }
  void absurdTimeSpanIsRefused() {
    QFETCH(double, lastTime);
    dsp::TimedSeries r{{0.0, 1.0, 2.0, 3.0, lastTime}, {0.0, 1.0, 2.0, 1.0, 0.0}};
    QVERIFY_THROWS_EXCEPTION(rb::Error, dsp::alignRecords(r, r));
  }

  // An error about a column names the header's line, wherever the header is.
  void missingColumnNamesTheHeaderLine() {
    io::CsvOptions o;
    o.valueColumn = "pitch";
    try {
      io::parseAngleRecord("\n\ntime,roll\n0,1\n1,2\n", "late.csv", o);
      QFAIL("a missing column must throw");
    } catch (const io::CsvError& e) {
      QVERIFY2(std::string_view(e.what()).starts_with("late.csv:3: "), e.what());
    }
  }

  void doubleSignIsNotANumber() {
    QVERIFY_THROWS_EXCEPTION(io::CsvError, io::parseAngleRecord("t,roll\n0,+-5\n1,2\n", "s.csv"));
    QCOMPARE(io::parseAngleRecord("t,roll\n0,+5\n1,2\n", "s.csv").series.value.front(), 5.0);
  }

  // Plans are made under one mutex: analyses on several threads give the serial result exactly.
  void concurrentAnalysesMatchSerial() {
    const auto x = rollMotion();
    auto y = x;
    const auto noise = test::whiteNoise(0.05, y.size(), 7);
    for (std::size_t i = 0; i < y.size(); ++i) y[i] = 0.99 * y[i] + noise[i];
    const double serial = dsp::analyzeDynamicError(x, y, kFs).errorRms_deg;
    std::vector<double> results(4 * 3);
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < 4; ++t)
      threads.emplace_back([&, t] {
        for (std::size_t k = 0; k < 3; ++k)
          results[t * 3 + k] = dsp::analyzeDynamicError(x, y, kFs).errorRms_deg;
      });
    for (auto& th : threads) th.join();
    for (double v : results) QCOMPARE(v, serial);
  }
};

QTEST_APPLESS_MAIN(TestEngineEdgeCases)
#include "tst_engine_edge_cases.moc"
