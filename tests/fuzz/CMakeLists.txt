# libFuzzer targets (RCDPR_FUZZ=ON with clang; .ci/fuzz builds and runs them). Each links only the
# libraries it reads with, so that the fuzz build compiles systems, diagrams and learning alone.
function(rcdpr_add_fuzzer name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARGN} rcdpr_compile_options)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

rcdpr_add_fuzzer(config_fuzzer rcdpr::experiments)
rcdpr_add_fuzzer(policy_fuzzer rcdpr::cdpr)
rcdpr_add_fuzzer(checkpoint_fuzzer rcdpr::learning)
rcdpr_add_fuzzer(inputs_fuzzer rcdpr::cdpr)

# The seed writer is an ordinary program (its main is its own).
add_executable(make_fuzz_seeds make_fuzz_seeds.cc)
target_link_libraries(make_fuzz_seeds PRIVATE rcdpr::experiments rcdpr_compile_options)
