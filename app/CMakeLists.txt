# app: the executables (composition roots). See README.md.
add_subdirectory(cli)
