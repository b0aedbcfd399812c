#pragma once
// The archive's connection in QSettings ("archive/url", "archive/pushOnClose"). Never a password:
// a URL holding one is refused before it is stored, and the password comes from libpq's own
// ~/.pgpass, PGPASSFILE or a service file (docs/archive.md).
#include <QString>

namespace rb::ui {

struct ArchiveSettings {
  QString url;               // libpq URI or keyword=value; empty: no archive
  bool pushOnClose = false;  // push each finished test automatically

  static ArchiveSettings load();
  // Throws rb::archive::ArchiveError (the reason) for a URL libpq cannot parse or with a password.
  void save() const;
};

}  // namespace rb::ui
