# The Python module rcdpr: the extension rcdpr._rcdpr (pybind11, one source per submodule) and the
# pure-Python package beside it, assembled in <build>/python/rcdpr so that
# `PYTHONPATH=<build>/python python3 -c "import rcdpr"` works without installing; installed to
# <prefix>/${RCDPR_PYTHON_INSTALL_DIR}/rcdpr. Tests: tests/python (pytest, registered there).

pybind11_add_module(rcdpr_python MODULE NO_EXTRAS
  src/module.cc
  src/ownership.cc
  src/lent_objects.cc
  src/port_mimic.cc
  src/py_leaf_system.cc
  src/framework_py.cc
  src/analysis_py.cc
  src/primitives_py.cc
  src/cdpr_learning_py.cc
  src/cdpr_py.cc
  src/closed_loop_py.cc
  src/diagrams_py.cc
  src/optim_py.cc
  src/learning_py.cc
  src/log_columns.cc
  src/controller_episode.cc
  src/experiments_py.cc
  src/robustness_py.cc)
target_include_directories(rcdpr_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(rcdpr_python PRIVATE rcdpr::experiments rcdpr_compile_options)
# NO_EXTRAS: no link-time optimisation (the libraries are not built for it, and it slows the link).
# No unity batches: each binding file is a large translation unit of its own, compiled in parallel.
set_target_properties(rcdpr_python PROPERTIES
  OUTPUT_NAME _rcdpr
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/rcdpr
  UNITY_BUILD OFF)

set(rcdpr_python_package __init__.py gym.py)
foreach(file ${rcdpr_python_package})
  configure_file(rcdpr/${file} ${CMAKE_CURRENT_BINARY_DIR}/rcdpr/${file} COPYONLY)
endforeach()

# The default is where Debian's interpreter looks under the default prefix /usr/local.
set(RCDPR_PYTHON_INSTALL_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages CACHE PATH
  "Where `cmake --install` puts the Python package rcdpr (relative to the prefix)")
install(TARGETS rcdpr_python LIBRARY DESTINATION ${RCDPR_PYTHON_INSTALL_DIR}/rcdpr)
list(TRANSFORM rcdpr_python_package PREPEND rcdpr/)
install(FILES ${rcdpr_python_package} DESTINATION ${RCDPR_PYTHON_INSTALL_DIR}/rcdpr)

# The C++ twin of examples/python/step_rate.py (not run by ctest).
if(RCDPR_BUILD_EXAMPLES)
  add_executable(env_step_rate benchmarks/env_step_rate.cc)
  target_link_libraries(env_step_rate PRIVATE rcdpr::experiments rcdpr_compile_options)
endif()
