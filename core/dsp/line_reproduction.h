#pragma once
// How well a record reproduces the lines of a multisine (the stand's reproduction of its
// program, for the "target reproduction" input of the uncertainty budget, uncertainty.h). Over
// a span of whole cycles of every line, each line's amplitude is the record's projection on
// cos and sin at its frequency; the relative error of its variance is r_k = A'_k^2 / A_k^2 - 1,
// and the result is the variance-weighted RMS, sqrt(sum A_k^2 r_k^2 / sum A_k^2).
#include <optional>
#include <vector>

#include "dsp/series.h"

namespace rb::dsp {

struct Line {
  double frequency_hz = 0.0;
  double amplitude = 0.0;  // as programmed
};

// record: the samples over [from_s, to_s], a span that holds whole cycles of every line.
// nullopt when the record holds fewer than 16 samples or no line has an amplitude.
std::optional<double> lineReproductionError(const TimedSeries& record, double from_s,
                                            const std::vector<Line>& lines);

}  // namespace rb::dsp
