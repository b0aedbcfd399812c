#include "common/app_settings.h"

#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>

namespace rb::ui {

AppSettings::AppSettings()
    : settings_(QSettings::IniFormat, QSettings::UserScope, "RollBench", "rollbench") {}

LabSettings AppSettings::lab() const {
  LabSettings lab;
  settings_.beginGroup("lab");
  lab.name = settings_.value("name").toString();
  lab.address = settings_.value("address").toString();
  lab.authorisingPersons = settings_.value("authorising_persons").toStringList();
  lab.certificatePath = settings_.value("certificate").toString();
  lab.nssDirectory = settings_.value("nss_directory").toString();
  settings_.endGroup();
  return lab;
}

void AppSettings::setLab(const LabSettings& lab) {
  settings_.beginGroup("lab");
  settings_.setValue("name", lab.name);
  settings_.setValue("address", lab.address);
  settings_.setValue("authorising_persons", lab.authorisingPersons);
  settings_.setValue("certificate", lab.certificatePath);
  settings_.setValue("nss_directory", lab.nssDirectory);
  settings_.endGroup();
}

QString AppSettings::language() const {
  return settings_.value("ui/language").toString();
}
void AppSettings::setLanguage(const QString& code) {
  settings_.setValue("ui/language", code);
}

QStringList AppSettings::recentSessions() const {
  QStringList kept;
  for (const QString& path : settings_.value("sessions/recent").toStringList()) {
    if (QFileInfo::exists(path)) kept << path;
  }
  return kept;
}

void AppSettings::addRecentSession(const QString& path) {
  QStringList list = recentSessions();
  const QString absolute = QFileInfo(path).absoluteFilePath();
  list.removeAll(absolute);
  list.prepend(absolute);
  while (list.size() > kRecentLimit) list.removeLast();
  settings_.setValue("sessions/recent", list);
}

void AppSettings::removeRecentSession(const QString& path) {
  QStringList list = recentSessions();
  list.removeAll(QFileInfo(path).absoluteFilePath());
  settings_.setValue("sessions/recent", list);
}

QVariantMap AppSettings::deviceSettings(const QString& driverId) const {
  return settings_.value("devices/" + driverId).toMap();
}

void AppSettings::setDeviceSettings(const QString& driverId, const QVariantMap& values) {
  settings_.setValue("devices/" + driverId, values);
}

QByteArray AppSettings::windowGeometry() const {
  return settings_.value("window/geometry").toByteArray();
}

void AppSettings::setWindowGeometry(const QByteArray& geometry) {
  settings_.setValue("window/geometry", geometry);
}

QString AppSettings::sessionFolder() const {
  const QString fallback = QDir(QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation))
                               .filePath("RollBench");
  return settings_.value("sessions/folder", fallback).toString();
}

void AppSettings::setSessionFolder(const QString& folder) {
  settings_.setValue("sessions/folder", folder);
}

}  // namespace rb::ui
