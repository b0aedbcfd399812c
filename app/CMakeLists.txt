# app: the executables (composition roots). See README.md.
add_subdirectory(cli)
add_subdirectory(devsim)
if(ROLLBENCH_BUILD_GUI)
  add_subdirectory(gui)
endif()
