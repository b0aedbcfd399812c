#pragma once
// Internal steps of synthesis (synthesis.cpp), split into small files; not a public API.
#include <cstdint>
#include <string>
#include <vector>

#include "dsp/spectrum.h"
#include "program/stand_program.h"

namespace rb::program::detail {

// The band layout: one harmonic per band, band g spanning edges[g]..edges[g+1].
struct BandLayout {
  std::vector<double> edges_hz;
  std::vector<Harmonic> harmonics;  // phases still zero
  std::vector<std::string> warnings;
};

BandLayout layoutBands(const dsp::Spectrum& target, const StandLimits& limits, double period_s,
                       std::size_t harmonics, double bandShare);

// Target variance over [low, high] (trapezoid with interpolated edges; 0 outside the grid).
double targetVariance(const dsp::Spectrum& target, double low_hz, double high_hz);

void randomPhases(std::vector<Harmonic>& harmonics, std::uint64_t seed);
void schroederPhases(std::vector<Harmonic>& harmonics);
// Iterative clipping on the derivative of order `order` (0 angle, 1 rate, 2 acceleration) of
// the steady multisine with period period_s; keeps the phases with the lowest peak found.
void clipPhases(std::vector<Harmonic>& harmonics, double period_s, int order,
                std::size_t iterations);
// printf-style formatting for messages and warnings.
std::string formatText(const char* format, ...) __attribute__((format(printf, 1, 2)));

// Peak of the steady multisine's derivative of `order`, over one period (FFT, 16x oversampled).
double steadyPeak(const std::vector<Harmonic>& harmonics, double period_s, int order);

}  // namespace rb::program::detail
