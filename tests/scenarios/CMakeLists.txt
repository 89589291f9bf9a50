# Closed-loop scenarios as ctest tests, registered the way users register theirs.
set(configs ${PROJECT_SOURCE_DIR}/examples/config)
rcdpr_add_simulation_test(NAME scenario_computed_torque_noise_free SEED 1
                          EXPECT "rmse_mm<0.5, feasible_share>=1, min_kappa>0.3" ARGS --no-noise)
rcdpr_add_simulation_test(NAME scenario_computed_torque_with_noise SEED 2
                          EXPECT "rmse_mm<1.5, max_error_mm<5, feasible_share>=1")
rcdpr_add_simulation_test(NAME scenario_authors_layout CONFIG ${configs}/authors.yaml SEED 3
                          EXPECT "rmse_mm<0.5, feasible_share>=1" ARGS --no-noise)
# A bound that cannot hold fails the run (exit status 1, the bound named), so the ones above can fail.
rcdpr_add_simulation_test(NAME scenario_a_failing_bound_fails SEED 1 EXPECT "rmse_mm<0.001" FAILS)
# Balanced tensions at the centre, replayed open loop while slider 1 moves at half its speed limit.
rcdpr_add_simulation_test(NAME scenario_open_loop_replay CONTROLLER open-loop
                          EXPECT "min_kappa>0.8, mean_tension_n<0.7, duration_s>=0.99"
                          ARGS --inputs ${CMAKE_CURRENT_SOURCE_DIR}/replay_inputs.csv --initial-pose 0.43,0.43,0)
# The model-based controller with the Ipopt slider priors (pi0), and the paper's
# learned policies with the shipped actors, each held to the paper's bar of 5 mm on one reference.
rcdpr_add_simulation_test(NAME scenario_slider_priors CONTROLLER pi0 SEED 5
                          EXPECT "rmse_mm<1.5, feasible_share>=1, mean_lambda>0.85")
rcdpr_add_simulation_test(NAME scenario_computed_torque_on_the_priors SEED 5
                          EXPECT "rmse_mm<1.5, feasible_share>=1, mean_lambda>0.85" ARGS --sliders prior)
rcdpr_add_simulation_test(NAME scenario_pi1 CONTROLLER pi1 SEED 1 EXPECT "rmse_mm<5, feasible_share>=1")
rcdpr_add_simulation_test(NAME scenario_pi2 CONTROLLER pi2 SEED 1 EXPECT "rmse_mm<5, feasible_share>=1")
rcdpr_add_simulation_test(NAME scenario_pi3 CONTROLLER pi3 SEED 1 EXPECT "rmse_mm<5, feasible_share>=1")
rcdpr_add_simulation_test(NAME scenario_pi4 CONTROLLER pi4 SEED 1 EXPECT "rmse_mm<5, feasible_share>=1")
set_tests_properties(scenario_slider_priors scenario_computed_torque_on_the_priors scenario_pi3 PROPERTIES LABELS slow)
