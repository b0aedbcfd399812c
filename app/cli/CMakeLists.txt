# rollbench-cli: the headless front end; every subcommand is one cmd_*.cpp, the demo's steps are
# in demo/.
#
# Two executables: rollbench-cli holds `analyze` and what every command shares, and links only
# QtCore and the engine; for every other command it executes rollbench-cli-commands, which links
# the ~75 shared libraries they need (PostgreSQL, poppler, QtGui, serial ports). A 15-min
# `analyze` no longer spends ~35 ms mapping and relocating libraries it never calls.
add_library(rollbench_cli_common STATIC command_line.cpp cli_records.cpp cli_dispatch.cpp
  cmd_analyze.cpp)
target_include_directories(rollbench_cli_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rollbench_cli_common PUBLIC rollbench_io rollbench_json rollbench_version
  Qt6::Core)
rollbench_apply_warnings(rollbench_cli_common)

add_executable(rollbench-cli-commands
  commands_main.cpp
  cli_password.cpp
  cli_stand.cpp
  cmd_allan.cpp
  cmd_archive.cpp
  cmd_archive_query.cpp
  cmd_decode.cpp
  cmd_demo.cpp
  cmd_devices.cpp
  cmd_linearity.cpp
  cmd_predict.cpp
  cmd_protocol.cpp
  cmd_record.cpp
  cmd_session.cpp
  cmd_session_edit.cpp
  cmd_session_info.cpp
  cmd_session_sign.cpp
  cmd_spectrum.cpp
  cmd_synthesize.cpp
  cmd_validate.cpp
  cmd_verify.cpp
  cmd_profile.cpp
  demo/demo_dynamic.cpp
  demo/demo_imo.cpp
  demo/demo_linearity.cpp
  demo/demo_plan.cpp
  demo/demo_protocol.cpp
  demo/demo_recording.cpp
  demo/demo_scenario.cpp
  demo/demo_session.cpp
  predict_report.cpp
)
target_compile_definitions(rollbench-cli-commands PRIVATE
  ROLLBENCH_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/resources/data")
target_link_libraries(rollbench-cli-commands PRIVATE rollbench_cli_common
  rollbench_archive rollbench_report rollbench_session rollbench_hardware rollbench_program rollbench_io
  rollbench_json rollbench_noise rollbench_version Qt6::Core Qt6::Gui)
rollbench_apply_warnings(rollbench-cli-commands)

# Installed, rollbench-cli-commands is in LIBEXECDIR/rollbench; rollbench-cli finds it relative to
# itself (or beside itself, as in the build tree).
set(rollbench_cli_commands_dir ${CMAKE_INSTALL_LIBEXECDIR}/rollbench)
file(RELATIVE_PATH rollbench_cli_commands_from_bin ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}
     ${CMAKE_INSTALL_PREFIX}/${rollbench_cli_commands_dir})
add_executable(rollbench-cli main.cpp)
target_compile_definitions(rollbench-cli PRIVATE
  ROLLBENCH_CLI_COMMANDS="$<TARGET_FILE_NAME:rollbench-cli-commands>"
  ROLLBENCH_CLI_COMMANDS_FROM_BIN="${rollbench_cli_commands_from_bin}")
target_link_libraries(rollbench-cli PRIVATE rollbench_cli_common)
rollbench_apply_warnings(rollbench-cli)
add_dependencies(rollbench-cli rollbench-cli-commands)  # tests run rollbench-cli, which runs it
install(TARGETS rollbench-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS rollbench-cli-commands RUNTIME DESTINATION ${rollbench_cli_commands_dir})
