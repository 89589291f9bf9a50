rcdpr_add_test(framework_test
  "abstract_value_test.cc;context_test.cc;context_clone_test.cc;instruction_set_test.cc;leaf_system_test.cc;random_generator_test.cc;split_mix64_test.cc;threading_test.cc"
  rcdpr_test_systems rcdpr::diagrams)
