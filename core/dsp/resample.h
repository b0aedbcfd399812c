#pragma once
// Bringing a reference and a device record onto one uniform time grid.
//
// Interpolation is linear between the two neighbouring samples of each record. Its
// amplitude response is sinc^2(f/fs_record): at the roll band (f < 0.5 Hz) of a 1 Hz record
// it attenuates by < 2 % at 0.1 Hz and is negligible for records sampled >= 10 Hz.
// The grid spans the overlap of the two records; its rate is the lower of the two
// records' median rates unless set.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "dsp/series.h"

namespace rb::dsp {

struct Gap {
  std::string record;  // "reference" or "device"
  std::size_t index = 0;  // sample after the gap
  double start_s = 0.0;
  double length_s = 0.0;
};

struct AlignOptions {
  std::optional<double> rateHz;       // grid rate; default: the lower median rate
  double gapFactor = 3.0;             // a step longer than gapFactor x median step is a gap
};

struct AlignedPair {
  UniformSeries reference;  // x(t)
  UniformSeries device;     // y(t)
  std::vector<Gap> gaps;
  double referenceRateHz = 0.0;  // median rates of the inputs
  double deviceRateHz = 0.0;
};

// Throws rb::Error when a record has < 2 samples, non-increasing or non-finite time,
// the records do not overlap, or the overlap needs more than 1e8 grid samples.
AlignedPair alignRecords(const TimedSeries& reference, const TimedSeries& device,
                         const AlignOptions& options = {});

// Median sample rate of a record, in Hz.
double medianRate(const TimedSeries& record);

// Linear interpolation of a record at increasing times t0 + k/rate, k < count.
std::vector<double> interpolateLinear(const TimedSeries& record, double t0, double rateHz,
                                      std::size_t count);

}  // namespace rb::dsp
