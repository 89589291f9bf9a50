#include "experiments/training/evaluation_tracking.h"

#include <gtest/gtest.h>

#include "experiments/training/agent_environment.h"
#include "learning/environments/policy_evaluation.h"
#include "tests/experiments/experiment_fixtures.h"

namespace rcdpr::experiments {
namespace {

// D12: one actor evaluated twice in one run gave two held-out RMSEs (the difference of ever larger
// running sums), and a resumed run (no sums before) a third. An evaluation's figures are now those
// of its own episodes alone.
TEST(EvaluationTracking, AnEvaluationsFiguresDoNotDependOnTheEpisodesBeforeIt) {
  const ExperimentConfig& config = test::ShippedExperimentConfig();
  const auto evaluate = [&](int evaluations_before) {
    cdpr::CdprEnvironment environment = MakeAgentEnvironment(config, cdpr::Agent::kTau, "");
    EvaluationTracking tracking(*environment.tracking);
    const learning::PolicyFunction constant = [](const Eigen::VectorXf&, Eigen::VectorXf* action) {
      action->setConstant(1.1f);
    };
    const learning::PolicyFunction varying = [](const Eigen::VectorXf& observation, Eigen::VectorXf* action) {
      for (int i = 0; i < action->size(); ++i) (*action)[i] = 1.0f + 0.2f * std::tanh(observation[i]);
    };
    for (int k = 0; k < evaluations_before; ++k) {
      learning::EvaluatePolicy(environment.env.get(), {7, 8, 9}, 0.9, varying, "test", "");
      tracking.TakeRmseMmAndPhiRmsDeg();
    }
    learning::EvaluatePolicy(environment.env.get(), {1000000, 1000001}, 0.9, constant, "test", "");
    return tracking.TakeRmseMmAndPhiRmsDeg();
  };
  const auto fresh = evaluate(0);
  EXPECT_GT(fresh.first, 0.0);
  for (int before : {1, 3}) {
    const auto later = evaluate(before);
    EXPECT_EQ(later.first, fresh.first) << before << " evaluations before";  // bit for bit
    EXPECT_EQ(later.second, fresh.second) << before << " evaluations before";
  }
}

}  // namespace
}  // namespace rcdpr::experiments
