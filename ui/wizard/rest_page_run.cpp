// The rest page's run: the stand held still, the sensor recorded into the session as a rest run;
// its Allan deviation computed on a pool thread once the run has completed, and stored.
#include <algorithm>
#include <cmath>

#include "common/background.h"
#include "common/retranslate.h"
#include "dsp/error.h"
#include "json/noise_json.h"
#include "noise/stability.h"
#include "plots/allan_plot.h"
#include "plots/strip_chart.h"
#include "program/linearity.h"
#include "recorder/test_lifecycle.h"
#include "wizard/rest_page.h"
#include "wizard/run_controller.h"

namespace rb::ui {
namespace {

// The record's sample interval: the median step of its times (device time).
double medianStep(const std::vector<double>& t) {
  std::vector<double> steps;
  for (std::size_t i = 1; i < t.size(); ++i) steps.push_back(t[i] - t[i - 1]);
  if (steps.empty()) return 0.0;
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  return steps[steps.size() / 2];
}

// The overlapping Allan deviation of the angle (frequency-like data, degrees) over octave taus,
// from when RUN went; the allan JSON shape.
QJsonObject analyseRest(const dsp::TimedSeries& device, double from_s) {
  std::vector<double> time, angle;
  for (std::size_t i = 0; i < device.size(); ++i)
    if (device.time_s[i] >= from_s) {
      time.push_back(device.time_s[i]);
      angle.push_back(device.value[i]);
    }
  const double step = medianStep(time);
  if (!(step > 0)) throw rb::Error("the rest record holds too few samples");
  noise::StabilityOptions o;
  o.tau0_s = step;
  const auto r = noise::analyzeStability(angle, o);
  return json::stabilityToJson(r, o, {"session: device stream", "roll_deg", 1.0 / step});
}

}  // namespace

RestPage::~RestPage() = default;

void RestPage::connectController() {
  connect(controller_.get(), &RunController::chunks, this,
          [this](const ChunkPtr&, const ChunkPtr& y) { live_->append(0, y->time_s, y->value); });
  connect(controller_.get(), &RunController::progressed, this,
          [this](const hw::RecorderProgress& p) { showProgress(p.runTime_s); });
  connect(controller_.get(), &RunController::finished, this, &RestPage::onFinished);
}

void RestPage::showProgress(double done_s) {
  const double total = std::max(program_.duration_s, 1e-9);
  progress_->setValue(static_cast<int>(std::clamp(done_s / total, 0.0, 1.0) * 1000));
}

void RestPage::run() {
  if (busy()) return;
  showProblem({});
  result_ = {};
  done_ = false;
  plot_->clearResult();
  showTable();
  live_->clearChannels();
  QString refused;
  const bool started = attempt(tr("Sensor at rest"), [&] {
    const auto limits = context_.program ? context_.program->limits : program::StandLimits{};
    program_ = program::makeRestProgram(duration_->value() * 60.0, limits);
    controller_->start(context_.connections, program_, session::RunKind::Rest, tr("sensor at rest"),
                       &refused);
  });
  if (!started) return;
  if (!controller_->running()) {
    showProblem(tr("The rest record cannot start: %1.").arg(refused));
    return;
  }
  running_ = true;
  run_->setEnabled(false);
  stop_->setEnabled(true);
  bindText(summary_, [] { return tr("Recording the sensor at rest…"); });
  emit completeChanged();
}

void RestPage::abort(const QString& reason) {
  if (running_) controller_->abort(reason);
}

void RestPage::stopWith(const QString& problem) {
  running_ = false;
  analysing_ = false;
  run_->setEnabled(true);
  stop_->setEnabled(false);
  if (!problem.isEmpty()) showProblem(problem);
  bindText(summary_, [] { return QString(); });
  emit completeChanged();
}

void RestPage::onFinished(const hw::RecorderResult& result) {
  if (result.outcome != hw::RunOutcome::Completed) {
    stopWith(tr("The rest record did not complete: %1").arg(result.reason));
    return;
  }
  running_ = false;
  analysing_ = true;
  stop_->setEnabled(false);
  bindText(summary_, [] { return tr("Computing the Allan deviation…"); });
  runInBackground(
      this,
      [device = joinChunks(controller_->device()), from = result.runStart_s] {
        return analyseRest(device, from);
      },
      [this](const QJsonObject& r) { onAnalysed(r); },
      [this](const QString& error) {
        stopWith(error);
        emit failed(tr("Allan deviation"), error);
      });
}

void RestPage::onAnalysed(const QJsonObject& result) {
  result_ = result;
  plot_->setResult(result_);
  showTable();
  const bool stored = attempt(tr("Sensor at rest"), [this] {
    const auto run = controller_->runId();
    if (!run) throw rb::Error("the rest run is not in the session");
    session::NewAnalysis analysis;
    analysis.runId = *run;
    analysis.kind = "noise";
    analysis.reason = tr("the sensor at rest, before stage 1");
    analysis.parameters = {{"deviation", "oadev"},
                           {"data", "frequency"},
                           {"taus", "octave"},
                           {"duration_s", program_.duration_s}};
    analysis.result = result_;
    test_.session().storeAnalysis(analysis);  // on the store's thread; a failure is a fault
  });
  running_ = false;
  analysing_ = false;
  done_ = stored;
  run_->setEnabled(true);
  bindText(summary_, [samples = result_["input"].toObject()["samples"].toInteger(),
                      rate = result_["rate_hz"].toDouble()] {
    const QLocale l;
    return tr("Allan deviation of %1 samples at %2 Hz; stored with the session.")
        .arg(l.toString(samples), l.toString(rate, 'g', 5));
  });
  emit completeChanged();
}

}  // namespace rb::ui
