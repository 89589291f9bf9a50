# Closed-loop scenarios as ctest tests, registered the way users register theirs.
set(configs ${PROJECT_SOURCE_DIR}/examples/config)
rcdpr_add_simulation_test(NAME scenario_computed_torque_noise_free CONFIG ${configs}/default.yaml SEED 1
                          EXPECT "rmse_mm<0.5, feasible_share>=1, min_kappa>0.3" ARGS --no-noise)
rcdpr_add_simulation_test(NAME scenario_computed_torque_with_noise CONFIG ${configs}/default.yaml SEED 2
                          EXPECT "rmse_mm<1.5, max_error_mm<5, feasible_share>=1")
rcdpr_add_simulation_test(NAME scenario_authors_layout CONFIG ${configs}/authors.yaml SEED 3
                          EXPECT "rmse_mm<0.5, feasible_share>=1" ARGS --no-noise)
# Balanced tensions at the centre, replayed open loop while slider 1 moves at half its speed limit.
rcdpr_add_simulation_test(NAME scenario_open_loop_replay CONFIG ${configs}/default.yaml CONTROLLER open-loop
                          EXPECT "min_kappa>0.8, mean_tension_n<0.7, duration_s>=0.99"
                          ARGS --inputs ${CMAKE_CURRENT_SOURCE_DIR}/replay_inputs.csv --initial-pose 0.43,0.43,0)
# The model-based controller with the Ipopt slider priors (pi0 of DESIGN.md section 6).
rcdpr_add_simulation_test(NAME scenario_slider_priors CONFIG ${configs}/default.yaml SEED 5
                          EXPECT "rmse_mm<1.5, feasible_share>=1, mean_lambda>0.85" ARGS --sliders prior)
set_tests_properties(scenario_slider_priors PROPERTIES LABELS slow)
