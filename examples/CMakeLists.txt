add_executable(mass_spring_damper mass_spring_damper.cc)
target_link_libraries(mass_spring_damper PRIVATE rcdpr::diagrams rcdpr_compile_options)

add_executable(cdpr_by_hand cdpr_by_hand.cc)
target_link_libraries(cdpr_by_hand PRIVATE rcdpr::cdpr rcdpr_compile_options)
target_compile_definitions(cdpr_by_hand PRIVATE RCDPR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_subdirectory(rcdpr)
install(DIRECTORY config policies DESTINATION share/rcdpr)

add_executable(slider_prior_study slider_prior_study.cc)
target_link_libraries(slider_prior_study PRIVATE rcdpr::optim Threads::Threads rcdpr_compile_options)
target_compile_definitions(slider_prior_study PRIVATE RCDPR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(pendulum_td3 pendulum_td3.cc)
target_link_libraries(pendulum_td3 PRIVATE rcdpr::learning rcdpr_compile_options)
