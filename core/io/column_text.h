#pragma once
// One-column numeric text, as Stable32 and AllanTools write noise records: one value a line,
// lines starting with '#' (and blank lines) ignored. Errors name the file and the line.
#include <string>
#include <vector>

namespace rb::io {

// Throws CsvError ("FILE:LINE: 'abc' is not a number", "FILE: cannot open", "FILE: no values").
std::vector<double> readColumnText(const std::string& path);

}  // namespace rb::io
