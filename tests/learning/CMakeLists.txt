rcdpr_add_test(learning_test
  "action_bounds_test.cc;adam_test.cc;checkpoint_test.cc;dagger_trainer_test.cc;dense_kernel_test.cc;environment_test.cc;mlp_test.cc;off_policy_config_test.cc;pendulum_env_test.cc;random_generator_test.cc;replay_buffer_test.cc;td3_config_test.cc"
  rcdpr::learning)

# These replace operator new/delete and observe malloc, to count allocations.
rcdpr_add_test(learning_allocation_test "actor_policy_test.cc;off_policy_algorithm_test.cc;off_policy_trainer_test.cc;td3_agent_test.cc"
  rcdpr::learning rcdpr_allocation_counter rcdpr_test_systems)

# Any diagram as an environment.
rcdpr_add_test(learning_environment_test diagram_env_test.cc rcdpr::learning rcdpr_test_systems)

# The end-to-end TD3 run on the pendulum: about a second in Release, a minute under the sanitizers.
rcdpr_add_test(td3_pendulum_test td3_pendulum_test.cc rcdpr::learning LABELS slow)
