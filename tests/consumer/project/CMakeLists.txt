cmake_minimum_required(VERSION 3.22)
project(rcdpr_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
enable_testing()
find_package(rcdpr REQUIRED)
add_executable(consumer consumer.cc)
target_link_libraries(consumer PRIVATE rcdpr::systems)
add_test(NAME consumer COMMAND consumer)
# A closed-loop simulation registered from an outside project.
rcdpr_add_simulation_test(NAME consumer_simulation CONFIG ${RCDPR_CONFIG_DIR}/default.yaml SEED 4
                          EXPECT "rmse_mm<0.5, feasible_share>=1" ARGS --no-noise)
