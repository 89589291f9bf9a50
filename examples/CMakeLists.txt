add_executable(mass_spring_damper mass_spring_damper.cc)
target_link_libraries(mass_spring_damper PRIVATE rcdpr::diagrams rcdpr_compile_options)

add_subdirectory(rcdpr)
install(DIRECTORY config DESTINATION share/rcdpr)
