#pragma once
// Spectra: frequency in Hz on x, density or amplitude on y (log for PSDs), optionally the
// sensor's working band shaded.
#include <optional>
#include <vector>

#include "dsp/series.h"
#include "dsp/spectrum.h"
#include "plots/plot_view.h"

namespace rb::ui {

struct SpectrumPoints {
  std::vector<double> frequency_hz, value;
};

// At most maxPoints points for display: the largest value of each of maxPoints equal bins of the
// frequency axis (log or linear), so peaks survive however long the spectrum (a 15-minute 1 kHz
// PSD has ~10^5 bins, and no screen has as many pixels).
SpectrumPoints peakDecimate(std::span<const double> frequency_hz, std::span<const double> value,
                            std::size_t maxPoints, bool logFrequency);

class SpectrumPlot : public PlotView {
  Q_OBJECT
 public:
  explicit SpectrumPlot(QWidget* parent = nullptr);

  // Adds or replaces the curve called `name`; the zero-frequency bin is left out on log axes.
  void setCurve(const QString& name, const QColor& color, std::span<const double> frequency_hz,
                std::span<const double> values);
  void setCurve(const QString& name, const QColor& color, const dsp::Spectrum& spectrum) {
    setCurve(name, color, spectrum.frequency_hz, spectrum.density);
  }
  // The same with a name that follows the interface language.
  void setCurve(std::function<QString()> name, const QColor& color,
                std::span<const double> frequency_hz, std::span<const double> values);
  void setCurve(std::function<QString()> name, const QColor& color, const dsp::Spectrum& spectrum) {
    setCurve(std::move(name), color, spectrum.frequency_hz, spectrum.density);
  }
  void removeCurves();
  void setBand(std::optional<dsp::Band> band);
  int curveCount() const { return graphCount(); }

 private:
  static constexpr std::size_t kMaxPoints = 3000;
  int indexOf(const QString& name) const;
  QCPItemRect* bandRect_ = nullptr;
};

}  // namespace rb::ui
