# Tests of rollbench_archive against a real PostgreSQL 15 server the test starts
# (tests/support/pg_cluster.h). A server that cannot start fails the test; it never skips.
rollbench_add_test(archive SOURCES tst_archive.cpp LIBS rollbench_archive rollbench_session TIMEOUT 600)
