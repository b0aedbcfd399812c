// rollbench_ui_measure: a measured run of the GUI (not a test; nothing is asserted).
//  frames  — a recording at 2 x 1 kHz (stand feedback and sensor) on the simulators, compressed
//            `speed` times, through the real recording page with its live plots and the live
//            error PSD refreshed every second, until the record holds 900 000 samples: the GUI
//            thread's longest handling of a live block, the paint times of the page, the
//            event-loop lateness of a 16 ms timer, and the live PSD's compute time.
//  make-session PATH — writes a 15-minute 1 kHz session (2 x 900 000 samples);
//  rss PATH — in a fresh process, opens it in the main window's read-only view, then
//            re-analyses it: the resident set size.
// Usage: rollbench_ui_measure frames [speed] | make-session PATH | rss PATH
#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFile>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "browser/session_view.h"
#include "dsp/memory_policy.h"
#include "main/main_window.h"
#include "session/session_import.h"
#include "ui_test_support.h"

using namespace rb;

namespace {

struct Stats {
  std::vector<double> values;
  void add(double v) { values.push_back(v); }
  double quantile(double q) {
    if (values.empty()) return 0;
    std::sort(values.begin(), values.end());
    return values[static_cast<std::size_t>(q * static_cast<double>(values.size() - 1))];
  }
  void print(const char* name) {
    std::printf("%-34s n=%6zu  median %7.2f  p99 %7.2f  p99.9 %7.2f  max %7.2f ms\n", name,
                values.size(), quantile(0.5), quantile(0.99), quantile(0.999), quantile(1.0));
  }
};

// Times every paint event of the widgets below a root (the cost of drawing a frame).
class PaintTimer : public QObject {
 public:
  Stats paints;
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (event->type() != QEvent::Paint) return false;
    auto* widget = static_cast<QWidget*>(watched);
    QElapsedTimer clock;
    clock.start();
    widget->removeEventFilter(this);
    QApplication::sendEvent(widget, event);
    widget->installEventFilter(this);
    paints.add(static_cast<double>(clock.nsecsElapsed()) / 1e6);
    return true;
  }
};

long rssKb(const char* key) {
  QFile status("/proc/self/status");
  if (!status.open(QIODevice::ReadOnly)) return -1;
  for (const QByteArray& line : status.readAll().split('\n')) {
    if (line.startsWith(key))
      return line.mid(static_cast<int>(strlen(key))).trimmed().split(' ').value(0).toLong();
  }
  return -1;
}

int measureFrames(double speed) {
  QTemporaryDir tmp;
  test::isolateSettings(tmp);
  hw::TestLifecycle test;
  ui::TestWizard wizard(test, {}, tmp.filePath("sessions"));
  wizard.resize(1360, 860);
  wizard.show();
  wizard.setErrorHandler([](const QString& t, const QString& m) {
    std::fprintf(stderr, "%s: %s\n", qPrintable(t), qPrintable(m));
  });
  test::child<QDoubleSpinBox>(wizard.setupPage(), "feedbackRate")->setValue(1000);
  if (!test::passSetup(wizard, speed, 1000)) return 1;
  if (!test::passConditions(wizard, 930, 48)) return 1;
  if (!test::passRest(wizard)) return 1;
  wizard.linearityPage()->setSkipped(true);
  wizard.next();
  ui::RecordingPage* page = wizard.recordingPage();
  PaintTimer painter;
  for (QWidget* w : page->findChildren<QWidget*>()) w->installEventFilter(&painter);
  Stats lateness, psd;
  QElapsedTimer clock;
  QTimer ticker;
  ticker.setTimerType(Qt::PreciseTimer);
  double last = 0;
  QObject::connect(&ticker, &QTimer::timeout, [&] {
    const double now = static_cast<double>(clock.nsecsElapsed()) / 1e6;
    if (last > 0) lateness.add(std::max(0.0, now - last - 16.0));
    last = now;
  });
  std::size_t samples = 0;
  page->start();
  QObject::connect(page->analyzer(), &ui::LiveAnalyzer::analysed,
                   [&](const std::shared_ptr<const ui::LiveResult>& r) {
                     psd.add(r->computeTime_ms);
                     samples = std::min(r->referenceSamples, r->deviceSamples);
                   });
  clock.start();
  ticker.start(16);
  // A plain event loop (QTest::qWaitFor would sleep 10 ms between rounds and add lateness).
  Stats replots;
  std::map<QString, Stats> byPlot;  // by the y-axis label, to find the costly one
  for (ui::PlotView* plot : page->findChildren<ui::PlotView*>()) {
    QObject::connect(plot, &QCustomPlot::afterReplot, [&replots, &byPlot, plot] {
      replots.add(plot->replotTime(false));
      byPlot[plot->yAxis->label()].add(plot->replotTime(false));
    });
  }
  QEventLoop loop;
  QTimer check;
  QObject::connect(&check, &QTimer::timeout, [&] {
    if (samples >= 900000 || page->finished()) loop.quit();
  });
  check.start(100);
  loop.exec();
  const bool filled = samples >= 900000;
  ticker.stop();
  const int analyses = page->liveAnalyses();
  const double wall_s = static_cast<double>(clock.elapsed()) / 1000.0;
  page->abort();
  if (!QTest::qWaitFor([&] { return page->finished(); }, 60000)) return 1;
  if (!filled) std::printf("the record did not reach 900 000 samples\n");
  std::printf("recording 2 x 1 kHz at %.0fx: %zu samples per stream in %.1f s wall, %d live PSDs\n",
              speed, samples, wall_s, analyses);
  std::printf("longest live-block handling on the GUI thread: %.2f ms\n",
              page->longestBlockHandling_ms());
  replots.print("replot of a live plot");
  for (auto& [label, stats] : byPlot) stats.print(qPrintable("  replot: " + label));
  painter.paints.print("paint of a recording-page widget");
  lateness.print("event-loop lateness (16 ms timer)");
  psd.print("live PSD compute (pool thread)");
  // Issue 14, target 4 (reported, never asserted): frames within 16 ms at the 99.9th percentile
  // and 33 ms at worst, the live PSD refreshed at least once a second.
  const double frameP999 = std::max(painter.paints.quantile(0.999), lateness.quantile(0.999));
  const double frameMax = std::max(painter.paints.quantile(1.0), lateness.quantile(1.0));
  const double refresh = wall_s > 0 ? analyses / wall_s : 0.0;
  std::printf(
      "target 4: frame p99.9 %.2f ms (<= 16: %s), worst %.2f ms (<= 33: %s), live PSD "
      "%.2f per s (>= 1: %s)\n",
      frameP999, frameP999 <= 16 ? "met" : "not met", frameMax, frameMax <= 33 ? "met" : "not met",
      refresh, refresh >= 1 ? "met" : "not met");
  return 0;
}

// A 15-minute 1 kHz session: a 0.07 Hz roll of 5 deg and a lagging, noisy copy.
int makeSession(const QString& path) {
  session::ImportedRecord x{{}, "stand", "synthetic"}, y{{}, "sensor", "synthetic"};
  std::uint32_t state = 7;
  for (int i = 0; i < 900000; ++i) {
    const double t = i / 1000.0;
    state = state * 1664525u + 1013904223u;
    x.series.time_s.push_back(t);
    x.series.value.push_back(5 * std::sin(2 * M_PI * 0.07 * t));
    y.series.time_s.push_back(t);
    y.series.value.push_back(0.995 * 5 * std::sin(2 * M_PI * 0.07 * (t - 0.02)) +
                             0.05 * (static_cast<double>(state >> 8) / 16777216.0 - 0.5));
  }
  session::SessionMetadata meta;
  meta.device.serial = "RSS-1";
  session::importRecords(path, meta, x, y);
  return 0;
}

// In a fresh process: the main window, then the session opened read-only, then re-analysed.
// With the GUI's malloc policy (app/gui/main.cpp).
int measureRss(const QString& path) {
  dsp::returnLargeBlocksToSystem();
  QTemporaryDir tmp;
  test::isolateSettings(tmp);
  ui::AppSettings settings;
  hw::TestLifecycle test;
  ui::MainWindow window(settings, test);
  window.show();
  QTest::qWait(300);
  const long shown = rssKb("VmRSS:");
  QSignalSpy loaded(window.sessionView(), &ui::SessionView::loaded);
  window.openSession(path);
  if (!loaded.wait(120000)) return 1;
  QTest::qWait(500);
  const long open = rssKb("VmRSS:");
  const long openPeak = rssKb("VmHWM:");
  QSignalSpy reanalysed(window.sessionView(), &ui::SessionView::reanalysed);
  window.sessionView()->reanalyse();
  if (!reanalysed.wait(600000) || !loaded.wait(120000)) return 1;
  std::printf(
      "RSS: main window %ld MB; 15-min 1 kHz session open %ld MB (peak so far %ld MB); "
      "after re-analysing it %ld MB (peak %ld MB)\n",
      shown / 1024, open / 1024, openPeak / 1024, rssKb("VmRSS:") / 1024, rssKb("VmHWM:") / 1024);
  std::printf("target 4: re-analysis peak %ld MB (<= 200: %s)\n", rssKb("VmHWM:") / 1024,
              rssKb("VmHWM:") / 1024 <= 200 ? "met" : "not met");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  const QString mode = argc > 1 ? QString::fromLocal8Bit(argv[1]) : QString();
  if (mode == "frames") return measureFrames(argc > 2 ? std::atof(argv[2]) : 10.0);
  if (mode == "make-session" && argc > 2) return makeSession(QString::fromLocal8Bit(argv[2]));
  if (mode == "rss" && argc > 2) return measureRss(QString::fromLocal8Bit(argv[2]));
  std::fprintf(stderr,
               "usage: rollbench_ui_measure frames [speed] | make-session PATH | rss PATH\n");
  return 2;
}
