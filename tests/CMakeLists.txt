find_package(GTest REQUIRED)
include(GoogleTest)

# rcdpr_add_test(<name> <sources> <libraries...> [LABELS <labels...>]): one GoogleTest binary per
# folder, its cases registered with ctest one by one. Label "slow": long numerical studies, run by
# the Release suite (the README's test command) and skipped by the sanitizer preset.
function(rcdpr_add_test name source)
  cmake_parse_arguments(ARG "" "" "LABELS" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARG_UNPARSED_ARGUMENTS} GTest::gmock GTest::gtest_main rcdpr_compile_options)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS "${ARG_LABELS}")
endfunction()

add_subdirectory(test_utilities)
add_subdirectory(framework)
add_subdirectory(analysis)
add_subdirectory(primitives)
add_subdirectory(diagrams)
add_subdirectory(cdpr)
add_subdirectory(optim)
add_subdirectory(consumer)
add_subdirectory(readme)
if(RCDPR_BUILD_EXAMPLES)
  add_subdirectory(scenarios)
  add_subdirectory(tool)
endif()
if(RCDPR_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
