#pragma once

#include <Eigen/Core>

#include "cdpr/model/cdpr_model.h"

namespace rcdpr::cdpr {

// The result of distributing a wrench over the four cables.
struct TensionSolution {
  Eigen::Vector4d tensions_n = Eigen::Vector4d::Zero();
  bool feasible = false;  // the wrench is produced exactly with tensions within the limits
};

// Tension distribution for a redundant (one-dimensional null space) CDPR: among the tensions that
// produce wrench w (P tau = w), tau = P^+ w + alpha z, the one of minimum 2-norm within
// [tension_min, tension_max]. P^+ w is orthogonal to z, so ||tau||^2 = ||P^+ w||^2 + alpha^2 and
// the optimum is the point of the feasible interval of alpha closest to 0 (closed form).
// When no alpha is feasible it takes the alpha that minimises the squared violation of the limits,
// clips the tensions into them, and reports feasible = false; a degenerate P gives the minimum
// tensions, infeasible. It keeps its own copy of the model (a block may hold one by value).
class TensionDistribution {
 public:
  explicit TensionDistribution(const CdprModel& model) : model_(model) {}

  TensionSolution Solve(const PullingMap& pulling_map, const Eigen::Vector3d& wrench) const;

 private:
  CdprModel model_;
};

}  // namespace rcdpr::cdpr
