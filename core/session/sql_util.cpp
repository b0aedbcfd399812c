#include "session/sql_util.h"

#include <QDateTime>
#include <QSqlError>
#include <QUuid>

#include "session/session_types.h"

namespace rb::session::sql {
namespace {

QString describe(const QSqlError& e) {
  QString text = e.databaseText().isEmpty() ? e.text() : e.databaseText();
  if (!e.nativeErrorCode().isEmpty())
    text += QStringLiteral(" (SQLite %1)").arg(e.nativeErrorCode());
  return text;
}

bool execute(Connection& c, QSqlQuery& q, const QString& sql,
             std::initializer_list<QVariant> values, QString* error) {
  if (!q.prepare(sql)) {
    *error =
        QStringLiteral("%1: cannot prepare '%2': %3").arg(c.path(), sql, describe(q.lastError()));
    return false;
  }
  for (const auto& v : values) {
    // A null QString would bind as SQL NULL; text columns are NOT NULL and hold '' instead.
    const bool nullText = v.metaType() == QMetaType::fromType<QString>() && v.toString().isNull();
    q.addBindValue(nullText ? QVariant(QStringLiteral("")) : v);
  }
  if (!q.exec()) {
    *error = QStringLiteral("%1: '%2' failed: %3").arg(c.path(), sql, describe(q.lastError()));
    return false;
  }
  return true;
}

}  // namespace

Connection::Connection(const QString& path, bool readOnly)
    : path_(path),
      name_(QStringLiteral("rbsession-") + QUuid::createUuid().toString(QUuid::WithoutBraces)) {
  db_ = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name_);
  db_.setDatabaseName(path);
  // A file locked by another connection is waited for at most 2 s (SQLite's busy timeout), then
  // reported as an error: a recording never blocks longer on someone else's lock.
  db_.setConnectOptions(readOnly ? QStringLiteral("QSQLITE_OPEN_READONLY;QSQLITE_BUSY_TIMEOUT=2000")
                                 : QStringLiteral("QSQLITE_BUSY_TIMEOUT=2000"));
  if (!db_.open()) {
    const QString why = describe(db_.lastError());
    close();
    throw SessionError(path.toStdString() + ": cannot open with SQLite: " + why.toStdString());
  }
}

Connection::~Connection() {
  close();
}

void Connection::close() {
  if (name_.isEmpty()) return;
  if (db_.isOpen()) db_.close();
  db_ = QSqlDatabase();
  QSqlDatabase::removeDatabase(name_);
  name_.clear();
}

QSqlQuery run(Connection& c, const QString& sql, std::initializer_list<QVariant> values) {
  QSqlQuery q(c.db());
  QString error;
  if (!execute(c, q, sql, values, &error)) throw SessionError(error.toStdString());
  return q;
}

bool tryRun(Connection& c, const QString& sql, QString* error,
            std::initializer_list<QVariant> values) {
  QSqlQuery q(c.db());
  return execute(c, q, sql, values, error);
}

QVariant scalar(Connection& c, const QString& sql, std::initializer_list<QVariant> values) {
  QSqlQuery q = run(c, sql, values);
  return q.next() ? q.value(0) : QVariant();
}

QString utcNow() {
  return QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs);
}

}  // namespace rb::session::sql
