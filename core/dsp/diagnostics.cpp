#include "dsp/diagnostics.h"

#include <algorithm>

namespace rb::dsp {
namespace {

std::size_t descendTo(const std::vector<double>& d, std::size_t i, int direction) {
  const auto last = static_cast<long>(d.size()) - 1;
  auto j = static_cast<long>(i);
  while (j + direction >= 0 && j + direction <= last &&
         d[static_cast<std::size_t>(j + direction)] <= d[static_cast<std::size_t>(j)])
    j += direction;
  return static_cast<std::size_t>(j);
}

double refinedFrequency(const Spectrum& s, std::size_t i) {
  if (i == 0 || i + 1 >= s.density.size()) return s.frequency_hz[i];
  const double a = s.density[i - 1], b = s.density[i], c = s.density[i + 1];
  const double curvature = a - 2.0 * b + c;
  const double offset = curvature < 0 ? 0.5 * (a - c) / curvature : 0.0;
  return s.frequency_hz[i] + offset * s.step_hz();
}

}  // namespace

std::vector<ErrorPeak> findErrorPeaks(const Spectrum& s, double totalVariance, std::size_t maxPeaks,
                                      double minShare) {
  std::vector<ErrorPeak> peaks;
  const auto& d = s.density;
  if (d.size() < 3 || !(totalVariance > 0)) return peaks;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const bool leftLower = i == 0 || d[i - 1] < d[i];
    const bool rightLower = i + 1 == d.size() || d[i + 1] <= d[i];
    if (!leftLower || !rightLower) continue;
    const std::size_t lo = descendTo(d, i, -1), hi = descendTo(d, i, +1);
    const double area = bandArea(s, {s.frequency_hz[lo], s.frequency_hz[hi]});
    const double share = area / totalVariance;
    if (share >= minShare) peaks.push_back({refinedFrequency(s, i), share});
  }
  std::sort(peaks.begin(), peaks.end(), [](auto& a, auto& b) { return a.share > b.share; });
  if (peaks.size() > maxPeaks) peaks.resize(maxPeaks);
  return peaks;
}

Diagnostics diagnose(const Spectrum& psd, double totalVariance, const AnalysisOptions& options) {
  Diagnostics out;
  if (!(totalVariance > 0)) return out;
  const double nyquist = psd.frequency_hz.back();
  const double noiseFrom =
      options.workingBand ? options.workingBand->high_hz : options.noiseCutoff_hz;
  // Clamped: the Tukey-Hanning window's negative side lobes can make a band's area negative.
  auto share = [&](Band b) { return std::clamp(bandArea(psd, b) / totalVariance, 0.0, 1.0); };
  out.driftShare = share({0.0, options.driftCutoff_hz});
  out.hfNoiseShare = noiseFrom < nyquist ? share({noiseFrom, nyquist}) : 0.0;
  if (out.driftShare > options.flagShare) out.flags.push_back("low-frequency drift");
  if (out.hfNoiseShare > options.flagShare) out.flags.push_back("high-frequency noise");
  out.peaks = findErrorPeaks(psd, totalVariance);
  return out;
}

}  // namespace rb::dsp
