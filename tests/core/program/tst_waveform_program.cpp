// Waveform programs: the real LMG1903 record replayed, band-limited and within the limits.
#include <QTest>
#include <cmath>

#include "dsp/error.h"
#include "program/program_eval.h"
#include "program/waveform_program.h"
#include "test_targets.h"

using namespace rb;
using namespace rb::program;

class TestWaveformProgram : public QObject {
  Q_OBJECT
 private slots:
  void replaysTheRecord() {
    RB_LOAD(record, testing::lmg1903Roll());
    const StandProgram p = makeWaveformProgram(record.series, {}, {});
    QVERIFY(p.waveform.has_value());
    QVERIFY(p.harmonics.empty());
    QCOMPARE(p.waveform->rate_hz, 10.0);
    QVERIFY(std::abs(p.duration_s - 1999.1) < 0.2);  // PROVENANCE.txt: 1999.1 s
    QVERIFY(!p.fidelity.scaled);
    // The replay keeps the record's spectrum: bands within 0.5 dB (the ramps take 0.6 % here).
    QVERIFY2(p.fidelity.bandErrorDbMax < 0.5,
             qPrintable(QString::number(p.fidelity.bandErrorDbMax)));
    // PROVENANCE.txt: roll min -3.95, max 2.85 deg, mean -0.24: the mean is removed.
    QVERIFY(p.fidelity.peakAngle_deg > 3.0 && p.fidelity.peakAngle_deg < 3.8);
  }

  void bandLimitedAndScaledToTheStand() {
    RB_LOAD(record, testing::lmg1903Roll());
    StandLimits limits;
    limits.maxFrequency_hz = 0.1;
    limits.maxAngle_deg = 2.0;
    WaveformOptions o;
    o.duration_s = 600.0;
    const StandProgram p = makeWaveformProgram(record.series, limits, o);
    QVERIFY(p.fidelity.scaled);
    QVERIFY(QString::fromStdString(p.fidelity.warnings.front()).contains("angle"));
    QVERIFY(std::abs(p.duration_s - 600.0) < 1e-9);
    const SampledMotion m = sampleMotion(p, 40.0);
    QVERIFY(peaksOf(m).angle_deg <= 2.0);
    // Band-limited: above 0.12 Hz less than 0.1 % of the variance remains (the ramps and Welch's
    // Hann window spread a little of the band's edge).
    const auto psd =
        analyzeRecordSpectrum(dsp::UniformSeries{0.0, 10.0, p.waveform->angle_deg}).psd;
    QVERIFY(dsp::bandArea(psd, {0.12, 5.0}) < 1e-3 * dsp::totalArea(psd));
  }

  void badInputIsRefused() {
    dsp::TimedSeries tiny{{0.0, 1.0}, {0.0, 1.0}};
    QVERIFY_THROWS_EXCEPTION(Error, makeWaveformProgram(tiny, {}, {}));
    WaveformOptions slow;
    slow.rate_hz = 1.0;                       // below twice the stand's 2 Hz band
    RB_LOAD(record, testing::lmg1903Roll());  // loaded first: a missing file is no refusal
    QVERIFY_THROWS_EXCEPTION(Error, makeWaveformProgram(record.series, {}, slow));
  }
};

QTEST_APPLESS_MAIN(TestWaveformProgram)
#include "tst_waveform_program.moc"
