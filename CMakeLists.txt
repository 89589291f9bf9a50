cmake_minimum_required(VERSION 3.22)
project(rcdpr VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RCDPR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RCDPR_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(RCDPR_BUILD_EXAMPLES "Build the rcdpr tool and examples" ON)
option(RCDPR_USE_MPI "Spread compare's references and sweep's trainings over MPI ranks when MPI is found" ON)
option(RCDPR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RCDPR_FUZZ "Build the libFuzzer targets of tests/fuzz (clang, with RCDPR_SANITIZE; see .ci/fuzz)" OFF)
if(RCDPR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT RCDPR_SANITIZE)
    message(FATAL_ERROR "RCDPR_FUZZ needs clang (CMAKE_CXX_COMPILER=clang++-14) and RCDPR_SANITIZE=ON")
  endif()
  # libFuzzer's coverage instrumentation in every target; the fuzzers link its main (tests/fuzz).
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS REQUIRED)
find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(NLopt REQUIRED)
# MPI is optional: without it, compare and sweep run in local worker processes only.
set(RCDPR_WITH_MPI OFF)
if(RCDPR_USE_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API from C++, not the deprecated C++ bindings
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(RCDPR_WITH_MPI ON)
  endif()
endif()
message(STATUS "rcdpr: MPI ${RCDPR_WITH_MPI}")

include(cmake/RcdprTargets.cmake)
# The shipped configurations and trained policies, as the installed package names them.
set(RCDPR_CONFIG_DIR ${PROJECT_SOURCE_DIR}/examples/config)
set(RCDPR_POLICY_DIR ${PROJECT_SOURCE_DIR}/examples/policies)
include(cmake/RcdprSimulationTest.cmake)

add_subdirectory(systems)
add_subdirectory(diagrams)
add_subdirectory(learning)
add_subdirectory(cdpr)
add_subdirectory(optim)
add_subdirectory(experiments)

if(RCDPR_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
# The Python module rcdpr (python/): built by default when Python 3 (its Development.Module and
# NumPy components) and pybind11 are found. CMake looks for Debian's own interpreter,
# /usr/bin/python3, unless -DPython3_EXECUTABLE=... names another. Not by default in a sanitizer
# build (-DRCDPR_BUILD_PYTHON=ON builds it, and tests/python preloads the sanitizer runtimes; the
# debug-asan preset does, so that the pytest suite runs under ASan and UBSan: 3.4 CPU minutes of
# compilation and 15 s of tests, README "Python"), nor in the fuzzing build.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 CONFIG)
if(Python3_FOUND AND pybind11_FOUND AND NOT RCDPR_SANITIZE AND NOT RCDPR_FUZZ)
  set(rcdpr_python_default ON)
else()
  set(rcdpr_python_default OFF)
endif()
option(RCDPR_BUILD_PYTHON "Build the Python module rcdpr (pybind11) and its pytest suite" ${rcdpr_python_default})
if(RCDPR_BUILD_PYTHON)
  if(NOT Python3_FOUND OR NOT pybind11_FOUND)
    message(FATAL_ERROR "RCDPR_BUILD_PYTHON needs Python 3 with NumPy (python3-dev python3-numpy) and pybind11 (pybind11-dev)")
  endif()
  add_subdirectory(python)
endif()
if(RCDPR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RCDPR_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(cmake/RcdprInstall.cmake)
