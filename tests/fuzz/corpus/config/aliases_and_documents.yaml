robot: &r
  mass_kg: 0.1
  cables:
    - {rail_origin_m: [0.145, 0.0], rail_angle_deg: 0.0, attachment_m: [-0.08, 0.02]}
simulation: *r
trajectory: {waypoints: 4, max_attempts: 1e3}
learning:
  agents:
    tau:
      td3: {discount: 0.9}
---
extra: 1
