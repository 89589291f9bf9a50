#pragma once

#include <cstdint>
#include <vector>

namespace rcdpr::learning {

// What the trainers (OffPolicyTrainer, DaggerTrainer) report to their callers.

// One finished training episode.
struct EpisodeReport {
  int episode = 0;        // 0-based index of the episode that just ended
  int64_t env_steps = 0;  // environment steps since the start of training, this episode included
  int episode_steps = 0;
  double episode_return = 0.0;
  bool warmup = false;            // every step of the episode was a warm-up step
  double steps_per_second = 0.0;  // this episode, gradient updates included
  double wall_time_s = 0.0;       // since the current Train call started
};

// One evaluation of the noise-free actor, one episode per evaluation seed: the undiscounted return
// (the sum of the episode's rewards, what the best actor is chosen by) and the discounted return
// sum_k discount^k r_k from the episode's first step (what the critics estimate; a trainer without
// critics, DaggerTrainer, reports the undiscounted return there).
struct EvaluationReport {
  int64_t env_steps = 0;
  int episodes_completed = 0;
  std::vector<double> returns;
  std::vector<double> discounted_returns;
  double mean_return = 0.0;
  double mean_discounted_return = 0.0;
  bool is_best = false;  // the best mean return so far (the best actor was just updated)
};

}  // namespace rcdpr::learning
