#pragma once

#include <Eigen/Core>

namespace rcdpr::learning {

// Per-dimension box [low, high] of a continuous action space, and the affine map from the actor's
// tanh output u in [-1, 1] to it: a = center + half_range * u, with center = (low + high) / 2 and
// half_range = (high - low) / 2. For symmetric bounds [-max_action, max_action] this is the
// reference TD3 actor's `max_action * tanh(.)`; half_range also scales TD3's exploration and
// target-smoothing noise (the reference's `max_action * noise`).
class ActionBounds {
 public:
  // Requires finite bounds of equal size with low < high in every dimension.
  ActionBounds(const Eigen::VectorXf& low, const Eigen::VectorXf& high);

  int size() const { return static_cast<int>(low_.size()); }
  const Eigen::VectorXf& low() const { return low_; }
  const Eigen::VectorXf& high() const { return high_; }
  const Eigen::VectorXf& center() const { return center_; }
  const Eigen::VectorXf& half_range() const { return half_range_; }

  // action = center + half_range * unit, column by column (size() x n each).
  void ScaleFromUnit(const Eigen::Ref<const Eigen::MatrixXf>& unit, Eigen::Ref<Eigen::MatrixXf> action) const;
  // Clamps every column of `action` (size() x n) into [low, high].
  void Clip(Eigen::Ref<Eigen::MatrixXf> action) const;

 private:
  Eigen::VectorXf low_;
  Eigen::VectorXf high_;
  Eigen::VectorXf center_;
  Eigen::VectorXf half_range_;
};

}  // namespace rcdpr::learning
