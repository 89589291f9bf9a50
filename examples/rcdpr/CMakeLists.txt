# The rcdpr tool: the experiments library's commands (simulate, graph, prior, train, sweep, compare,
# animate) and its own convert-policy (for policy files of the first stage).
add_executable(rcdpr main.cc convert_policy_command.cc)
target_link_libraries(rcdpr PRIVATE rcdpr::experiments rcdpr_compile_options)
add_executable(rcdpr::rcdpr ALIAS rcdpr)
install(TARGETS rcdpr EXPORT rcdpr_toolTargets RUNTIME DESTINATION bin)
