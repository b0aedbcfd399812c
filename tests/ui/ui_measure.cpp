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
#include <execinfo.h>
#include <pthread.h>
#include <signal.h>
#include <time.h>

#include <unistd.h>

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFile>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <map>
#include <thread>

#include "browser/session_view.h"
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

// Finds the GUI thread's stalls: every event delivered on it is timed (the outermost delivery
// is what delays the next frame); a delivery over kSlow_ms is kept with its receiver, event type,
// when it began in the recording and the thread's CPU time in it (CPU well below wall: the
// thread waited or was not scheduled). A watchdog samples the GUI thread's stack once a
// delivery has lasted kSample_ms, so that the stall's code shows, not only its event.
constexpr double kSlow_ms = 20.0;
constexpr double kSample_ms = 25.0;

struct SlowDelivery {
  double wall_ms, cpu_ms, at_s;
  QString receiver;
  int eventType;
  QStringList stack;
};

// The calling thread's time waiting on the run queue (runnable, no core free), from the kernel.
double threadRunQueueWait_ms() {
  QFile stat(QString("/proc/thread-self/schedstat"));
  if (!stat.open(QIODevice::ReadOnly)) return 0;
  const QList<QByteArray> fields = stat.readAll().split(' ');
  return fields.size() > 1 ? fields[1].toDouble() / 1e6 : 0;
}

double threadCpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) / 1e6;
}

// The sampled stacks (written by the signal handler on the GUI thread itself): of a slow
// delivery, or of a wait between two 16 ms ticks outside any delivery (g_sampleTick).
void* g_frames[48];
std::atomic<int> g_frameCount{0};
void* g_tickFrames[48];
std::atomic<int> g_tickFrameCount{0};
std::atomic<bool> g_sampleTick{false};

void sampleStack(int) {
  if (g_sampleTick.load())
    g_tickFrameCount.store(backtrace(g_tickFrames, 48));
  else
    g_frameCount.store(backtrace(g_frames, 48));
}

QStringList symbolized(void* const* frames, int n) {
  QStringList out;
  if (n <= 0) return out;
  char** names = backtrace_symbols(frames, n);
  for (int i = 2; i < n; ++i) out << QString::fromLocal8Bit(names[i]);
  free(names);
  return out;
}

class TimingApp : public QApplication {
 public:
  TimingApp(int& argc, char** argv) : QApplication(argc, argv) {
    gui_ = pthread_self();
    void* warm[2];
    backtrace(warm, 2);  // loads libgcc outside the signal handler
    struct sigaction action {};
    action.sa_handler = sampleStack;
    action.sa_flags = SA_RESTART;  // the sampled thread's system calls go on
    sigaction(SIGUSR2, &action, nullptr);
  }
  ~TimingApp() override { stopWatchdog(); }

  // Starts timing deliveries (t = 0 for `at_s`) and the stack sampler.
  void startTiming() {
    clock_.start();
    timing_ = true;
    watchdog_ = std::thread([this] { watch(); });
  }
  void stopWatchdog() {
    timing_ = false;
    if (watchdog_.joinable()) watchdog_.join();
  }

  bool notify(QObject* receiver, QEvent* event) override {
    if (!timing_ || depth_ > 0 || QThread::currentThread() != thread())
      return QApplication::notify(receiver, event);
    const qint64 begin = clock_.nsecsElapsed();
    const double cpu = threadCpu_ms();
    g_frameCount.store(0);
    deliveryStart_ns_.store(begin);
    ++depth_;
    const bool done = QApplication::notify(receiver, event);
    --depth_;
    deliveryStart_ns_.store(-1);
    const double wall = static_cast<double>(clock_.nsecsElapsed() - begin) / 1e6;
    if (wall > kSlow_ms) {
      SlowDelivery d{
          wall,
          threadCpu_ms() - cpu,
          static_cast<double>(begin) / 1e9,
          QString("%1 \"%2\"").arg(receiver->metaObject()->className(), receiver->objectName()),
          static_cast<int>(event->type()),
          {}};
      d.stack = symbolized(g_frames, g_frameCount.load());
      slow_.push_back(std::move(d));
    }
    return done;
  }

  // A 16 ms tick came; the stack sampled since the previous one, if the wait was long.
  QStringList tick() {
    lastTick_ns_.store(clock_.nsecsElapsed());
    const int n = g_tickFrameCount.exchange(0);
    return symbolized(g_tickFrames, n);
  }

  void printSlowest(std::size_t count) {
    std::sort(slow_.begin(), slow_.end(),
              [](const SlowDelivery& a, const SlowDelivery& b) { return a.wall_ms > b.wall_ms; });
    std::printf("GUI-thread deliveries over %.0f ms: %zu; the slowest %zu:\n", kSlow_ms,
                slow_.size(), std::min(count, slow_.size()));
    for (std::size_t i = 0; i < std::min(count, slow_.size()); ++i) {
      const SlowDelivery& d = slow_[i];
      std::printf("  %7.2f ms (cpu %6.2f) at %6.2f s: event %d to %s\n", d.wall_ms, d.cpu_ms,
                  d.at_s, d.eventType, qPrintable(d.receiver));
      if (std::getenv("RB_MEASURE_STACKS"))
        for (const QString& f : d.stack) std::printf("      %s\n", qPrintable(f));
    }
  }

 private:
  // Samples the GUI thread's stack once per delivery that passes kSample_ms, and once per wait
  // for a 16 ms tick that passes kTickSample_ms outside any delivery.
  void watch() {
    qint64 sampled = -1, sampledTick = -1;
    while (timing_) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      const double now = static_cast<double>(clock_.nsecsElapsed());
      const qint64 start = deliveryStart_ns_.load(), tick = lastTick_ns_.load();
      if (start >= 0 && start != sampled &&
          (now - static_cast<double>(start)) / 1e6 >= kSample_ms) {
        sampled = start;
        g_sampleTick.store(false);
        pthread_kill(gui_, SIGUSR2);
      } else if (start < 0 && tick > 0 && tick != sampledTick &&
                 (now - static_cast<double>(tick)) / 1e6 >= kTickSample_ms) {
        sampledTick = tick;
        g_sampleTick.store(true);
        pthread_kill(gui_, SIGUSR2);
      }
    }
  }
  static constexpr double kTickSample_ms = 45.0;
  std::atomic<qint64> lastTick_ns_{-1};

  QElapsedTimer clock_;
  std::atomic<bool> timing_{false};
  std::atomic<qint64> deliveryStart_ns_{-1};
  int depth_ = 0;
  pthread_t gui_{};
  std::thread watchdog_;
  std::vector<SlowDelivery> slow_;
};

// CPU seconds of each of this process's threads (by id, with its name), from /proc.
struct ThreadCpu {
  QString name;
  double cpu_s = 0;
};
std::map<int, ThreadCpu> threadCpu() {
  std::map<int, ThreadCpu> out;
  const double tick = static_cast<double>(sysconf(_SC_CLK_TCK));
  for (const QString& tid : QDir("/proc/self/task").entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
    QFile stat("/proc/self/task/" + tid + "/stat"), comm("/proc/self/task/" + tid + "/comm");
    if (!stat.open(QIODevice::ReadOnly) || !comm.open(QIODevice::ReadOnly)) continue;
    const QByteArray text = stat.readAll();
    // The fields after the name in parentheses: state is the 3rd, utime and stime the 14th, 15th.
    const QList<QByteArray> f = text.mid(text.lastIndexOf(')') + 2).split(' ');
    if (f.size() < 13) continue;
    out[tid.toInt()] = {QString::fromLocal8Bit(comm.readAll()).trimmed(),
                        (f[11].toDouble() + f[12].toDouble()) / tick};
  }
  return out;
}

// Where the process's CPU went during the recording, busiest threads first.
void printThreadCpu(const std::map<int, ThreadCpu>& before, const std::map<int, ThreadCpu>& after,
                    double wall_s) {
  std::vector<std::pair<double, QString>> used;
  double total = 0;
  for (const auto& [tid, now] : after) {
    const auto was = before.find(tid);
    const double cpu = now.cpu_s - (was != before.end() ? was->second.cpu_s : 0.0);
    total += cpu;
    used.emplace_back(cpu, QString("%1 (%2)").arg(now.name).arg(tid));
  }
  std::sort(used.rbegin(), used.rend());
  std::printf("process CPU while recording: %.1f s in %.1f s wall (%.0f %% of a core); busiest:\n",
              total, wall_s, 100 * total / wall_s);
  for (std::size_t i = 0; i < std::min<std::size_t>(6, used.size()); ++i)
    std::printf("  %6.1f s  %s\n", used[i].first, qPrintable(used[i].second));
}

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
  double last = 0, lastWait = 0, lastCpu = 0;
  // The late ticks (over 33 ms): when, and how much of the wait the GUI thread spent runnable
  // on the run queue (no core free) or running, the rest it was blocked or idle.
  struct LateTick {
    double late_ms, at_s, queued_ms, cpu_ms;
    QStringList stack;  // sampled while waiting, outside any delivery
  };
  std::vector<LateTick> lateTicks;
  QObject::connect(&ticker, &QTimer::timeout, [&] {
    QStringList stack = static_cast<TimingApp*>(qApp)->tick();
    const double now = static_cast<double>(clock.nsecsElapsed()) / 1e6;
    const double wait = threadRunQueueWait_ms(), cpu = threadCpu_ms();
    const double late = std::max(0.0, now - last - 16.0);
    if (last > 0) lateness.add(late);
    if (last > 0 && late > 33.0)
      lateTicks.push_back({late, now / 1000.0, wait - lastWait, cpu - lastCpu, std::move(stack)});
    last = now;
    lastWait = wait;
    lastCpu = cpu;
  });
  std::size_t samples = 0;
  Stats refreshGaps;  // wall time between two live PSD results
  double lastResult_ms = -1, firstResult_ms = -1;
  QElapsedTimer starting;
  starting.start();
  page->start();
  const double start_ms = static_cast<double>(starting.nsecsElapsed()) / 1e6;
  QObject::connect(page->analyzer(), &ui::LiveAnalyzer::analysed,
                   [&](const std::shared_ptr<const ui::LiveResult>& r) {
                     const double now = static_cast<double>(clock.nsecsElapsed()) / 1e6;
                     if (lastResult_ms >= 0)
                       refreshGaps.add(now - lastResult_ms);
                     else
                       firstResult_ms = now;
                     lastResult_ms = now;
                     psd.add(r->computeTime_ms);
                     samples = std::min(r->referenceSamples, r->deviceSamples);
                   });
  const auto cpuAtStart = threadCpu();
  clock.start();
  static_cast<TimingApp*>(qApp)->startTiming();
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
  static_cast<TimingApp*>(qApp)->stopWatchdog();
  const int analyses = page->liveAnalyses();
  const double wall_s = static_cast<double>(clock.elapsed()) / 1000.0;
  const auto cpuAtEnd = threadCpu();
  page->abort();
  if (!QTest::qWaitFor([&] { return page->finished(); }, 60000)) return 1;
  if (!filled) std::printf("the record did not reach 900 000 samples\n");
  std::printf("recording 2 x 1 kHz at %.0fx: %zu samples per stream in %.1f s wall, %d live PSDs\n",
              speed, samples, wall_s, analyses);
  std::printf("page start (outside the event loop): %.2f ms\n", start_ms);
  std::printf("longest live-block handling on the GUI thread: %.2f ms\n",
              page->longestBlockHandling_ms());
  replots.print("replot of a live plot");
  for (auto& [label, stats] : byPlot) stats.print(qPrintable("  replot: " + label));
  painter.paints.print("paint of a recording-page widget");
  lateness.print("event-loop lateness (16 ms timer)");
  psd.print("live PSD compute (pool thread)");
  refreshGaps.print("wall time between live PSDs");
  std::printf("first live PSD %.0f ms after the recording started\n", firstResult_ms);
  static_cast<TimingApp*>(qApp)->printSlowest(10);
  printThreadCpu(cpuAtStart, cpuAtEnd, wall_s);
  std::sort(lateTicks.begin(), lateTicks.end(),
            [](const LateTick& a, const LateTick& b) { return a.late_ms > b.late_ms; });
  std::printf("16 ms ticks over 33 ms late: %zu; the latest 10:\n", lateTicks.size());
  for (std::size_t i = 0; i < std::min<std::size_t>(10, lateTicks.size()); ++i) {
    std::printf("  %7.2f ms late at %6.2f s: GUI thread queued %6.2f ms, running %6.2f ms\n",
                lateTicks[i].late_ms, lateTicks[i].at_s, lateTicks[i].queued_ms,
                lateTicks[i].cpu_ms);
    if (std::getenv("RB_MEASURE_STACKS"))
      for (const QString& f : lateTicks[i].stack) std::printf("      %s\n", qPrintable(f));
  }
  // Issue 14, target 4 (reported, never asserted): frames within 16 ms at the 99.9th percentile
  // and 33 ms at worst, the live PSD refreshed at least once a second.
  const double frameP999 = std::max(painter.paints.quantile(0.999), lateness.quantile(0.999));
  const double frameMax = std::max(painter.paints.quantile(1.0), lateness.quantile(1.0));
  const double refresh = wall_s > 0 ? analyses / wall_s : 0.0;
  // At least once a second: on average, and no wait between two results over 1 s either.
  const double longestGap_ms = refreshGaps.quantile(1.0);
  std::printf(
      "target 4: frame p99.9 %.2f ms (<= 16: %s), worst %.2f ms (<= 33: %s), live PSD "
      "%.2f per s, longest wait %.0f ms (>= 1 per s, every wait <= 1 s: %s)\n",
      frameP999, frameP999 <= 16 ? "met" : "not met", frameMax, frameMax <= 33 ? "met" : "not met",
      refresh, longestGap_ms, refresh >= 1 && longestGap_ms <= 1000 ? "met" : "not met");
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
int measureRss(const QString& path) {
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
  TimingApp app(argc, argv);
  const QString mode = argc > 1 ? QString::fromLocal8Bit(argv[1]) : QString();
  if (mode == "frames") return measureFrames(argc > 2 ? std::atof(argv[2]) : 10.0);
  if (mode == "make-session" && argc > 2) return makeSession(QString::fromLocal8Bit(argv[2]));
  if (mode == "rss" && argc > 2) return measureRss(QString::fromLocal8Bit(argv[2]));
  std::fprintf(stderr,
               "usage: rollbench_ui_measure frames [speed] | make-session PATH | rss PATH\n");
  return 2;
}
