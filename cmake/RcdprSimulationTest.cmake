# rcdpr_add_simulation_test(NAME <name> CONFIG <file> [CONTROLLER <name>] [SEED <n>]
#                           [EXPECT "<bounds>"] [ARGS <more rcdpr simulate flags>...])
# Registers `rcdpr simulate` as a ctest test that fails when a bound of EXPECT fails, e.g.
#   rcdpr_add_simulation_test(NAME tracks CONFIG ${CMAKE_CURRENT_SOURCE_DIR}/robot.yaml
#                             EXPECT "rmse_mm<0.5, feasible_share>=1" ARGS --no-noise)
# Outputs go to <current binary dir>/<name>/.
function(rcdpr_add_simulation_test)
  cmake_parse_arguments(ARG "" "NAME;CONFIG;CONTROLLER;SEED;EXPECT" "ARGS" ${ARGN})
  if(NOT ARG_NAME OR NOT ARG_CONFIG)
    message(FATAL_ERROR "rcdpr_add_simulation_test: NAME and CONFIG are required")
  endif()
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "rcdpr_add_simulation_test(${ARG_NAME}): unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT ARG_CONTROLLER)
    set(ARG_CONTROLLER computed-torque)
  endif()
  if(NOT DEFINED ARG_SEED)
    set(ARG_SEED 0)
  endif()
  set(command rcdpr::rcdpr simulate --config ${ARG_CONFIG} --controller ${ARG_CONTROLLER} --seed ${ARG_SEED}
              --out ${CMAKE_CURRENT_BINARY_DIR}/${ARG_NAME} --no-plot)
  if(ARG_EXPECT)
    list(APPEND command --expect "${ARG_EXPECT}")
  endif()
  add_test(NAME ${ARG_NAME} COMMAND ${command} ${ARG_ARGS})
endfunction()
