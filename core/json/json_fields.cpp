#include "json/json_fields.h"

#include <cmath>

#include "dsp/error.h"

namespace rb::json {

Fields::Fields(QJsonObject object, std::string source, std::string path)
    : object_(std::move(object)), source_(std::move(source)), path_(std::move(path)) {}

void Fields::fail(const std::string& key, const std::string& why) const {
  throw Error(source_ + ": " + path_ + key + ": " + why);
}

QJsonValue Fields::value(const char* key) const {
  if (!object_.contains(key)) fail(key, "missing");
  return object_.value(key);
}

double Fields::number(const char* key) const {
  const QJsonValue v = value(key);
  if (!v.isDouble() || !std::isfinite(v.toDouble())) fail(key, "must be a number");
  return v.toDouble();
}

double Fields::positive(const char* key) const {
  const double v = number(key);
  if (!(v > 0.0)) fail(key, "must be positive");
  return v;
}

double Fields::nonNegative(const char* key) const {
  const double v = number(key);
  if (v < 0.0) fail(key, "must not be negative");
  return v;
}

bool Fields::boolean(const char* key) const {
  const QJsonValue v = value(key);
  if (!v.isBool()) fail(key, "must be true or false");
  return v.toBool();
}

std::string Fields::text(const char* key) const {
  const QJsonValue v = value(key);
  if (!v.isString()) fail(key, "must be a string");
  return v.toString().toStdString();
}

QJsonArray Fields::array(const char* key) const {
  const QJsonValue v = value(key);
  if (!v.isArray()) fail(key, "must be an array");
  return v.toArray();
}

Fields Fields::object(const char* key) const {
  const QJsonValue v = value(key);
  if (!v.isObject()) fail(key, "must be an object");
  return Fields(v.toObject(), source_, path_ + key + ".");
}

Fields Fields::item(const QJsonArray& array, qsizetype i, const char* key) const {
  const std::string name = std::string(key) + "[" + std::to_string(i) + "]";
  if (!array.at(i).isObject()) fail(name, "must be an object");
  return Fields(array.at(i).toObject(), source_, path_ + name + ".");
}

double Fields::element(const QJsonArray& array, qsizetype i, const char* key) const {
  const QJsonValue v = array.at(i);
  if (!v.isDouble() || !std::isfinite(v.toDouble()))
    fail(std::string(key) + "[" + std::to_string(i) + "]", "must be a number");
  return v.toDouble();
}

}  // namespace rb::json
