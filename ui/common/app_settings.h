#pragma once
// Everything the GUI remembers between runs, kept in QSettings (organisation "RollBench",
// application "rollbench"): the lab, the language, recent sessions, device settings and folders.
// Tests point QSettings at a temporary folder (QSettings::setPath) so $HOME is never touched.
#include <QSettings>
#include <QStringList>
#include <QVariantMap>

namespace rb::ui {

struct LabSettings {
  QString name;
  QString address;
  QStringList authorisingPersons;  // who may sign a protocol
  QString certificatePath;         // PKCS#12 file; empty: the self-signed test certificate
  QString nssDirectory;            // empty: the default under the app data folder
};

class AppSettings {
 public:
  AppSettings();

  LabSettings lab() const;
  void setLab(const LabSettings& lab);

  // "en", "ru", or empty to follow the system locale.
  QString language() const;
  void setLanguage(const QString& code);

  QStringList recentSessions() const;
  // Puts the path first, drops missing files, keeps at most kRecentLimit.
  void addRecentSession(const QString& path);
  // A file that failed to open leaves the list.
  void removeRecentSession(const QString& path);
  static constexpr int kRecentLimit = 8;

  // Values of a driver's self-describing settings, by driver id ("stand/serial", ...).
  QVariantMap deviceSettings(const QString& driverId) const;
  void setDeviceSettings(const QString& driverId, const QVariantMap& values);

  QByteArray windowGeometry() const;
  void setWindowGeometry(const QByteArray& geometry);

  QString sessionFolder() const;
  void setSessionFolder(const QString& folder);

 private:
  mutable QSettings settings_;
};

}  // namespace rb::ui
