// The real pair of Seapath units on R/V N.B. Palmer (NBP1406, same ship, same time): unit 330 as
// reference, unit 200 as device. PROVENANCE.txt: mean roll offset seap - s330 = +0.228 deg,
// correlation 0.998, best alignment at a -0.1 s shift.
#include <QtTest>

#include "dsp/record_analysis.h"
#include "io/csv_reader.h"

using namespace rb;

namespace {

dsp::TimedSeries load(const char* unit) {
  const std::string path = std::string(ROLLBENCH_TEST_DATA) + "/field/openrvdas_NBP1406_" + unit +
                           "/psxn23_roll_pitch_heading_heave.csv";
  io::CsvOptions o;
  o.valueColumn = "roll_deg";
  return io::readAngleRecord(path, o).series;
}

}  // namespace

class TestRealData : public QObject {
  Q_OBJECT
 private slots:
  void seapathPairGivesTheMountingOffset() {
    const auto a = dsp::analyzeRecords(load("seapath330"), load("seapath200"));
    const auto& r = a.result;
    // The 624 s overlap at 1 Hz, less the band-limited interpolator's 14.3 s half-width at each
    // end (the units' clocks are 0.43 s apart, so unit 330 is interpolated onto unit 200's).
    QCOMPARE(r.samples, std::size_t(596));
    QVERIFY2(std::fabs(r.bias_deg - 0.228) < 0.005, qPrintable(QString::number(r.bias_deg)));
    // Roll std is 0.58 deg and the correlation 0.998: the error is a few hundredths of a degree.
    QVERIFY2(r.errorRms_deg > 0.02 && r.errorRms_deg < 0.06, qPrintable(QString::number(r.errorRms_deg)));
    QVERIFY(r.ciLow_deg < r.errorRms_deg && r.errorRms_deg < r.ciHigh_deg);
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
    const auto ref = load("seapath330"), dev = load("seapath200");
    const auto base = dsp::analyzeRecords(ref, dev).result;
    dsp::AnalysisOptions o;
    o.window = static_cast<dsp::LagWindow>(window);
    o.maxLag_s = maxLag;
    const auto r = dsp::analyzeRecords(ref, dev, {}, o).result;
    QVERIFY(std::fabs(r.errorRms_deg / base.errorRms_deg - 1.0) < 1e-9);  // the area is R_e(0)
    QCOMPARE(r.bias_deg, base.bias_deg);
    QVERIFY(std::fabs(r.latency_s - base.latency_s) < 0.03);
  }

  void halvesAgree() {
    // The same pair split in two halves: bias within 0.02 deg, sigma within a factor 1.5.
    auto ref = load("seapath330");
    auto dev = load("seapath200");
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
