# The pieces of the rcdpr tool, as a library so that tests can reach them.
add_library(rcdpr_tool STATIC
  agent_setup.cc atomic_file.cc command_line.cc compare_command.cc csv_table.cc expectations.cc gnuplot.cc graph_command.cc input_replay.cc
  policy_run.cc policy_set.cc prior_command.cc progress.cc simulate_command.cc tool_config.cc train_command.cc tool_paths.cc trajectory_plot.cc
  worker_processes.cc)
target_link_libraries(rcdpr_tool PUBLIC rcdpr::optim rcdpr::learning PRIVATE rcdpr_compile_options)
target_compile_definitions(rcdpr_tool PRIVATE RCDPR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(rcdpr main.cc)
target_link_libraries(rcdpr PRIVATE rcdpr_tool rcdpr_compile_options)
add_executable(rcdpr::rcdpr ALIAS rcdpr)
install(TARGETS rcdpr EXPORT rcdprTargets RUNTIME DESTINATION bin)
