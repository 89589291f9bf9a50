find_package(benchmark REQUIRED)

# td3_bench: TD3 training throughput on the pendulum (environment step + one update per step),
# single-sample actor inference, and an sgemm baseline measured in the same program so the TD3
# figures can be read as a share of this machine's peak. Not run by ctest.
add_executable(td3_bench td3_bench.cc)
target_link_libraries(td3_bench PRIVATE rcdpr::learning benchmark::benchmark rcdpr_compile_options)
