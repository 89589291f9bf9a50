#pragma once

namespace rcdpr::cdpr {

// Elastic cables, each reeled by a tension-commanded winch (RobotDeviations: the true robot's).
// A cable of rest length L0 between anchor and platform, of geometric length L, pulls with
//   T = max(0, (EA / L0) (L - L0) + c (L' - L0'))
// (an axial spring of stiffness EA / L0 with damping c; a slack cable pulls nothing), and its winch
// (a drum of inertia J and radius r: an effective mass m_w = J / r^2 at the cable, with viscous
// friction b_w) reels the rest length under the commanded tension tau_c:
//   m_w L0'' = T - tau_c - b_w L0'
// (the motor pulls the cable in with tau_c; the tension pulls it out). At rest T = tau_c; in motion
// the drum's inertia and friction and the cable's stretch make the tension differ from the
// command. As EA grows and m_w and b_w vanish, T tends to tau_c: the rigid cables of eq. (2).
struct ElasticCables {
  double axial_stiffness_n = 0.0;        // EA
  double damping_n_s_per_m = 0.0;        // c
  double winch_mass_kg = 0.0;            // m_w = J / r^2, > 0
  double winch_damping_n_s_per_m = 0.0;  // b_w
};

// T of one cable (above), from its length L, rest length L0 and their rates.
double ElasticCableTension(const ElasticCables& cables, double length_m, double rest_length_m,
                           double length_rate_m_per_s, double rest_length_rate_m_per_s);

// L0'' of one cable's winch under the commanded tension (above).
double WinchAcceleration(const ElasticCables& cables, double tension_n, double commanded_n,
                         double rest_length_rate_m_per_s);

// The rest length at which a cable of length L at rest pulls with `tension_n`: EA L / (EA + T).
double RestLengthFor(const ElasticCables& cables, double length_m, double tension_n);

// The fastest natural frequency of the cables (rad/s), sqrt(EA / (L m)) for the lighter of the
// winch and the platform (`platform_mass_kg`) on a cable `shortest_length_m` long.
double FastestCableFrequency(const ElasticCables& cables, double platform_mass_kg, double shortest_length_m);

}  // namespace rcdpr::cdpr
