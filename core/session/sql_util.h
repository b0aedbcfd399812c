#pragma once
// Small helpers around QtSql: one uniquely named connection per owner (QtSql connections are
// per thread), statements that throw SessionError naming the file and the SQL on failure.
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QString>
#include <QVariant>
#include <initializer_list>

namespace rb::session::sql {

class Connection {
 public:
  // readOnly: SQLite opens the file with SQLITE_OPEN_READONLY and never writes it.
  Connection(const QString& path, bool readOnly);
  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  QSqlDatabase& db() { return db_; }
  const QString& path() const { return path_; }
  void close();  // closes and removes the connection; idempotent

 private:
  QString path_, name_;
  QSqlDatabase db_;
};

// Runs sql with positional bindings; throws SessionError("<file>: <what>: <sqlite error>").
QSqlQuery run(Connection& c, const QString& sql, std::initializer_list<QVariant> values = {});
// The same, returning false and the message instead of throwing.
bool tryRun(Connection& c, const QString& sql, QString* error,
            std::initializer_list<QVariant> values = {});
// The first column of the first row, or an invalid QVariant when there is no row.
QVariant scalar(Connection& c, const QString& sql, std::initializer_list<QVariant> values = {});

QString utcNow();  // ISO-8601 UTC with milliseconds and 'Z'

}  // namespace rb::session::sql
