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
  config.global_evaluations = node.GetInt("global_evaluations");
  if (config.global_evaluations < 10) node.Fail("global_evaluations", "at least 10 evaluations");
  config.global_starts = node.GetInt("global_starts");
  if (config.global_starts < 1) node.Fail("global_starts", "at least 1 start");
  config.global_check_every = node.GetInt("global_check_every");
  if (config.global_check_every < 0) node.Fail("global_check_every", "0 (never) or a number of solves");
  config.quality_drop = node.GetDouble("quality_drop");
  if (!(config.quality_drop > 0.0)) node.Fail("quality_drop", "a drop > 0");
  config.ipopt_tolerance = node.GetDouble("ipopt_tolerance");
  if (!(config.ipopt_tolerance > 0.0)) node.Fail("ipopt_tolerance", "a tolerance > 0");
  config.ipopt_max_iterations = node.GetInt("ipopt_max_iterations");
  if (config.ipopt_max_iterations < 1) node.Fail("ipopt_max_iterations", "at least 1 iteration");
  node.RejectUnreadFields();
  return config;
}

}  // namespace rcdpr::optim
