# The rcdpr tool: its pieces as unit tests, its command line as process tests.

# Broken configurations, made from the shipped one at configure time so that they stay current.
set(default_config ${PROJECT_SOURCE_DIR}/examples/config/default.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${default_config})
file(READ ${default_config} default_text)
string(REPLACE "mass_kg: 0.1" "mass_kg: 0" bad_mass_text "${default_text}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bad_mass.yaml "${bad_mass_text}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/unknown_section.yaml "${default_text}\nextras:\n  colour: red\n")
rcdpr_add_test(tool_test "command_line_test.cc;csv_table_test.cc;expectations_test.cc;input_replay_test.cc"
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
