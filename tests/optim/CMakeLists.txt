rcdpr_add_test(optim_test "prior_config_test.cc;slider_prior_block_test.cc;slider_prior_problem_test.cc;slider_prior_schedule_test.cc;slider_prior_solver_test.cc;slider_quality_test.cc;warm_interior_point_test.cc"
  rcdpr::optim rcdpr_test_systems)
rcdpr_add_test(optim_study_test slider_prior_study_test.cc rcdpr::optim rcdpr_test_systems LABELS slow)
