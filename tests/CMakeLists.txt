# Tests: Qt Test executables, one folder per layer, all run by ctest under QT_QPA_PLATFORM=offscreen.

# rollbench_add_test(NAME SOURCES a.cpp ... LIBS lib ...): the executable tst_NAME, the ctest NAME.
function(rollbench_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS" ${ARGN})
  add_executable(tst_${name} ${T_SOURCES})
  target_link_libraries(tst_${name} PRIVATE ${T_LIBS} Qt6::Test)
  set_target_properties(tst_${name} PROPERTIES AUTOMOC ON)
  target_include_directories(tst_${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(tst_${name} PRIVATE
    ROLLBENCH_TEST_DATA="${ROLLBENCH_TEST_DATA}"
    ROLLBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  rollbench_apply_warnings(tst_${name})
  add_test(NAME ${name} COMMAND tst_${name})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  # Sanitized code runs a few times slower: the test gets 3x the time. Qt Test's own watchdog
  # (QTEST_FUNCTION_TIMEOUT, ms; 5 minutes by default) gets the test's whole time: Qt 6.4's
  # watchdog fired in a test's third function once the functions together passed 5 minutes.
  if(ROLLBENCH_SANITIZE)
    math(EXPR T_TIMEOUT "${T_TIMEOUT} * 3")
  endif()
  math(EXPR qtest_timeout_ms "${T_TIMEOUT} * 1000")
  # The label is the layer folder (core, hardware, app, ui): CI runs core and hardware under the
  # sanitizers with `ctest -L "core|hardware"`, built alone by the target tests-core-hardware.
  file(RELATIVE_PATH folder "${PROJECT_SOURCE_DIR}/tests" "${CMAKE_CURRENT_SOURCE_DIR}")
  string(REGEX REPLACE "/.*" "" layer "${folder}")
  set_tests_properties(${name} PROPERTIES
                       ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QTEST_FUNCTION_TIMEOUT=${qtest_timeout_ms}"
                       TIMEOUT ${T_TIMEOUT} LABELS ${layer})
  set_property(GLOBAL APPEND PROPERTY ROLLBENCH_TESTS_${layer} tst_${name})
endfunction()

add_subdirectory(core)
add_subdirectory(hardware)
add_subdirectory(app)
get_property(core_tests GLOBAL PROPERTY ROLLBENCH_TESTS_core)
get_property(hardware_tests GLOBAL PROPERTY ROLLBENCH_TESTS_hardware)
add_custom_target(tests-core-hardware DEPENDS ${core_tests} ${hardware_tests})
if(ROLLBENCH_BUILD_GUI)
  add_subdirectory(ui)
  add_subdirectory(packaging)
endif()
