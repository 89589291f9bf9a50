#include "optim/prior_config.h"

namespace rcdpr::optim {

PriorConfig ReadPriorConfig(const systems::ConfigFile& file) {
  const systems::ConfigNode node = file.Section("prior");
  PriorConfig config;
  config.weights.kappa = node.GetDouble("kappa_weight");
  config.weights.lambda = node.GetDouble("lambda_weight");
  if (!(config.weights.kappa >= 0.0)) node.Fail("kappa_weight", "a weight >= 0");
  if (!(config.weights.lambda >= 0.0)) node.Fail("lambda_weight", "a weight >= 0");
  if (!(config.weights.kappa + config.weights.lambda > 0.0)) node.Fail("lambda_weight", "weights that are not both 0");
  // Integer fields within ranges far beyond any useful solve (the shipped configuration: 4,000
  // DIRECT evaluations, 4 polishes, at most 200 Ipopt iterations), so that no typo runs for hours.
  config.global_evaluations = node.GetInt("global_evaluations", 10, 1000000);
  config.global_starts = node.GetInt("global_starts", 1, 100);
  config.global_check_every = node.GetInt("global_check_every", 0, 1000000);
  config.quality_drop = node.GetDouble("quality_drop");
  if (!(config.quality_drop > 0.0)) node.Fail("quality_drop", "a drop > 0");
  config.ipopt_tolerance = node.GetDouble("ipopt_tolerance");
  if (!(config.ipopt_tolerance > 0.0)) node.Fail("ipopt_tolerance", "a tolerance > 0");
  config.ipopt_max_iterations = node.GetInt("ipopt_max_iterations", 1, 100000);
  if (node.Has("warm_solver")) {
    const std::string warm_solver = node.GetString("warm_solver");
    if (warm_solver == "interior_point") {
      config.warm_solver = PriorConfig::WarmSolver::kInteriorPoint;
    } else if (warm_solver == "ipopt") {
      config.warm_solver = PriorConfig::WarmSolver::kIpopt;
    } else {
      node.Fail("warm_solver", "interior_point or ipopt");
    }
  }
  node.RejectUnreadFields();
  return config;
}

}  // namespace rcdpr::optim
