#include "plots/spectrum_plot.h"

#include <cmath>
#include <vector>

namespace rb::ui {

SpectrumPoints peakDecimate(std::span<const double> frequency_hz, std::span<const double> value,
                            std::size_t maxPoints, bool logFrequency) {
  SpectrumPoints out;
  const std::size_t n = std::min(frequency_hz.size(), value.size());
  if (n <= maxPoints || n < 2) {
    out.frequency_hz.assign(frequency_hz.begin(),
                            frequency_hz.begin() + static_cast<std::ptrdiff_t>(n));
    out.value.assign(value.begin(), value.begin() + static_cast<std::ptrdiff_t>(n));
    return out;
  }
  const auto axis = [logFrequency](double f) { return logFrequency ? std::log(f) : f; };
  const double lo = axis(frequency_hz[0]), span = axis(frequency_hz[n - 1]) - lo;
  std::size_t i = 0;
  for (std::size_t bin = 0; bin < maxPoints && i < n; ++bin) {
    const double end = lo + span * static_cast<double>(bin + 1) / static_cast<double>(maxPoints);
    const std::size_t first = i;
    std::size_t peak = i;
    for (; i < n && (axis(frequency_hz[i]) <= end || bin + 1 == maxPoints); ++i) {
      if (value[i] > value[peak]) peak = i;
    }
    if (i > first) {  // an empty bin (sparse low frequencies on a log axis) adds nothing
      out.frequency_hz.push_back(frequency_hz[peak]);
      out.value.push_back(value[peak]);
    }
  }
  return out;
}

SpectrumPlot::SpectrumPlot(QWidget* parent) : PlotView(parent) {
  bandRect_ = new QCPItemRect(this);
  bandRect_->setPen(Qt::NoPen);
  bandRect_->setBrush(QColor(60, 160, 90, 40));
  bandRect_->topLeft->setTypeY(QCPItemPosition::ptAxisRectRatio);
  bandRect_->bottomRight->setTypeY(QCPItemPosition::ptAxisRectRatio);
  bandRect_->setVisible(false);
  bandRect_->setLayer("background");
}

int SpectrumPlot::indexOf(const QString& name) const {
  for (int i = 0; i < graphCount(); ++i) {
    if (graph(i)->name() == name) return i;
  }
  return -1;
}

void SpectrumPlot::setCurve(const QString& name, const QColor& color,
                            std::span<const double> frequency_hz, std::span<const double> values) {
  int index = indexOf(name);
  if (index < 0) index = addLine(name, color);
  // A log axis cannot show non-positive values; skip them rather than draw spikes.
  const auto skipped = [this](double f, double v) {
    return (logY() && (v <= 0.0 || f <= 0.0)) || (logX() && f <= 0.0);
  };
  const std::size_t n = std::min(values.size(), frequency_hz.size());
  // Usually only leading bins (0 Hz) are skipped: then the spectrum is decimated in place, with
  // no copy of its ~10^5 bins on the GUI thread.
  std::size_t first = 0;
  while (first < n && skipped(frequency_hz[first], values[first])) ++first;
  std::size_t i = first;
  while (i < n && !skipped(frequency_hz[i], values[i])) ++i;
  if (i == n) {
    const SpectrumPoints points =
        peakDecimate(frequency_hz.subspan(first, n - first), values.subspan(first, n - first),
                     kMaxPoints, logX());
    setLineData(index, points.frequency_hz, points.value);
    return;
  }
  std::vector<double> keys, shown;
  keys.reserve(n);
  shown.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (skipped(frequency_hz[k], values[k])) continue;
    keys.push_back(frequency_hz[k]);
    shown.push_back(values[k]);
  }
  const SpectrumPoints points = peakDecimate(keys, shown, kMaxPoints, logX());
  setLineData(index, points.frequency_hz, points.value);
}

void SpectrumPlot::setCurve(std::function<QString()> name, const QColor& color,
                            std::span<const double> frequency_hz, std::span<const double> values) {
  const QString current = name();
  setCurve(current, color, frequency_hz, values);
  nameGraph(graph(indexOf(current)), std::move(name));
}

void SpectrumPlot::removeCurves() {
  clearGraphs();
  legend->setVisible(false);
}

void SpectrumPlot::setBand(std::optional<dsp::Band> band) {
  bandRect_->setVisible(band.has_value());
  if (!band) return;
  bandRect_->topLeft->setCoords(band->low_hz, 0.0);
  bandRect_->bottomRight->setCoords(band->high_hz, 1.0);
}

}  // namespace rb::ui
