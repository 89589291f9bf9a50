rcdpr_add_test(cdpr_test
  "bezier_trajectory_test.cc;cdpr_config_test.cc;cdpr_model_test.cc;cdpr_plant_test.cc;measurement_noise_test.cc;input_replay_test.cc;slider_clamp_test.cc;tension_distribution_test.cc"
  rcdpr::diagrams rcdpr_test_systems)
