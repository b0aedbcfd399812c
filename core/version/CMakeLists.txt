# rollbench_version: the software version and git hash, for --version, sessions and protocols.
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/version/version.h @ONLY)
add_library(rollbench_version INTERFACE)
target_include_directories(rollbench_version INTERFACE ${CMAKE_CURRENT_BINARY_DIR}/generated)
