# rollbench: the GUI executable, a composition root over rollbench_ui.
add_executable(rollbench main.cpp)
target_link_libraries(rollbench PRIVATE rollbench_ui)
target_compile_definitions(rollbench PRIVATE
  ROLLBENCH_SOURCE_DEMO_RECORD="${PROJECT_SOURCE_DIR}/resources/data/LMG1903_seapath_roll.csv"
  ROLLBENCH_INSTALLED_DEMO_RECORD="${CMAKE_INSTALL_FULL_DATADIR}/rollbench/data/LMG1903_seapath_roll.csv")
rollbench_apply_warnings(rollbench)
install(TARGETS rollbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
