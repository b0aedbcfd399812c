#pragma once
// The live error PSD during a recording. Samples arrive in immutable chunks and are only
// referenced (no copy on the GUI thread); an analysis runs on the analyzer's own pool thread
// (at a lower priority than the GUI's, so frames are never starved of the CPU) through
// QtConcurrent over a snapshot of the chunk lists, at most one at a time: a request made while
// one runs is folded into a single re-run with the newest data. With a refresh period the
// analyzer schedules itself so that results come at least that often (see refreshDelay_ms).
#include <QFutureWatcher>
#include <QObject>
#include <QThreadPool>
#include <QTimer>
#include <deque>
#include <memory>
#include <vector>

#include "dsp/record_analysis.h"

namespace rb::ui {

struct SampleChunk {
  std::vector<double> time_s;
  std::vector<double> value;
};
using ChunkPtr = std::shared_ptr<const SampleChunk>;

struct LiveResult {
  dsp::AnalysisResult error;   // of the whole record so far
  dsp::Spectrum referencePsd;  // Welch PSD of the stand's reference, for the amplitude plot
  std::size_t referenceSamples = 0, deviceSamples = 0;
  double computeTime_ms = 0.0;
};

class LiveAnalyzer : public QObject {
  Q_OBJECT
 public:
  explicit LiveAnalyzer(dsp::AnalysisOptions options, QObject* parent = nullptr);
  ~LiveAnalyzer() override;

  void appendReference(ChunkPtr chunk);
  void appendDevice(ChunkPtr chunk);
  void reset();
  // The frequency step the reference's PSD should reach (the target's), 0 for none.
  void setReferenceResolution(double step_hz) { referenceResolution_hz_ = step_hz; }
  // Starts an analysis, or remembers to run again when the running one finishes.
  void request();
  // Refreshes on its own: the first analysis as soon as there are samples enough, each next one
  // refreshDelay_ms after a result. 0 stops the refreshing (an analysis in flight still ends).
  void setRefreshPeriod(int period_ms);
  bool refreshScheduled() const { return refresh_.isActive(); }
  // An analysis was started and its result not yet handed on.
  bool busy() const { return running_; }
  int completed() const { return completed_; }
  // Blocks until the running analysis (if any) has finished; used before shutdown.
  void waitForIdle();

 signals:
  void analysed(std::shared_ptr<const rb::ui::LiveResult> result);
  void failed(const QString& message);

 private:
  void start();
  void onFinished();
  void requestFirst();

  dsp::AnalysisOptions options_;
  double referenceResolution_hz_ = 0.0;
  std::vector<ChunkPtr> reference_, device_;
  std::size_t referenceSamples_ = 0, deviceSamples_ = 0;
  QThreadPool pool_;  // one thread, below the GUI's priority
  QFutureWatcher<std::shared_ptr<const LiveResult>> watcher_;
  QTimer refresh_;
  int period_ms_ = 0;
  std::deque<double> recentCompute_ms_;  // the last few analyses
  QString lastError_;
  bool pending_ = false;
  bool running_ = false;  // until onFinished: the watcher stops running before that
  int completed_ = 0;
};

// Welch segment length of the reference's live PSD: two thirds of the record (two segments with
// 50 % overlap) until a segment spans 1 / step_hz, then that, so that the resolution grows with
// the record up to the target's and the averages grow after. step_hz 0: four segments.
std::size_t referenceSegmentLength(std::size_t samples, double rate_hz, double step_hz);

// The wait after a result before the next analysis starts, so that the next result comes within
// period_ms of this one: the period less 1.25 times the compute time to expect (the record, and
// so the work, grows between them); 0 once that is the period or longer (back to back).
int refreshDelay_ms(int period_ms, double expectedCompute_ms);
// The compute time to expect: the longest of the recent ones (a loaded machine's slow one
// recurs), 0 for none.
double expectedCompute_ms(const std::deque<double>& recentCompute_ms);

// Joins chunks into one series (exported for tests and the results page).
dsp::TimedSeries joinChunks(const std::vector<ChunkPtr>& chunks);

}  // namespace rb::ui

Q_DECLARE_METATYPE(std::shared_ptr<const rb::ui::LiveResult>)
