#include "demo/demo_plan.h"

#include <algorithm>
#include <cmath>

#include "dsp/error.h"

namespace rb::cli {

std::optional<DemoPlan> parseDemoPlan(const QString& name) {
  if (name == "quick") return DemoPlan::Quick;
  if (name == "paper") return DemoPlan::Paper;
  return std::nullopt;
}

QString demoPlanName(DemoPlan plan) {
  return plan == DemoPlan::Quick ? "quick" : "paper";
}

double dynamicPeriod_s(const program::RecordSpectrum& target) {
  const double width = target.varianceBand.high_hz - target.varianceBand.low_hz;
  if (!(width > 0.0)) throw rb::Error("demo: the target spectrum has no variance band");
  const double period = std::ceil(kLinesAcrossBand / width - 1e-9);
  const double resolution = static_cast<double>(target.segmentLength) / target.sampleRate_hz;
  return std::min(period, std::ceil(resolution));
}

}  // namespace rb::cli
