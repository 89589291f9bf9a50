find_package(benchmark REQUIRED)

# rcdpr_add_benchmark(<name> <source> <libraries...>): a Google Benchmark program (not run by ctest).
function(rcdpr_add_benchmark name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN} benchmark::benchmark rcdpr_compile_options)
endfunction()

rcdpr_add_benchmark(framework_bench framework_bench.cc rcdpr::diagrams)
rcdpr_add_benchmark(closed_loop_bench closed_loop_bench.cc rcdpr::cdpr)
target_compile_definitions(closed_loop_bench PRIVATE RCDPR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
rcdpr_add_benchmark(prior_bench prior_bench.cc rcdpr::optim)
target_compile_definitions(prior_bench PRIVATE RCDPR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
rcdpr_add_benchmark(td3_bench td3_bench.cc rcdpr::learning)
