rcdpr_add_test(config_test config_file_test.cc rcdpr::systems)
