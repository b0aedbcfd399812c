// The plot widgets: coalesced redraws, export in three formats, the live analysis (same numbers
// as the core on the same data), and the Qt Charts linearity chart built from the JSON contract.
#include <QJsonArray>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QToolBar>
#include <QtTest>
#include <cmath>

#include "dsp/record_analysis.h"
#include "plots/linearity_chart.h"
#include "plots/live_analyzer.h"
#include "plots/plot_tools.h"
#include "plots/replot_throttle.h"
#include "plots/spectrum_plot.h"
#include "plots/strip_chart.h"
#include "plots/transfer_view.h"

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
  void liveRefreshDelayLeavesRoomForTheCompute();
  void liveAnalysisRefreshesItself();
  void liveReferenceResolutionGrowsWithTheRecord();
  void linearityChartFromJson();
  void cursorSnapsToTheTraces();
  void markersGiveTheirDifferences();
  void peakLabelsFindTheLargestPeaks();
  void plottedDataExportsAsCsv();
  void toolbarSwitchesTheTools();
  void stripChartScrollsBackAfterTheRun();
  void transferViewShowsTheCoherentBand();
};

namespace {

// Three Gaussian peaks (at 0.1, 0.25 and 0.4, heights 3, 5 and 1) on a small floor, 0 .. 0.5.
ui::PlotView* peakedPlot(ui::PlotView& plot) {
  std::vector<double> x, y;
  for (int i = 0; i <= 500; ++i) {
    const double f = i * 0.001;
    const auto bump = [f](double at, double h) {
      return h * std::exp(-std::pow((f - at) / 0.01, 2));
    };
    x.push_back(f);
    y.push_back(0.01 + bump(0.1, 3) + bump(0.25, 5) + bump(0.4, 1));
  }
  plot.setLabels("frequency, Hz", "amplitude, °");
  const int g = plot.addLine("amplitude", Qt::blue);
  plot.setLineData(g, x, y);
  plot.fitToData();
  return &plot;
}

}  // namespace

void TestPlots::cursorSnapsToTheTraces() {
  ui::PlotView plot;
  const int a = plot.addLine("a", Qt::red), b = plot.addLine("b", Qt::blue);
  plot.setLineData(a, std::vector<double>{0, 1, 2, 3}, std::vector<double>{10, 11, 12, 13});
  plot.setLineData(b, std::vector<double>{0, 1.5, 3}, std::vector<double>{-1, -2, -3});
  plot.fitToData();
  QCOMPARE(plot.nearestSample(0, 1.4)->x(), 1.0);
  QCOMPARE(plot.nearestSample(0, 1.6)->y(), 12.0);
  QCOMPARE(plot.nearestSample(1, 1.4)->y(), -2.0);
  QVERIFY(!plot.nearestSample(2, 1.0));
  const QString text = plot.readoutAt(2.0);
  QVERIFY2(text.contains("a = 12") && text.contains("b = -2"), qPrintable(text));
}

void TestPlots::markersGiveTheirDifferences() {
  ui::PlotView plot;
  peakedPlot(plot);
  auto* tools = new ui::PlotTools(&plot);
  tools->setMarkersOn(true);
  tools->placeMarker(0.1004);  // snaps to the sample at 0.100
  tools->placeMarker(0.2502);
  const auto m = tools->markers();
  QCOMPARE(m.size(), std::size_t(2));
  QVERIFY(std::abs(m[0].x() - 0.1) < 1e-12 && std::abs(m[1].x() - 0.25) < 1e-12);
  const QString text = tools->markerText();
  QVERIFY2(text.contains("Δx = 0.15") && text.contains("1/Δx = 6.6667"), qPrintable(text));
  tools->placeMarker(0.4);  // a third click moves A
  QVERIFY(std::abs(tools->markers()[0].x() - 0.4) < 1e-12);
  tools->setMarkersOn(false);
  QVERIFY(tools->markers().empty());
}

void TestPlots::peakLabelsFindTheLargestPeaks() {
  ui::PlotView plot;
  peakedPlot(plot);
  auto* tools = new ui::PlotTools(&plot);
  tools->setPeakLabels(true);
  const auto peaks = tools->peaks();
  QCOMPARE(peaks.size(), std::size_t(3));
  QVERIFY(std::abs(peaks[0].x() - 0.25) < 1e-9 && std::abs(peaks[1].x() - 0.1) < 1e-9 &&
          std::abs(peaks[2].x() - 0.4) < 1e-9);
  plot.xAxis->setRange(0, 0.2);  // in view only the one at 0.1
  plot.replot();
  QCOMPARE(tools->peaks().size(), std::size_t(1));
  QVERIFY(std::abs(tools->peaks()[0].x() - 0.1) < 1e-9);
}

void TestPlots::plottedDataExportsAsCsv() {
  ui::PlotView plot;
  const int a = plot.addLine("error, e", Qt::red);
  plot.setLineData(a, std::vector<double>{0, 0.5}, std::vector<double>{1.25, -3e-7});
  plot.setLabels("time, s", "angle, °");
  ui::PlotTools tools(&plot);
  QTemporaryDir dir;
  const QString path = dir.filePath("plot.csv");
  QVERIFY(tools.exportCsv(path));
  QFile file(path);
  QVERIFY(file.open(QIODevice::ReadOnly));
  const QStringList lines = QString::fromUtf8(file.readAll()).split('\n', Qt::SkipEmptyParts);
  QCOMPARE(lines, (QStringList{"# x: time, s; y: angle, °", "series,x,y", "\"error, e\",0,1.25",
                               "\"error, e\",0.5,-3e-07"}));
  QVERIFY(!tools.exportCsv(dir.filePath("missing/folder/plot.csv")));
}

void TestPlots::toolbarSwitchesTheTools() {
  auto* plot = new ui::PlotView;
  std::unique_ptr<QWidget> framed(ui::withToolbar(plot));
  ui::PlotTools* tools = ui::toolsOf(plot);
  QVERIFY(tools);
  auto* bar = framed->findChild<QToolBar*>("plotToolbar");
  QVERIFY(bar);
  bar->findChild<QAction*>("boxZoom")->trigger();
  QCOMPARE(plot->selectionRectMode(), QCP::srmZoom);
  bar->findChild<QAction*>("pan")->trigger();
  QCOMPARE(plot->selectionRectMode(), QCP::srmNone);
  bar->findChild<QAction*>("markers")->trigger();
  QVERIFY(tools->markersOn());
  bar->findChild<QAction*>("peaks")->trigger();
  QVERIFY(tools->peakLabels());
}

void TestPlots::stripChartScrollsBackAfterTheRun() {
  ui::StripChart chart;
  chart.setWindow(30);
  const int c = chart.addChannel("x", Qt::blue);
  std::vector<double> t, v;
  for (int i = 0; i < 3000; ++i) t.push_back(i * 0.1), v.push_back(std::sin(i * 0.01));
  chart.append(c, t, v);
  QVERIFY(std::abs(chart.xAxis->range().lower - 269.9) < 1e-6);  // following: the last 30 s
  chart.browseWholeRecord();
  QVERIFY(!chart.following());
  QCOMPARE(chart.xAxis->range().lower, 0.0);  // the whole 300 s, from the start
  QVERIFY(std::abs(chart.xAxis->range().upper - 299.9) < 1e-6);
  QVERIFY(chart.interactions().testFlag(QCP::iRangeDrag));
  chart.clearChannels();
  QVERIFY(chart.following());
}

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

// The next analysis starts early enough for its result to come within a period of the last one:
// the period less 1.25 times the longest recent compute time, never negative (back to back).
void TestPlots::liveRefreshDelayLeavesRoomForTheCompute() {
  QCOMPARE(ui::refreshDelay_ms(1000, 0), 1000);
  QCOMPARE(ui::refreshDelay_ms(1000, 100), 875);
  QCOMPARE(ui::refreshDelay_ms(1000, 600), 250);
  QCOMPARE(ui::refreshDelay_ms(1000, 800), 0);   // 1000 ms to expect: start at once
  QCOMPARE(ui::refreshDelay_ms(1000, 5000), 0);  // slower than the period: back to back
  QCOMPARE(ui::refreshDelay_ms(1000, -1), 1000);
  QCOMPARE(ui::expectedCompute_ms({}), 0.0);
  QCOMPARE(ui::expectedCompute_ms({120, 430, 140, 150}), 430.0);  // a slow one recurs
}

// With a refresh period, no request is needed: the first analysis starts with the chunk that
// brings samples enough, each result schedules the next, and period 0 stops the refreshing.
void TestPlots::liveAnalysisRefreshesItself() {
  const auto [x, y] = rollPair(4000);
  ui::LiveAnalyzer analyzer({});
  QSignalSpy spy(&analyzer, &ui::LiveAnalyzer::analysed);
  analyzer.setRefreshPeriod(1);
  analyzer.appendReference(chunkOf(x, 0, 100));
  analyzer.appendDevice(chunkOf(y, 0, 100));
  QVERIFY(!analyzer.busy());  // 100 samples: too few for an estimate, nothing started
  QVERIFY(!analyzer.refreshScheduled());
  analyzer.appendReference(chunkOf(x, 100, x.size()));
  QVERIFY(!analyzer.busy());  // the sensor's stream is still short
  analyzer.appendDevice(chunkOf(y, 100, y.size()));
  QVERIFY(analyzer.busy());                           // started by the chunk, no request()
  QTRY_VERIFY_WITH_TIMEOUT(spy.count() >= 3, 60000);  // each result started the next
  analyzer.setRefreshPeriod(0);
  QVERIFY(!analyzer.refreshScheduled());
  QTRY_VERIFY_WITH_TIMEOUT(!analyzer.busy(), 60000);
  const int count = analyzer.completed();
  QTest::qWait(100);
  QVERIFY(!analyzer.busy());
  QVERIFY(!analyzer.refreshScheduled());
  QCOMPARE(analyzer.completed(), count);  // stopped: nothing more was started
  // The last result is of the whole record.
  const auto last = spy.last().at(0).value<std::shared_ptr<const ui::LiveResult>>();
  QCOMPARE(last->referenceSamples, x.size());
  QCOMPARE(last->deviceSamples, y.size());
}

// The live "reproduced" spectrum: its resolution follows the record (two thirds of it per
// segment) until it reaches the target's step, then stays there while the averages grow.
void TestPlots::liveReferenceResolutionGrowsWithTheRecord() {
  const double fs = 100, target = 0.005;  // 200 s segments at the target's resolution
  const auto resolution = [&](double seconds) {
    const auto n = static_cast<std::size_t>(seconds * fs);
    return fs / static_cast<double>(ui::referenceSegmentLength(n, fs, target));
  };
  QVERIFY(std::abs(resolution(60) - 1.0 / 40) < 1e-9);  // 40 s segments
  QVERIFY(std::abs(resolution(200) - 1.0 / 133.33) < 1e-4);
  QCOMPARE(resolution(300), target);          // reached: 200 s segments
  QCOMPARE(resolution(900), target);          // then more averages, not finer bins
  QVERIFY(resolution(120) < resolution(60));  // finer as the record grows
  QCOMPARE(ui::referenceSegmentLength(5, fs, target), std::size_t(5));  // never past the record
  // Without a target: four segments, as before.
  QCOMPARE(ui::referenceSegmentLength(9000, fs, 0), std::size_t(3600));
}

// A 2 s latency: phase -360 f tau degrees, wrapping every 0.5 Hz; coherent up to 1 Hz.
void TestPlots::transferViewShowsTheCoherentBand() {
  dsp::TransferEstimate t;
  for (int i = 0; i <= 500; ++i) {
    const double f = i * 0.01, degrees = -360.0 * f * 2.0;
    t.frequency_hz.push_back(f);
    t.gain.push_back(0.99);
    t.phase_rad.push_back(std::remainder(degrees, 360.0) * M_PI / 180.0);
    // Coherent up to 1 Hz, and by chance at every 50th bin above (a few-segment estimate).
    t.coherence.push_back(f <= 1.0 ? 0.95 : i % 50 == 0 ? 0.9 : 0.1);
  }
  ui::TransferView view;
  view.setTransfer(t);
  const auto gain = view.gainPlot()->graph(0)->data();
  const auto coherence = view.gainPlot()->graph(1)->data();
  const auto phase = view.phasePlot()->graph(0)->data();
  QCOMPARE(gain->size(), 100);       // 0.01 .. 1.00 Hz: coherent, f > 0
  QCOMPARE(coherence->size(), 200);  // up to twice the last coherent bin
  QCOMPARE((gain->constEnd() - 1)->key, 1.0);
  // Unwrapped: the phase falls on one line, -720 deg at 1 Hz.
  for (auto it = phase->constBegin(); it != phase->constEnd(); ++it)
    QVERIFY2(std::abs(it->value + 720.0 * it->key) < 1e-6,
             qPrintable(QString("%1 Hz: %2").arg(it->key).arg(it->value)));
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
