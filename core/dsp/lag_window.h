#pragma once
// Lag windows for the Blackman-Tukey spectral estimate; w(0) = 1, w(M) = 0 (except none).
//   Tukey-Hanning: w(k) = (1 + cos(pi k / M)) / 2
//   Parzen:        u = k/M; 1 - 6u^2 + 6u^3 for u <= 1/2, 2(1 - u)^3 above
//   Bartlett:      w(k) = 1 - k/M
//   none:          w(k) = 1 (truncation only)
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace rb::dsp {

enum class LagWindow { TukeyHanning, Parzen, Bartlett, None };

double lagWindowWeight(LagWindow window, std::size_t k, std::size_t maxLag);
std::string lagWindowName(LagWindow window);  // "tukey", "parzen", "bartlett", "none"
std::optional<LagWindow> parseLagWindow(std::string_view name);

}  // namespace rb::dsp
