# The rcdpr tool: the experiments library's program over the built-in controllers.
add_executable(rcdpr main.cc)
target_link_libraries(rcdpr PRIVATE rcdpr::experiments rcdpr_compile_options)
add_executable(rcdpr::rcdpr ALIAS rcdpr)
install(TARGETS rcdpr EXPORT rcdpr_toolTargets RUNTIME DESTINATION bin)
