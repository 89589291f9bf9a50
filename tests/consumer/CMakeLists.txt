# Outside projects that find the installed package: install this build into a private prefix, then
# configure, build and test each against it (ctest --build-and-test).
set(prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
add_test(NAME consumer_install COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${prefix})
set_tests_properties(consumer_install PROPERTIES FIXTURES_SETUP rcdpr_package)
# project: a controller of its own in a comparison with pi0-pi4 and in ctest simulations.
# learning_only: find_package(rcdpr COMPONENTS learning) needs neither Ipopt nor NLopt.
foreach(project project learning_only)
  add_test(NAME consumer_${project}
    COMMAND ${CMAKE_CTEST_COMMAND}
      --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/${project} ${CMAKE_CURRENT_BINARY_DIR}/${project}
      --build-generator ${CMAKE_GENERATOR}
      --build-options -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
      --test-command ${CMAKE_CTEST_COMMAND} --output-on-failure)
  # Label slow: they compile projects against the installed package (over a minute under the
  # sanitizers), which the Release suite checks; the sanitizer suite skips them.
  set_tests_properties(consumer_${project} PROPERTIES FIXTURES_REQUIRED rcdpr_package TIMEOUT 600 LABELS slow)
endforeach()
