# rollbench_archive: the lab's archive on PostgreSQL (QtCore + QtSql's QPSQL driver; libpq only to
# parse connection URLs). See README.md.
pkg_check_modules(LIBPQ REQUIRED IMPORTED_TARGET libpq)
add_library(rollbench_archive STATIC
  archive_connection.cpp
  archive_push.cpp
  archive_query.cpp
  archive_rows.cpp
  archive_schema.cpp
  archive_schema_v1.cpp
  archive_trend.cpp
  offline_queue.cpp
  session_facts.cpp
)
target_link_libraries(rollbench_archive PUBLIC rollbench_session Qt6::Core Qt6::Sql
  PRIVATE rollbench_version PkgConfig::LIBPQ)
rollbench_apply_warnings(rollbench_archive)
