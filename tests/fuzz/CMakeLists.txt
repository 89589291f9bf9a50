# libFuzzer targets (RCDPR_FUZZ=ON with clang; .ci/fuzz builds and runs them). Each links only the
# libraries it reads with, so that the fuzz build compiles systems, diagrams, learning and cdpr
# alone: the configuration fuzzer takes the three files of experiments/config that read the
# "learning" section rather than the whole experiments library (and with it Ipopt's optim).
function(rcdpr_add_fuzzer name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARGN} rcdpr_compile_options)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

rcdpr_add_fuzzer(config_fuzzer rcdpr::cdpr)
target_sources(config_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/experiments/config/learning_config.cc
                                     ${PROJECT_SOURCE_DIR}/experiments/config/table_i.cc
                                     ${PROJECT_SOURCE_DIR}/experiments/config/domain_randomization.cc)
rcdpr_add_fuzzer(policy_fuzzer rcdpr::learning)
rcdpr_add_fuzzer(checkpoint_fuzzer rcdpr::learning)
rcdpr_add_fuzzer(inputs_fuzzer rcdpr::cdpr)

# The seed writer is an ordinary program (its main is its own).
add_executable(make_fuzz_seeds make_fuzz_seeds.cc)
target_link_libraries(make_fuzz_seeds PRIVATE rcdpr::learning rcdpr_compile_options)
