# Simulations and commands as ctest tests, for this project and for projects that find_package(rcdpr).
set(RCDPR_RUN_COMMAND_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/RcdprRunCommand.cmake)

# rcdpr_add_command_test(NAME <name> [EXIT_CODE <n>] [MATCH <regex>] [NO_MATCH <regex>]
#                        [CLEAN <dir>] COMMAND <program> [<arg>...])
# A test that runs <program> (a target or a path) and passes only when it exits with status
# EXIT_CODE (default 0) and its output (stdout and stderr together) matches MATCH and not
# NO_MATCH. (ctest's PASS_REGULAR_EXPRESSION alone would ignore the exit status.) The regular
# expressions may not hold a semicolon. CLEAN: a folder removed before the command runs, so that
# it starts from nothing (an output folder of an earlier run of the suite).
function(rcdpr_add_command_test)
  cmake_parse_arguments(ARG "" "NAME;EXIT_CODE;MATCH;NO_MATCH;CLEAN" "COMMAND" ${ARGN})
  if(NOT ARG_NAME OR NOT ARG_COMMAND)
    message(FATAL_ERROR "rcdpr_add_command_test: NAME and COMMAND are required")
  endif()
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "rcdpr_add_command_test(${ARG_NAME}): unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT DEFINED ARG_EXIT_CODE)
    set(ARG_EXIT_CODE 0)
  endif()
  list(POP_FRONT ARG_COMMAND program)
  if(TARGET ${program})
    set(program $<TARGET_FILE:${program}>)
  endif()
  set(checks -DEXIT_CODE=${ARG_EXIT_CODE})
  if(DEFINED ARG_MATCH)
    list(APPEND checks "-DMATCH=${ARG_MATCH}")
  endif()
  if(DEFINED ARG_NO_MATCH)
    list(APPEND checks "-DNO_MATCH=${ARG_NO_MATCH}")
  endif()
  if(DEFINED ARG_CLEAN)
    list(APPEND checks "-DCLEAN=${ARG_CLEAN}")
  endif()
  add_test(NAME ${ARG_NAME}
           COMMAND ${CMAKE_COMMAND} ${checks} -P ${RCDPR_RUN_COMMAND_SCRIPT} -- ${program} ${ARG_COMMAND})
endfunction()

# rcdpr_add_simulation_test(NAME <name> [COMMAND <program>] [CONTROLLER <name>] [CONFIG <file>]
#                           [POLICIES <dir>] [SEED <n>] [EXPECT "<bounds>"] [FAILS]
#                           [ARGS <more simulate flags>...])
# Registers `<program> simulate` as a ctest test that fails when a bound of EXPECT fails (exit
# status 1) or the run fails otherwise, e.g.
#   rcdpr_add_simulation_test(NAME pi3_tracks CONTROLLER pi3 EXPECT "rmse_mm<5")
#   rcdpr_add_simulation_test(NAME my_pd_tracks COMMAND my_sim CONTROLLER my_pd EXPECT "rmse_mm<1")
# COMMAND: the rcdpr tool (default) or a program of one's own (a target or a path) whose main is
# experiments::ExperimentMain, so that it knows its own controllers. CONTROLLER: any registered
# controller (default: computed-torque) or open-loop. CONFIG defaults to
# ${RCDPR_CONFIG_DIR}/default.yaml and POLICIES (the trained actors of learned controllers) to
# ${RCDPR_POLICY_DIR}. FAILS turns the test around: it passes only when the run exits with status 1
# and names a failed bound (the proof that a bound can fail). Outputs go to
# <current binary dir>/<name>/.
function(rcdpr_add_simulation_test)
  cmake_parse_arguments(ARG "FAILS" "NAME;COMMAND;CONFIG;POLICIES;CONTROLLER;SEED;EXPECT" "ARGS" ${ARGN})
  if(NOT ARG_NAME)
    message(FATAL_ERROR "rcdpr_add_simulation_test: NAME is required")
  endif()
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "rcdpr_add_simulation_test(${ARG_NAME}): unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(ARG_FAILS AND NOT ARG_EXPECT)
    message(FATAL_ERROR "rcdpr_add_simulation_test(${ARG_NAME}): FAILS needs EXPECT")
  endif()
  if(NOT ARG_COMMAND)
    set(ARG_COMMAND rcdpr::rcdpr)
  endif()
  if(NOT ARG_CONFIG)
    set(ARG_CONFIG ${RCDPR_CONFIG_DIR}/default.yaml)
  endif()
  if(NOT ARG_POLICIES)
    set(ARG_POLICIES ${RCDPR_POLICY_DIR})
  endif()
  if(NOT ARG_CONTROLLER)
    set(ARG_CONTROLLER computed-torque)
  endif()
  if(NOT DEFINED ARG_SEED)
    set(ARG_SEED 0)
  endif()
  set(arguments simulate --config ${ARG_CONFIG} --policies ${ARG_POLICIES} --controller ${ARG_CONTROLLER}
                --seed ${ARG_SEED} --out ${CMAKE_CURRENT_BINARY_DIR}/${ARG_NAME} --no-plot)
  if(ARG_EXPECT)
    list(APPEND arguments --expect "${ARG_EXPECT}")
  endif()
  if(ARG_FAILS)
    rcdpr_add_command_test(NAME ${ARG_NAME} EXIT_CODE 1 MATCH "simulate: bound failed: "
                           COMMAND ${ARG_COMMAND} ${arguments} ${ARG_ARGS})
  else()
    rcdpr_add_command_test(NAME ${ARG_NAME} COMMAND ${ARG_COMMAND} ${arguments} ${ARG_ARGS})
  endif()
endfunction()
