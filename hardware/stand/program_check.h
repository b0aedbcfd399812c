#pragma once
// The safety rule: a program is checked against the stand's limits before the first PROG line
// goes out. The motion (program/program_eval.h, ramps included) is sampled at checkRate() and
// its peak angle, rate and acceleration compared with the limits; every harmonic must lie in
// the stand's band (a waveform's high frequencies show in its rate and acceleration). Plain C++.
#include <string>
#include <vector>

#include "program/stand_program.h"

namespace rb::hw {

// Everything that breaks a limit, one message per kind; empty when the program is safe.
// A program with no motion, a non-positive duration or a bad waveform is refused as well.
std::vector<std::string> programViolations(const program::StandProgram& p,
                                           const program::StandLimits& limits);

}  // namespace rb::hw
