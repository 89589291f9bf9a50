# The pytest suite of the Python module (tests/python/test_*.py), one ctest test, run by Debian's
# interpreter (the one the module was built for) with the module found in the build tree.
# RCDPR_TOOL lets a test compare against the rcdpr tool's output (skipped without examples).
if(NOT TARGET rcdpr_python)
  return()
endif()
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE rcdpr_no_pytest OUTPUT_QUIET ERROR_QUIET)
if(rcdpr_no_pytest)
  message(WARNING "pytest not found for ${Python3_EXECUTABLE} (python3-pytest): the Python tests are not registered")
  return()
endif()
set(rcdpr_pytest_environment PYTHONPATH=${PROJECT_BINARY_DIR}/python PYTHONDONTWRITEBYTECODE=1)
# An instrumented module (RCDPR_SANITIZE with RCDPR_BUILD_PYTHON=ON) needs the sanitizer runtimes
# loaded before the interpreter; the interpreter's own allocations at exit are no leaks of ours.
if(RCDPR_SANITIZE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE rcdpr_libasan
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so OUTPUT_VARIABLE rcdpr_libubsan
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  list(APPEND rcdpr_pytest_environment "LD_PRELOAD=${rcdpr_libasan}:${rcdpr_libubsan}"
       ASAN_OPTIONS=detect_leaks=0:abort_on_error=1)
endif()
if(TARGET rcdpr)
  list(APPEND rcdpr_pytest_environment RCDPR_TOOL=$<TARGET_FILE:rcdpr>)
endif()
add_test(NAME python_pytest
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(python_pytest PROPERTIES ENVIRONMENT "${rcdpr_pytest_environment}" TIMEOUT 300)
