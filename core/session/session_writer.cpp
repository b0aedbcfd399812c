#include "session/session_writer.h"

#include <QFileInfo>
#include <QJsonDocument>
#include <QUuid>
#include <cmath>

#include "session/audit_chain.h"
#include "session/file_seal.h"
#include "session/integrity.h"
#include "session/metadata_store.h"
#include "session/schema.h"
#include "session/writer_state.h"
#include "version/version.h"

namespace rb::session {
namespace {

QString compact(const QJsonObject& o) {
  return QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Compact));
}

QJsonObject keysJson(const QMap<QString, QString>& keys) {
  QJsonObject o;
  for (auto it = keys.cbegin(); it != keys.cend(); ++it) o[it.key()] = it.value();
  return o;
}

std::unique_ptr<SessionWriter::Impl> makeImpl(const QString& path, const WriterOptions& options) {
  if (options.commitInterval_ms < 1 || options.commitInterval_ms > 100)
    throw SessionError("SessionWriter: commitInterval_ms must be 1..100, not " +
                       std::to_string(options.commitInterval_ms));
  auto d = std::make_unique<SessionWriter::Impl>();
  d->path = path;
  d->options = options;
  return d;
}

void applySizeLimit(SessionWriter::Impl& d) {
  if (d.options.maxFileBytes <= 0) return;
  const qint64 pageSize = sql::scalar(d.db(), QStringLiteral("PRAGMA page_size")).toLongLong();
  const qint64 pages = std::max<qint64>(1, d.options.maxFileBytes / pageSize);
  sql::run(d.db(), QStringLiteral("PRAGMA max_page_count = %1").arg(pages));
}

}  // namespace

SessionWriter::SessionWriter(std::unique_ptr<Impl> impl) : d_(std::move(impl)) {}

SessionWriter::~SessionWriter() {
  close();
}

std::unique_ptr<SessionWriter> SessionWriter::create(const QString& path,
                                                     const SessionMetadata& metadata,
                                                     const WriterOptions& options) {
  // A stale log would be replayed into the new file.
  if (QFileInfo::exists(path + "-wal"))
    throw SessionError(path.toStdString() + ": exists already; a session is never overwritten");
  return create(LiveLock::claimNew(path), metadata, options);
}

std::unique_ptr<SessionWriter> SessionWriter::create(LiveLock claim,
                                                     const SessionMetadata& metadata,
                                                     const WriterOptions& options) {
  const QString path = claim.path();
  if (!claim.held()) throw SessionError(path.toStdString() + ": create(): the claim is not held");
  auto d = makeImpl(path, options);
  d->lock = std::move(claim);
  d->actor = options.actor.isEmpty() ? metadata.operatorName : options.actor;
  d->sessionId = QUuid::createUuid().toString(QUuid::WithoutBraces);
  d->connection = std::make_unique<sql::Connection>(path, false);
  schema::configureNewFile(d->db());
  schema::configureWriter(d->db());
  applySizeLimit(*d);
  d->ensureTransaction();
  schema::create(d->db());
  QMap<QString, QString> keys = metadataToKeys(metadata);
  keys[schema::kSchemaVersionKey] = QString::number(kSchemaVersion);
  keys[schema::kSessionIdKey] = d->sessionId;
  keys[schema::kCreatedKey] = sql::utcNow();
  keys[schema::kSoftwareKey] = QString::fromLatin1(rb::kVersion);
  keys[schema::kGitHashKey] = QString::fromLatin1(rb::kGitHash);
  keys[schema::kStateKey] = QStringLiteral("recording");
  for (auto it = keys.cbegin(); it != keys.cend(); ++it) storeKey(d->db(), it.key(), it.value());
  appendAudit(d->db(), d->actor, QStringLiteral("session.create"), compact(keysJson(keys)));
  d->commit();
  d->startTimerIfEventLoop();
  return std::unique_ptr<SessionWriter>(new SessionWriter(std::move(d)));
}

std::unique_ptr<SessionWriter> SessionWriter::openForAppend(const QString& path,
                                                            const WriterOptions& options) {
  LiveLock lock = LiveLock::acquire(path);  // before anything reads or writes the file
  IntegrityReport report;
  checkFileLevel(path, report);
  if (!report.ok())
    throw SessionError(path.toStdString() + ": refusing to append to a damaged session: " +
                       report.issues.front().what.toStdString());
  auto d = makeImpl(path, options);
  d->lock = std::move(lock);
  d->connection = std::make_unique<sql::Connection>(path, false);
  checkApplicationId(d->db());
  const auto keys = loadMetadataKeys(d->db());
  // Version 1 files are upgraded: closing records the version 2 content digest.
  const int version = keys.value(schema::kSchemaVersionKey).toInt();
  if (version < 1 || version > kSchemaVersion)
    throw SessionError(path.toStdString() + ": schema version " +
                       keys.value(schema::kSchemaVersionKey).toStdString() +
                       " cannot be appended to");
  d->sessionId = keys.value(schema::kSessionIdKey);
  d->actor = options.actor.isEmpty() ? keys.value("operator") : options.actor;
  d->recovering = keys.value(schema::kStateKey) == QLatin1String("recording");
  schema::configureWriter(d->db());
  applySizeLimit(*d);
  sql::run(d->db(), QStringLiteral("PRAGMA user_version = 0"));  // unsealed until closed
  d->ensureTransaction();
  storeKey(d->db(), schema::kStateKey, QStringLiteral("reviewing"));
  appendAudit(d->db(), d->actor, QStringLiteral("session.reopen"),
              QStringLiteral("previous state: %1").arg(keys.value(schema::kStateKey)));
  d->commit();
  return std::unique_ptr<SessionWriter>(new SessionWriter(std::move(d)));
}

const QString& SessionWriter::path() const {
  return d_->path;
}
const QString& SessionWriter::sessionId() const {
  return d_->sessionId;
}
bool SessionWriter::failed() const {
  return !d_->failure.isEmpty();
}
QString SessionWriter::failure() const {
  return d_->failure;
}

void SessionWriter::updateMetadata(const SessionMetadata& metadata) {
  const auto keys = metadataToKeys(metadata);
  d_->guarded([&] {
    d_->ensureTransaction();
    storeDescriptiveKeys(d_->db(), keys);
    appendAudit(d_->db(), d_->actor, QStringLiteral("metadata.update"), compact(keysJson(keys)));
    d_->commit();
  });
}

StreamId SessionWriter::addStream(const StreamSpec& spec) {
  if (spec.name.isEmpty()) throw SessionError("addStream(): a stream needs a name");
  for (const auto& [id, s] : d_->streams)
    if (s.name == spec.name)
      throw SessionError("addStream(): stream '" + spec.name.toStdString() + "' exists already");
  StreamId id = 0;
  const bool ok = d_->guarded([&] {
    d_->ensureTransaction();
    QSqlQuery q =
        sql::run(d_->db(),
                 QStringLiteral("INSERT INTO streams (name, role, unit, source,"
                                " nominal_rate_hz, created_utc) VALUES (?, ?, ?, ?, ?, ?)"),
                 {spec.name, roleName(spec.role), spec.unit, spec.source, spec.nominalRate_hz,
                  sql::utcNow()});
    id = q.lastInsertId().toLongLong();
    appendAudit(d_->db(), d_->actor, QStringLiteral("stream.add"),
                QStringLiteral("%1 (%2, %3)").arg(spec.name, roleName(spec.role), spec.source));
    d_->commit();
  });
  if (!ok)
    throw SessionError(d_->path.toStdString() +
                       ": cannot add a stream: " + d_->failure.toStdString());
  d_->streams[id].name = spec.name;
  return id;
}

bool SessionWriter::append(StreamId stream, std::span<const double> time_s,
                           std::span<const double> value) {
  const auto it = d_->streams.find(stream);
  if (it == d_->streams.end())
    throw SessionError("append(): no stream with id " + std::to_string(stream));
  if (time_s.size() != value.size())
    throw SessionError("append(): stream '" + it->second.name.toStdString() +
                       "': " + std::to_string(time_s.size()) + " times but " +
                       std::to_string(value.size()) + " values");
  if (!d_->failure.isEmpty() || d_->closed) return false;
  if (time_s.empty()) return true;
  double previous = it->second.lastTime_s;
  for (std::size_t i = 0; i < time_s.size(); ++i) {
    if (!std::isfinite(time_s[i]) || !(time_s[i] > previous))
      throw SessionError("append(): stream '" + it->second.name.toStdString() + "': time " +
                         std::to_string(time_s[i]) + " s is not after " + std::to_string(previous) +
                         " s");
    previous = time_s[i];
  }
  return d_->guarded([&] {
    StreamBuffer& s = it->second;
    const auto maxSamples = static_cast<std::size_t>(std::max(1, d_->options.maxChunkSamples));
    for (std::size_t done = 0; done < time_s.size();) {
      const std::size_t n = std::min(maxSamples - s.time_s.size(), time_s.size() - done);
      d_->bufferSamples(s, time_s.subspan(done, n), value.subspan(done, n));
      done += n;
      if (s.time_s.size() >= maxSamples ||
          s.time_s.back() - s.time_s.front() >= d_->options.chunkSpan_s)
        d_->writeChunk(stream, s);
    }
    if (d_->commitDue()) d_->flushBuffers(), d_->commit();
  });
}

bool SessionWriter::append(StreamId stream, double time_s, double value) {
  return append(stream, std::span<const double>(&time_s, 1), std::span<const double>(&value, 1));
}

void SessionWriter::flush() {
  d_->guarded([this] { d_->flushBuffers(), d_->commit(); });
}

void SessionWriter::poll() {
  d_->guarded([this] {
    if (d_->commitDue()) d_->flushBuffers(), d_->commit();
  });
}

void SessionWriter::close() {
  if (d_->closed) return;
  d_->finish();
}

}  // namespace rb::session
