# An outside project built against the installed rcdpr package: its own controller block, compared
# with the paper's policies and tested as ctest simulations, as a user's project would.
cmake_minimum_required(VERSION 3.22)
project(rcdpr_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
enable_testing()
find_package(rcdpr REQUIRED)

# The framework alone: a system of one's own, simulated.
add_executable(consumer consumer.cc)
target_link_libraries(consumer PRIVATE rcdpr::systems)
add_test(NAME consumer COMMAND consumer)

# An experiment program with a controller of one's own (my_pd) beside pi0-pi4.
add_executable(my_experiments my_experiments.cc pd_tension_controller.cc)
target_link_libraries(my_experiments PRIVATE rcdpr::experiments)

# my_pd in the comparison table, after pi0-pi4, on three references.
rcdpr_add_command_test(NAME consumer_compares_its_controller
  MATCH "\npi0 [^\n]*\npi1 [^\n]*\npi2 [^\n]*\npi3 [^\n]*\npi4 [^\n]*\nmy_pd +[0-9.]+ +\\+- [^\n]*PD on the pose error"
  COMMAND my_experiments compare --only pi0,pi1,pi2,pi3,pi4,my_pd --trajectories 3 --config ${RCDPR_CONFIG_DIR}/default.yaml
          --policies ${RCDPR_POLICY_DIR} --out ${CMAKE_CURRENT_BINARY_DIR}/compare --no-plot)
# my_pd in the installed default robustness study, beside computed torque and pi1, on one reference.
rcdpr_add_command_test(NAME consumer_studies_its_controller
  MATCH "axis mass_scale:\npos RMSE mm[^\n]*\ncomputed-torque +[0-9.]+ [^\n]*\npi1 \\* +[0-9.]+ [^\n]*\nmy_pd +[0-9.]+ \\+- [^\n]*\n.*scenario realistic"
  COMMAND my_experiments robustness --only computed-torque,pi1,my_pd --trajectories 1
          --config ${RCDPR_CONFIG_DIR}/default.yaml --study ${RCDPR_CONFIG_DIR}/studies/robustness.yaml
          --policies ${RCDPR_POLICY_DIR} --out ${CMAKE_CURRENT_BINARY_DIR}/robustness --no-plot)
# Simulations as tests: the own controller, a shipped policy, and a bound that must fail.
rcdpr_add_simulation_test(NAME consumer_my_pd_tracks COMMAND my_experiments CONTROLLER my_pd SEED 1
                          EXPECT "rmse_mm<4, feasible_share>=1")
rcdpr_add_simulation_test(NAME consumer_pi3_tracks COMMAND my_experiments CONTROLLER pi3 SEED 1 EXPECT "rmse_mm<4")
rcdpr_add_simulation_test(NAME consumer_my_pd_bound_fails COMMAND my_experiments CONTROLLER my_pd SEED 1
                          EXPECT "rmse_mm<0.5" FAILS)
# The installed rcdpr tool, registered the same way.
rcdpr_add_simulation_test(NAME consumer_simulation SEED 4 EXPECT "rmse_mm<0.5, feasible_share>=1" ARGS --no-noise)
