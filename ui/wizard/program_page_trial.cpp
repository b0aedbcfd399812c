// The program page's equalisation: trial runs of the command on the stand, each analysed
// against the target per harmonic (on a pool thread), until the reproduced spectrum is within
// ±1 dB.
#include "common/background.h"
#include "dsp/resample.h"
#include "wizard/program_page.h"
#include "wizard/run_controller.h"

namespace rb::ui {

ProgramPage::~ProgramPage() = default;

bool ProgramPage::trialRunning() const {
  return trialRun_->running();
}

void ProgramPage::abortTrial(const QString& reason) {
  if (!trialRunning()) return;
  stopRequested_ = true;
  trialRun_->abort(reason);
}

void ProgramPage::startTrial() {
  if (!context_.program || busy_) return;
  if (context_.program->harmonics.empty()) {
    showProblem(tr("Equalisation needs a multisine program; a waveform is replayed as it is."));
    return;
  }
  if (!attempt(tr("Equalisation"),
               [this] { equaliser_ = std::make_unique<program::Equaliser>(*context_.program); })) {
    return;
  }
  stopRequested_ = false;
  checks_->addItem(
      tr("Trial runs of %1 s each…").arg(QLocale().toString(context_.program->duration_s)));
  runTrialIteration();
}

void ProgramPage::runTrialIteration() {
  setBusy(true);
  const auto iteration = equaliser_->history().size() + 1;
  QString refused;
  const bool started = attempt(tr("Trial run"), [&] {
    if (!trialRun_->start(context_.connections, equaliser_->command(), session::RunKind::Trial,
                          tr("trial %1").arg(iteration), &refused)) {
      showProblem(tr("The trial run cannot start: %1.").arg(refused));
    }
  });
  if (!started || !trialRun_->running()) return setBusy(false);
  trialProgress_->setValue(0);
  stopTrial_->setEnabled(true);
}

// The measured motion, resampled, against the command: on a pool thread (it may be long).
void ProgramPage::onTrialFinished(const hw::RecorderResult& result) {
  if (result.outcome != hw::RunOutcome::Completed) {
    setBusy(false);
    showProblem(tr("The trial run did not complete: %1").arg(result.reason));
    return;
  }
  dsp::TimedSeries reference = joinChunks(trialRun_->reference());
  if (reference.size() < 16) {
    setBusy(false);
    showProblem(tr("The trial run recorded no stand feedback."));
    return;
  }
  program::Equaliser* equaliser = equaliser_.get();
  runInBackground(
      this,
      [equaliser, reference = std::move(reference)]() -> program::EqualisationStep {
        dsp::UniformSeries measured;
        measured.rate_hz = dsp::medianRate(reference);
        measured.start_s = 0.0;
        const auto count = static_cast<std::size_t>(reference.time_s.back() * measured.rate_hz);
        measured.value = dsp::interpolateLinear(reference, 0.0, measured.rate_hz, count);
        return equaliser->update(measured);
      },
      [this](const program::EqualisationStep& step) { onTrialAnalysed(step); },
      [this](const QString& error) {
        setBusy(false);
        showProblem(error);
        emit failed(tr("Equalisation"), error);
      });
}

void ProgramPage::onTrialAnalysed(const program::EqualisationStep& step) {
  checks_->addItem(tr("trial %1: level error up to %2 dB, phase error up to %3°")
                       .arg(step.iteration)
                       .arg(QLocale().toString(step.maxLevelError_db, 'f', 2),
                            QLocale().toString(step.maxPhaseError_deg, 'f', 1)));
  if (equaliser_->converged()) {
    checks_->addItem(tr("✔ equalised: the stand reproduces every harmonic within ±1 dB"));
  } else if (equaliser_->exhausted()) {
    checks_->addItem(
        tr("✘ not within ±1 dB after %1 trial runs").arg(equaliser_->history().size()));
  } else if (!stopRequested_) {
    runTrialIteration();
    return;
  }
  setBusy(false);
  context_.program = equaliser_->command();
  fillTable(*context_.program);
}

}  // namespace rb::ui
