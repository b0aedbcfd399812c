#include "session/session_types.h"

#include <algorithm>
#include <array>
#include <utility>

namespace rb::session {
namespace {

template <typename Enum, std::size_t N>
std::optional<Enum> parseName(const std::array<std::pair<Enum, const char*>, N>& table,
                              const QString& name) {
  for (const auto& [value, text] : table)
    if (name == QLatin1String(text)) return value;
  return std::nullopt;
}

template <typename Enum, std::size_t N>
QString nameOf(const std::array<std::pair<Enum, const char*>, N>& table, Enum value) {
  for (const auto& [v, text] : table)
    if (v == value) return QString::fromLatin1(text);
  return {};
}

constexpr std::array<std::pair<StreamRole, const char*>, 5> kRoles{{
    {StreamRole::Reference, "reference"},
    {StreamRole::Device, "device"},
    {StreamRole::Command, "command"},
    {StreamRole::Field, "field"},
    {StreamRole::Other, "other"},
}};

constexpr std::array<std::pair<RunKind, const char*>, 5> kKinds{{
    {RunKind::Linearity, "linearity"},
    {RunKind::Dynamic, "dynamic"},
    {RunKind::Trial, "trial"},
    {RunKind::Other, "other"},
    {RunKind::Rest, "rest"},
}};

constexpr std::array<std::pair<RunStatus, const char*>, 4> kStatuses{{
    {RunStatus::Running, "running"},
    {RunStatus::Completed, "completed"},
    {RunStatus::Interrupted, "interrupted"},
    {RunStatus::Failed, "failed"},
}};

}  // namespace

QString roleName(StreamRole role) {
  return nameOf(kRoles, role);
}
std::optional<StreamRole> parseRole(const QString& name) {
  return parseName(kRoles, name);
}
QString kindName(RunKind kind) {
  return nameOf(kKinds, kind);
}
std::optional<RunKind> parseKind(const QString& name) {
  return parseName(kKinds, name);
}
QString statusName(RunStatus status) {
  return nameOf(kStatuses, status);
}
std::optional<RunStatus> parseStatus(const QString& name) {
  return parseName(kStatuses, name);
}

bool IntegrityReport::ok() const {
  return std::none_of(issues.begin(), issues.end(), [](const IntegrityIssue& i) {
    return i.severity == IntegrityIssue::Severity::Error;
  });
}

void IntegrityReport::add(IntegrityIssue::Severity severity, const QString& where,
                          const QString& what) {
  issues.push_back({severity, where, what});
}

}  // namespace rb::session
