cmake_minimum_required(VERSION 3.22)
# C is enabled because PCL's exported VTK targets reference MPI::MPI_C.
project(fpx VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The static module libraries are linked into the Python extension module too.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(FPX_BUILD_TESTS "Build the GoogleTest suites" ON)
option(FPX_BUILD_BENCH "Build the benchmarks under bench/" ON)
option(FPX_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer, -O1 -g1" OFF)
option(FPX_BUILD_PYTHON "Build the Python module fpx (pybind11, Debian's python3)" ON)
option(FPX_FUZZ "Also build the libFuzzer harnesses under fuzz/ (clang; implies FPX_SANITIZE)" OFF)
set(FPX_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
    "Shared real test data (maps, tsplib, trajectories); tests skip when absent")

# Sanitizers apply to every target (third-party libraries from Debian stay uninstrumented);
# -O1 -g1 come after the build type's flags and win (NDEBUG stays as in the release).
# -g1 (line tables) is all a sanitizer's stack trace needs, and builds much faster than -g.
# One such tree serves both scripts/test.sh --sanitize and scripts/fuzz.sh: the fuzzer's
# coverage hooks (fuzzer-no-link) cost the test suites little and save a second build.
set(FPX_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined
                        -fno-omit-frame-pointer)
if(FPX_FUZZ OR FPX_SANITIZE)
  # Under -fsanitize GCC's -Wmaybe-uninitialized reports false positives inside CGAL's
  # headers (CGAL/Epic_converter.h); the release build keeps the warning.
  add_compile_options(${FPX_SANITIZER_FLAGS} -O1 -g1
                      $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  add_link_options(${FPX_SANITIZER_FLAGS})
endif()
if(FPX_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FPX_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# All third-party libraries come from Debian's packages.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(embree 3 REQUIRED)
find_package(octomap REQUIRED)
find_package(PCL 1.12 REQUIRED COMPONENTS common registration)
find_package(Ceres REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
# Clipper (polygon offsets) ships a pkg-config file only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(polyclipping REQUIRED IMPORTED_TARGET GLOBAL polyclipping)

include(GNUInstallDirs)
include(cmake/FpxModule.cmake)
# The build tree has the install layout, so bin/fpx finds ../share/fpx/assets in both.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/fpx)
file(CREATE_LINK ${CMAKE_SOURCE_DIR}/assets ${CMAKE_BINARY_DIR}/share/fpx/assets SYMBOLIC)

add_subdirectory(geometry)
add_subdirectory(floorplan)
add_subdirectory(coverage)
add_subdirectory(render)
add_subdirectory(explorer)
add_subdirectory(evaluation)
add_subdirectory(apps)
add_subdirectory(fuzz)
if(FPX_BUILD_PYTHON)
  # Debian's interpreter, whose numpy and pybind11 come from Debian's packages.
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  add_subdirectory(python)
endif()
include(cmake/FpxInstall.cmake)

if(FPX_BUILD_TESTS)
  include(cmake/FpxHeaderCheck.cmake)
  fpx_header_check(geometry geometry)
  fpx_header_check(floorplan floorplan)
  fpx_header_check(coverage coverage)
  fpx_header_check(render render)
  fpx_header_check(evaluation_metrics evaluation/metrics)
  fpx_header_check(explorer_mapping explorer/mapping)
  fpx_header_check(explorer_sim explorer/sim)
  fpx_header_check(explorer_planning explorer/planning)
  fpx_header_check(explorer explorer)
  fpx_header_check(evaluation_experiments evaluation/experiments)
  fpx_header_check(evaluation_report evaluation/report)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(FPX_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
