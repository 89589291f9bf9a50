#pragma once

#include <vector>

#include <Eigen/Core>

#include "optim/slider_quality.h"

namespace rcdpr::optim {

// The global stage of the slider prior: NLopt's DIRECT (Jones et al.; deterministic and
// derivative-free, so it takes the non-smooth eqs. (4) and (5) as they are) maximises J(l) over the
// box of slider travel with a fixed budget of objective evaluations. Not DIRECT-L: optima often sit
// at rail ends, which its local bias under-explores (on 200 random poses, 2000 evaluations missed a
// 13^4 grid's best by up to 1.9 with DIRECT-L and 0.007 with DIRECT). Its best points, kept apart
// from each other so that they lie in different basins, seed Ipopt (a multistart).
struct GlobalSearchResult {
  struct Candidate {
    Eigen::Vector4d sliders_m;
    double objective;
  };
  std::vector<Candidate> candidates;  // best first, pairwise at least `separation_m` apart
  int evaluations = 0;
};

GlobalSearchResult SearchSlidersGlobally(const SliderQuality& quality, int max_evaluations, int num_candidates,
                                         double separation_m);

}  // namespace rcdpr::optim
