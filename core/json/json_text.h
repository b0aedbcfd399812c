#pragma once
// Compact JSON text written directly, for arrays too large to go through QJsonArray quickly (a
// 900 k-sample analysis has 120 001-point spectra: QJsonArray and QJsonDocument spend more time
// on them than the analysis). Numbers are written in the shortest form that reads back to the
// same double, as QJsonDocument::Compact writes them; non-finite numbers as null, as Qt does.
#include <QJsonObject>
#include <cstdio>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace rb::json {

// One member of an object given as its key and its value's JSON text.
using RawMember = std::pair<std::string, std::string>;

void appendNumber(std::string& out, double value);
void appendNumberArray(std::string& out, std::span<const double> values);
// {"name":[...],...} from named columns.
std::string numberColumnsText(
    std::initializer_list<std::pair<const char*, std::span<const double>>> columns);

// The compact text of `object` with `members` added after its own members.
std::string compactTextWith(const QJsonObject& object, const std::vector<RawMember>& members);
// The same text written to `out` as it is made (the members' text is not copied again: a
// 15-min analysis's is ~5 MB); false when a write failed.
bool writeCompactWith(std::FILE* out, const QJsonObject& object,
                      const std::vector<RawMember>& members);

}  // namespace rb::json
