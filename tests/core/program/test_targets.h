#pragma once
// Targets shared by the program tests: a JONSWAP-based roll spectrum and the real LMG1903 record.
#include <QString>
#include <QTest>

#include "io/csv_reader.h"
#include "program/record_spectrum.h"
#include "program/roll_response.h"
#include "test_data.h"

namespace rb::program::testing {

inline dsp::Spectrum jonswapRoll() {
  // A moderate sea (Hs 3 m, Tp 10 s) on a small ship (roll period 12 s, 8 % damping).
  const SeaSpectrum sea({SeaModel::Jonswap, 3.0, 10.0, 3.3});
  return rollSpectrum(sea, {12.0, 0.08, 1.0}, 1.0, 0.0005);
}

inline QString lmg1903Path() {
  return test::dataPath("field/openrvdas_LMG1903_seapath/psxn23_roll_pitch_heading_heave.csv");
}

// Throws io::CsvError naming the file when it is missing or bad: call it through RB_LOAD.
inline io::AngleRecord lmg1903Roll() {
  io::CsvOptions csv;
  csv.valueColumn = "roll_deg";
  csv.timeColumn = "t_rel_s";
  return io::readAngleRecord(lmg1903Path().toStdString(), csv);
}

}  // namespace rb::program::testing
