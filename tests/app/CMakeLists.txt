# Tests of the executables, run as a user runs them (QProcess).
rollbench_add_test(cli_analyze SOURCES tst_cli_analyze.cpp LIBS Qt6::Core)
target_compile_definitions(tst_cli_analyze PRIVATE ROLLBENCH_CLI="$<TARGET_FILE:rollbench-cli>")
add_dependencies(tst_cli_analyze rollbench-cli)

rollbench_add_test(demo SOURCES tst_demo.cpp LIBS Qt6::Core TIMEOUT 900)
target_compile_definitions(tst_demo PRIVATE ROLLBENCH_CLI="$<TARGET_FILE:rollbench-cli>")
add_dependencies(tst_demo rollbench-cli)

# The archive's CLI against a real PostgreSQL server the test starts (tests/support/pg_cluster.h).
rollbench_add_test(cli_archive SOURCES tst_cli_archive.cpp LIBS rollbench_archive rollbench_session TIMEOUT 600)
target_compile_definitions(tst_cli_archive PRIVATE ROLLBENCH_CLI="$<TARGET_FILE:rollbench-cli>")
add_dependencies(tst_cli_archive rollbench-cli)

rollbench_add_test(cli_uncertainty SOURCES tst_cli_uncertainty.cpp LIBS Qt6::Core)
target_compile_definitions(tst_cli_uncertainty PRIVATE ROLLBENCH_CLI="$<TARGET_FILE:rollbench-cli>")
add_dependencies(tst_cli_uncertainty rollbench-cli)

rollbench_add_test(cli_allan SOURCES tst_cli_allan.cpp LIBS Qt6::Core)
target_compile_definitions(tst_cli_allan PRIVATE ROLLBENCH_CLI="$<TARGET_FILE:rollbench-cli>")
add_dependencies(tst_cli_allan rollbench-cli)

rollbench_add_test(cli_session SOURCES tst_cli_session.cpp LIBS Qt6::Core TIMEOUT 600)
target_compile_definitions(tst_cli_session PRIVATE ROLLBENCH_CLI="$<TARGET_FILE:rollbench-cli>"
  SESSION_WRITER="$<TARGET_FILE:session_crash_child>")
add_dependencies(tst_cli_session rollbench-cli session_crash_child)

rollbench_add_test(cli_record SOURCES tst_cli_record.cpp LIBS Qt6::Core TIMEOUT 300)
target_compile_definitions(tst_cli_record PRIVATE ROLLBENCH_CLI="$<TARGET_FILE:rollbench-cli>"
  ROLLBENCH_DEVSIM="$<TARGET_FILE:rollbench-devsim>")
add_dependencies(tst_cli_record rollbench-cli rollbench-devsim)

rollbench_add_test(cli_bad_input SOURCES tst_cli_bad_input.cpp LIBS Qt6::Core)
target_compile_definitions(tst_cli_bad_input PRIVATE ROLLBENCH_CLI="$<TARGET_FILE:rollbench-cli>")
add_dependencies(tst_cli_bad_input rollbench-cli)

rollbench_add_test(cli_decode_hrm SOURCES tst_cli_decode_hrm.cpp LIBS Qt6::Core)
target_compile_definitions(tst_cli_decode_hrm PRIVATE ROLLBENCH_CLI="$<TARGET_FILE:rollbench-cli>")
add_dependencies(tst_cli_decode_hrm rollbench-cli)

rollbench_add_test(cli_predict SOURCES tst_cli_predict.cpp LIBS Qt6::Core)
target_compile_definitions(tst_cli_predict PRIVATE ROLLBENCH_CLI="$<TARGET_FILE:rollbench-cli>")
add_dependencies(tst_cli_predict rollbench-cli)
rollbench_add_test(demo_imo SOURCES tst_demo_imo.cpp LIBS Qt6::Core TIMEOUT 1200)
target_compile_definitions(tst_demo_imo PRIVATE ROLLBENCH_CLI="$<TARGET_FILE:rollbench-cli>")
add_dependencies(tst_demo_imo rollbench-cli)
# At 20x real time a host stall of 25 ms is half a second of device time: never beside another
# whole-test run (tests/ui: wizard_end_to_end, wizard_imo).
set_tests_properties(demo demo_imo PROPERTIES RESOURCE_LOCK simulators_at_speed)

# The lever arms stored with a session: session info, the protocol, predict --session (issue 15).
rollbench_add_test(cli_lever_arm SOURCES tst_cli_lever_arm.cpp LIBS rollbench_session)
target_compile_definitions(tst_cli_lever_arm PRIVATE ROLLBENCH_CLI="$<TARGET_FILE:rollbench-cli>")
add_dependencies(tst_cli_lever_arm rollbench-cli)
