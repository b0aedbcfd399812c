#pragma once
// The whole-file seal of a closed session: the CRC-32 of every byte of the database file, with
// the 4 bytes of SQLite's user_version field (offset 60) counted as zero, stored in that field.
// SQLite leaves user_version to the application. A closed file changes only through
// SessionWriter::openForAppend, which clears the seal first; so any flipped bit, truncation or
// edit of a sealed file is detected before SQLite reads a page.
#include <QString>
#include <cstdint>
#include <optional>

namespace rb::session {

inline constexpr std::uint32_t kApplicationId = 0x52425331;  // "RBS1", SQLite application_id

struct FileHeader {
  qint64 size = 0;
  std::uint32_t applicationId = 0;
  std::uint32_t seal = 0;  // user_version; 0: not sealed
  bool walMode = false;    // file format write version 2
  qint64 pageSize = 0;
  qint64 headerPages = 0;  // the in-header database size, when SQLite marks it valid
};

// Reads the 100-byte SQLite header; nullopt with *error set when the file is not one.
std::optional<FileHeader> readFileHeader(const QString& path, QString* error);
// The CRC as defined above; nullopt when the file cannot be read.
std::optional<std::uint32_t> computeSeal(const QString& path);
// Computes and stores the seal; the file must be closed by every SQLite connection.
bool writeSeal(const QString& path, QString* error);

}  // namespace rb::session
