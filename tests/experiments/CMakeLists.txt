rcdpr_add_test(experiments_test
  "animate_command_test.cc;robustness_study_test.cc;robustness_test.cc;animation_page_test.cc;closed_loop_log_test.cc;command_line_test.cc;comparison_test.cc;controller_registry_test.cc;controller_run_test.cc;expectations_test.cc;experiment_main_test.cc;learning_config_test.cc;paper_claims_test.cc;table_i_test.cc;rank_work_test.cc;statistics_test.cc;sweep_test.cc;trained_actors_test.cc;training_folder_test.cc;training_record_test.cc;training_setting_test.cc;worker_processes_test.cc"
  rcdpr::experiments rcdpr_test_systems)
