rcdpr_add_test(io_test "csv_file_test.cc" rcdpr::systems)
