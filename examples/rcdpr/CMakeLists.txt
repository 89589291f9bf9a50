# The rcdpr tool: the experiments library's commands (simulate, graph, compare) and its own (train, prior).
add_executable(rcdpr main.cc prior_command.cc train_command.cc)
target_link_libraries(rcdpr PRIVATE rcdpr::experiments rcdpr_compile_options)
add_executable(rcdpr::rcdpr ALIAS rcdpr)
install(TARGETS rcdpr EXPORT rcdpr_toolTargets RUNTIME DESTINATION bin)
