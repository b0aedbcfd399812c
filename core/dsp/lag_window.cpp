#include "dsp/lag_window.h"

#include <cmath>
#include <numbers>

namespace rb::dsp {

double lagWindowWeight(LagWindow window, std::size_t k, std::size_t maxLag) {
  if (k > maxLag) return 0.0;
  if (maxLag == 0) return 1.0;
  const double u = static_cast<double>(k) / static_cast<double>(maxLag);
  switch (window) {
    case LagWindow::TukeyHanning:
      return 0.5 * (1.0 + std::cos(std::numbers::pi * u));
    case LagWindow::Parzen:
      return u <= 0.5 ? 1.0 - 6.0 * u * u + 6.0 * u * u * u : 2.0 * std::pow(1.0 - u, 3);
    case LagWindow::Bartlett:
      return 1.0 - u;
    case LagWindow::None:
      return 1.0;
  }
  return 1.0;
}

std::string lagWindowName(LagWindow window) {
  switch (window) {
    case LagWindow::TukeyHanning:
      return "tukey";
    case LagWindow::Parzen:
      return "parzen";
    case LagWindow::Bartlett:
      return "bartlett";
    case LagWindow::None:
      return "none";
  }
  return "tukey";
}

std::optional<LagWindow> parseLagWindow(std::string_view name) {
  if (name == "tukey" || name == "tukey-hanning" || name == "hanning")
    return LagWindow::TukeyHanning;
  if (name == "parzen") return LagWindow::Parzen;
  if (name == "bartlett") return LagWindow::Bartlett;
  if (name == "none") return LagWindow::None;
  return std::nullopt;
}

}  // namespace rb::dsp
