cmake_minimum_required(VERSION 3.24)
project(filament_wake_harness VERSION 0.1.0 LANGUAGES C CXX)  # C: FindHDF5 probes with a C compile

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the static libraries also go into the pybind11 module
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(WAKE_NATIVE "Compile for the build machine's CPU (-march=native)" ON)
option(WAKE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(WAKE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(WAKE_BUILD_PYTHON "Build the pybind11 module 'wake'" ON)
option(WAKE_BUILD_FUZZERS "Build the libFuzzer targets (clang only; see scripts/fuzz_smoke.sh)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(WakeWarnings)
include(WakeVersion)

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(nlohmann_json 3 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

if(WAKE_NATIVE)
  add_compile_options(-march=native)
endif()
if(WAKE_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "WAKE_BUILD_FUZZERS needs clang (CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  # Every library the fuzzer links is instrumented for coverage and checked by the sanitizers;
  # undefined behaviour aborts instead of printing and going on.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

enable_testing()
add_subdirectory(solvers)
add_subdirectory(experiments)
if(WAKE_BUILD_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG REQUIRED)
  add_subdirectory(experiments/python)
endif()
if(WAKE_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
  add_subdirectory(validation)
endif()
if(WAKE_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
