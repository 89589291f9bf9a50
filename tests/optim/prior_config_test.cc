#include "optim/prior_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace rcdpr::optim {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::string Section(const std::string& replaced, const std::string& by) {
  std::string text =
      "prior:\n  kappa_weight: 1.0\n  lambda_weight: 1.0\n  global_evaluations: 4000\n  global_starts: 4\n"
      "  global_check_every: 0\n  quality_drop: 0.05\n  ipopt_tolerance: 1.0e-8\n  ipopt_max_iterations: 200\n";
  if (!replaced.empty()) text.replace(text.find(replaced), replaced.size(), by);
  return text;
}

PriorConfig Read(const std::string& text) { return ReadPriorConfig(systems::ConfigFile::Parse(text, "p.yaml")); }

TEST(PriorConfig, ReadsEveryField) {
  const PriorConfig config = Read(Section("", ""));
  EXPECT_EQ(config.global_evaluations, 4000);
  EXPECT_EQ(config.global_starts, 4);
  EXPECT_EQ(config.ipopt_max_iterations, 200);
  EXPECT_EQ(config.ipopt_tolerance, 1e-8);
}

TEST(PriorConfig, IntegerFieldsHaveRanges) {
  EXPECT_THAT(
      [] { Read(Section("global_evaluations: 4000", "global_evaluations: 4294967297")); },
      ThrowsMessage<systems::ConfigError>(HasSubstr(
          "p.yaml:4: field 'prior.global_evaluations': expected an integer in [10, 1000000], got '4294967297'")));
  EXPECT_THAT(
      [] { Read(Section("global_starts: 4", "global_starts: 0")); },
      ThrowsMessage<systems::ConfigError>(HasSubstr("field 'prior.global_starts': expected an integer in [1, 100]")));
  EXPECT_THAT([] { Read(Section("ipopt_max_iterations: 200", "ipopt_max_iterations: 2.5")); },
              ThrowsMessage<systems::ConfigError>(
                  HasSubstr("field 'prior.ipopt_max_iterations': expected an integer in [1, 100000], got '2.5'")));
  EXPECT_THAT([] { Read(Section("kappa_weight: 1.0", "kappa_weight: -1")); },
              ThrowsMessage<systems::ConfigError>(HasSubstr("field 'prior.kappa_weight': expected a weight >= 0")));
}

TEST(PriorConfig, TheWarmSolverIsOptional) {
  EXPECT_EQ(Read(Section("", "")).warm_solver, PriorConfig::WarmSolver::kInteriorPoint);
  EXPECT_EQ(Read(Section("ipopt_max_iterations: 200", "ipopt_max_iterations: 200\n  warm_solver: ipopt")).warm_solver,
            PriorConfig::WarmSolver::kIpopt);
  EXPECT_THAT([] { Read(Section("ipopt_max_iterations: 200", "ipopt_max_iterations: 200\n  warm_solver: newton")); },
              ThrowsMessage<systems::ConfigError>(
                  HasSubstr("field 'prior.warm_solver': expected interior_point or ipopt, got 'newton'")));
}

}  // namespace
}  // namespace rcdpr::optim
