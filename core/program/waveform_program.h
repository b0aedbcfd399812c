#pragma once
// Waveform programs (time-waveform replication): the field record itself, replayed.
// The record is resampled uniformly at rate_hz, its mean removed, band-limited to the stand's
// band by zeroing FFT bins outside [minFrequency_hz, maxFrequency_hz], cut to duration_s,
// and scaled down (with a warning) when its motion with the ramps would exceed a limit.
// Fidelity compares the Welch PSD of the program with that of the record in `bands` equal
// bands over the record's band holding 99 % of its variance (clipped to the stand's band).
#include <cstddef>
#include <optional>

#include "dsp/series.h"
#include "program/stand_program.h"

namespace rb::program {

struct WaveformOptions {
  double rate_hz = 10.0;             // sample rate of the program, > 2 x maxFrequency_hz
  std::optional<double> duration_s;  // default: the whole record
  double ramp_s = 10.0;              // 0 <= 2 ramp_s < duration
  std::size_t bands = 20;            // bands of the fidelity comparison, >= 1
  double limitMargin = 0.01;         // as SynthesisOptions::limitMargin
};

// record: at least 16 samples with increasing time. Throws rb::Error.
StandProgram makeWaveformProgram(const dsp::TimedSeries& record, const StandLimits& limits,
                                 const WaveformOptions& options = {});

}  // namespace rb::program
