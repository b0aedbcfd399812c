// The plot widgets: coalesced redraws, export in three formats, the live analysis (same numbers
// as the core on the same data), and the Qt Charts linearity chart built from the JSON contract.
#include <QJsonArray>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "dsp/record_analysis.h"
#include "plots/linearity_chart.h"
#include "plots/live_analyzer.h"
#include "plots/replot_throttle.h"
#include "plots/spectrum_plot.h"

using namespace rb;

namespace {

// A 0.1 Hz roll with a lagging, noisy copy: x and y at 20 Hz for n samples.
std::pair<dsp::TimedSeries, dsp::TimedSeries> rollPair(std::size_t n) {
  dsp::TimedSeries x, y;
  std::uint32_t state = 12345;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / 20.0;
    state = state * 1664525u + 1013904223u;
    const double noise = (static_cast<double>(state >> 8) / 16777216.0 - 0.5) * 0.1;
    x.time_s.push_back(t);
    x.value.push_back(5.0 * std::sin(2 * M_PI * 0.1 * t));
    y.time_s.push_back(t);
    y.value.push_back(0.99 * 5.0 * std::sin(2 * M_PI * 0.1 * (t - 0.05)) + noise);
  }
  return {x, y};
}

ui::ChunkPtr chunkOf(const dsp::TimedSeries& s, std::size_t from, std::size_t to) {
  auto c = std::make_shared<ui::SampleChunk>();
  c->time_s.assign(s.time_s.begin() + static_cast<std::ptrdiff_t>(from),
                   s.time_s.begin() + static_cast<std::ptrdiff_t>(to));
  c->value.assign(s.value.begin() + static_cast<std::ptrdiff_t>(from),
                  s.value.begin() + static_cast<std::ptrdiff_t>(to));
  return c;
}

}  // namespace

class TestPlots : public QObject {
  Q_OBJECT
 private slots:
  void throttleFoldsABurstIntoOneRedraw();
  void exportWritesEachFormat_data();
  void exportWritesEachFormat();
  void decimationKeepsThePeaks_data();
  void decimationKeepsThePeaks();
  void liveAnalysisEqualsTheCore();
  void liveAnalysisFoldsRequestsWhileBusy();
  void linearityChartFromJson();
};

void TestPlots::throttleFoldsABurstIntoOneRedraw() {
  int redraws = 0;
  ui::ReplotThrottle throttle([&] { ++redraws; }, 25.0);
  for (int i = 0; i < 1000; ++i) throttle.request();
  QCOMPARE(redraws, 0);  // nothing is drawn synchronously
  QTRY_COMPARE(redraws, 1);
  QTest::qWait(100);
  QCOMPARE(redraws, 1);  // and nothing more without a new request
}

void TestPlots::exportWritesEachFormat_data() {
  QTest::addColumn<QString>("suffix");
  QTest::addColumn<QByteArray>("magic");
  QTest::newRow("png") << "png" << QByteArray("\x89PNG");
  QTest::newRow("svg") << "svg" << QByteArray("<?xml");
  QTest::newRow("pdf") << "pdf" << QByteArray("%PDF");
}

void TestPlots::exportWritesEachFormat() {
  QFETCH(QString, suffix);
  QFETCH(QByteArray, magic);
  QTemporaryDir dir;
  ui::SpectrumPlot plot;
  plot.setLogY(true);
  const std::vector<double> f{0.0, 0.1, 0.2, 0.3}, g{1.0, 2.0, 0.5, 0.1};
  plot.setCurve("psd", Qt::red, f, g);
  plot.fitToData();
  const QString path = dir.filePath("plot." + suffix);
  QVERIFY(plot.exportTo(path, 640, 400));
  QFile file(path);
  QVERIFY(file.open(QIODevice::ReadOnly));
  QCOMPARE(file.read(magic.size()), magic);
  // the zero-frequency bin is left out on the log axis
  QCOMPARE(plot.graph(0)->dataCount(), 3);
}

void TestPlots::decimationKeepsThePeaks_data() {
  QTest::addColumn<bool>("logFrequency");
  QTest::newRow("linear frequency") << false;
  QTest::newRow("log frequency") << true;
}

void TestPlots::decimationKeepsThePeaks() {
  QFETCH(bool, logFrequency);
  // 10^5 bins of a flat density with one narrow peak of 10^4 at bin 61 234.
  std::vector<double> f(100000), g(100000, 1.0);
  for (std::size_t i = 0; i < f.size(); ++i) f[i] = 0.001 * static_cast<double>(i + 1);
  g[61234] = 1e4;
  const auto points = ui::peakDecimate(f, g, 3000, logFrequency);
  QVERIFY(points.value.size() <= 3000);
  // on a log axis the first decades hold fewer bins than pixels, so fewer points remain
  QVERIFY(points.value.size() >= (logFrequency ? 1500u : 2900u));
  const auto peak = std::max_element(points.value.begin(), points.value.end());
  QCOMPARE(*peak, 1e4);
  QCOMPARE(points.frequency_hz[peak - points.value.begin()], f[61234]);
  QVERIFY(std::adjacent_find(points.frequency_hz.begin(), points.frequency_hz.end(),
                             std::greater_equal<>()) == points.frequency_hz.end());
}

void TestPlots::liveAnalysisEqualsTheCore() {
  const auto [x, y] = rollPair(6000);
  ui::LiveAnalyzer analyzer({});
  for (std::size_t i = 0; i < x.size(); i += 500) {
    analyzer.appendReference(chunkOf(x, i, std::min(x.size(), i + 500)));
    analyzer.appendDevice(chunkOf(y, i, std::min(y.size(), i + 500)));
  }
  QSignalSpy spy(&analyzer, &ui::LiveAnalyzer::analysed);
  analyzer.request();
  QVERIFY(spy.wait(20000));
  const auto live = spy.at(0).at(0).value<std::shared_ptr<const ui::LiveResult>>();
  const auto core = dsp::analyzeRecords(x, y);
  // The same code on the same doubles: identical to the last bit.
  QCOMPARE(live->error.errorRms_deg, core.result.errorRms_deg);
  QCOMPARE(live->error.psd.density, core.result.psd.density);
  QCOMPARE(live->referenceSamples, x.size());
}

void TestPlots::liveAnalysisFoldsRequestsWhileBusy() {
  const auto [x, y] = rollPair(20000);
  ui::LiveAnalyzer analyzer({});
  analyzer.appendReference(chunkOf(x, 0, x.size()));
  analyzer.appendDevice(chunkOf(y, 0, y.size()));
  QSignalSpy spy(&analyzer, &ui::LiveAnalyzer::analysed);
  analyzer.request();
  QVERIFY(analyzer.busy());
  for (int i = 0; i < 50; ++i) analyzer.request();  // folded into one re-run
  QTRY_COMPARE_WITH_TIMEOUT(spy.count(), 2, 30000);
  QTest::qWait(200);
  QCOMPARE(spy.count(), 2);
  QCOMPARE(analyzer.completed(), 2);
}

void TestPlots::linearityChartFromJson() {
  QJsonArray points;
  for (double a : {2.0, 5.0}) {
    for (double t : {3.0, 5.0, 10.0}) {
      const double k = (a == 5.0 && t == 3.0) ? 0.97 : 0.995;
      points.append(QJsonObject{{"period_s", t},
                                {"amplitude_deg", a},
                                {"gain", k},
                                {"phase_deg", -1.0},
                                {"residual_deg", 0.01},
                                {"thd", 0.001},
                                {"pass", std::abs(k - 1) <= 0.01}});
    }
  }
  ui::LinearityChart chart;
  chart.setTable({{"tolerance", 0.01},
                  {"points", points},
                  {"gain_mean", 0.99},
                  {"gain_std", 0.01},
                  {"pass", false}});
  // two amplitude lines, the two tolerance lines, and one series of failed points
  QCOMPARE(chart.seriesCount(), 5);
  chart.setTable({});
  QCOMPARE(chart.seriesCount(), 0);
}

QTEST_MAIN(TestPlots)
#include "tst_plots.moc"
