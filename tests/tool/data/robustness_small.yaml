# A small robustness study for the tool's tests: one field axis and one scenario.
robustness:
  axes:
    - field: actuator_time_constant_s
      levels: [0.0, 0.02]
  scenarios:
    - name: heavy
      true_robot: {mass_scale: 1.3, measurement_delay_s: 0.002}
