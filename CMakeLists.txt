cmake_minimum_required(VERSION 3.22)
project(rcdpr VERSION 0.1.0 LANGUAGES CXX)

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
option(RCDPR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS REQUIRED)
find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(NLopt REQUIRED)

include(cmake/RcdprTargets.cmake)
# The shipped configurations and trained policies, as the installed package names them.
set(RCDPR_CONFIG_DIR ${PROJECT_SOURCE_DIR}/examples/config)
set(RCDPR_POLICY_DIR ${PROJECT_SOURCE_DIR}/examples/policies)
include(cmake/RcdprSimulationTest.cmake)

add_subdirectory(systems)
add_subdirectory(diagrams)
add_subdirectory(learning)
add_subdirectory(optim)
add_subdirectory(experiments)

if(RCDPR_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(RCDPR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(cmake/RcdprInstall.cmake)
