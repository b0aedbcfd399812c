#pragma once
// The demo's test plans. "paper": Gryazin & Belova's, 12 harmonic linearity runs (3, 5, 7, 10 s x
// 2, 5, 10 deg) and a 15-minute dynamic run. "quick" (the default, issue 14): stage 1 as three
// multisine runs (one per amplitude level, each carrying the four periods' tones), stage 2 as
// whole repeats of a program period chosen from the target spectrum's resolution, stopped at the
// first period boundary where the expanded uncertainty U of sigma is within the tolerance.
#include <QString>
#include <cstddef>
#include <optional>

#include "program/record_spectrum.h"

namespace rb::cli {

enum class DemoPlan { Quick, Paper };

std::optional<DemoPlan> parseDemoPlan(const QString& name);
QString demoPlanName(DemoPlan plan);

// Stage 2's program period (the rule, docs/operating-conditions.md "The demo's quick plan"): the
// shortest whole second T whose line spacing 1/T is at most 1/kLinesAcrossBand of the width of
// the band holding 95 % of the target's variance, i.e. the peak region carries at least that many
// lines; never finer than the target's own resolution (its Welch segment), beyond which the
// target says nothing more. LMG1903: band 0.0487-0.0943 Hz, 6 lines: T = 132 s. (8 lines, 176 s,
// left too coarse a stop: U's floor is 9.3 % of sigma, one period often just missed 10 %, and a
// second made 660 s of stand time; at 132 s the second period still ends within 10 minutes.)
inline constexpr double kLinesAcrossBand = 6.0;
double dynamicPeriod_s(const program::RecordSpectrum& target);

// The quick plan's stage 2 stops after the first whole period where U(sigma) <= kUncertainty-
// Tolerance x sigma, after at most kMaxDynamicPeriods periods (then the program's own end).
inline constexpr double kUncertaintyTolerance = 0.10;
inline constexpr std::size_t kMaxDynamicPeriods = 5;

}  // namespace rb::cli
