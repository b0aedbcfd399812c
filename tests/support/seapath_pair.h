#pragma once
// The real NBP1406 Seapath pair (tests/data/field): two co-located Seapath units' roll, one
// file each ("330" and "200"), as records to import into a session.
#include "io/csv_reader.h"
#include "session/session_import.h"
#include "test_data.h"

namespace rb::test {

inline QString seapathPairFile(const QString& which) {
  return dataPath("field/openrvdas_NBP1406_seapath" + which +
                  "/psxn23_roll_pitch_heading_heave.csv");
}

// One unit's roll as a record named `name`; throws (naming the file and line) on a bad file.
inline session::ImportedRecord seapathRecord(const QString& which, const QString& name) {
  const QString path = seapathPairFile(which);
  io::CsvOptions options;
  options.valueColumn = "roll_deg";
  return {io::readAngleRecord(path.toStdString(), options).series, name, path};
}

}  // namespace rb::test
