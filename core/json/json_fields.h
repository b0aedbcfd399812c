#pragma once
// Checked reading of a JSON object: every failure names the document and the field's path
// ("prog.json: harmonics[3].frequency_hz: must be positive") and throws rb::Error.
#include <QJsonArray>
#include <QJsonObject>
#include <string>

namespace rb::json {

class Fields {
 public:
  Fields(QJsonObject object, std::string source, std::string path = {});

  bool has(const char* key) const { return object_.contains(key); }
  double number(const char* key) const;       // a finite number
  double positive(const char* key) const;     // > 0
  double nonNegative(const char* key) const;  // >= 0
  bool boolean(const char* key) const;
  std::string text(const char* key) const;
  QJsonArray array(const char* key) const;
  Fields object(const char* key) const;
  // Element i of an array read from key: an object, or a finite number.
  Fields item(const QJsonArray& array, qsizetype i, const char* key) const;
  double element(const QJsonArray& array, qsizetype i, const char* key) const;

  [[noreturn]] void fail(const std::string& key, const std::string& why) const;

 private:
  QJsonValue value(const char* key) const;
  QJsonObject object_;
  std::string source_, path_;
};

}  // namespace rb::json
