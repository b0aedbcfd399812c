#pragma once
// Reading chunk rows from a possibly damaged file: one sequential scan while SQLite can; after
// a read error, row by row by id, stepping over the rows that cannot be read, so that every
// chunk on a readable page is still recovered.
#include <QByteArray>
#include <QStringList>
#include <functional>
#include <optional>

#include "session/chunk_codec.h"
#include "session/sql_util.h"

namespace rb::session {

struct StoredChunk {
  qint64 id = 0, streamId = 0, seq = 0, count = 0;
  double first_s = 0, last_s = 0;
  QByteArray payload;
  qint64 crc = 0;
};

// Visits the chunks (of one stream, or all) in id order; read errors go to problems.
void scanChunks(sql::Connection& c, std::optional<qint64> streamId,
                const std::function<void(const StoredChunk&)>& visit, QStringList& problems);

// Decodes a chunk and checks its CRC, size and times; false with *why when it is not valid.
bool validateChunk(const StoredChunk& chunk, DecodedChunk& out, QString* why);

}  // namespace rb::session
