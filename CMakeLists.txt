cmake_minimum_required(VERSION 3.25)

include(cmake/Version.cmake)
project(RollBench VERSION ${ROLLBENCH_VERSION_NUMBER} LANGUAGES CXX
        DESCRIPTION "Dynamic error of navigation sensors under ship motion")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(ROLLBENCH_WERROR "Treat warnings as errors (CI)" OFF)
option(ROLLBENCH_SANITIZE "Build with ASan and UBSan" OFF)
option(ROLLBENCH_BUILD_TESTS "Build the tests" ON)
option(ROLLBENCH_BUILD_BENCH "Build the benchmarks" ON)
option(ROLLBENCH_BUILD_GUI "Build the Qt Widgets GUI" ON)

include(cmake/Warnings.cmake)
include(GNUInstallDirs)

find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Sql SerialPort Test Concurrent)
if(ROLLBENCH_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Charts PrintSupport Svg LinguistTools)
  find_package(QCustomPlotQt6 REQUIRED)
endif()

if(ROLLBENCH_BUILD_TESTS)
  enable_testing()
endif()

# Real data measured by others, copied into the repository with its provenance and licences
# (tests/data/README.md); the tests and benchmarks read it from here, never from outside.
set(ROLLBENCH_TEST_DATA "${CMAKE_SOURCE_DIR}/tests/data")

add_subdirectory(core)
add_subdirectory(hardware)
if(ROLLBENCH_BUILD_GUI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
if(ROLLBENCH_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(ROLLBENCH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
add_subdirectory(packaging)
