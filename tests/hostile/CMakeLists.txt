# The hostile-input suite: inputs a careless or hostile user gives the rcdpr tool, each with the exit
# status and the message it must get (0 success, 1 bad data, 2 bad usage). Its rows are the defects
# found by trying 297 such inputs on the shipped build (D1-D15; the ones that are no single command,
# kill -9, a 3 GB CSV, Python, are tested where they live, named below) and the errors that already
# held then, so that no change brings one back. Tests hostile_<case>, label "hostile". The inputs
# are made here from the shipped configuration (so that they stay current) or live in data/.
# Python's rows are tests/python/test_hostile_inputs.py.

set(config ${PROJECT_SOURCE_DIR}/examples/config/default.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${config})
file(READ ${config} default_text)
set(in ${CMAKE_CURRENT_BINARY_DIR}/inputs)
set(out ${CMAKE_CURRENT_BINARY_DIR}/outputs)
set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(policies ${PROJECT_SOURCE_DIR}/examples/policies)

# hostile_config(<name> <from> <to>): the shipped configuration with `from` replaced by `to`, as
# ${in}/<name>.yaml; fails the configuration when `from` is not in it (the row would test nothing).
function(hostile_config name from to)
  string(FIND "${default_text}" "${from}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "tests/hostile: default.yaml has no '${from}' for ${name}.yaml")
  endif()
  string(REPLACE "${from}" "${to}" text "${default_text}")
  file(WRITE ${in}/${name}.yaml "${text}")
endfunction()

# hostile_case(<case> <exit status> <message pattern> <rcdpr arguments...>)
function(hostile_case name exit_code pattern)
  rcdpr_add_command_test(NAME hostile_${name} EXIT_CODE ${exit_code} MATCH "${pattern}" COMMAND rcdpr ${ARGN})
  set_tests_properties(hostile_${name} PROPERTIES LABELS hostile)
endfunction()

hostile_config(heavier_robot "mass_kg: 0.1" "mass_kg: 0.2")
hostile_config(travel_5_m "slider_travel_m: [0.0, 0.57]" "slider_travel_m: [0.0, 5.0]")
hostile_config(rail_at_5_5 "rail_origin_m: [0.145, 0.0]" "rail_origin_m: [5.0, 5.0]")
hostile_config(frame_1e300 "frame_side_m: 0.86" "frame_side_m: 1e300")
hostile_config(platform_wider_than_frame "platform_width_m: 0.16" "platform_width_m: 0.9")
hostile_config(tiny_inertia "inertia_kg_m2: 2.2666666666666667e-4" "inertia_kg_m2: 1e-12")
hostile_config(mass_twice "  mass_kg: 0.1" "  mass_kg: 0.1\n  mass_kg: 0.2")
hostile_config(negative_noise "position_sigma_m: 1.0e-3" "position_sigma_m: -1.0e-3")
hostile_config(zero_mass "mass_kg: 0.1" "mass_kg: 0")
hostile_config(impossible_reference "kappa_margin: 0.3 " "kappa_margin: 0.99 ")
string(REPEAT "[" 3000 open)
string(REPEAT "]" 3000 close)
file(WRITE ${in}/nested_deeply.yaml "robot: ${open}${close}\n")
file(WRITE ${in}/not_yaml.yaml "robot: [1, 2\n")
# A folder holding an earlier run's outputs and no checkpoint (D2), a policy file cut short, a
# policy folder whose pi3 actor is pi4's (D5).
file(WRITE ${in}/earlier_run/best.policy "an earlier run's actor\n")
file(WRITE ${in}/earlier_run/training.txt "agent: tau\n")
file(MAKE_DIRECTORY ${in}/cut_policy ${in}/swapped_tension)
execute_process(COMMAND head -c 300 ${policies}/seed-0/tau.policy OUTPUT_FILE ${in}/cut_policy/tau.policy)
file(COPY_FILE ${policies}/seed-0/tension-slider.policy ${in}/swapped_tension/tension-priors.policy)
file(COPY_FILE ${policies}/seed-0/tau.policy ${in}/tau.policy)

# D1: a converter never rewrites the robot a policy records.
hostile_case(D1_convert_policy_keeps_the_robot_record 1
  "tau.policy: already records the robot it was trained with, which is not [^ ]*heavier_robot.yaml's \\(robot.mass_kg: trained with 0.1, this configuration has 0.2\\)"
  convert-policy --policy ${in}/tau.policy --config ${in}/heavier_robot.yaml --out ${out}/converted.policy)
# D2: an earlier run's outputs without a checkpoint are kept.
hostile_case(D2_train_keeps_an_earlier_run_without_checkpoint 1
  "earlier_run: holds the outputs of an earlier run \\(best.policy, training.txt\\) and no checkpoint.ckpt"
  train --agent tau --episodes 1 --out ${in}/earlier_run)
# D3: tests/tool, tool_compare_owns_its_output_folder and tool_simulate_owns_its_output_folder.
# D5: a tension actor runs only on the sliders it was trained on.
hostile_case(D5_pi3_refuses_pi4s_tension_actor 1
  "tension-priors.policy: a tension actor trained on a slider policy, where controller pi3's sliders come from the Ipopt priors"
  compare --only pi3 --policies ${in}/swapped_tension --trajectories 1 --out ${out}/d5 --no-plot)
# D6: the geometry against the frame.
hostile_case(D6_slider_travel_beyond_the_frame 1
  "field 'robot.cables': expected rails on the frame \\[0, 0.86\\]\\^2 \\(at most 0.043 m outside it\\)"
  simulate --config ${in}/travel_5_m.yaml --out ${out}/d6 --no-plot)
hostile_case(D6_rail_outside_the_frame 1 "cable 0's anchor is at \\(5, 5\\) m at travel 0 m"
  simulate --config ${in}/rail_at_5_5.yaml --out ${out}/d6 --no-plot)
hostile_case(D6_frame_of_1e300_m 1 "field 'robot.frame_side_m': expected a frame side in \\(0, 1000. m, got '1e300'"
  simulate --config ${in}/frame_1e300.yaml --out ${out}/d6 --no-plot)
hostile_case(D6_platform_wider_than_the_frame 1 "field 'robot.platform_width_m': expected a platform that fits in the frame"
  simulate --config ${in}/platform_wider_than_frame.yaml --out ${out}/d6 --no-plot)
# D7: tests/experiments, JobProcesses.AJobEndsWhenItsParentIsKilled. D8: tests/io, the CSV
# reader's limits (a 512 MiB or 2,000,000-row file is no row of a fast table).
# D9-D10: a name given twice.
hostile_case(D10_compare_names_a_controller_once 2 "--only: controller 'pi0' is named twice"
  compare --only pi0,pi0 --out ${out}/d10)
hostile_case(D10_compare_baseline_must_be_compared 2 "--baseline: 'foo' is not one of the compared controllers"
  compare --only pi0 --baseline foo --out ${out}/d10)
# D11: tests/tool, tool_train_resume_must_train_more (it needs a checkpoint of its own).
# D13: messages that name what is wrong.
hostile_case(D13_yaml_nested_too_deeply 1 "nested_deeply.yaml:1: invalid YAML: nested [0-9]+ levels deep"
  simulate --config ${in}/nested_deeply.yaml --out ${out}/d13 --no-plot)
hostile_case(D13_inertia_too_small_for_rk4 1 "field 'robot.inertia_kg_m2': expected an inertia of at least 4e-06 kg m\\^2"
  simulate --config ${in}/tiny_inertia.yaml --out ${out}/d13 --no-plot)
hostile_case(D13_impossible_reference_names_the_seed 1
  "random seed 0 of system 'closed_loop': BezierTrajectorySource: no trajectory with kappa > 0.99"
  simulate --config ${in}/impossible_reference.yaml --seed 7 --out ${out}/d13 --no-plot)
hostile_case(D13_inputs_with_a_byte_order_mark 0 "wrote [^\n]*d13_bom/log.csv"
  simulate --controller open-loop --inputs ${data}/inputs_with_bom.csv --initial-pose 0.43,0.43,0
  --out ${out}/d13_bom --no-plot)
# D15: a column named twice.
hostile_case(D15_inputs_column_named_twice 1 "inputs_tau1_twice.csv:1: column 'tau1' is named twice \\(columns 2 and 3\\)"
  simulate --controller open-loop --inputs ${data}/inputs_tau1_twice.csv --initial-pose 0.43,0.43,0
  --out ${out}/d15 --no-plot)

# The errors that held when the 297 inputs were tried.
hostile_case(inputs_not_finite 1 "inputs_nan.csv:2: column 'tau2': expected a finite number, got 'nan'"
  simulate --controller open-loop --inputs ${data}/inputs_nan.csv --initial-pose 0.43,0.43,0 --out ${out}/e --no-plot)
hostile_case(config_field_twice 1 "mass_twice.yaml:[0-9]+: duplicate field 'robot.mass_kg'"
  simulate --config ${in}/mass_twice.yaml --out ${out}/e --no-plot)
hostile_case(config_negative_noise 1 "field 'noise.position_sigma_m': expected a value >= 0 m, got '-1.0e-3'"
  simulate --config ${in}/negative_noise.yaml --out ${out}/e --no-plot)
hostile_case(config_zero_mass 1 "field 'robot.mass_kg': expected a mass > 0 kg, got '0'"
  simulate --config ${in}/zero_mass.yaml --out ${out}/e --no-plot)
hostile_case(config_not_yaml 1 "not_yaml.yaml:[0-9]+: invalid YAML"
  simulate --config ${in}/not_yaml.yaml --out ${out}/e --no-plot)
hostile_case(config_missing 1 "no_such.yaml: cannot open the configuration file \\(No such file or directory\\)"
  simulate --config ${in}/no_such.yaml --out ${out}/e --no-plot)
hostile_case(policy_cut_short 1 "tau.policy' is truncated or corrupt"
  simulate --controller pi1 --policies ${in}/cut_policy --out ${out}/e --no-plot)
hostile_case(policy_missing 1 "no_policies/tau.policy: no such policy file"
  simulate --controller pi1 --policies ${in}/no_policies --out ${out}/e --no-plot)
hostile_case(checkpoint_not_a_checkpoint 1 "garbage.ckpt' is not an rcdpr checkpoint"
  train --agent tau --resume ${data}/garbage.ckpt --out ${out}/resumed)
hostile_case(out_cannot_be_made 1 "--out: cannot create the folder '/proc/rcdpr'"
  simulate --out /proc/rcdpr --no-plot)
hostile_case(unknown_flag 2 "rcdpr simulate: unknown flag '--colour'" simulate --out ${out}/e --colour red)
hostile_case(negative_seed 2 "'--seed' expects an integer in \\[0, 18446744073709551615\\], got '-1'"
  simulate --seed -1 --out ${out}/e)
hostile_case(negative_workers 2 "'--workers' expects an integer in \\[0, 4096\\], got '-1'"
  compare --workers -1 --out ${out}/e)
hostile_case(unknown_controller 2 "--controller: no controller 'pi9'" simulate --controller pi9 --out ${out}/e)
hostile_case(malformed_bound 2 "--expect: 'rmse_mm<<1' needs a number after '<'" simulate --expect "rmse_mm<<1" --out ${out}/e --no-plot)
hostile_case(unknown_command 2 "rcdpr: unknown command 'fly'" fly)
