rcdpr_add_test(cdpr_test
  "bezier_trajectory_test.cc;cdpr_config_test.cc;cdpr_model_test.cc;cdpr_plant_test.cc;closed_loop_test.cc;elastic_cable_test.cc;integral_computed_torque_controller_test.cc;measurement_noise_test.cc;robot_deviations_test.cc;input_replay_test.cc;lqr_tracking_controller_test.cc;slider_clamp_test.cc;tension_distribution_test.cc"
  rcdpr::cdpr rcdpr_test_systems)

# The robot's learning environment over the closed-loop diagram.
rcdpr_add_test(cdpr_environment_test "cdpr_environment_test.cc;imitation_environment_test.cc;observation_reward_test.cc"
  rcdpr::cdpr rcdpr_test_systems)

# Replaces operator new/delete and observes malloc, to count allocations.
rcdpr_add_test(cdpr_allocation_test policy_block_test.cc rcdpr::cdpr rcdpr_allocation_counter rcdpr_test_systems)

# The tracking LQR as the tool runs it (controller "lqr" of the built-in registry): it tracks the
# seed-1 reference (0.65 mm RMSE when written) and the bound's failure would be exit status 1.
if(TARGET rcdpr)
  rcdpr_add_command_test(NAME cdpr_lqr_simulate_tracks MATCH "expect rmse_mm < 1: 0\\.[0-9]+ \\(ok\\)"
                         COMMAND rcdpr simulate --controller lqr --seed 1 --expect "rmse_mm<1"
                                 --out ${CMAKE_CURRENT_BINARY_DIR}/lqr_simulate --no-plot)
endif()
