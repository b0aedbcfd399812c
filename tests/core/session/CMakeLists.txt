# Tests of rollbench_session: round trip, review, crash (SIGKILL), live and killed sessions,
# damage, disk full.
rollbench_add_test(session_store SOURCES tst_session_store.cpp LIBS rollbench_session rollbench_io rollbench_version)

add_executable(session_crash_child crash_child.cpp)
target_link_libraries(session_crash_child PRIVATE rollbench_session)
rollbench_apply_warnings(session_crash_child)
rollbench_add_test(session_crash SOURCES tst_session_crash.cpp LIBS rollbench_session TIMEOUT 600)
target_compile_definitions(tst_session_crash PRIVATE SESSION_CRASH_CHILD="$<TARGET_FILE:session_crash_child>")
add_dependencies(tst_session_crash session_crash_child)
rollbench_add_test(session_damage SOURCES tst_session_damage.cpp LIBS rollbench_session TIMEOUT 600)
rollbench_add_test(session_live SOURCES tst_session_live.cpp LIBS rollbench_session TIMEOUT 300)
target_compile_definitions(tst_session_live PRIVATE SESSION_CRASH_CHILD="$<TARGET_FILE:session_crash_child>")
add_dependencies(tst_session_live session_crash_child)
rollbench_add_test(session_evidence SOURCES tst_session_evidence.cpp LIBS rollbench_session)
rollbench_add_test(session_verdict SOURCES tst_session_verdict.cpp LIBS rollbench_session)
rollbench_add_test(session_rest_noise SOURCES tst_session_rest_noise.cpp
  LIBS rollbench_session rollbench_report)
