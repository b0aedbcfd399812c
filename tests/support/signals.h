#pragma once
// Test signals with exactly known properties, shared by the engine's tests.
#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <vector>

namespace rb::test {

struct Tone {
  double frequency_hz, amplitude, phase_rad;
};

// Sum of tones sampled at fs: v[n] = sum A sin(2 pi f n/fs + phi).
inline std::vector<double> multisine(const std::vector<Tone>& tones, double fs, std::size_t n) {
  std::vector<double> v(n, 0.0);
  for (const auto& t : tones)
    for (std::size_t i = 0; i < n; ++i)
      v[i] += t.amplitude *
              std::sin(2.0 * std::numbers::pi * t.frequency_hz * static_cast<double>(i) / fs +
                       t.phase_rad);
  return v;
}

inline std::vector<double> whiteNoise(double sigma, std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> dist(0.0, sigma);
  std::vector<double> v(n);
  for (auto& x : v) x = dist(rng);
  return v;
}

// Frequency response of a sensor: gain K, first-order lag T, pure delay d.
inline std::complex<double> sensorResponse(double f, double gain, double lag_s, double delay_s) {
  const double w = 2.0 * std::numbers::pi * f;
  return gain * std::exp(std::complex<double>(0.0, -w * delay_s)) /
         std::complex<double>(1.0, w * lag_s);
}

}  // namespace rb::test
