# The default reconfigurable planar CDPR (docs/robot_model.md, "The default robot"). It follows the authors' own planar
# rCDPR with four deliberate changes, marked (*) below.
robot:
  frame_side_m: 0.86            # square frame, origin at its lower-left corner
  slider_travel_m: [0.0, 0.57]  # l_s,i in [min, max]; l_s = 0 is the classic fixed CDPR of pi1
  # One slider rail per side: frame {S1}_i at rail_origin_m rotated by rail_angle_deg; each cable
  # ends at attachment_m on the platform (body frame).
  # (*) Attachments mirrored top-to-bottom against the authors' layout: each cable reaches across
  # the platform to its far long edge. Wrench-feasible on 69% of a pose grid with fixed sliders and
  # 97% with optimal ones (the authors' layout: 45% and 50%).
  cables:
    - {rail_origin_m: [0.145, 0.0], rail_angle_deg: 0.0, attachment_m: [-0.08, 0.02]}    # bottom
    - {rail_origin_m: [0.86, 0.145], rail_angle_deg: 90.0, attachment_m: [0.08, 0.02]}   # right
    - {rail_origin_m: [0.715, 0.86], rail_angle_deg: 180.0, attachment_m: [0.08, -0.02]} # top
    - {rail_origin_m: [0.0, 0.715], rail_angle_deg: 270.0, attachment_m: [-0.08, -0.02]} # left
  platform_width_m: 0.16
  platform_height_m: 0.04
  mass_kg: 0.1
  inertia_kg_m2: 2.2666666666666667e-4  # (*) m (b^2 + h^2) / 12
  linear_damping_n_s_per_m: 1.0
  angular_damping_n_m_s_per_rad: 0.01
  tension_min_n: 0.5
  tension_max_n: 2.0                    # (*) the authors' 5 N throws the light platform out early in training
  slider_speed_limit_m_per_s: 0.05      # (*)

simulation:
  dynamics_period_s: 0.001   # dt_d of eq. (1), also the RK4 step
  control_period_s: 0.05     # the authors' own
  integrator: rk4            # rk4 | cvode-bdf | cvode-adams
  relative_tolerance: 1.0e-8 # CVODE only
  absolute_tolerance: 1.0e-10
  log_period_s: 0.01

noise:
  position_sigma_m: 1.0e-3
  angle_sigma_rad: 1.0e-3
  velocity_sigma_m_per_s: 5.0e-3
  angular_velocity_sigma_rad_per_s: 5.0e-3

trajectory:
  waypoints: 4
  waypoint_spacing_m: [0.08, 0.15]
  peak_speed_m_per_s: 0.1
  kappa_margin: 0.3          # fixed robot (sliders at 0), waypoints and path; static balance needs kappa >= tension_min/tension_max = 0.25
  workspace_margin_m: 0.1
  max_attempts: 1000

controller:                  # computed torque (pi0's tension block)
  position_gain_per_s2: [225.0, 225.0, 225.0]  # omega_n = 15 rad/s, critically damped
  velocity_gain_per_s: [30.0, 30.0, 30.0]

prior:                       # the slider priors l_s*(x_d) (Section VI-C.1), by Ipopt after NLopt DIRECT
  kappa_weight: 1.0          # objective w_kappa kappa + w_lambda lambda
  lambda_weight: 1.0
  global_evaluations: 4000   # DIRECT evaluations for a cold solve
  global_starts: 4           # distinct DIRECT points that Ipopt polishes (multistart)
  global_check_every: 0      # warm solves between global cross-checks (0: only on a quality drop)
  quality_drop: 0.05         # a warm solve this much worse than the last one runs the global stage
  ipopt_tolerance: 1.0e-8
  ipopt_max_iterations: 200
  warm_solver: interior_point  # warm solves along a reference: interior_point (falls back to Ipopt) or ipopt

learning:                    # the TD3 agents of Table I (Sections V-VI)
  observation:               # eq. (7) normalisation besides the robot's own ranges
    angle_scale_rad: 0.1
    angular_velocity_scale_rad_per_s: 1.0
    position_error_scale_m: 0.01
    velocity_error_scale_m_per_s: 0.05
  # The rewards' e_x and its velocity counterpart are the pose error [x, y, phi] of eq. (2): the
  # orientation per 0.05 rad (2.9 deg) and its rate per 0.25 rad/s, beside x and y per 10 mm and
  # 50 mm/s. Without it the learned policies turned the platform by up to 23 deg (issue 13). Remove
  # the line for the x-y-only reading of the first stage (examples/policies/xy-only/).
  pose_error: {orientation_scale_rad: 0.05, angular_velocity_scale_rad_per_s: 0.25}
  max_position_error_m: 0.1  # a larger tracking error ends an episode (no bootstrap)
  termination_reward_per_step: -10.0  # charged for every step the reference had left: the position term at 0.1 m
  evaluation_trajectories: 10
  first_evaluation_seed: 1000000   # held-out references: 1000000 .. 1000009
  checkpoint_every_episodes: 50
  td3:                       # for every agent, over Table I (any Td3Config field)
    warmup_steps: 500          # random tensions end an episode within ~7 steps: keep the warm-up short
    evaluation_period_steps: 2000
  agents:                    # rewards: position and velocity errors per 10 mm and 50 mm/s, tensions per 1.5 N
    tau:                     # A_tau, eq. (9)
      reward: {w1: 1.0, w2: 0.2, w3: 0.5}
      # Table I's actor learning rate of 1e-3 saturates the tanh actor at the tension floor within
      # 100 episodes here (every tension 0.5 N, evaluation RMSE 68 mm); 1e-4 tracks to 8-10 mm in
      # the same 500 episodes (seeds 0-2). A shorter horizon (discount 0.9: about 10 steps, 0.5 s,
      # several closed-loop time constants) sharpens the critic: 4.1-6.2 mm; two updates per
      # environment step: 3.0-4.1 mm (seeds 0-2, evaluation RMSE of the best actor).
      td3: {actor_learning_rate: 0.0001, discount: 0.9, updates_per_step: 2}
    end-to-end:              # A_{ls,tau}, eq. (8)
      reward: {w1: 1.0, w2: 0.2, w3: 0.5, w4: 0.5, w5: 0.5}
      td3: {actor_learning_rate: 0.0001, discount: 0.9}  # as for tau (one update per step: time)
    slider:                  # dA_ls, eq. (10): slider error per travel
      reward: {w1: 10.0, w2: 0.5, w3: 0.5}
      td3: {}
    tension:                 # dA_tau, eq. (11)
      reward: {w1: 1.0, w2: 0.2, w3: 0.5}
      # On the slider agent's sliders (pi4): Table I as is; with the actor learning rate of 1e-5
      # the discount of 0.99 tracked better than 0.9 on x and y alone (seed 0: 4.1 against 7.7 mm).
      # With the pose term that setting stalls at 15-25 mm and 3.5-8 deg; the tau agent's settings
      # reach 3.45 mm at 0.67 deg (seed 0; x-y-only: td3: {}). 1,500 episodes, not Table I's 1,000:
      # the held-out phi of seeds 1, 3 and 4 was still falling at 1,000; over seeds 0-4 the best
      # actors went from 4.61 mm at 1.20 deg (mean) to 3.51 mm at 0.94 deg (examples/RESULTS.md).
      td3: {actor_learning_rate: 0.0001, discount: 0.9, updates_per_step: 2, episodes: 1500}
      # On the Ipopt priors (pi3), over the above. On x and y alone, Table I's 1e-5 ended its 1000
      # episodes in a tension limit cycle (9.2 mm); 1e-4 tracked to 6.4 mm at 1000 episodes, still
      # improving, and to 4.4 mm at episode 1256, then drifted (5.5-9 mm up to 2000); the x-y-only
      # actor: 2.9 mm at episode 1177 (seed 0). With the pose term at 0.05 rad: 3.52 mm at 1.17 deg;
      # at 0.03 rad (0.15 rad/s): 4.00 mm at 0.60 deg (seed 0, held-out best actors), the one of the
      # two within both 5 mm and 1 deg.
      on_priors:
        pose_error: {orientation_scale_rad: 0.03, angular_velocity_scale_rad_per_s: 0.15}
  # Fine-tuning TD3 from a given actor (rcdpr train --init-policy FILE, e.g. a student below), over
  # every agent's settings: no random warm-up, the critics alone for the first 5000 steps, then the
  # actor at a tenth of the tau agent's rate with TD3+BC's pull towards the actor it started from
  # (anchor_alpha), exploration and target smoothing a tenth of Table I's (0.01 of the tension
  # half-range is 7.5 mN). On the held-out references (pi1's slot, the seed-0 student at 0.886 mm
  # and 0.253 deg; `rcdpr train --agent tau --init-policy examples/policies/seed-0/tau-dagger.policy`
  # with these settings changed one at a time; training.txt's best_ and final_evaluation_*): without
  # the anchor every actor rate tried (1e-5, 1e-6, 1e-7; critics first for 5000-40000 steps;
  # exploration 0.01-0.1) left the student within 2000 actor steps, ending at 1.8-21 mm; with the
  # anchor, alpha 2.5 (TD3+BC's own) ended at 5.6 mm, 0.5 at 1.9 mm, 0.1 at 1.10 mm and 0.18 deg,
  # 0.02 at 0.92 mm and 0.14 deg after 300 episodes, and 0.89 mm and 0.11 deg after 1000 (458 s).
  fine_tuning:
    td3: {warmup_steps: 0, actor_start_steps: 5000, actor_learning_rate: 0.00001, anchor_alpha: 0.02,
          exploration_noise: 0.01, policy_noise: 0.02, noise_clip: 0.05, episodes: 1000}
  # Students of a controller's tension block (rcdpr train --teacher NAME, docs/imitation.md): DAgger
  # rounds of 200 episodes, the teacher acting on a share of the steps that halves every round from
  # 1 (cloning), each round fitting the aggregated dataset for 200 epochs. On the held-out references
  # (`rcdpr train --agent tau --teacher computed-torque --seed 0 [--observation feedforward]` with
  # these settings changed one at a time; training.txt's best_evaluation_*, and evaluations.csv
  # per round; pi1's slot, wrench loss, round 10): 64-64 with the eq. (7)
  # observation 1.26 mm at 0.30 deg; with the feed-forward 1.10 mm at 0.29 deg; 128-128 with it
  # 1.05 mm at 0.28 deg (best round 1.01 mm), and with the learning rate decaying by 0.7 per round
  # 0.86 mm at 0.27 deg (best round by return 0.89 mm at 0.25 deg): Adam's noise at a constant rate
  # was the limit (training loss 6.2e-6 against 2.1e-6). The same decay cost the 64-64 student 0.35
  # mm. Epochs matter as much: 100 instead of 200 left the 64-64 student at 1.79 mm after 6 rounds.
  imitation:
    null_weight_m_per_n: 0.01  # the wrench loss's weight on tension errors in P's null space
    dagger:                    # any DaggerConfig field
      rounds: 10
      episodes_per_round: 200
      epochs_per_round: 200
      batch_size: 256
      hidden_sizes: "128,128"
      learning_rate_decay: 0.7
