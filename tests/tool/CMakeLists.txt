# The rcdpr tool's command line as process tests: each checks the exit status it documents (0
# success, 1 bad data or a failed bound, 2 bad usage) and the output (rcdpr_add_command_test).

# Broken configurations, made from the shipped one at configure time so that they stay current.
set(default_config ${PROJECT_SOURCE_DIR}/examples/config/default.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${default_config})
file(READ ${default_config} default_text)
string(REPLACE "mass_kg: 0.1" "mass_kg: 0" bad_mass_text "${default_text}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bad_mass.yaml "${bad_mass_text}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/unknown_section.yaml "${default_text}\nextras:\n  colour: red\n")
string(REPLACE "kappa_margin: 0.3 " "kappa_margin: 0.99 " strict_kappa_text "${default_text}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/strict_kappa.yaml "${strict_kappa_text}")
set(out ${CMAKE_CURRENT_BINARY_DIR})

rcdpr_add_command_test(NAME tool_rejects_unknown_flags EXIT_CODE 2 MATCH "rcdpr simulate: unknown flag '--colour'"
                       COMMAND rcdpr simulate --out ${out}/x --colour red)
rcdpr_add_command_test(NAME tool_names_a_failed_bound EXIT_CODE 1
                       MATCH "rcdpr simulate: bound failed: rmse_mm < 0.001: [0-9.]+ \\(FAILED\\)"
                       COMMAND rcdpr simulate --out ${out}/bound --no-plot --expect "rmse_mm<0.001")
rcdpr_add_command_test(NAME tool_reports_bad_config EXIT_CODE 1
                       MATCH "bad_mass.yaml:[0-9]+: field 'robot.mass_kg': expected a mass > 0 kg, got '0'"
                       COMMAND rcdpr simulate --config ${out}/bad_mass.yaml --out ${out}/bad)
# A reference that cannot be drawn names the diagram's seed (the blocks see seeds derived from it):
# here the default context's, 0, before the run's seed is set.
rcdpr_add_command_test(NAME tool_names_the_seed_of_an_impossible_reference EXIT_CODE 1
                       MATCH "random seed 0 of [^:]*: BezierTrajectorySource: no trajectory with kappa > 0.99"
                       COMMAND rcdpr simulate --config ${out}/strict_kappa.yaml --seed 7 --out ${out}/strict --no-plot)
rcdpr_add_command_test(NAME tool_graph MATCH "digraph \"closed_loop\".*computed_torque" COMMAND rcdpr graph)
rcdpr_add_command_test(NAME tool_graph_of_a_learned_controller MATCH "slider_policy.*tension_policy"
                       COMMAND rcdpr graph --controller pi4)
rcdpr_add_command_test(NAME tool_rejects_unknown_sections EXIT_CODE 1
                       MATCH "unknown_section.yaml: unknown section\\(s\\): 'extras' \\(line [0-9]+\\)"
                       COMMAND rcdpr simulate --config ${out}/unknown_section.yaml --out ${out}/u)
rcdpr_add_command_test(NAME tool_prior MATCH "kappa +0\\.5[0-9]+ +\\(fixed sliders: 0\\.36[0-9]+\\)"
                       COMMAND rcdpr prior --pose 0.3,0.35,0)
rcdpr_add_command_test(NAME tool_lists_its_commands MATCH "simulate.*graph.*prior.*train.*compare"
                       COMMAND rcdpr --help)
rcdpr_add_command_test(NAME tool_rejects_unknown_commands EXIT_CODE 2 MATCH "rcdpr: unknown command 'fly'"
                       COMMAND rcdpr fly)

# Any registered controller runs in simulate, learned ones with the shipped policies.
rcdpr_add_command_test(NAME tool_simulates_a_learned_controller MATCH "expect rmse_mm < 5: [0-9.]+ \\(ok\\)"
                       COMMAND rcdpr simulate --controller pi3 --seed 1 --expect "rmse_mm<5" --out ${out}/pi3 --no-plot)
rcdpr_add_command_test(NAME tool_rejects_unknown_controllers EXIT_CODE 2
                       MATCH "--controller: no controller 'pi9' \\(registered: pi0, pi1, pi2, pi3, pi4, computed-torque"
                       COMMAND rcdpr simulate --controller pi9 --out ${out}/x)
rcdpr_add_command_test(NAME tool_swaps_the_sliders_of_a_combined_block EXIT_CODE 1
                       MATCH "controller 'pi2' commands its sliders from one combined block"
                       COMMAND rcdpr simulate --controller pi2 --sliders prior --out ${out}/x --no-plot)
rcdpr_add_command_test(NAME tool_rejects_negative_seeds EXIT_CODE 2
                       MATCH "'--seed' expects an integer in \\[0, 18446744073709551615\\], got '-1'"
                       COMMAND rcdpr simulate --seed -1 --out ${out}/x)

# End to end: train every agent for a few episodes, resume one, gather the policies, compare on three
# references. A configuration with a small evaluation set keeps it quick. The trainings pass --force
# so that ctest can run again over the folders of its last run.
string(REPLACE "evaluation_trajectories: 10" "evaluation_trajectories: 2" quick_text "${default_text}")
string(REPLACE "warmup_steps: 500" "warmup_steps: 50" quick_text "${quick_text}")
# One quick DAgger round of a small student.
foreach(pair "rounds: 10|rounds: 1" "episodes_per_round: 200|episodes_per_round: 3" "epochs_per_round: 200|epochs_per_round: 2"
             "batch_size: 256|batch_size: 32" "hidden_sizes: \"128,128\"|hidden_sizes: \"16,16\"")
  string(REPLACE "|" ";" parts "${pair}")
  list(GET parts 0 from)
  list(GET parts 1 to)
  string(FIND "${quick_text}" "${from}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "tests/tool: default.yaml has no '${from}' to make the quick configuration from")
  endif()
  string(REPLACE "${from}" "${to}" quick_text "${quick_text}")
endforeach()
set(quick_config ${out}/quick_training.yaml)
file(WRITE ${quick_config} "${quick_text}")
set(agents_dir ${out}/agents)
foreach(agent tau end-to-end slider tension)
  rcdpr_add_command_test(NAME tool_train_${agent} MATCH "episodes: 3\nenv_steps: [0-9]+\nwall_time_s"
    COMMAND rcdpr train --agent ${agent} --config ${quick_config} --episodes 3 --seed 1 --force --out ${agents_dir}/${agent})
  set_tests_properties(tool_train_${agent} PROPERTIES FIXTURES_SETUP trained_${agent})
endforeach()
rcdpr_add_command_test(NAME tool_train_tension_on_slider_policy MATCH "episodes: 3"
  COMMAND rcdpr train --agent tension --config ${quick_config} --episodes 3 --seed 1 --force
          --slider-policy ${agents_dir}/slider/best.policy --out ${agents_dir}/tension-slider)
set_tests_properties(tool_train_tension_on_slider_policy PROPERTIES
  FIXTURES_REQUIRED trained_slider FIXTURES_SETUP trained_tension_slider)
rcdpr_add_command_test(NAME tool_train_resumes MATCH "episodes: 5"
  COMMAND rcdpr train --agent tau --config ${quick_config} --episodes 5 --seed 1 --force
          --resume ${agents_dir}/tau/checkpoint.ckpt --out ${agents_dir}/tau-resumed)
set_tests_properties(tool_train_resumes PROPERTIES FIXTURES_REQUIRED trained_tau FIXTURES_SETUP resumed_tau)
# The resumed run's learning curve continues the checkpoint's: episodes 0-4, not only 3-4.
add_test(NAME tool_train_resume_keeps_the_learning_curve
  COMMAND ${CMAKE_COMMAND} -DCSV=${agents_dir}/tau-resumed/learning_curve.csv -DROWS=5
          "-DHEADER=episode,env_steps,return,rmse_mm,steps,steps_per_s,wall_time_s"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_csv.cmake)
set_tests_properties(tool_train_resume_keeps_the_learning_curve PROPERTIES FIXTURES_REQUIRED resumed_tau)
add_test(NAME tool_train_evaluations_schema
  COMMAND ${CMAKE_COMMAND} -DCSV=${agents_dir}/tau-resumed/evaluations.csv -DROWS=2
          "-DHEADER=episodes,env_steps,mean_return,mean_rmse_mm,is_best,mean_discounted_return,mean_phi_rms_deg"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_csv.cmake)
set_tests_properties(tool_train_evaluations_schema PROPERTIES FIXTURES_REQUIRED resumed_tau)
rcdpr_add_command_test(NAME tool_train_resume_must_train_more EXIT_CODE 1
  MATCH "checkpoint.ckpt: has completed 3 episodes, so a run of 2 would train nothing \\(ask for more with --episodes\\)"
  COMMAND rcdpr train --agent tau --config ${quick_config} --episodes 2 --seed 1 --force
          --resume ${agents_dir}/tau/checkpoint.ckpt --out ${agents_dir}/tau-shorter)
set_tests_properties(tool_train_resume_must_train_more PROPERTIES FIXTURES_REQUIRED trained_tau)
rcdpr_add_command_test(NAME tool_train_student_resume_must_train_more EXIT_CODE 1
  MATCH "has completed 1 rounds, so a run of 1 would train nothing"
  COMMAND rcdpr train --agent tau --teacher computed-torque --rounds 1 --config ${quick_config} --seed 3 --force
          --resume ${agents_dir}/student-first/checkpoint.ckpt --out ${agents_dir}/student-again)
set_tests_properties(tool_train_student_resume_must_train_more PROPERTIES FIXTURES_REQUIRED student_first)
# D2: a folder with an earlier run's best.policy but no checkpoint is not overwritten.
file(MAKE_DIRECTORY ${out}/earlier_outputs)
file(WRITE ${out}/earlier_outputs/best.policy "an earlier actor")
rcdpr_add_command_test(NAME tool_train_keeps_an_earlier_runs_outputs EXIT_CODE 1
  MATCH "earlier_outputs: holds the outputs of an earlier run \\(best.policy\\) and no checkpoint.ckpt"
  COMMAND rcdpr train --agent tau --config ${quick_config} --episodes 1 --out ${out}/earlier_outputs)
rcdpr_add_command_test(NAME tool_train_rejects_a_corrupt_checkpoint EXIT_CODE 1
  MATCH "rcdpr train: error: .*quick_training.yaml' is not an rcdpr checkpoint"
  COMMAND rcdpr train --agent tau --config ${quick_config} --resume ${quick_config} --out ${agents_dir}/corrupt)
rcdpr_add_command_test(NAME tool_train_checks_the_range_of_episodes EXIT_CODE 2
  MATCH "'--episodes' expects an integer in \\[1, 1000000\\], got '4294967297'"
  COMMAND rcdpr train --agent tau --episodes 4294967297 --out ${agents_dir}/never)
# The students of a teacher (DAgger) in the three tension slots, on the feed-forward observation.
rcdpr_add_command_test(NAME tool_train_student_tau MATCH "trainer: dagger\nteacher: computed-torque\nloss: wrench\nobservation: feedforward\nseed: 1\nrounds: 1"
  COMMAND rcdpr train --agent tau --teacher computed-torque --observation feedforward --config ${quick_config}
          --seed 1 --force --out ${agents_dir}/tau-dagger)
set_tests_properties(tool_train_student_tau PROPERTIES FIXTURES_SETUP trained_tau_dagger)
rcdpr_add_command_test(NAME tool_train_student_priors MATCH "teacher: pi0\nloss: mse"
  COMMAND rcdpr train --agent tension --teacher pi0 --loss mse --observation feedforward --config ${quick_config}
          --seed 1 --force --out ${agents_dir}/priors-dagger)
set_tests_properties(tool_train_student_priors PROPERTIES FIXTURES_SETUP trained_priors_dagger)
rcdpr_add_command_test(NAME tool_train_student_slider MATCH "teacher: ct-slider-agent"
  COMMAND rcdpr train --agent tension --teacher ct-slider-agent --observation feedforward --config ${quick_config}
          --slider-policy ${agents_dir}/slider/best.policy --seed 1 --force --out ${agents_dir}/slider-dagger)
set_tests_properties(tool_train_student_slider PROPERTIES
  FIXTURES_REQUIRED trained_slider FIXTURES_SETUP trained_slider_dagger)
# Two rounds straight, and one round resumed for a second: the same student, bit for bit.
rcdpr_add_command_test(NAME tool_train_student_two_rounds MATCH "rounds: 2"
  COMMAND rcdpr train --agent tau --teacher computed-torque --rounds 2 --config ${quick_config}
          --seed 3 --force --out ${agents_dir}/student-straight)
set_tests_properties(tool_train_student_two_rounds PROPERTIES FIXTURES_SETUP student_straight)
rcdpr_add_command_test(NAME tool_train_student_one_round MATCH "rounds: 1"
  COMMAND rcdpr train --agent tau --teacher computed-torque --rounds 1 --config ${quick_config}
          --seed 3 --force --out ${agents_dir}/student-first)
set_tests_properties(tool_train_student_one_round PROPERTIES FIXTURES_SETUP student_first)
rcdpr_add_command_test(NAME tool_train_student_resumes MATCH "rounds: 2"
  COMMAND rcdpr train --agent tau --teacher computed-torque --rounds 2 --config ${quick_config}
          --seed 3 --force --resume ${agents_dir}/student-first/checkpoint.ckpt --out ${agents_dir}/student-resumed)
set_tests_properties(tool_train_student_resumes PROPERTIES FIXTURES_REQUIRED student_first FIXTURES_SETUP student_resumed)
add_test(NAME tool_train_student_resumes_bit_for_bit
  COMMAND ${CMAKE_COMMAND} -E compare_files ${agents_dir}/student-straight/policy.policy
          ${agents_dir}/student-resumed/policy.policy)
set_tests_properties(tool_train_student_resumes_bit_for_bit PROPERTIES FIXTURES_REQUIRED "student_straight;student_resumed")
rcdpr_add_command_test(NAME tool_train_student_names_the_teachers EXIT_CODE 2
  MATCH "--teacher: no controller 'nope' \\(registered: pi0, pi1, "
  COMMAND rcdpr train --agent tau --teacher nope --out ${agents_dir}/never)
rcdpr_add_command_test(NAME tool_train_student_learns_tensions EXIT_CODE 2
  MATCH "--teacher goes with --agent tau or tension"
  COMMAND rcdpr train --agent slider --teacher computed-torque --out ${agents_dir}/never)
rcdpr_add_command_test(NAME tool_train_rounds_need_a_teacher EXIT_CODE 2 MATCH "--rounds goes with --teacher"
  COMMAND rcdpr train --agent tau --rounds 3 --out ${agents_dir}/never)
rcdpr_add_command_test(NAME tool_train_student_checks_the_loss EXIT_CODE 2 MATCH "--loss: expected mse or wrench, got 'l1'"
  COMMAND rcdpr train --agent tau --teacher computed-torque --loss l1 --out ${agents_dir}/never)
# TD3 from a student's actor (fine-tuning): the start is evaluated first (the row at 0 steps), the
# run observes what the actor was trained on, and an actor of another agent or slider source is refused.
rcdpr_add_command_test(NAME tool_train_fine_tunes_a_student
  MATCH "agent: tau\ninitial_policy: .*tau-dagger/best.policy\nobservation: feedforward\nseed: 1\nepisodes: 2"
  COMMAND rcdpr train --agent tau --config ${quick_config} --episodes 2 --seed 1 --force
          --init-policy ${agents_dir}/tau-dagger/best.policy --out ${agents_dir}/tau-fine-tuned)
set_tests_properties(tool_train_fine_tunes_a_student PROPERTIES
  FIXTURES_REQUIRED trained_tau_dagger FIXTURES_SETUP fine_tuned_tau)
add_test(NAME tool_train_fine_tuning_evaluates_its_start
  COMMAND ${CMAKE_COMMAND} -DCSV=${agents_dir}/tau-fine-tuned/evaluations.csv -DROWS=2 -DFIRST_ROW_PREFIX=0,0,
          "-DHEADER=episodes,env_steps,mean_return,mean_rmse_mm,is_best,mean_discounted_return,mean_phi_rms_deg"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_csv.cmake)
set_tests_properties(tool_train_fine_tuning_evaluates_its_start PROPERTIES FIXTURES_REQUIRED fine_tuned_tau)
rcdpr_add_command_test(NAME tool_train_fine_tuning_checks_the_agent EXIT_CODE 1
  MATCH "tau-dagger/best.policy: holds an actor of agent tau, where an actor of agent slider is needed"
  COMMAND rcdpr train --agent slider --config ${quick_config} --episodes 2 --force
          --init-policy ${agents_dir}/tau-dagger/best.policy --out ${agents_dir}/never)
set_tests_properties(tool_train_fine_tuning_checks_the_agent PROPERTIES FIXTURES_REQUIRED trained_tau_dagger)
rcdpr_add_command_test(NAME tool_train_fine_tuning_checks_the_slider_source EXIT_CODE 1
  MATCH "a tension actor trained on a slider policy, where this run's sliders come from the Ipopt priors"
  COMMAND rcdpr train --agent tension --config ${quick_config} --episodes 2 --force
          --init-policy ${agents_dir}/slider-dagger/best.policy --out ${agents_dir}/never)
set_tests_properties(tool_train_fine_tuning_checks_the_slider_source PROPERTIES FIXTURES_REQUIRED trained_slider_dagger)
rcdpr_add_command_test(NAME tool_train_init_policy_is_td3s EXIT_CODE 2 MATCH "--init-policy is TD3's.*it goes without --teacher"
  COMMAND rcdpr train --agent tau --teacher computed-torque --init-policy ${quick_config} --out ${agents_dir}/never)
rcdpr_add_command_test(NAME tool_compare_names_a_controller_once EXIT_CODE 2
  MATCH "--only: controller 'pi0' is named twice" COMMAND rcdpr compare --only pi0,pi0 --out ${out}/never)
rcdpr_add_command_test(NAME tool_compare_baseline_is_compared EXIT_CODE 2
  MATCH "--baseline: 'foo' is not one of the compared controllers \\(pi0\\)"
  COMMAND rcdpr compare --only pi0 --baseline foo --out ${out}/never)
add_test(NAME tool_gather_policies
  COMMAND ${CMAKE_COMMAND} -DAGENTS=${agents_dir} -DPOLICIES=${out}/policies
          -P ${CMAKE_CURRENT_SOURCE_DIR}/gather_policies.cmake)
set_tests_properties(tool_gather_policies PROPERTIES FIXTURES_SETUP gathered_policies
  FIXTURES_REQUIRED "trained_tau;trained_end-to-end;trained_slider;trained_tension;trained_tension_slider;trained_tau_dagger;fine_tuned_tau;trained_priors_dagger;trained_slider_dagger")
rcdpr_add_command_test(NAME tool_compare
  MATCH "policy +pos RMSE mm +vel RMSE mm/s +max err mm +mean kappa +min kappa +mean lambda +kappa>0 share +mean tau N +tau rate N/s +phi RMS deg +max phi deg +CPU us/step\npi0 .*\npi1 .*\npi2 .*\npi3 .*\npi4 "
  COMMAND rcdpr compare --config ${quick_config} --policies ${out}/policies --trajectories 3
          --out ${out}/compare --no-plot)
set_tests_properties(tool_compare PROPERTIES FIXTURES_REQUIRED gathered_policies FIXTURES_SETUP compared)
add_test(NAME tool_compare_csv_schema
  COMMAND ${CMAKE_COMMAND} -DCSV=${out}/compare/summary.csv -DROWS=36
          "-DHEADER=policy,trajectory,seed,rmse_mm,velocity_rmse_mm_per_s,max_error_mm,mean_kappa,min_kappa,mean_lambda,feasible_share,mean_tension_n,tension_rate_rms_n_per_s,phi_rms_deg,max_phi_deg,compute_us_per_step,policy_seed"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_csv.cmake)
set_tests_properties(tool_compare_csv_schema PROPERTIES FIXTURES_REQUIRED compared)
# The shipped comparison pinned for its first reference: every controller on the five shipped
# training seeds, every column but the CPU time. A change that changes any result fails here; a
# change meant to change results regenerates tests/tool/data/compare_first_reference.csv (rcdpr
# compare --trajectories 1 --no-plot) and says so in the CHANGELOG.
rcdpr_add_command_test(NAME tool_compare_first_reference MATCH "wrote [^\n]*compare_first/summary.csv"
  CLEAN ${out}/compare_first COMMAND rcdpr compare --trajectories 1 --no-plot --out ${out}/compare_first)
set_tests_properties(tool_compare_first_reference PROPERTIES FIXTURES_SETUP compared_first)
# To 1e-4 relative: the same build on AVX2 and on AVX-512 rounds differently in the last bits,
# and pi2's closed loop amplifies that to about 1e-5 (measured); every other controller agrees far
# closer. On one machine the results are equal bit for bit.
add_executable(same_csv_within same_csv_within.cc)
target_link_libraries(same_csv_within PRIVATE rcdpr_compile_options)
add_test(NAME tool_compare_first_reference_is_pinned
  COMMAND same_csv_within ${CMAKE_CURRENT_SOURCE_DIR}/data/compare_first_reference.csv
          ${out}/compare_first/summary.csv 1e-4 compute_us_per_step)
set_tests_properties(tool_compare_first_reference_is_pinned PROPERTIES FIXTURES_REQUIRED compared_first)
# The results do not depend on how the references are spread over worker processes (all columns
# but the CPU time, to the last bit: summary.csv holds every double exactly).
rcdpr_add_command_test(NAME tool_compare_with_three_workers
  COMMAND rcdpr compare --config ${quick_config} --policies ${out}/policies --trajectories 3
          --workers 3 --out ${out}/compare3 --no-plot)
set_tests_properties(tool_compare_with_three_workers PROPERTIES FIXTURES_REQUIRED gathered_policies
  FIXTURES_SETUP compared3)
add_test(NAME tool_compare_results_do_not_depend_on_workers
  COMMAND ${CMAKE_COMMAND} -DA=${out}/compare/summary.csv -DB=${out}/compare3/summary.csv -DCOLUMNS=14
          -P ${CMAKE_CURRENT_SOURCE_DIR}/same_csv_columns.cmake)
set_tests_properties(tool_compare_results_do_not_depend_on_workers PROPERTIES FIXTURES_REQUIRED "compared;compared3")
rcdpr_add_command_test(NAME tool_compare_rejects_negative_workers EXIT_CODE 2
  MATCH "'--workers' expects an integer in \\[0, 4096\\], got '-1'"
  COMMAND rcdpr compare --policies ${out}/no_policies --workers -1 --out ${out}/x)
rcdpr_add_command_test(NAME tool_compare_checks_the_number_of_references EXIT_CODE 2
  MATCH "'--trajectories' expects an integer in \\[1, 1000000\\], got '2147483649'"
  COMMAND rcdpr compare --trajectories 2147483649 --out ${out}/x)
rcdpr_add_command_test(NAME tool_compare_rejects_unknown_controllers EXIT_CODE 2
  MATCH "--only: no controller 'pi7'"
  COMMAND rcdpr compare --only pi0,pi7 --out ${out}/x)
# The model-based reference alone needs no trained actors.
rcdpr_add_command_test(NAME tool_compare_pi0_without_policies MATCH "\npi0 +0\\.[0-9]+ "
  COMMAND rcdpr compare --config ${quick_config} --only pi0 --policies ${out}/no_policies
          --trajectories 1 --out ${out}/compare_pi0 --no-plot)
rcdpr_add_command_test(NAME tool_compare_names_missing_policies EXIT_CODE 1
  MATCH "no_policies/tau.policy: no such policy file \\(the chosen controllers need tau.policy, end-to-end.policy"
  COMMAND rcdpr compare --policies ${out}/no_policies --trajectories 1 --out ${out}/missing)

# A run owns its output folder: no output of the run before it stays beside its own.
add_test(NAME tool_compare_owns_its_output_folder
  COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:rcdpr> -DDIR=${out}/owned_compare
          "-DRUN1=compare;--only;computed-torque,ct-integral;--trajectories;1"
          "-DRUN2=compare;--only;computed-torque;--trajectories;1;--no-plot"
          "-DGONE=trajectory_computed-torque.csv;trajectory_ct-integral.csv;trajectories.html;claims.csv"
          "-DKEPT=summary.csv" -P ${CMAKE_CURRENT_SOURCE_DIR}/output_folder_owned.cmake)
add_test(NAME tool_simulate_owns_its_output_folder
  COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:rcdpr> -DDIR=${out}/owned_simulate
          "-DRUN1=simulate" "-DRUN2=simulate;--no-plot"
          "-DGONE=trajectory.html;trajectory.png" "-DKEPT=log.csv" -P ${CMAKE_CURRENT_SOURCE_DIR}/output_folder_owned.cmake)
set_tests_properties(tool_compare_owns_its_output_folder tool_simulate_owns_its_output_folder PROPERTIES LABELS hostile)

# No lost work: a folder that holds a run is kept unless the new run resumes it or --force replaces it.
rcdpr_add_command_test(NAME tool_train_keeps_an_earlier_run EXIT_CODE 1
  MATCH "agents/tau: holds a training run \\(.*agents/tau/checkpoint.ckpt\\). continue it with --resume"
  COMMAND rcdpr train --agent tau --config ${quick_config} --episodes 3 --seed 2 --out ${agents_dir}/tau)
set_tests_properties(tool_train_keeps_an_earlier_run PROPERTIES FIXTURES_REQUIRED trained_tau)
# (after every test that reads the run it replaces)
rcdpr_add_command_test(NAME tool_train_force_replaces_a_run MATCH "episodes: 2\nenv_steps"
  COMMAND rcdpr train --agent tau --config ${quick_config} --episodes 2 --seed 2 --force --out ${agents_dir}/tau)
set_tests_properties(tool_train_force_replaces_a_run PROPERTIES FIXTURES_CLEANUP trained_tau)
# A checkpoint resumes only with the configuration it was trained with.
string(REPLACE "mass_kg: 0.1" "mass_kg: 0.2" heavier_text "${quick_text}")
file(WRITE ${out}/heavier.yaml "${heavier_text}")
rcdpr_add_command_test(NAME tool_train_resume_checks_the_configuration EXIT_CODE 1
  MATCH "checkpoint.ckpt: trained with another configuration \\(robot.mass_kg: trained with 0.1, this configuration has 0.2\\)"
  COMMAND rcdpr train --agent tau --config ${out}/heavier.yaml --episodes 5 --seed 1
          --resume ${agents_dir}/tau/checkpoint.ckpt --out ${agents_dir}/tau-heavier)
set_tests_properties(tool_train_resume_checks_the_configuration PROPERTIES FIXTURES_REQUIRED trained_tau)
# An actor in the wrong slot, and a policy file of the format before this one.
file(MAKE_DIRECTORY ${out}/wrong_agent ${out}/old_format ${out}/converted)
configure_file(${PROJECT_SOURCE_DIR}/examples/policies/seed-0/slider.policy ${out}/wrong_agent/tau.policy COPYONLY)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/data/old_format_tau.policy ${out}/old_format/tau.policy COPYONLY)
rcdpr_add_command_test(NAME tool_compare_rejects_an_actor_of_another_agent EXIT_CODE 1
  MATCH "wrong_agent/tau.policy: holds an actor of agent slider, where an actor of agent tau is needed"
  COMMAND rcdpr compare --only pi1 --policies ${out}/wrong_agent --trajectories 1 --out ${out}/x)
# D5: pi4's tension actor copied over pi3's runs on sliders it was not trained on: refused.
file(MAKE_DIRECTORY ${out}/wrong_sliders)
configure_file(${PROJECT_SOURCE_DIR}/examples/policies/seed-0/tension-slider.policy
               ${out}/wrong_sliders/tension-priors.policy COPYONLY)
rcdpr_add_command_test(NAME tool_compare_rejects_a_tension_actor_of_other_sliders EXIT_CODE 1
  MATCH "wrong_sliders/tension-priors.policy: a tension actor trained on a slider policy, where controller pi3's sliders come from the Ipopt priors"
  COMMAND rcdpr compare --only pi3 --policies ${out}/wrong_sliders --trajectories 1 --out ${out}/x)
rcdpr_add_command_test(NAME tool_compare_rejects_old_policy_files EXIT_CODE 1
  MATCH "old_format/tau.policy: written before policy files recorded the robot they were trained with. convert it once with: rcdpr convert-policy --policy"
  COMMAND rcdpr compare --only pi1 --policies ${out}/old_format --trajectories 1 --out ${out}/x)
rcdpr_add_command_test(NAME tool_converts_an_old_policy_file MATCH "agent tau, recorded the robot of"
  COMMAND rcdpr convert-policy --policy ${out}/old_format/tau.policy --out ${out}/converted/tau.policy)
set_tests_properties(tool_converts_an_old_policy_file PROPERTIES FIXTURES_SETUP converted_policy)
rcdpr_add_command_test(NAME tool_runs_a_converted_policy MATCH "\npi1 +[0-9.]+ "
  COMMAND rcdpr compare --only pi1 --policies ${out}/converted --trajectories 1 --out ${out}/compare_converted --no-plot)
set_tests_properties(tool_runs_a_converted_policy PROPERTIES FIXTURES_REQUIRED converted_policy)
# D1: a file that records its robot is never rewritten (a heavier robot has the same observation
# scaling, so only the record can tell), and converting it again with its own robot writes nothing.
rcdpr_add_command_test(NAME tool_convert_keeps_the_recorded_robot EXIT_CODE 1
  MATCH "converted/tau.policy: already records the robot it was trained with, which is not .*heavier.yaml's \\(robot.mass_kg: trained with 0.1, this configuration has 0.2\\). convert-policy adds a missing record and never rewrites one"
  COMMAND rcdpr convert-policy --policy ${out}/converted/tau.policy --config ${out}/heavier.yaml
          --out ${out}/converted/heavier.policy)
set_tests_properties(tool_convert_keeps_the_recorded_robot PROPERTIES FIXTURES_REQUIRED converted_policy)
rcdpr_add_command_test(NAME tool_convert_of_a_recorded_policy_writes_nothing
  MATCH "agent tau, already records the robot of .*default.yaml. nothing to convert, nothing written"
  COMMAND rcdpr convert-policy --policy ${out}/converted/tau.policy --out ${out}/converted/again.policy)
set_tests_properties(tool_convert_of_a_recorded_policy_writes_nothing PROPERTIES FIXTURES_REQUIRED converted_policy)
# A configuration with other tension limits scales the observation otherwise: not the one it was trained with.
string(REPLACE "tension_max_n: 2.0" "tension_max_n: 3.0" stronger_text "${default_text}")
file(WRITE ${out}/stronger.yaml "${stronger_text}")
rcdpr_add_command_test(NAME tool_convert_checks_the_configuration EXIT_CODE 1
  MATCH "its observation scaling is not the one .*stronger.yaml gives"
  COMMAND rcdpr convert-policy --policy ${out}/old_format/tau.policy --config ${out}/stronger.yaml
          --out ${out}/converted/never.policy)

# Poses, sliders and replays are checked before anything runs.
rcdpr_add_command_test(NAME tool_prior_checks_the_pose EXIT_CODE 2
  MATCH "rcdpr prior: '--pose' 5,5,0 puts the platform outside the frame \\[0, 0.86\\] m x \\[0, 0.86\\] m"
  COMMAND rcdpr prior --pose 5,5,0)
rcdpr_add_command_test(NAME tool_prior_checks_the_warm_start EXIT_CODE 2
  MATCH "'--warm-start' 1,1,1,1 leaves the slider travel \\[0, 0.57\\] m"
  COMMAND rcdpr prior --pose 0.3,0.35,0 --warm-start 1,1,1,1)
set(replay_header "t,tau1,tau2,tau3,tau4,ls1,ls2,ls3,ls4")
file(WRITE ${out}/unordered_inputs.csv "${replay_header}\n0,1,1,1,1,0,0,0,0\n0.1,1,1,1,1,0,0,0,0\n\n0.1,1,1,1,1,0,0,0,0\n")
file(WRITE ${out}/endless_inputs.csv "${replay_header}\n0,1,1,1,1,0,0,0,0\n1e9,1,1,1,1,0,0,0,0\n")
rcdpr_add_command_test(NAME tool_replay_names_the_line_of_a_time_out_of_order EXIT_CODE 1
  MATCH "unordered_inputs.csv:5: t = 0.1 s does not come after t = 0.1 s of line 3 \\(times must increase\\)"
  COMMAND rcdpr simulate --controller open-loop --inputs ${out}/unordered_inputs.csv --initial-pose 0.43,0.43,0
          --out ${out}/x --no-plot)
rcdpr_add_command_test(NAME tool_replay_bounds_its_duration EXIT_CODE 1
  MATCH "endless_inputs.csv:3: t = 1e\\+09 s is beyond the longest replay, 600 s"
  COMMAND rcdpr simulate --controller open-loop --inputs ${out}/endless_inputs.csv --initial-pose 0.43,0.43,0
          --out ${out}/x --no-plot)
rcdpr_add_command_test(NAME tool_replay_checks_the_initial_pose EXIT_CODE 2
  MATCH "'--initial-pose' 5,5,0 puts the platform outside the frame"
  COMMAND rcdpr simulate --controller open-loop --inputs ${PROJECT_SOURCE_DIR}/tests/scenarios/replay_inputs.csv
          --initial-pose 5,5,0 --out ${out}/x --no-plot)

# Configurations and policy files that used to give a wrong answer or a poor message.
string(REPLACE "mass_kg: 0.1" "mass_kg: 0.1\n  mass_kg: 5.0" twice_text "${default_text}")
file(WRITE ${out}/mass_twice.yaml "${twice_text}")
rcdpr_add_command_test(NAME tool_rejects_a_key_given_twice EXIT_CODE 1
  MATCH "mass_twice.yaml:[0-9]+: duplicate field 'robot.mass_kg' \\(first at line [0-9]+, again at line [0-9]+\\)"
  COMMAND rcdpr simulate --config ${out}/mass_twice.yaml --out ${out}/x)
rcdpr_add_command_test(NAME tool_rejects_a_directory_as_configuration EXIT_CODE 1
  MATCH "${out}: cannot read the configuration file: it is a directory"
  COMMAND rcdpr simulate --config ${out} --out ${out}/x)
# tau.policy with a byte of its header's payload size overwritten (offset 20: the size's 5th byte).
add_test(NAME tool_corrupt_a_policy_header
  COMMAND sh -c "mkdir -p '${out}/corrupt_policy' && cp '${PROJECT_SOURCE_DIR}/examples/policies/seed-0/tau.policy' '${out}/corrupt_policy/tau.policy' && printf '\\100' | dd of='${out}/corrupt_policy/tau.policy' bs=1 seek=20 conv=notrunc status=none")
set_tests_properties(tool_corrupt_a_policy_header PROPERTIES FIXTURES_SETUP corrupt_policy)
rcdpr_add_command_test(NAME tool_names_a_corrupt_policy_header EXIT_CODE 1
  MATCH "corrupt_policy/tau.policy' is truncated or corrupt: its header gives a payload of [0-9]+ bytes, but the file has"
  COMMAND rcdpr compare --only pi1 --policies ${out}/corrupt_policy --trajectories 1 --out ${out}/x)
set_tests_properties(tool_names_a_corrupt_policy_header PROPERTIES FIXTURES_REQUIRED corrupt_policy)

# animate: a page of any closed-loop logs; bad data is status 1 naming file, line and column, a wrong
# command line 2. simulate and compare write their page beside their figures.
file(WRITE ${out}/short_log.csv "time,x\n0,0.4\n")
file(WRITE ${out}/wordy_log.csv "time,x\n0,fast\n")
rcdpr_add_command_test(NAME tool_animate_names_a_missing_column EXIT_CODE 1
  MATCH "rcdpr animate: error: [^\n]*short_log.csv:1: missing column 'x_d'"
  COMMAND rcdpr animate ${out}/short_log.csv --out ${out}/never.html)
rcdpr_add_command_test(NAME tool_animate_names_a_cell_that_is_no_number EXIT_CODE 1
  MATCH "wordy_log.csv:2: column 'x': expected a finite number, got 'fast'"
  COMMAND rcdpr animate ${out}/wordy_log.csv --out ${out}/never.html)
rcdpr_add_command_test(NAME tool_animate_needs_a_log EXIT_CODE 2 MATCH "rcdpr animate: needs at least 1 LOG.csv \\(got 0\\)"
  COMMAND rcdpr animate --out ${out}/never.html)
rcdpr_add_command_test(NAME tool_animate_checks_the_labels EXIT_CODE 2 MATCH "'--labels' gives 2 labels for 1 logs"
  COMMAND rcdpr animate ${out}/short_log.csv --labels a,b --out ${out}/never.html)
rcdpr_add_command_test(NAME tool_simulate_writes_its_animation MATCH "wrote [^\n]*animated/trajectory.html"
  COMMAND rcdpr simulate --seed 2 --out ${out}/animated)
set_tests_properties(tool_simulate_writes_its_animation PROPERTIES FIXTURES_SETUP simulated_log)
rcdpr_add_command_test(NAME tool_animates_a_simulated_log MATCH "wrote [^\n]*animated/view.html \\(animated\\)"
  COMMAND rcdpr animate ${out}/animated/log.csv --out ${out}/animated/view.html)
set_tests_properties(tool_animates_a_simulated_log PROPERTIES FIXTURES_REQUIRED simulated_log)
rcdpr_add_command_test(NAME tool_compare_writes_one_page_of_its_controllers MATCH "wrote [^\n]*compare_page/trajectories.html"
  COMMAND rcdpr compare --config ${quick_config} --only pi0,computed-torque --policies ${out}/no_policies
          --trajectories 1 --out ${out}/compare_page)

# Several training seeds: the policies folder holds seed-<n> folders; the table is across them.
add_test(NAME tool_make_seed_folders
  COMMAND sh -c "rm -rf '${out}/seeds' && mkdir -p '${out}/seeds' && cp -r '${out}/policies' '${out}/seeds/seed-0' && cp -r '${out}/policies' '${out}/seeds/seed-1'")
set_tests_properties(tool_make_seed_folders PROPERTIES FIXTURES_REQUIRED gathered_policies FIXTURES_SETUP seed_folders)
rcdpr_add_command_test(NAME tool_compare_across_training_seeds
  MATCH "2 references \\(seeds 2000000..2000001\\) x 2 training seeds \\(seed-0, seed-1\\).*\\+- 95% confidence half-width across the seeds.*the paper's findings \\(95% intervals\\).*\\(2 training seeds\\)"
  COMMAND rcdpr compare --config ${quick_config} --policies ${out}/seeds --trajectories 2 --out ${out}/compare_seeds --no-plot)
set_tests_properties(tool_compare_across_training_seeds PROPERTIES FIXTURES_REQUIRED seed_folders)

# A sweep of three trainings over two seeds, run twice: the second run keeps what the first trained.
rcdpr_add_command_test(NAME tool_sweep MATCH "rcdpr sweep: 6/6 tension-slider seed [01] done" CLEAN ${out}/sweep
  COMMAND rcdpr sweep --config ${quick_config} --seeds 0-1 --trainings tau,slider,tension-slider --episodes 3
          --out ${out}/sweep)
set_tests_properties(tool_sweep PROPERTIES FIXTURES_SETUP swept)
# Each record names the rcdpr train command that trains the same actor; each training has its figure.
rcdpr_add_command_test(NAME tool_sweep_gathers_the_policies
  MATCH "command: rcdpr train --agent tension --slider-policy [^ ]*/sweep/seed-1/slider/best.policy --config [^ ]*quick[^ ]*yaml --seed 1 --episodes 3 --out [^ ]*/sweep/seed-1/tension-slider \\(rcdpr sweep: tension-slider\\)"
  COMMAND sh -c "test -s '${out}/sweep/evaluations_tension-slider.png' && cat '${out}/sweep/policies/seed-1/tension-slider.txt'")
set_tests_properties(tool_sweep_gathers_the_policies PROPERTIES FIXTURES_REQUIRED swept)
rcdpr_add_command_test(NAME tool_sweep_resumes_job_by_job MATCH "6/6 .* done in 0 s" NO_MATCH "ETA"
  COMMAND rcdpr sweep --config ${quick_config} --seeds 0-1 --trainings tau,slider,tension-slider --episodes 3
          --out ${out}/sweep)
set_tests_properties(tool_sweep_resumes_job_by_job PROPERTIES FIXTURES_REQUIRED swept)
# A finished run brought in with its policy and record only (no evaluations.csv) is left out of the
# figure, not an error: a copy of the sweep with one such run.
add_test(NAME tool_sweep_copy_without_an_evaluation
  COMMAND sh -c "rm -rf '${out}/sweep_copy' && cp -r '${out}/sweep' '${out}/sweep_copy' && rm '${out}/sweep_copy/seed-0/tau/evaluations.csv'")
set_tests_properties(tool_sweep_copy_without_an_evaluation PROPERTIES FIXTURES_REQUIRED swept FIXTURES_SETUP swept_copy)
rcdpr_add_command_test(NAME tool_sweep_leaves_a_run_without_evaluations_out_of_its_figure
  MATCH "seed-0/tau has no evaluations.csv: left out of evaluations_tau.png"
  COMMAND rcdpr sweep --config ${quick_config} --seeds 0-1 --trainings tau,slider,tension-slider --episodes 3
          --out ${out}/sweep_copy)
set_tests_properties(tool_sweep_leaves_a_run_without_evaluations_out_of_its_figure PROPERTIES FIXTURES_REQUIRED swept_copy)
rcdpr_add_command_test(NAME tool_compare_a_sweep MATCH "x 2 training seeds \\(seed-0, seed-1\\)"
  COMMAND rcdpr compare --config ${quick_config} --only pi1,pi4 --policies ${out}/sweep/policies --trajectories 1
          --out ${out}/compare_sweep --no-plot)
set_tests_properties(tool_compare_a_sweep PROPERTIES FIXTURES_REQUIRED swept)
rcdpr_add_command_test(NAME tool_sweep_checks_its_seeds EXIT_CODE 2
  MATCH "'--seeds' expects a range a-b or a list a,b,c of seeds, got '3-1'"
  COMMAND rcdpr sweep --seeds 3-1 --out ${out}/never)

# The robustness study, small: one axis and one scenario on two references with two of the shipped
# training seeds (a folder of seed-0 and seed-1 links); its run under MPI is compared below.
set(small_study ${CMAKE_CURRENT_SOURCE_DIR}/data/robustness_small.yaml)
file(MAKE_DIRECTORY ${out}/two_seeds)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/examples/policies/seed-0 ${out}/two_seeds/seed-0 SYMBOLIC)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/examples/policies/seed-1 ${out}/two_seeds/seed-1 SYMBOLIC)
set(small_robustness robustness --study ${small_study} --policies ${out}/two_seeds --trajectories 2
                     --only computed-torque,ct-integral,pi1,pi4,ct-slider-agent)
rcdpr_add_command_test(NAME tool_robustness
  MATCH "2 references \\(seeds 3000000..3000001\\), 2 sets of trained actors.*axis actuator_time_constant_s:.*scenario heavy.*does learning pay\\?.*actuator_time_constant_s +rmse_mm +(holds|reversed|not distinguishable) at"
  CLEAN ${out}/robustness COMMAND rcdpr ${small_robustness} --out ${out}/robustness)
set_tests_properties(tool_robustness PROPERTIES FIXTURES_SETUP studied)
rcdpr_add_command_test(NAME tool_robustness_names_a_bad_study EXIT_CODE 1
  MATCH "bad_study.yaml:[0-9]+: field 'robustness.axes\\[0\\].field': expected a field of true_robot"
  COMMAND rcdpr robustness --study ${out}/bad_study.yaml --out ${out}/never)
file(WRITE ${out}/bad_study.yaml "robustness:\n  axes:\n    - {field: colour, levels: [1]}\n")
rcdpr_add_command_test(NAME tool_robustness_rejects_unknown_controllers EXIT_CODE 2
  MATCH "--only: no controller 'pi9'" COMMAND rcdpr robustness --only pi9 --out ${out}/never)

# On the ranks of an MPI job (mpirun -n 2; as root, and two ranks on two cores, need the flags and
# variables below): compare and a small sweep give what the local runs above give.
if(RCDPR_WITH_MPI)
  set(mpirun ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe ${MPIEXEC_PREFLAGS})
  set(mpi_environment "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  if(RCDPR_SANITIZE)
    # OpenMPI leaves its own allocations at exit, with stacks the fast unwinder cannot walk (no
    # frame pointers), so no suppression can single them out: leak checks off for the ranks, memory
    # errors still checked. The code of ours that only MPI runs (rank_work, rank_jobs) is
    # leak-checked by its unit tests (experiments_test, scripted ranks).
    list(APPEND mpi_environment "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
  # The table once (rank 0 reports); its content is checked through summary.csv below (the ranks'
  # standard error, where OpenMPI may write a line, is mixed into the output matched here).
  rcdpr_add_command_test(NAME tool_compare_on_mpi_ranks
    MATCH "3 references \\(seeds 2000000..2000002\\), 2 MPI ranks" NO_MATCH "pos RMSE mm[^`]*pos RMSE mm"
    COMMAND ${mpirun} $<TARGET_FILE:rcdpr> compare --config ${quick_config} --policies ${out}/policies
            --trajectories 3 --out ${out}/compare_mpi --no-plot)
  set_tests_properties(tool_compare_on_mpi_ranks PROPERTIES FIXTURES_REQUIRED gathered_policies
    FIXTURES_SETUP compared_on_ranks ENVIRONMENT "${mpi_environment}")
  add_test(NAME tool_compare_on_mpi_ranks_matches_the_local_run
    COMMAND ${CMAKE_COMMAND} -DA=${out}/compare/summary.csv -DB=${out}/compare_mpi/summary.csv -DCOLUMNS=14
            -P ${CMAKE_CURRENT_SOURCE_DIR}/same_csv_columns.cmake)
  set_tests_properties(tool_compare_on_mpi_ranks_matches_the_local_run PROPERTIES
    FIXTURES_REQUIRED "compared;compared_on_ranks")
  rcdpr_add_command_test(NAME tool_robustness_on_mpi_ranks MATCH "2 references .*2 MPI ranks"
    CLEAN ${out}/robustness_mpi COMMAND ${mpirun} $<TARGET_FILE:rcdpr> ${small_robustness} --out ${out}/robustness_mpi)
  set_tests_properties(tool_robustness_on_mpi_ranks PROPERTIES FIXTURES_SETUP studied_on_ranks
    ENVIRONMENT "${mpi_environment}")
  # Every column but the CPU time (the last) of every run, and every verdict.
  add_test(NAME tool_robustness_on_mpi_ranks_matches_the_local_run
    COMMAND ${CMAKE_COMMAND} -DA=${out}/robustness/robustness.csv -DB=${out}/robustness_mpi/robustness.csv
            -DCOLUMNS=18 -P ${CMAKE_CURRENT_SOURCE_DIR}/same_csv_columns.cmake)
  set_tests_properties(tool_robustness_on_mpi_ranks_matches_the_local_run PROPERTIES
    FIXTURES_REQUIRED "studied;studied_on_ranks")
  rcdpr_add_command_test(NAME tool_compare_on_mpi_ranks_rejects_workers EXIT_CODE 2
    MATCH "'--workers' does not apply under MPI: each of the 2 ranks is one worker"
    COMMAND ${mpirun} $<TARGET_FILE:rcdpr> compare --workers 2 --out ${out}/x)
  set_tests_properties(tool_compare_on_mpi_ranks_rejects_workers PROPERTIES ENVIRONMENT "${mpi_environment}")

  # The same small sweep locally and on the ranks, each with --out relative to its own folder: the
  # policy files record the path of the slider agent that tension-slider trained on.
  file(MAKE_DIRECTORY ${out}/ranks_local ${out}/ranks_mpi)
  set(small_sweep sweep --config ${quick_config} --seeds 0-1 --trainings tau,slider,tension-slider --episodes 3
                  --out sweep)
  rcdpr_add_command_test(NAME tool_sweep_locally_beside_the_ranks MATCH "rcdpr sweep: 6/6 "
    CLEAN ${out}/ranks_local/sweep COMMAND $<TARGET_FILE:rcdpr> ${small_sweep})
  set_tests_properties(tool_sweep_locally_beside_the_ranks PROPERTIES
    FIXTURES_SETUP swept_beside_ranks WORKING_DIRECTORY ${out}/ranks_local)
  rcdpr_add_command_test(NAME tool_sweep_on_mpi_ranks
    MATCH "rcdpr sweep: rank 1 of 2: 4/4 tension-slider seed 1 done" CLEAN ${out}/ranks_mpi/sweep
    COMMAND ${mpirun} $<TARGET_FILE:rcdpr> ${small_sweep})
  set_tests_properties(tool_sweep_on_mpi_ranks PROPERTIES
    FIXTURES_SETUP swept_on_ranks ENVIRONMENT "${mpi_environment}" WORKING_DIRECTORY ${out}/ranks_mpi)
  add_test(NAME tool_sweep_on_mpi_ranks_matches_the_local_run
    COMMAND ${CMAKE_COMMAND} -DA=${out}/ranks_local/sweep/policies -DB=${out}/ranks_mpi/sweep/policies
            "-DFILES=seed-0/tau.policy;seed-0/slider.policy;seed-0/tension-slider.policy;seed-1/tau.policy;seed-1/slider.policy;seed-1/tension-slider.policy"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/same_files.cmake)
  set_tests_properties(tool_sweep_on_mpi_ranks_matches_the_local_run PROPERTIES
    FIXTURES_REQUIRED "swept_beside_ranks;swept_on_ranks")
  # Slow under the sanitizers (two sweeps of six trainings, 150 s of the suite's 255), so left to the
  # Release suite there: tool_sweep runs the sweep's code under them, tool_compare_on_mpi_ranks the
  # ranks' (leak checks off there, as above).
  set_tests_properties(tool_sweep_locally_beside_the_ranks tool_sweep_on_mpi_ranks
    tool_sweep_on_mpi_ranks_matches_the_local_run PROPERTIES LABELS slow)
endif()
