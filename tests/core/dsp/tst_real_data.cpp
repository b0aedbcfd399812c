// The real pair of Seapath units on R/V N.B. Palmer (NBP1406, same ship, same time): unit 330 as
// reference, unit 200 as device. PROVENANCE.txt: mean roll offset seap - s330 = +0.228 deg,
// correlation 0.998, best alignment at a -0.1 s shift.
#include <QtTest>

#include "dsp/record_analysis.h"
#include "io/csv_reader.h"
#include "test_data.h"

using namespace rb;

namespace {

// Throws io::CsvError naming the file when it is missing or bad: call it through RB_LOAD.
dsp::TimedSeries load(const char* unit) {
  const QString path = test::dataPath(
      QStringLiteral("field/openrvdas_NBP1406_%1/psxn23_roll_pitch_heading_heave.csv").arg(unit));
  io::CsvOptions o;
  o.valueColumn = "roll_deg";
  return io::readAngleRecord(path.toStdString(), o).series;
}

// Rounding of sums over ~600 samples and ~100 bins of values ~1e-3 deg^2.
constexpr double kAreaTolerance = 1e-9;

}  // namespace

class TestRealData : public QObject {
  Q_OBJECT
 private slots:
  void seapathPairGivesTheMountingOffset() {
    RB_LOAD(reference, load("seapath330"));
    RB_LOAD(device, load("seapath200"));
    const auto a = dsp::analyzeRecords(reference, device);
    const auto& r = a.result;
    // The 624 s overlap at 1 Hz, less the band-limited interpolator's 14.3 s half-width at each
    // end (the units' clocks are 0.43 s apart, so unit 330 is interpolated onto unit 200's).
    QCOMPARE(r.samples, std::size_t(596));
    QVERIFY2(std::fabs(r.bias_deg - 0.228) < 0.005, qPrintable(QString::number(r.bias_deg)));
    // Independent of the engine, from PROVENANCE.txt's statistics: var(y - x) = sx^2 + sy^2 -
    // 2 rho sx sy with sx = 0.5838, sy = 0.5730 deg and rho = 0.998 as printed (so 0.9975 ..
    // 0.9985): sigma 0.0333 .. 0.0422 deg, 0.0381 at rho = 0.998.
    const QString sigma = QString::number(r.errorRms_deg);
    QVERIFY2(r.errorRms_deg > 0.0333 && r.errorRms_deg < 0.0422, qPrintable(sigma));
    // The 95 % interval holds that central value (too narrow or off-centre an interval would not).
    QVERIFY2(r.ciLow_deg < 0.0381 && 0.0381 < r.ciHigh_deg,
             qPrintable(QString("%1 .. %2").arg(r.ciLow_deg).arg(r.ciHigh_deg)));
    QVERIFY(std::fabs(r.errorRms_deg / r.sampleRms_deg - 1.0) < 1e-9);
    // The cross-correlation is best at -0.1 s: unit 200's stamps are about 0.1 s early.
    QVERIFY2(r.latency_s > -0.2 && r.latency_s < 0.0, qPrintable(QString::number(r.latency_s)));
  }

  // Taking the records over (the CLI's way, to free them once aligned) changes no number.
  void takingTheRecordsOverGivesTheSameResult() {
    auto ref = load("seapath330"), dev = load("seapath200");
    const auto kept = dsp::analyzeRecords(ref, dev).result;
    const auto taken = dsp::analyzeRecords(std::move(ref), std::move(dev)).result;
    QVERIFY(ref.value.empty() && dev.value.empty() && ref.time_s.empty());
    QCOMPARE(taken.samples, kept.samples);
    QCOMPARE(taken.errorRms_deg, kept.errorRms_deg);
    QCOMPARE(taken.bias_deg, kept.bias_deg);
    QCOMPARE(taken.psd.density, kept.psd.density);
  }

  void resultsAreStableAcrossSettings_data() {
    QTest::addColumn<int>("window");
    QTest::addColumn<double>("maxLag");
    QTest::newRow("parzen 40 s") << int(dsp::LagWindow::Parzen) << 40.0;
    QTest::newRow("bartlett 60 s") << int(dsp::LagWindow::Bartlett) << 60.0;
    QTest::newRow("tukey 30 s") << int(dsp::LagWindow::TukeyHanning) << 30.0;
  }
  void resultsAreStableAcrossSettings() {
    QFETCH(int, window);
    QFETCH(double, maxLag);
    RB_LOAD(ref, load("seapath330"));
    RB_LOAD(dev, load("seapath200"));
    const auto base = dsp::analyzeRecords(ref, dev).result;
    dsp::AnalysisOptions o;
    o.window = static_cast<dsp::LagWindow>(window);
    o.maxLag_s = maxLag;
    const auto r = dsp::analyzeRecords(ref, dev, {}, o).result;
    // Each window's G(f), summed here over its own grid, has the area of the error's mean
    // square taken directly in the time domain (sampleRms, R_e(0)): a window with a wrong
    // normalisation or a badly sampled spectrum would miss it. Tolerance: rounding of the sums.
    double area = 0.0;
    const std::size_t bins = r.psd.density.size();
    for (std::size_t k = 0; k < bins; ++k)
      area += r.psd.density[k] * r.psd.step_hz() * (k == 0 || k + 1 == bins ? 0.5 : 1.0);
    const double direct = r.sampleRms_deg * r.sampleRms_deg;
    QVERIFY2(std::fabs(area / direct - 1.0) < kAreaTolerance,
             qPrintable(QString("area %1, mean square %2").arg(area).arg(direct)));
    QVERIFY(std::fabs(r.latency_s - base.latency_s) < 0.03);
  }

  void halvesAgree() {
    // The same pair split in two halves: bias within 0.02 deg, sigma within a factor 1.5.
    RB_LOAD(ref, load("seapath330"));
    RB_LOAD(dev, load("seapath200"));
    const double mid = ref.time_s[ref.size() / 2];
    auto cut = [](const dsp::TimedSeries& s, double from, double to) {
      dsp::TimedSeries o;
      for (std::size_t i = 0; i < s.size(); ++i)
        if (s.time_s[i] >= from && s.time_s[i] < to) {
          o.time_s.push_back(s.time_s[i]);
          o.value.push_back(s.value[i]);
        }
      return o;
    };
    const auto a = dsp::analyzeRecords(cut(ref, 0, mid), cut(dev, 0, mid)).result;
    const auto b = dsp::analyzeRecords(cut(ref, mid, 1e12), cut(dev, mid, 1e12)).result;
    QVERIFY(std::fabs(a.bias_deg - b.bias_deg) < 0.02);
    QVERIFY(a.errorRms_deg / b.errorRms_deg < 1.5 && b.errorRms_deg / a.errorRms_deg < 1.5);
  }
};

QTEST_APPLESS_MAIN(TestRealData)
#include "tst_real_data.moc"
