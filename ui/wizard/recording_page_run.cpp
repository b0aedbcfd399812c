// The recording page's run: starts the recorder into the session, feeds the live views and the
// live analysis, and closes the session when the run ends (completed or not).
#include <QTimer>
#include <cmath>

#include "common/retranslate.h"
#include "recorder/test_lifecycle.h"
#include "wizard/recording_page.h"
#include "wizard/run_controller.h"

namespace rb::ui {

namespace {

QString clockText(double seconds) {
  const auto s = static_cast<qint64>(std::max(0.0, std::round(seconds)));
  return QString("%1:%2").arg(s / 60).arg(s % 60, 2, 10, QChar('0'));
}

// The recorder's phases, as the operator reads them.
QString phaseText(const QString& phase) {
  if (phase == "opening") return RecordingPage::tr("opening");
  if (phase == "uploading") return RecordingPage::tr("uploading the program");
  if (phase == "pre-roll") return RecordingPage::tr("pre-roll");
  if (phase == "running") return RecordingPage::tr("running");
  if (phase == "stopping") return RecordingPage::tr("stopping");
  if (phase == "done") return RecordingPage::tr("done");
  return phase;
}

// A stand event line "#E,code,text" (kept raw in the session) as the operator reads it.
QString standEventText(const QString& raw) {
  const QStringList parts = raw.split(',');
  bool ok = false;
  const int code = parts.size() >= 2 && parts[0] == "#E" ? parts[1].toInt(&ok) : 0;
  if (!ok) return raw;
  switch (code) {
    case 100:
      return RecordingPage::tr("the stand started the run");
    case 101:
      return RecordingPage::tr("the program finished");
    case 102:
      return RecordingPage::tr("the stand is at rest after a controlled stop");
    case 200:
      return RecordingPage::tr("the servo met an angle, rate or acceleration limit");
    case 201:
      return RecordingPage::tr("the stand's watchdog: no command for over 1 s, ramping down");
    case 300:
      return RecordingPage::tr("emergency stop");
    case 400:
      return RecordingPage::tr("drive fault, ramping down");
    default:
      return RecordingPage::tr("stand event %1: %2").arg(code).arg(parts.mid(2).join(','));
  }
}

// A profile part's name as the operator reads it (the session keeps the run's own name).
QString partText(const QString& run) {
  if (run == session::kImoStaticRun) return RecordingPage::tr("static heel");
  if (run == session::kImoRegularRun) return RecordingPage::tr("regular roll");
  if (run == session::kImoIrregularRun) return RecordingPage::tr("irregular roll");
  return run;
}

// The kind of a recorder event, as the operator reads it.
QString eventKindText(const QString& kind) {
  if (kind == "stand") return RecordingPage::tr("stand");
  if (kind == "health") return RecordingPage::tr("health");
  if (kind == "link") return RecordingPage::tr("link");
  if (kind == "fault") return RecordingPage::tr("fault");
  if (kind == "abort") return RecordingPage::tr("abort");
  if (kind == "open") return RecordingPage::tr("opening");
  if (kind == "alarm") return RecordingPage::tr("alarm");
  if (kind == "warning") return RecordingPage::tr("warning");
  return kind;
}

// Amplitude per bin at the target's resolution, so target and reproduced compare like for like.
std::vector<double> amplitudeAt(const dsp::Spectrum& psd, double step_hz) {
  std::vector<double> a(psd.density.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    a[i] = std::sqrt(2.0 * std::max(0.0, psd.density[i]) * step_hz);
  return a;
}

// The banner: red for an alarm that stopped the run, amber for a warning (the run goes on).
QString bannerStyle(bool warning) {
  return warning ? "QLabel { background: #f9a825; color: black; font-weight: bold; padding: 6px; }"
                 : "QLabel { background: #c62828; color: white; font-weight: bold; padding: 6px; }";
}

}  // namespace

QString RecordingPage::eventLine(const hw::RunEvent& event) {
  const QString text = event.kind == "stand" ? standEventText(event.text) : event.text;
  return tr("%1 s  %2: %3")
      .arg(QLocale().toString(event.t_s, 'f', 1), eventKindText(event.kind), text);
}

void RecordingPage::start() {
  if (running() || (!context_.program && context_.imoRuns.empty())) return;
  showProblem({});
  finished_ = false;
  context_.dynamicRunId.reset();
  context_.imoResult.reset();
  events_->clear();
  alarm_->clear();
  alarm_->setProperty("severity", QVariant());
  alarm_->hide();
  angles_->clearChannels();
  error_->clearChannels();
  part_ = 0;
  startPart();
}

void RecordingPage::startPart() {
  recentReference_.clear();
  for (int i = 0; i < convergence_->graphCount(); ++i) convergence_->graph(i)->data()->clear();
  dsp::AnalysisOptions options;
  if (context_.metadata.device.workingBand)
    options.workingBand = context_.metadata.device.workingBand;
  // The live budget is the stored one's: the stand's calibration is the reference standard.
  options.referenceUncertainty_deg = context_.metadata.stand.encoderUncertainty_deg;
  analyzer_ = std::make_unique<LiveAnalyzer>(options);
  if (context_.conditions)
    analyzer_->setReferenceResolution(context_.conditions->spectrum.psd.step_hz());
  connect(analyzer_.get(), &LiveAnalyzer::analysed, this, &RecordingPage::onAnalysed);
  const bool profile = !context_.imoRuns.empty();
  if (profile)
    events_->addItem(tr("Part %1 of %2: %3")
                         .arg(part_ + 1)
                         .arg(context_.imoRuns.size())
                         .arg(partText(context_.imoRuns[part_].name)));
  QString refused;
  const bool started = attempt(tr("Recording"), [&] {
    if (profile) {
      const ProfileRun& run = context_.imoRuns[part_];
      controller_->start(context_.connections, run.program, run.kind, run.name, &refused);
    } else {
      controller_->start(context_.connections, *context_.program, session::RunKind::Dynamic,
                         tr("dynamic error"), &refused);
    }
  });
  if (!started) return;
  if (!controller_->running()) {
    showProblem(tr("The recording cannot start: %1.").arg(refused));
    return;
  }
  clock_.start();
  analyzer_->setRefreshPeriod(analysisInterval_ms());
  start_->setEnabled(false);
  pause_->setEnabled(true);
  abort_->setEnabled(true);
  emit completeChanged();
}

// After the event loop has seen the run's end (the owner is ready for the next run); an abort or
// Back in between drops the parts left.
bool RecordingPage::startNextPart(const hw::RecorderResult& result) {
  if (context_.imoRuns.empty() || result.outcome != hw::RunOutcome::Completed ||
      part_ + 1 >= context_.imoRuns.size())
    return false;
  ++part_;
  betweenParts_ = true;
  QTimer::singleShot(0, this, [this] {
    if (!betweenParts_) return;
    betweenParts_ = false;
    if (wizard() && wizard()->currentPage() == this) {
      startPart();
    } else {
      finished_ = true;
      emit completeChanged();
    }
  });
  return true;
}

void RecordingPage::connectController() {
  connect(controller_.get(), &RunController::chunks, this, &RecordingPage::onChunks);
  connect(controller_.get(), &RunController::progressed, this, &RecordingPage::onProgress);
  connect(controller_.get(), &RunController::health, this, &RecordingPage::onHealth);
  connect(controller_.get(), &RunController::finished, this, &RecordingPage::onFinished);
  connect(&test_.session(), &hw::SessionStore::closed, this, [this] {
    if (!closing_) return;
    closing_ = false;
    sealed_ = true;
    start_->setEnabled(false);  // the session is sealed: another recording is another test
    showProblem({});
    if (wizard()) wizard()->next();
  });
}

void RecordingPage::onChunks(const ChunkPtr& reference, const ChunkPtr& device) {
  QElapsedTimer handling;
  handling.start();
  analyzer_->appendReference(reference);
  analyzer_->appendDevice(device);
  for (std::size_t i = 0; i < reference->value.size(); ++i) {
    recentReference_.emplace_back(reference->time_s[i], reference->value[i]);
  }
  // Two seconds of reference are enough to interpolate x at the newest sensor samples.
  while (recentReference_.size() > 2 &&
         recentReference_.back().first - recentReference_.front().first > 2.0) {
    recentReference_.pop_front();
  }
  if (!paused_) {
    angles_->append(0, reference->time_s, reference->value);
    angles_->append(1, device->time_s, device->value);
    appendError(device);
  }
  longestBlock_ms_ = std::max(longestBlock_ms_, static_cast<double>(handling.nsecsElapsed()) / 1e6);
}

void RecordingPage::appendError(const ChunkPtr& device) {
  std::vector<double> t, e;
  auto it = recentReference_.begin();
  for (std::size_t i = 0; i < device->value.size(); ++i) {
    const double ty = device->time_s[i];
    while (it != recentReference_.end() && it->first < ty) ++it;
    if (it == recentReference_.begin() || it == recentReference_.end()) continue;
    const auto& [t1, x1] = *it;
    const auto& [t0, x0] = *std::prev(it);
    const double x = x0 + (x1 - x0) * (ty - t0) / (t1 - t0);
    t.push_back(ty);
    e.push_back(device->value[i] - x);
  }
  error_->append(0, t, e);
}

void RecordingPage::onProgress(const hw::RecorderProgress& p) {
  const double share = p.duration_s > 0 ? std::clamp(p.runTime_s / p.duration_s, 0.0, 1.0) : 0.0;
  progress_->setValue(static_cast<int>(1000 * share));
  retranslate(progress_, "format", [bar = progress_, phase = p.phase] {
    bar->setFormat(phaseText(phase) + QString(" %p%"));
  });
  const double speed = context_.connections.speed;
  bindText(elapsed_, [elapsed = clockText(clock_.elapsed() / 1000.0),
                      remaining = clockText((p.duration_s - p.runTime_s) / speed)] {
    return tr("elapsed %1, remaining %2").arg(elapsed, remaining);
  });
  bindText(health_, [p] {
    const QLocale l;
    return tr("sensor %1 Hz: %2 good, %3 bad, %4 missing frames; stand %5 Hz, %6 gaps")
        .arg(l.toString(p.deviceRate_hz, 'f', 1), l.toString(qlonglong(p.sensor.good)),
             l.toString(qlonglong(p.sensor.bad)), l.toString(qlonglong(p.sensor.missing)),
             l.toString(p.referenceRate_hz, 'f', 1), l.toString(qlonglong(p.feedbackGaps)));
  });
}

void RecordingPage::onHealth(const hw::RunEvent& event) {
  auto* item = new QListWidgetItem(eventLine(event), events_);
  item->setData(Qt::UserRole, QVariant::fromValue(event));
  events_->scrollToBottom();
  if (event.kind == QLatin1String("alarm")) {
    alarm_->setStyleSheet(bannerStyle(false));
    alarm_->setProperty("severity", "alarm");
    alarm_->setText(tr("ALARM at %1 s: %2").arg(QLocale().toString(event.t_s, 'f', 1), event.text));
    alarm_->show();
  }
  // A warning shows until the next one, never over an alarm.
  if (event.kind == QLatin1String("warning") &&
      alarm_->property("severity").toString() != QLatin1String("alarm")) {
    alarm_->setStyleSheet(bannerStyle(true));
    alarm_->setProperty("severity", "warning");
    alarm_->setText(
        tr("WARNING at %1 s: %2").arg(QLocale().toString(event.t_s, 'f', 1), event.text));
    alarm_->show();
  }
}

void RecordingPage::onAnalysed(const std::shared_ptr<const LiveResult>& live) {
  const dsp::AnalysisResult& r = live->error;
  bindText(sigma_, [sigma = r.errorRms_deg, low = r.ciLow_deg, high = r.ciHigh_deg,
                    bias = r.bias_deg, duration = r.duration_s] {
    const QLocale l;
    return tr("σ = %1° (95 % CI %2–%3°), bias %4°, after %5 s")
        .arg(l.toString(sigma, 'f', 4), l.toString(low, 'f', 4), l.toString(high, 'f', 4),
             l.toString(bias, 'f', 4), l.toString(duration, 'f', 0));
  });
  convergence_->graph(0)->addData(r.duration_s, r.errorRms_deg);
  convergence_->graph(1)->addData(r.duration_s, r.ciLow_deg);
  convergence_->graph(2)->addData(r.duration_s, r.ciHigh_deg);
  if (!paused_) {
    errorPsd_->setCurve([] { return tr("error PSD"); }, QColor(214, 39, 40), r.psd);
    errorPsd_->setBand(r.band);
    errorPsd_->fitToData();
    errorPsd_->requestReplot();
    if (context_.conditions) {
      const auto& target = context_.conditions->spectrum;
      const double step = target.psd.step_hz();
      amplitudes_->setCurve([] { return tr("target"); }, QColor(120, 120, 120),
                            target.psd.frequency_hz, target.amplitude_deg);
      amplitudes_->setCurve([] { return tr("reproduced"); }, QColor(31, 119, 180),
                            live->referencePsd.frequency_hz, amplitudeAt(live->referencePsd, step));
      amplitudes_->fitToData();
      amplitudes_->xAxis->setRange(0, std::min(1.0, target.varianceBand.high_hz * 2));
      amplitudes_->requestReplot();
    }
    convergence_->fitToData();
    convergence_->requestReplot();
  }
  if (autoStopDue(r)) {
    const QString tolerance = QLocale().toString(autoStopTolerance_->value());
    events_->addItem(tr("U(σ) is within ±%1 % of σ: stopping.").arg(tolerance));
    controller_->abort(
        tr("stopped automatically: the expanded uncertainty U(σ) is within ±%1 % of σ")
            .arg(tolerance));
  }
}

// The same uncertainty as the verdict's: the budget's expanded U (its Type B part does not shrink
// with the record, so a tolerance below it is never reached and the run goes to its end).
bool RecordingPage::autoStopDue(const dsp::AnalysisResult& r) const {
  if (!autoStop_->isChecked() || !running() || r.errorRms_deg <= 0) return false;
  const double u = r.uncertainty.expanded_deg > 0 ? r.uncertainty.expanded_deg
                                                  : 0.5 * (r.ciHigh_deg - r.ciLow_deg);
  return u / r.errorRms_deg <= autoStopTolerance_->value() / 100.0;
}

// The analysis still in flight finishes on its own (the page waits for nothing here); the
// session is sealed on the store's thread and the page completes when it is. A profile's part
// that completed is followed by the next.
void RecordingPage::onFinished(const hw::RecorderResult& result) {
  if (analyzer_) analyzer_->setRefreshPeriod(0);
  const QString outcome = result.outcome == hw::RunOutcome::Completed     ? tr("completed")
                          : result.outcome == hw::RunOutcome::Interrupted ? tr("interrupted")
                                                                          : tr("failed");
  events_->addItem(result.reason.isEmpty() ? tr("Run %1.").arg(outcome)
                                           : tr("Run %1: %2").arg(outcome, result.reason));
  // The profile's criteria need the instrument's HRM: without it the parts left are not run.
  const bool profile = !context_.imoRuns.empty();
  const bool noHrm =
      profile && result.outcome == hw::RunOutcome::Completed && test_.lastRun().hrm.empty();
  if (noHrm)
    showProblem(tr("The instrument sent no HRM sentence during \"%1\": the profile's criteria "
                   "need its HRM (IEC 61162-1) beside the angle sentence. The parts left were "
                   "not run.")
                    .arg(partText(context_.imoRuns[part_].name)));
  if (!noHrm && startNextPart(result)) return;
  start_->setEnabled(test_.session().isOpen() && !sealed_);  // another run into this session
  pause_->setEnabled(false);
  abort_->setEnabled(false);
  finished_ = true;
  // The whole record stays in the strip charts: drag and zoom along time to look back at it.
  angles_->browseWholeRecord();
  error_->browseWholeRecord();
  // No "remaining" once the run is over, however it ended.
  elapsed_->setText(tr("elapsed %1; the run has ended").arg(clockText(clock_.elapsed() / 1000.0)));
  context_.recordingInterrupted = result.outcome != hw::RunOutcome::Completed;
  context_.recordingDetail = result.reason;
  // A profile's results need all its parts: its irregular roll is the dynamic run.
  if (!profile || context_.imoRuns[part_].kind == session::RunKind::Dynamic)
    context_.dynamicRunId = controller_->runId();
  if (context_.recordingInterrupted) {
    showProblem(tr("The run was interrupted (%1); the session keeps what was recorded.")
                    .arg(result.reason));
  }
  emit completeChanged();
}

}  // namespace rb::ui
