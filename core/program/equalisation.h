#pragma once
// Equalisation of a multisine program from trial runs, as vibration controllers do it.
// After each run, every harmonic of what the stand did (its reference angle) is measured by a
// least-squares fit at the program's frequencies over the steady part (after the ramp and a
// settling time, whole cycles of the grid where possible). The stand's response per harmonic is
// H_k = measured_k / commanded_k (complex); the next command is target_k / H_k:
//   amplitude  A_k <- A_k |T_k| / |M_k|   (limited to +-maxStep_db per iteration),
//   phase      phi_k <- phi_k + (arg T_k - arg M_k)   when replicating the waveform (correctPhase).
// Converged when every harmonic's level error 20 log10(|M_k| / |T_k|) is within tolerance_db.
// A corrected command that would exceed the stand's limits is scaled down with a warning.
#include <cstddef>
#include <string>
#include <vector>

#include "dsp/series.h"
#include "program/stand_program.h"

namespace rb::program {

struct EqualisationOptions {
  double tolerance_db = 1.0;      // > 0
  std::size_t maxIterations = 5;  // runs analysed before giving up, >= 1
  double maxStep_db = 12.0;       // largest amplitude correction per iteration, > 0
  bool correctPhase = true;       // waveform replication: also match each harmonic's phase
  double settling_s = 5.0;        // skipped after the ramp in, >= 0
  double limitMargin = 0.01;
};

struct EqualisationStep {
  std::size_t iteration = 0;           // 1-based: the run analysed
  std::vector<double> levelError_db;   // per harmonic, measured vs target
  std::vector<double> phaseError_deg;  // per harmonic, measured vs target
  double maxLevelError_db = 0.0;
  double maxPhaseError_deg = 0.0;
  bool withinTolerance = false;
  std::vector<std::string> warnings;
};

class Equaliser {
 public:
  // target: a multisine program (the motion wanted); throws rb::Error for a waveform program.
  Equaliser(StandProgram target, const EqualisationOptions& options = {});

  // The program to run next (the target itself before the first update).
  const StandProgram& command() const { return command_; }
  const StandProgram& target() const { return target_; }
  // Analyses a run of command(): measured = the stand's reference angle, t = 0 at the program's
  // start. Corrects command() unless within tolerance. Returns the step (also in history()).
  const EqualisationStep& update(const dsp::UniformSeries& measured);
  bool converged() const { return !history_.empty() && history_.back().withinTolerance; }
  bool exhausted() const { return history_.size() >= options_.maxIterations; }
  const std::vector<EqualisationStep>& history() const { return history_; }

 private:
  void correct(const std::vector<double>& amplitude, const std::vector<double>& phase,
               EqualisationStep& step);
  StandProgram target_, command_;
  EqualisationOptions options_;
  std::vector<EqualisationStep> history_;
};

}  // namespace rb::program
