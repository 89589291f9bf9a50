rcdpr_add_test(diagrams_test "diagram_builder_test.cc;diagram_test.cc" rcdpr::diagrams rcdpr_test_systems)
