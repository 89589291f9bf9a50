rcdpr_add_test(experiments_test "command_line_test.cc;expectations_test.cc;worker_processes_test.cc"
               rcdpr::experiments rcdpr_test_systems)
