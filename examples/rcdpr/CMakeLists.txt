# The rcdpr tool: the experiments library's commands (simulate, graph, compare, animate) and its own (train,
# prior, convert-policy).
add_executable(rcdpr main.cc convert_policy_command.cc prior_command.cc sweep_command.cc train_command.cc)
target_link_libraries(rcdpr PRIVATE rcdpr::experiments rcdpr_compile_options)
add_executable(rcdpr::rcdpr ALIAS rcdpr)
install(TARGETS rcdpr EXPORT rcdpr_toolTargets RUNTIME DESTINATION bin)
