add_executable(pendulum_td3 pendulum_td3.cc)
target_link_libraries(pendulum_td3 PRIVATE rcdpr::learning rcdpr_compile_options)
