#include "session/file_seal.h"

#include <QFile>
#include <QtEndian>
#include <span>

#include "session/chunk_codec.h"

namespace rb::session {
namespace {

constexpr qint64 kHeaderSize = 100;
constexpr qint64 kSealOffset = 60;
constexpr qint64 kReadBlock = 1 << 20;

}  // namespace

std::optional<FileHeader> readFileHeader(const QString& path, QString* error) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) {
    *error = QStringLiteral("cannot open (%1)").arg(file.errorString());
    return std::nullopt;
  }
  const QByteArray h = file.read(kHeaderSize);
  if (h.size() < kHeaderSize) {
    *error = QStringLiteral("%1 bytes long: truncated inside the SQLite header").arg(file.size());
    return std::nullopt;
  }
  if (!h.startsWith(QByteArrayLiteral("SQLite format 3\0"))) {
    *error = QStringLiteral("not an SQLite database (bad header)");
    return std::nullopt;
  }
  FileHeader out;
  out.size = file.size();
  out.seal = qFromBigEndian<std::uint32_t>(h.constData() + kSealOffset);
  out.applicationId = qFromBigEndian<std::uint32_t>(h.constData() + 68);
  out.walMode = h.at(18) == 2 || h.at(19) == 2;
  const auto pageField = qFromBigEndian<std::uint16_t>(h.constData() + 16);
  out.pageSize = pageField == 1 ? 65536 : pageField;
  const auto changeCounter = qFromBigEndian<std::uint32_t>(h.constData() + 24);
  if (changeCounter == qFromBigEndian<std::uint32_t>(h.constData() + 92))
    out.headerPages = qFromBigEndian<std::uint32_t>(h.constData() + 28);
  return out;
}

std::optional<std::uint32_t> computeSeal(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return std::nullopt;
  std::uint32_t crc = 0;
  qint64 offset = 0;
  while (!file.atEnd()) {
    QByteArray block = file.read(kReadBlock);
    if (block.isEmpty()) return std::nullopt;
    for (qint64 i = kSealOffset; i < kSealOffset + 4; ++i)
      if (i >= offset && i < offset + block.size()) block[i - offset] = 0;
    crc = crc32(std::span<const char>(block.constData(), block.size()), crc);
    offset += block.size();
  }
  return crc;
}

bool writeSeal(const QString& path, QString* error) {
  const auto crc = computeSeal(path);
  QFile file(path);
  if (!crc || !file.open(QIODevice::ReadWrite)) {
    *error = QStringLiteral("cannot seal %1 (%2)").arg(path, file.errorString());
    return false;
  }
  char bytes[4];
  qToBigEndian(*crc, bytes);
  if (!file.seek(kSealOffset) || file.write(bytes, 4) != 4 || !file.flush()) {
    *error = QStringLiteral("cannot seal %1 (%2)").arg(path, file.errorString());
    return false;
  }
  return true;
}

}  // namespace rb::session
