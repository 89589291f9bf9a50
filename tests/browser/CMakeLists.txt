# The animation page in Debian's headless Chromium: the page of known logs, opened from disk, must
# draw what the logs say (animation_browser_test.cc). Skipped, saying why, where there is none.
find_program(RCDPR_CHROMIUM NAMES chromium chromium-browser DOC "Chromium, for the browser test of the animation page")
add_executable(animation_browser_test animation_browser_test.cc)
# GCC 12 warns falsely inside <regex> (-Wmaybe-uninitialized) in the sanitizer build on AVX2.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(animation_browser_test PRIVATE -Wno-maybe-uninitialized)
endif()
target_link_libraries(animation_browser_test PRIVATE rcdpr::experiments rcdpr_test_systems GTest::gmock GTest::gtest_main
                      rcdpr_compile_options)
target_compile_definitions(animation_browser_test PRIVATE RCDPR_TOOL="$<TARGET_FILE:rcdpr>"
                           RCDPR_CHROMIUM="${RCDPR_CHROMIUM}")
add_dependencies(animation_browser_test rcdpr)
gtest_discover_tests(animation_browser_test DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 120 SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
