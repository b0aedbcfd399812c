# rollbench-cli: the headless front end; every subcommand is one cmd_*.cpp.
add_executable(rollbench-cli
  main.cpp
  command_line.cpp
  cmd_analyze.cpp
)
target_link_libraries(rollbench-cli PRIVATE rollbench_io rollbench_json rollbench_version Qt6::Core Qt6::Gui)
rollbench_apply_warnings(rollbench-cli)
install(TARGETS rollbench-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
