// The linearity page's runs: one harmonic program per grid point, recorded into the session,
// fitted when it ends; the table and the chart fill point by point.
#include <QJsonDocument>

#include "common/background.h"
#include "common/retranslate.h"
#include "json/linearity_json.h"
#include "recorder/test_lifecycle.h"
#include "wizard/linearity_page.h"
#include "wizard/run_controller.h"

namespace rb::ui {

LinearityPage::~LinearityPage() = default;

void LinearityPage::connectController() {
  connect(controller_.get(), &RunController::chunks, this,
          [this](const ChunkPtr& x, const ChunkPtr& y) {
            live_->append(0, x->time_s, x->value);
            live_->append(1, y->time_s, y->value);
          });
  connect(controller_.get(), &RunController::finished, this, &LinearityPage::onPointFinished);
}

void LinearityPage::abort(const QString& reason) {
  if (!running_) return;
  stopRequested_ = true;
  controller_->abort(reason);
}

void LinearityPage::stopGrid(const QString& problem) {
  if (!problem.isEmpty()) showProblem(problem);
  pending_.clear();
  running_ = false;
  run_->setEnabled(true);
  stop_->setEnabled(false);
  showProgress();
  emit completeChanged();
}

void LinearityPage::runNext() {
  if (pending_.empty()) {
    finish();
    return;
  }
  const GridPoint point = pending_.front();
  const QString name =
      tr("linearity T = %1 s, A = %2°").arg(point.period_s).arg(point.amplitude_deg);
  bindText(summary_, [point] {
    const QLocale l;
    return tr("Running %1…")
        .arg(tr("linearity T = %1 s, A = %2°")
                 .arg(l.toString(point.period_s), l.toString(point.amplitude_deg)));
  });
  live_->clearChannels();
  showProgress();
  QString refused;
  const bool started = attempt(tr("Linearity"), [&] {
    const auto limits = context_.program ? context_.program->limits : program::StandLimits{};
    // Ramps of one period at each end let the servo settle gently.
    pointProgram_ = program::makeHarmonicProgram(point.period_s, point.amplitude_deg,
                                                 static_cast<std::size_t>(cycles_->value()),
                                                 point.period_s, limits);
    controller_->start(context_.connections, pointProgram_, session::RunKind::Linearity, name,
                       &refused);
  });
  if (!started)
    stopGrid({});
  else if (!controller_->running())
    stopGrid(tr("The linearity run cannot start: %1.").arg(refused));
}

// The sine fit of a point runs on a pool thread; the next point starts when it is back.
void LinearityPage::onPointFinished(const hw::RecorderResult& result) {
  const GridPoint point = pending_.front();
  if (result.outcome != hw::RunOutcome::Completed) {
    stopGrid(tr("The run at T = %1 s, A = %2° did not complete: %3")
                 .arg(point.period_s)
                 .arg(point.amplitude_deg)
                 .arg(result.reason));
    return;
  }
  // The steady part only, from when RUN went: one more period is skipped after the ramp in;
  // the ramp out is left out.
  const auto span =
      program::steadySpan(pointProgram_, result.runStart_s, point.period_s, point.period_s);
  runInBackground(
      this,
      [reference = joinChunks(controller_->reference()), device = joinChunks(controller_->device()),
       point, span, tolerance = tolerance_->value()] {
        const auto aligned = dsp::alignRecords(dsp::timeWindow(reference, span.from_s, span.to_s),
                                               dsp::timeWindow(device, span.from_s, span.to_s));
        return program::measureLinearity(aligned.reference, aligned.device, point.period_s,
                                         point.amplitude_deg, {}, tolerance);
      },
      [this](const program::LinearityPoint& fitted) { onPointFitted(fitted); },
      [this](const QString& error) {
        stopGrid(error);
        emit failed(tr("Linearity fit"), error);
      });
}

void LinearityPage::onPointFitted(const program::LinearityPoint& fitted) {
  pending_.erase(pending_.begin());
  points_.push_back(fitted);
  table_ = program::makeLinearityTable(points_, tolerance_->value());
  showTable();
  if (stopRequested_) return stopGrid(tr("The linearity grid was stopped."));
  runNext();
}

void LinearityPage::finish() {
  running_ = false;
  run_->setEnabled(true);
  stop_->setEnabled(false);
  showProgress();
  context_.linearity = json::linearityTableToJson(table_);
  done_ = attempt(tr("Linearity"), [this] {
    const auto run = controller_->runId();
    if (!run) return;
    session::NewAnalysis analysis;
    analysis.runId = *run;
    analysis.kind = "linearity";
    analysis.reason = tr("stage 1 of the test");
    analysis.parameters = {{"cycles", cycles_->value()}, {"tolerance", tolerance_->value()}};
    analysis.result = context_.linearity;
    test_.session().storeAnalysis(analysis);  // on the store's thread; a failure is a fault
  });
  bindText(summary_, [mean = table_.gainMean, sd = table_.gainStd, count = table_.points.size(),
                      pass = table_.pass] {
    const QLocale l;
    return (pass ? tr("K = %1 ± %2 over %3 points: linear within the tolerance")
                 : tr("K = %1 ± %2 over %3 points: NOT linear within the tolerance"))
        .arg(l.toString(mean, 'f', 4), l.toString(sd, 'f', 4), l.toString(qlonglong(count)));
  });
  emit completeChanged();
}

void LinearityPage::showTable() {
  // Laid out like the paper's table: one row per period, one column per amplitude.
  std::vector<double> periods, amplitudes;
  auto addUnique = [](std::vector<double>& v, double x) {
    if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
  };
  for (const auto& p : points_)
    addUnique(periods, p.period_s), addUnique(amplitudes, p.amplitude_deg);
  for (const auto& p : pending_)
    addUnique(periods, p.period_s), addUnique(amplitudes, p.amplitude_deg);
  std::sort(periods.begin(), periods.end());
  std::sort(amplitudes.begin(), amplitudes.end());
  grid_->clear();
  grid_->setRowCount(static_cast<int>(periods.size()));
  grid_->setColumnCount(static_cast<int>(amplitudes.size()));
  QStringList rows, columns;
  const QLocale l;
  for (double t : periods) rows << tr("T = %1 s").arg(l.toString(t));
  for (double a : amplitudes) columns << tr("K at ±%1°").arg(l.toString(a));
  grid_->setVerticalHeaderLabels(rows);
  grid_->setHorizontalHeaderLabels(columns);
  for (const auto& p : points_) {
    const auto row = std::find(periods.begin(), periods.end(), p.period_s) - periods.begin();
    const auto col =
        std::find(amplitudes.begin(), amplitudes.end(), p.amplitude_deg) - amplitudes.begin();
    auto* item = new QTableWidgetItem(l.toString(p.gain, 'f', 4));
    item->setToolTip(tr("phase %1°, residual %2°, THD %3 %")
                         .arg(l.toString(p.phase_deg, 'f', 2), l.toString(p.residual_deg, 'f', 4),
                              l.toString(100 * p.thd, 'f', 2)));
    item->setForeground(p.pass ? QColor(30, 120, 50) : QColor(176, 0, 32));
    grid_->setItem(static_cast<int>(row), static_cast<int>(col), item);
  }
  if (points_.empty()) {
    chart_->setTable({});
    return;
  }
  chart_->setTable(
      json::linearityTableToJson(program::makeLinearityTable(points_, tolerance_->value())));
}

}  // namespace rb::ui
