# The version comes from git: the newest tag vX.Y.Z if any, else 0.1.0, plus the commit hash.
set(ROLLBENCH_VERSION_NUMBER "0.1.0")
set(ROLLBENCH_GIT_HASH "unknown")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS "${CMAKE_CURRENT_LIST_DIR}/../.git")
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --tags --match "v[0-9]*" --abbrev=0
                  WORKING_DIRECTORY "${CMAKE_CURRENT_LIST_DIR}/.."
                  OUTPUT_VARIABLE _tag OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(_tag MATCHES "^v([0-9]+\\.[0-9]+\\.[0-9]+)")
    set(ROLLBENCH_VERSION_NUMBER "${CMAKE_MATCH_1}")
  endif()
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD
                  WORKING_DIRECTORY "${CMAKE_CURRENT_LIST_DIR}/.."
                  OUTPUT_VARIABLE _hash OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(_hash)
    set(ROLLBENCH_GIT_HASH "${_hash}")
  endif()
endif()
