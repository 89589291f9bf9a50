rcdpr_add_test(io_test "csv_file_test.cc;exact_sum_test.cc" rcdpr::systems)
