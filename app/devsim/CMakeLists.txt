# rollbench-devsim: the device emulator (hardware/emulator) as a program.
add_executable(rollbench-devsim main.cpp)
target_link_libraries(rollbench-devsim PRIVATE rollbench_hardware rollbench_version Qt6::Core)
rollbench_apply_warnings(rollbench-devsim)
install(TARGETS rollbench-devsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
