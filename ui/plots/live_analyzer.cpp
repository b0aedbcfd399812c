#include "plots/live_analyzer.h"

#include <QElapsedTimer>
#include <QtConcurrent>
#include <algorithm>
#include <cmath>
#ifdef Q_OS_LINUX
#include <sys/resource.h>
#include <unistd.h>
#endif

#include "common/user_message.h"
#include "dsp/welch.h"

namespace rb::ui {

dsp::TimedSeries joinChunks(const std::vector<ChunkPtr>& chunks) {
  dsp::TimedSeries out;
  std::size_t total = 0;
  for (const ChunkPtr& c : chunks) total += c->value.size();
  out.time_s.reserve(total);
  out.value.reserve(total);
  for (const ChunkPtr& c : chunks) {
    out.time_s.insert(out.time_s.end(), c->time_s.begin(), c->time_s.end());
    out.value.insert(out.value.end(), c->value.begin(), c->value.end());
  }
  return out;
}

std::size_t referenceSegmentLength(std::size_t samples, double rate_hz, double step_hz) {
  if (!(step_hz > 0) || !(rate_hz > 0)) return dsp::welchSegmentLength(samples, 4);
  const auto full = static_cast<std::size_t>(std::llround(rate_hz / step_hz));
  return std::max<std::size_t>(std::min<std::size_t>(8, samples), std::min(full, 2 * samples / 3));
}

int refreshDelay_ms(int period_ms, double expectedCompute_ms) {
  const double delay = period_ms - 1.25 * std::max(0.0, expectedCompute_ms);
  return delay > 0 ? static_cast<int>(delay) : 0;
}

double expectedCompute_ms(const std::deque<double>& recentCompute_ms) {
  return recentCompute_ms.empty()
             ? 0.0
             : *std::max_element(recentCompute_ms.begin(), recentCompute_ms.end());
}

namespace {

// Too short a record gives no meaningful estimate; wait for a few slow periods first.
constexpr std::size_t kMinimumSamples = 256;
// The compute times the refresh expects from (see expectedCompute_ms).
constexpr std::size_t kRecentComputes = 4;
// Nice +5: about a third of a normal thread's share of a contended core, enough for the live
// PSD (~150 ms a second at 900 k samples) and small enough to yield to every frame.
[[maybe_unused]] constexpr int kAnalysisNice = 5;

// On Linux QThread::LowPriority does nothing for a normal (SCHED_OTHER) thread, so the nice
// value of this thread alone is raised: the GUI thread, the X server and the recorder then win
// the 2 cores whenever they want them (a 16 ms frame otherwise waited behind 100+ ms of FFTs).
void lowerThisThreadsPriority() {
#ifdef Q_OS_LINUX
  static thread_local bool lowered = false;
  if (lowered) return;
  lowered = true;
  setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), kAnalysisNice);
#endif
}

std::shared_ptr<const LiveResult> analyse(std::vector<ChunkPtr> reference,
                                          std::vector<ChunkPtr> device,
                                          dsp::AnalysisOptions options, double referenceStep_hz,
                                          QString* error) {
  lowerThisThreadsPriority();
  QElapsedTimer clock;
  clock.start();
  auto out = std::make_shared<LiveResult>();
  try {
    const dsp::TimedSeries x = joinChunks(reference);
    const dsp::TimedSeries y = joinChunks(device);
    out->referenceSamples = x.size();
    out->deviceSamples = y.size();
    const dsp::RecordAnalysis analysis = dsp::analyzeRecords(x, y, {}, options);
    out->error = analysis.result;
    const auto& ref = analysis.aligned.reference;
    out->referencePsd =
        dsp::welchPsd(ref.value, ref.rate_hz,
                      referenceSegmentLength(ref.value.size(), ref.rate_hz, referenceStep_hz));
  } catch (const std::exception& e) {
    *error = userMessage(e);
    return nullptr;
  }
  out->computeTime_ms = static_cast<double>(clock.nsecsElapsed()) / 1e6;
  return out;
}

}  // namespace

LiveAnalyzer::LiveAnalyzer(dsp::AnalysisOptions options, QObject* parent)
    : QObject(parent), options_(std::move(options)) {
  pool_.setMaxThreadCount(1);
  pool_.setThreadPriority(QThread::LowPriority);  // where QThread's priorities mean something
  refresh_.setSingleShot(true);
  refresh_.setTimerType(Qt::PreciseTimer);
  connect(&refresh_, &QTimer::timeout, this, &LiveAnalyzer::request);
  connect(&watcher_, &QFutureWatcherBase::finished, this, &LiveAnalyzer::onFinished);
}

LiveAnalyzer::~LiveAnalyzer() {
  waitForIdle();
}

void LiveAnalyzer::appendReference(ChunkPtr chunk) {
  referenceSamples_ += chunk->value.size();
  reference_.push_back(std::move(chunk));
  requestFirst();
}

void LiveAnalyzer::appendDevice(ChunkPtr chunk) {
  deviceSamples_ += chunk->value.size();
  device_.push_back(std::move(chunk));
  requestFirst();
}

// Refreshing: the first analysis starts with the first samples enough for one.
void LiveAnalyzer::requestFirst() {
  if (period_ms_ > 0 && completed_ == 0 && !running_ && !refresh_.isActive()) request();
}

void LiveAnalyzer::setRefreshPeriod(int period_ms) {
  period_ms_ = std::max(0, period_ms);
  if (period_ms_ == 0) {
    refresh_.stop();
    return;
  }
  if (completed_ == 0)
    requestFirst();
  else if (!running_ && !refresh_.isActive())
    request();
}

void LiveAnalyzer::reset() {
  waitForIdle();
  reference_.clear();
  device_.clear();
  referenceSamples_ = deviceSamples_ = 0;
  pending_ = false;
  refresh_.stop();
  recentCompute_ms_.clear();
}

void LiveAnalyzer::request() {
  if (referenceSamples_ < kMinimumSamples || deviceSamples_ < kMinimumSamples) return;
  if (running_) {
    pending_ = true;
    return;
  }
  start();
}

void LiveAnalyzer::start() {
  pending_ = false;
  running_ = true;
  lastError_.clear();
  // The chunk lists are copied as pointers only; the samples themselves are shared, immutable.
  watcher_.setFuture(QtConcurrent::run(&pool_, analyse, reference_, device_, options_,
                                       referenceResolution_hz_, &lastError_));
}

void LiveAnalyzer::onFinished() {
  running_ = false;
  const auto result = watcher_.result();
  if (result) {
    ++completed_;
    recentCompute_ms_.push_back(result->computeTime_ms);
    if (recentCompute_ms_.size() > kRecentComputes) recentCompute_ms_.pop_front();
    emit analysed(result);
  } else {
    emit failed(lastError_);
  }
  if (pending_) {
    start();
  } else if (period_ms_ > 0) {
    refresh_.start(refreshDelay_ms(period_ms_, expectedCompute_ms(recentCompute_ms_)));
  }
}

void LiveAnalyzer::waitForIdle() {
  pending_ = false;
  watcher_.waitForFinished();
}

}  // namespace rb::ui
