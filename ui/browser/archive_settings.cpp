#include "browser/archive_settings.h"

#include <QSettings>

#include "archive/archive_connection.h"

namespace rb::ui {

ArchiveSettings ArchiveSettings::load() {
  QSettings s;
  return {s.value("archive/url").toString(), s.value("archive/pushOnClose", false).toBool()};
}

void ArchiveSettings::save() const {
  if (!url.trimmed().isEmpty()) archive::parseConnectionUrl(url);  // refuses a password
  QSettings s;
  s.setValue("archive/url", url.trimmed());
  s.setValue("archive/pushOnClose", pushOnClose);
}

}  // namespace rb::ui
