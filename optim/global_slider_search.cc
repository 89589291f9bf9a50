#include "optim/global_slider_search.h"

#include <algorithm>
#include <vector>

#include <nlopt.hpp>

namespace rcdpr::optim {
namespace {

struct SearchData {
  const SliderQuality* quality;
  std::vector<GlobalSearchResult::Candidate> evaluated;
};

double Objective(unsigned, const double* x, double*, void* data) {
  auto* search = static_cast<SearchData*>(data);
  const Eigen::Vector4d sliders(x[0], x[1], x[2], x[3]);
  const double value = search->quality->Objective(sliders);
  search->evaluated.push_back({sliders, value});
  return value;
}

}  // namespace

GlobalSearchResult SearchSlidersGlobally(const SliderQuality& quality, int max_evaluations, int num_candidates,
                                         double separation_m) {
  const auto& robot = quality.model().parameters();
  SearchData data{&quality, {}};
  data.evaluated.reserve(max_evaluations + 16);
  nlopt::opt optimizer(nlopt::GN_DIRECT, 4);
  optimizer.set_lower_bounds(std::vector<double>(4, robot.slider_min_m));
  optimizer.set_upper_bounds(std::vector<double>(4, robot.slider_max_m));
  optimizer.set_max_objective(&Objective, &data);
  optimizer.set_maxeval(max_evaluations);
  std::vector<double> x(4, 0.5 * (robot.slider_min_m + robot.slider_max_m));
  double value = 0.0;
  try {
    optimizer.optimize(x, value);
  } catch (const nlopt::roundoff_limited&) {
    // DIRECT stopped early on round-off; the points seen stand.
  }
  std::sort(data.evaluated.begin(), data.evaluated.end(),
            [](const auto& a, const auto& b) { return a.objective > b.objective; });
  GlobalSearchResult result;
  result.evaluations = static_cast<int>(data.evaluated.size());
  for (const auto& point : data.evaluated) {
    if (static_cast<int>(result.candidates.size()) >= num_candidates) break;
    bool apart = true;
    for (const auto& kept : result.candidates)
      apart = apart && (kept.sliders_m - point.sliders_m).norm() >= separation_m;
    if (apart) result.candidates.push_back(point);
  }
  return result;
}

}  // namespace rcdpr::optim
