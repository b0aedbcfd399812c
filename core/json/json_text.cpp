#include "json/json_text.h"

#include <QJsonDocument>
#include <array>
#include <charconv>
#include <cmath>

namespace rb::json {

void appendNumber(std::string& out, double value) {
  if (!std::isfinite(value)) {
    out += "null";
    return;
  }
  std::array<char, 32> buffer;  // the shortest round-trip form needs at most 24
  const auto end = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value).ptr;
  out.append(buffer.data(), end);
}

void appendNumberArray(std::string& out, std::span<const double> values) {
  out.reserve(out.size() + 24 * values.size() + 2);
  out += '[';
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) out += ',';
    appendNumber(out, values[i]);
  }
  out += ']';
}

std::string numberColumnsText(
    std::initializer_list<std::pair<const char*, std::span<const double>>> columns) {
  std::string out = "{";
  for (const auto& [name, values] : columns) {
    if (out.size() > 1) out += ',';
    out.append("\"").append(name).append("\":");
    appendNumberArray(out, values);
  }
  out += '}';
  return out;
}

namespace {

// The text of `object` with `members` added, handed to `put` piece by piece.
template <typename Put>
void compactPieces(const QJsonObject& object, const std::vector<RawMember>& members, Put put) {
  const QByteArray own = QJsonDocument(object).toJson(QJsonDocument::Compact);
  put(std::string_view(own.constData(), static_cast<std::size_t>(own.size()) - 1));  // no '}'
  bool first = object.isEmpty();
  for (const auto& [key, text] : members) {
    put(first ? "\"" : ",\"");
    put(key);
    put("\":");
    put(text);
    first = false;
  }
  put("}");
}

}  // namespace

std::string compactTextWith(const QJsonObject& object, const std::vector<RawMember>& members) {
  std::string out;
  compactPieces(object, members, [&out](std::string_view piece) { out.append(piece); });
  return out;
}

bool writeCompactWith(std::FILE* out, const QJsonObject& object,
                      const std::vector<RawMember>& members) {
  bool written = true;
  compactPieces(object, members, [&](std::string_view piece) {
    written = written && std::fwrite(piece.data(), 1, piece.size(), out) == piece.size();
  });
  return written;
}

}  // namespace rb::json
