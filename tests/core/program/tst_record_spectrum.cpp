// The spectrum of a field record: analytic sines and the real LMG1903 roll record.
#include <QTest>
#include <cmath>
#include <numbers>

#include "dsp/error.h"
#include "test_targets.h"

using namespace rb;
using namespace rb::program;

namespace {

dsp::UniformSeries sine(double amplitude, double f, double rate, double duration,
                        double offset = 0.0) {
  dsp::UniformSeries s{0.0, rate, {}};
  const auto n = static_cast<std::size_t>(duration * rate);
  for (std::size_t i = 0; i < n; ++i)
    s.value.push_back(
        offset + amplitude * std::sin(2.0 * std::numbers::pi * f * static_cast<double>(i) / rate));
  return s;
}

}  // namespace

class TestRecordSpectrum : public QObject {
  Q_OBJECT
 private slots:
  void sineFigures_data() {
    QTest::addColumn<double>("amplitude");
    QTest::addColumn<double>("frequency");
    QTest::newRow("3 deg at 0.08 Hz") << 3.0 << 0.08;
    QTest::newRow("1 deg at 0.125 Hz") << 1.0 << 0.125;
    QTest::newRow("10 deg at 0.2 Hz") << 10.0 << 0.2;
  }
  void sineFigures() {
    QFETCH(double, amplitude);
    QFETCH(double, frequency);
    const auto r = analyzeRecordSpectrum(sine(amplitude, frequency, 4.0, 1800.0, 0.7));
    // Variance A^2/2 (Welch of a sine: within 1 % for a whole record of 1800 s).
    QVERIFY(std::abs(r.significantAmplitude_deg / (2.0 * amplitude / std::sqrt(2.0)) - 1.0) < 0.01);
    // Peak within a tenth of the resolution step after the parabola.
    QVERIFY(std::abs(r.peakFrequency_hz - frequency) < 0.1 * r.psd.step_hz());
    // Mean and zero-crossing periods of a sine are its period (leakage of the Hann window: 2 %).
    QVERIFY(std::abs(r.meanPeriod_s * frequency - 1.0) < 0.02);
    QVERIFY(std::abs(r.zeroCrossingPeriod_s * frequency - 1.0) < 0.02);
    QVERIFY(r.varianceBand.low_hz < frequency && frequency < r.varianceBand.high_hz);
    QVERIFY(r.varianceBand.high_hz - r.varianceBand.low_hz < 4.0 * r.psd.step_hz());
    // The amplitude spectrum's largest bin carries most of the sine: Hann spreads it over 3 bins,
    // the centre bin holding 2/3 of the variance when the sine sits on a bin.
    const double aMax = *std::max_element(r.amplitude_deg.begin(), r.amplitude_deg.end());
    QVERIFY(aMax > 0.7 * amplitude && aMax <= amplitude * 1.0001);
    QVERIFY(r.psd.step_hz() <= 0.005);
  }

  void lmg1903RollPeaksAtItsPeriod() {
    RB_LOAD(record, testing::lmg1903Roll());
    const auto r = analyzeRecordSpectrum(record.series);
    QCOMPARE(r.sampleRate_hz, 1.0);
    QVERIFY(std::abs(r.duration_s - 2000.0) < 2.0);
    // PROVENANCE.txt: periodogram peak 0.0675 Hz (T = 14.8 s), zero-up-crossing period 14.69 s.
    const auto j =
        std::max_element(r.amplitude_deg.begin(), r.amplitude_deg.end()) - r.amplitude_deg.begin();
    const double fPeak = r.psd.frequency_hz[static_cast<std::size_t>(j)];
    QVERIFY2(std::abs(fPeak - 0.068) < 0.003, qPrintable(QString::number(fPeak)));
    QVERIFY(std::abs(r.peakPeriod_s - 14.7) < 0.6);
    // PROVENANCE.txt: roll std 1.0749 deg, so 2 sqrt(m0) = 2.15 deg; Welch's Hann segments and the
    // mean removal leave it within 3 %.
    QVERIFY2(std::abs(r.significantAmplitude_deg / (2.0 * 1.0749) - 1.0) < 0.03,
             qPrintable(QString::number(r.significantAmplitude_deg)));
    QVERIFY(r.varianceBand.low_hz < fPeak && fPeak < r.varianceBand.high_hz);
    // Spectral Tz against the counted zero-up-crossing period: within 5 % (noise raises m2).
    QVERIFY(std::abs(r.zeroCrossingPeriod_s - 14.69) < 0.05 * 14.69);
    qInfo("LMG1903: peak %.4f Hz, 2sqrt(m0) %.3f, T1 %.2f s, Tz %.2f s, band %.4f-%.4f Hz",
          r.peakFrequency_hz, r.significantAmplitude_deg, r.meanPeriod_s, r.zeroCrossingPeriod_s,
          r.varianceBand.low_hz, r.varianceBand.high_hz);
  }

  void badRecordsAreRefused() {
    QVERIFY_THROWS_EXCEPTION(Error, analyzeRecordSpectrum(sine(1.0, 0.1, 1.0, 10.0)));
    QVERIFY_THROWS_EXCEPTION(Error, analyzeRecordSpectrum(sine(0.0, 0.1, 1.0, 100.0, 2.0)));
    dsp::TimedSeries backwards{{0, 1, 2, 1.5, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15},
                               std::vector<double>(16, 1.0)};
    QVERIFY_THROWS_EXCEPTION(Error, analyzeRecordSpectrum(backwards));
  }
};

QTEST_APPLESS_MAIN(TestRecordSpectrum)
#include "tst_record_spectrum.moc"
