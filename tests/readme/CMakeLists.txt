# The README's custom-diagram example must compile and run: extract its first C++ block at
# configure time, build it, and run it as a test.
set(readme ${PROJECT_SOURCE_DIR}/README.md)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${readme})
file(READ ${readme} readme_text)
string(FIND "${readme_text}" "```cpp\n" begin)
if(begin LESS 0)
  message(FATAL_ERROR "README.md has no ```cpp block for tests/readme to build")
endif()
math(EXPR begin "${begin} + 7")
string(SUBSTRING "${readme_text}" ${begin} -1 rest)
string(FIND "${rest}" "```" end)
string(SUBSTRING "${rest}" 0 ${end} snippet)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/readme_example.cc "${snippet}")
add_executable(readme_example ${CMAKE_CURRENT_BINARY_DIR}/readme_example.cc)
target_link_libraries(readme_example PRIVATE rcdpr::diagrams rcdpr_compile_options)
rcdpr_add_command_test(NAME readme_example MATCH "\\|x\\| at 5 s: 0\\.[0-9]+ \\(envelope 0\\.3679\\)" COMMAND readme_example)

# The README's other blocks are copies or excerpts of files that ctest builds and runs: they must
# agree with them.
add_test(NAME readme_copies_agree_with_their_files
  COMMAND ${CMAKE_COMMAND} -DREADME=${readme} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_copies.cmake)
if(RCDPR_BUILD_EXAMPLES)
  # The rCDPR loop wired by hand (the README's first use) tracks as rcdpr simulate --seed 1 does.
  rcdpr_add_command_test(NAME example_cdpr_by_hand MATCH "position RMSE 0\\.69[0-9] mm" COMMAND cdpr_by_hand)
endif()
