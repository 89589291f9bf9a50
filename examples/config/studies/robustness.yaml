# The default robustness study of `rcdpr robustness` (docs/robustness.md): how the simulated robot
# differs from the nominal one of config/default.yaml that the controllers believe. Each axis sets
# one field of the configuration's true_robot section to each level (on top of the axis's own
# true_robot fields); a scenario is a whole true_robot. The levels were chosen before any run of
# the study, as what a small cable robot built to this configuration could plausibly be off by.
robustness:
  axes:
    - field: mass_scale                 # the platform with a payload, or lighter than drawn
      levels: [0.7, 0.85, 1.0, 1.15, 1.3]
    - field: linear_damping_scale       # friction of the platform on its table
      levels: [0.0, 1.0, 3.0, 10.0]
    - field: actuator_time_constant_s   # the tension actuators' first-order lag
      levels: [0.0, 0.005, 0.01, 0.02, 0.05]
    - field: actuator_delay_s           # a pure delay between command and tension
      levels: [0.0, 0.002, 0.005, 0.01, 0.02]
    # EA, from rigid (0) down to soft, each cable reeled by a winch; stiffer cables on these winches
    # need simulation.integrator cvode-bdf (RK4 at 1 ms is stable below 2.78 krad/s) at about 14
    # times RK4's cost
    - field: cable_axial_stiffness_n
      levels: [0.0, 2.0e4, 1.0e4, 5.0e3, 2.0e3]
      true_robot: {winch_mass_kg: 0.05, winch_damping_n_s_per_m: 0.2, cable_damping_n_s_per_m: 1.0}
    - field: winch_mass_kg              # the winches' effective mass (drum and motor inertia / radius^2)
      levels: [0.02, 0.05, 0.1, 0.2]
      true_robot: {cable_axial_stiffness_n: 5.0e3, winch_damping_n_s_per_m: 0.2, cable_damping_n_s_per_m: 1.0}
    - field: rail_offset_m              # each rail origin off by this much, in a direction per cable and reference
      levels: [0.0, 0.002, 0.005, 0.01]
    - field: measurement_delay_s        # the pose and velocity measured this long ago
      levels: [0.0, 0.002, 0.005, 0.01]
  scenarios:
    - name: realistic                   # all of them at once, at moderate levels
      true_robot:
        mass_scale: 1.15
        inertia_scale: 1.2
        linear_damping_scale: 3.0
        angular_damping_scale: 3.0
        actuator_delay_s: 0.002
        actuator_time_constant_s: 0.01
        actuator_rate_limit_n_per_s: 100.0
        cable_axial_stiffness_n: 2.0e4
        cable_damping_n_s_per_m: 1.0
        winch_mass_kg: 0.05
        winch_damping_n_s_per_m: 0.2
        measurement_delay_s: 0.002
        cables:
          - {rail_offset_m: [0.003, -0.002], attachment_offset_m: [0.001, 0.0]}
          - {rail_offset_m: [-0.002, 0.003], attachment_offset_m: [0.0, -0.001]}
          - {rail_offset_m: [0.002, 0.002], attachment_offset_m: [-0.001, 0.0]}
          - {rail_offset_m: [-0.003, -0.001], attachment_offset_m: [0.0, 0.001]}
