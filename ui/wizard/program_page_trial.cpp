// The program page's equalisation: trial runs of the command on the stand, each analysed
// against the target per harmonic, until the reproduced spectrum is within ±1 dB.
#include "dsp/resample.h"
#include "wizard/program_page.h"
#include "wizard/run_controller.h"
#include "wizard/session_store.h"

namespace rb::ui {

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
  checks_->addItem(tr("Trial runs of %1 s each…").arg(context_.program->duration_s));
  runTrialIteration();
}

void ProgramPage::runTrialIteration() {
  trialRun_ = std::make_unique<RunController>();
  connect(trialRun_.get(), &RunController::finished, this, &ProgramPage::onTrialFinished);
  setBusy(true);
  const auto iteration = equaliser_->history().size() + 1;
  const bool started = attempt(tr("Trial run"), [&] {
    trialRun_->start(context_.connections, equaliser_->command(),
                     store_.makeSink(session::RunKind::Trial, tr("trial %1").arg(iteration)));
  });
  if (!started) setBusy(false);
}

void ProgramPage::onTrialFinished(const hw::RecorderResult& result) {
  setBusy(false);
  if (result.outcome != hw::RunOutcome::Completed) {
    showProblem(tr("The trial run did not complete: %1").arg(result.reason));
    return;
  }
  dsp::TimedSeries reference = joinChunks(trialRun_->reference());
  if (reference.size() < 16) {
    showProblem(tr("The trial run recorded no stand feedback."));
    return;
  }
  const bool analysed = attempt(tr("Equalisation"), [&] {
    dsp::UniformSeries measured;
    measured.rate_hz = dsp::medianRate(reference);
    measured.start_s = 0.0;
    const auto count = static_cast<std::size_t>(reference.time_s.back() * measured.rate_hz);
    measured.value = dsp::interpolateLinear(reference, 0.0, measured.rate_hz, count);
    const program::EqualisationStep& step = equaliser_->update(measured);
    checks_->addItem(tr("trial %1: level error up to %2 dB, phase error up to %3°")
                         .arg(step.iteration)
                         .arg(step.maxLevelError_db, 0, 'f', 2)
                         .arg(step.maxPhaseError_deg, 0, 'f', 1));
  });
  if (!analysed) return;
  if (equaliser_->converged()) {
    checks_->addItem(tr("✔ equalised: the stand reproduces every harmonic within ±1 dB"));
    context_.program = equaliser_->command();
    fillTable(*context_.program);
    return;
  }
  if (equaliser_->exhausted()) {
    checks_->addItem(
        tr("✘ not within ±1 dB after %1 trial runs").arg(equaliser_->history().size()));
    context_.program = equaliser_->command();
    fillTable(*context_.program);
    return;
  }
  runTrialIteration();
}

}  // namespace rb::ui
