rcdpr_add_test(primitives_test
  "adder_test.cc;constant_vector_source_test.cc;delay_line_test.cc;demultiplexer_test.cc;first_order_lag_test.cc;gain_test.cc;multiplexer_test.cc;pass_through_test.cc;random_source_test.cc;rate_limiter_test.cc;saturation_test.cc;sequence_source_test.cc;vector_log_sink_test.cc;zero_order_hold_test.cc"
  rcdpr::diagrams)
