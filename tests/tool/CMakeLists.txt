# The rcdpr tool: its pieces as unit tests, its command line as process tests.

# Broken configurations, made from the shipped one at configure time so that they stay current.
set(default_config ${PROJECT_SOURCE_DIR}/examples/config/default.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${default_config})
file(READ ${default_config} default_text)
string(REPLACE "mass_kg: 0.1" "mass_kg: 0" bad_mass_text "${default_text}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bad_mass.yaml "${bad_mass_text}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/unknown_section.yaml "${default_text}\nextras:\n  colour: red\n")
rcdpr_add_test(tool_test "command_line_test.cc;csv_table_test.cc;expectations_test.cc;input_replay_test.cc;worker_processes_test.cc"
               rcdpr_tool rcdpr_test_systems)

add_test(NAME tool_rejects_unknown_flags COMMAND rcdpr simulate --out ${CMAKE_CURRENT_BINARY_DIR}/x --colour red)
set_tests_properties(tool_rejects_unknown_flags PROPERTIES
  PASS_REGULAR_EXPRESSION "rcdpr simulate: unknown flag '--colour'")
add_test(NAME tool_names_a_failed_bound
  COMMAND rcdpr simulate --out ${CMAKE_CURRENT_BINARY_DIR}/bound --no-plot --expect "rmse_mm<0.001")
set_tests_properties(tool_names_a_failed_bound PROPERTIES
  PASS_REGULAR_EXPRESSION "bound failed: rmse_mm < 0.001: [0-9.]+ \\(FAILED\\)")
add_test(NAME tool_reports_bad_config
  COMMAND rcdpr simulate --config ${CMAKE_CURRENT_BINARY_DIR}/bad_mass.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/bad)
set_tests_properties(tool_reports_bad_config PROPERTIES
  PASS_REGULAR_EXPRESSION "bad_mass.yaml:[0-9]+: field 'robot.mass_kg': expected a mass > 0 kg, got '0'")
add_test(NAME tool_graph COMMAND rcdpr graph)
set_tests_properties(tool_graph PROPERTIES PASS_REGULAR_EXPRESSION "digraph \"closed_loop\"")
add_test(NAME tool_rejects_unknown_sections
  COMMAND rcdpr simulate --config ${CMAKE_CURRENT_BINARY_DIR}/unknown_section.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/u)
set_tests_properties(tool_rejects_unknown_sections PROPERTIES
  PASS_REGULAR_EXPRESSION "unknown_section.yaml: unknown section\\(s\\): 'extras' \\(line [0-9]+\\)")
add_test(NAME tool_prior COMMAND rcdpr prior --pose 0.3,0.35,0)
set_tests_properties(tool_prior PROPERTIES
  PASS_REGULAR_EXPRESSION "kappa +0\\.5[0-9]+ +\\(fixed sliders: 0\\.36[0-9]+\\)")

# End to end: train every agent for a few episodes, resume one, gather the policies, compare on three
# references. A configuration with a small evaluation set keeps it quick.
string(REPLACE "evaluation_trajectories: 10" "evaluation_trajectories: 2" quick_text "${default_text}")
string(REPLACE "warmup_steps: 500" "warmup_steps: 50" quick_text "${quick_text}")
set(quick_config ${CMAKE_CURRENT_BINARY_DIR}/quick_training.yaml)
file(WRITE ${quick_config} "${quick_text}")
set(agents_dir ${CMAKE_CURRENT_BINARY_DIR}/agents)
foreach(agent tau end-to-end slider tension)
  add_test(NAME tool_train_${agent}
    COMMAND rcdpr train --agent ${agent} --config ${quick_config} --episodes 3 --seed 1 --out ${agents_dir}/${agent})
  set_tests_properties(tool_train_${agent} PROPERTIES FIXTURES_SETUP trained_${agent}
    PASS_REGULAR_EXPRESSION "episodes: 3\nenv_steps: [0-9]+\nwall_time_s")
endforeach()
add_test(NAME tool_train_tension_on_slider_policy
  COMMAND rcdpr train --agent tension --config ${quick_config} --episodes 3 --seed 1
          --slider-policy ${agents_dir}/slider/best.policy --out ${agents_dir}/tension-slider)
set_tests_properties(tool_train_tension_on_slider_policy PROPERTIES
  FIXTURES_REQUIRED trained_slider FIXTURES_SETUP trained_tension_slider)
add_test(NAME tool_train_resumes
  COMMAND rcdpr train --agent tau --config ${quick_config} --episodes 5 --seed 1
          --resume ${agents_dir}/tau/checkpoint.ckpt --out ${agents_dir}/tau-resumed)
set_tests_properties(tool_train_resumes PROPERTIES FIXTURES_REQUIRED trained_tau FIXTURES_SETUP resumed_tau
  PASS_REGULAR_EXPRESSION "episodes: 5")
# The resumed run's learning curve continues the checkpoint's: episodes 0-4, not only 3-4.
add_test(NAME tool_train_resume_keeps_the_learning_curve
  COMMAND ${CMAKE_COMMAND} -DCSV=${agents_dir}/tau-resumed/learning_curve.csv -DROWS=5
          "-DHEADER=episode,env_steps,return,rmse_mm,steps,steps_per_s,wall_time_s"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_csv.cmake)
set_tests_properties(tool_train_resume_keeps_the_learning_curve PROPERTIES FIXTURES_REQUIRED resumed_tau)
add_test(NAME tool_train_rejects_a_corrupt_checkpoint
  COMMAND rcdpr train --agent tau --config ${quick_config} --resume ${quick_config} --out ${agents_dir}/corrupt)
set_tests_properties(tool_train_rejects_a_corrupt_checkpoint PROPERTIES
  PASS_REGULAR_EXPRESSION "rcdpr train: error: .*quick_training.yaml' is not an rcdpr checkpoint")
add_test(NAME tool_gather_policies
  COMMAND ${CMAKE_COMMAND} -DAGENTS=${agents_dir} -DPOLICIES=${CMAKE_CURRENT_BINARY_DIR}/policies
          -P ${CMAKE_CURRENT_SOURCE_DIR}/gather_policies.cmake)
set_tests_properties(tool_gather_policies PROPERTIES FIXTURES_SETUP gathered_policies
  FIXTURES_REQUIRED "trained_tau;trained_end-to-end;trained_slider;trained_tension;trained_tension_slider")
add_test(NAME tool_compare
  COMMAND rcdpr compare --config ${quick_config} --policies ${CMAKE_CURRENT_BINARY_DIR}/policies --trajectories 3
          --out ${CMAKE_CURRENT_BINARY_DIR}/compare --no-plot)
set_tests_properties(tool_compare PROPERTIES FIXTURES_REQUIRED gathered_policies FIXTURES_SETUP compared
  PASS_REGULAR_EXPRESSION "policy +pos RMSE mm +vel RMSE mm/s +max err mm +mean kappa +min kappa +mean lambda +kappa>0 share +mean tau N +tau rate N/s +CPU us/step\npi0 .*\npi1 .*\npi2 .*\npi3 .*\npi4 ")
add_test(NAME tool_compare_csv_schema
  COMMAND ${CMAKE_COMMAND} -DCSV=${CMAKE_CURRENT_BINARY_DIR}/compare/summary.csv -DROWS=15
          "-DHEADER=policy,trajectory,seed,rmse_mm,velocity_rmse_mm_per_s,max_error_mm,mean_kappa,min_kappa,mean_lambda,feasible_share,mean_tension_n,tension_rate_rms_n_per_s,compute_us_per_step"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_csv.cmake)
set_tests_properties(tool_compare_csv_schema PROPERTIES FIXTURES_REQUIRED compared)
# The results do not depend on how the references are spread over worker processes (all columns
# but the CPU time).
add_test(NAME tool_compare_with_three_workers
  COMMAND rcdpr compare --config ${quick_config} --policies ${CMAKE_CURRENT_BINARY_DIR}/policies --trajectories 3
          --workers 3 --out ${CMAKE_CURRENT_BINARY_DIR}/compare3 --no-plot)
set_tests_properties(tool_compare_with_three_workers PROPERTIES FIXTURES_REQUIRED gathered_policies
  FIXTURES_SETUP compared3)
add_test(NAME tool_compare_results_do_not_depend_on_workers
  COMMAND ${CMAKE_COMMAND} -DA=${CMAKE_CURRENT_BINARY_DIR}/compare/summary.csv
          -DB=${CMAKE_CURRENT_BINARY_DIR}/compare3/summary.csv -DCOLUMNS=12
          -P ${CMAKE_CURRENT_SOURCE_DIR}/same_csv_columns.cmake)
set_tests_properties(tool_compare_results_do_not_depend_on_workers PROPERTIES FIXTURES_REQUIRED "compared;compared3")
add_test(NAME tool_compare_rejects_negative_workers
  COMMAND rcdpr compare --policies ${CMAKE_CURRENT_BINARY_DIR}/no_policies --workers -1 --out ${CMAKE_CURRENT_BINARY_DIR}/x)
set_tests_properties(tool_compare_rejects_negative_workers PROPERTIES
  PASS_REGULAR_EXPRESSION "--workers must be 0 \\(one per core\\) or more")
# The model-based reference alone needs no trained actors.
add_test(NAME tool_compare_pi0_without_policies
  COMMAND rcdpr compare --config ${quick_config} --only pi0 --policies ${CMAKE_CURRENT_BINARY_DIR}/no_policies
          --trajectories 1 --out ${CMAKE_CURRENT_BINARY_DIR}/compare_pi0 --no-plot)
set_tests_properties(tool_compare_pi0_without_policies PROPERTIES PASS_REGULAR_EXPRESSION "\npi0 +0\\.[0-9]+ ")
add_test(NAME tool_compare_names_missing_policies
  COMMAND rcdpr compare --policies ${CMAKE_CURRENT_BINARY_DIR}/no_policies --trajectories 1 --out ${CMAKE_CURRENT_BINARY_DIR}/x)
set_tests_properties(tool_compare_names_missing_policies PROPERTIES
  PASS_REGULAR_EXPRESSION "no_policies/tau.policy: no such policy file")
