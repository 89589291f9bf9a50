find_package(GTest REQUIRED)
include(GoogleTest)

# rcdpr_add_test(<name> <source> <libraries...>): one GoogleTest binary per unit, its cases
# registered with ctest one by one.
function(rcdpr_add_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gmock GTest::gtest_main rcdpr_compile_options)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

add_subdirectory(learning)

if(RCDPR_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
