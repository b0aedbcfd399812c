#pragma once
// The reference values an electronic inclinometer to IMO MSC.363(92) is checked against,
// computed from the stand's encoder record by the standard's definitions (docs/imo-profile.md):
//  - roll period: the time between two successive maxima of heel on the same side;
//  - roll amplitude to port / to starboard: the largest heel reached on that side in one
//    excursion, measured from upright, as a positive number;
//  - actual heel: the mean heel over a window (the instrument's heel angle is its low-passed
//    angle; with no list and a symmetric roll it is about 0).
// Peak rule, robust to noise and small ripples: the record is split into excursions by the
// crossings of the mean heel with a hysteresis of h = max(hysteresis_deg, share x the typical
// half-range); an excursion to starboard runs from an upward crossing of mean + h to the next
// downward crossing of mean - h, and its maximum is one starboard peak; likewise to port. Ripple
// smaller than 2h never makes a peak. The maximum is the vertex of the least-squares parabola
// through the crest: the contiguous samples around the largest one within crestShare (5 %) of
// its height above the mean. On a sine that is +-18 deg of phase, where the parabola's vertex
// errs by 4e-5 of the amplitude; a noisy instrument's maximum is placed from many samples,
// not from the one its noise lifted highest.
#include <vector>

#include "dsp/series.h"

namespace rb::program {

struct RollPeak {
  double time_s = 0;
  double heel_deg = 0;  // signed: positive to starboard
  bool starboard = false;
  double endTime_s = 0;  // the excursion ended (the opposite threshold was crossed): known then
};

struct RollPeriod {
  double time_s = 0;  // the later of the two maxima: when the period is known
  double period_s = 0;
  bool starboard = false;  // which side's maxima
};

struct RollCycleOptions {
  double hysteresis_deg = 0.2;   // floor of h
  double hysteresisShare = 0.1;  // h is at least this share of the median half-range
  double crestShare = 0.05;      // the crest fitted for a maximum (share of its height)
};

struct RollCycles {
  double meanHeel_deg = 0;
  double hysteresis_deg = 0;
  std::vector<RollPeak> peaks;      // alternate sides, in time order
  std::vector<RollPeriod> periods;  // from both sides, in time order
};

// heel: the stand's angle (deg) against time (s), increasing times. Throws rb::Error naming the
// problem when the record is too short (fewer than 8 samples) or not increasing.
RollCycles rollCycles(const dsp::TimedSeries& heel, const RollCycleOptions& options = {});

// The latest period (either side) and the latest amplitude of each side known at time t, as an
// instrument reports them at t (NaN when none is known yet). Amplitudes are measured from
// upright: to port -heel at the port peak, to starboard +heel at the starboard peak (negative
// when a list keeps the ship from reaching that side).
struct RollState {
  double period_s, amplitudePort_deg, amplitudeStarboard_deg;
};
RollState rollStateAt(const RollCycles& cycles, double time_s);

}  // namespace rb::program
