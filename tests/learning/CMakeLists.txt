rcdpr_add_test(action_bounds_test action_bounds_test.cc rcdpr::learning)
rcdpr_add_test(adam_test adam_test.cc rcdpr::learning)
rcdpr_add_test(checkpoint_test checkpoint_test.cc rcdpr::learning)
rcdpr_add_test(dense_kernel_test dense_kernel_test.cc rcdpr::learning)
rcdpr_add_test(environment_test environment_test.cc rcdpr::learning)
rcdpr_add_test(mlp_test mlp_test.cc rcdpr::learning)
rcdpr_add_test(pendulum_env_test pendulum_env_test.cc rcdpr::learning)
rcdpr_add_test(random_generator_test random_generator_test.cc rcdpr::learning)
rcdpr_add_test(replay_buffer_test replay_buffer_test.cc rcdpr::learning)
rcdpr_add_test(td3_config_test td3_config_test.cc rcdpr::learning)

# These binaries replace operator new/delete and observe malloc to count allocations.
rcdpr_add_test(actor_policy_test actor_policy_test.cc rcdpr::learning)
target_sources(actor_policy_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/test_utilities/allocation_counter.cc)
rcdpr_add_test(td3_agent_test td3_agent_test.cc rcdpr::learning)
target_sources(td3_agent_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/test_utilities/allocation_counter.cc)
rcdpr_add_test(td3_trainer_test td3_trainer_test.cc rcdpr::learning)
target_sources(td3_trainer_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/test_utilities/allocation_counter.cc)

# The end-to-end TD3 run on the pendulum takes about a second in Release and a minute under the
# sanitizers: its cases carry the ctest label "slow" (skip with `ctest -LE slow`) and the suite name
# prefix Slow.
add_executable(td3_pendulum_test td3_pendulum_test.cc)
target_link_libraries(td3_pendulum_test PRIVATE rcdpr::learning GTest::gmock GTest::gtest_main rcdpr_compile_options)
gtest_discover_tests(td3_pendulum_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS slow)
