#include "experiments/robustness/robustness.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "experiments/comparison/comparison.h"
#include "experiments/controllers/built_in_controllers.h"
#include "experiments/controllers/controller_resources.h"
#include "experiments/robustness/robustness_report.h"
#include "experiments/robustness/robustness_verdicts.h"
#include "systems/primitives/constant_vector_source.h"
#include "tests/experiments/experiment_fixtures.h"

namespace rcdpr::experiments {
namespace {

using ::testing::HasSubstr;

// The built-in controllers and one that cannot hold the platform: every tension at its minimum.
ControllerRegistry StudyRegistry() {
  ControllerRegistry registry = BuiltInControllers();
  registry.Register({"slack", "every tension at its minimum", {}, [](const ControllerResources& r) {
                       cdpr::ControllerBlocks blocks;
                       blocks.slider = r.MakeFixedSliders();
                       blocks.tension = std::make_unique<systems::ConstantVectorSource>(
                           Eigen::Vector4d::Constant(r.config().cdpr.robot.tension_min_n));
                       return blocks;
                     }});
  return registry;
}

RobustnessSpec StudySpec(int workers) {
  RobustnessSpec spec;
  spec.controllers = {"computed-torque", "pi1", "ct-slider-agent", "slack"};
  RobustnessAxis mass;
  mass.name = mass.field = "mass_scale";
  mass.levels = {1.0, 1.3};
  RobustnessAxis lag;
  lag.name = lag.field = "actuator_time_constant_s";
  lag.levels = {0.02};
  spec.study.axes = {mass, lag};
  spec.references = 2;
  spec.first_seed = 70;
  spec.workers = workers;
  return spec;
}

std::vector<PolicySet> TwoTrainingSeeds() {
  std::vector<PolicySet> sets = FindPolicySets(test::ShippedPolicies());
  sets.resize(2);
  return sets;
}

const RobustnessResult& StudyOnTwoWorkers() {
  static const RobustnessResult result =
      RunRobustness(StudyRegistry(), test::ShippedExperimentConfig(), StudySpec(2), TwoTrainingSeeds());
  return result;
}

TEST(Robustness, ControllersWithActorsRunOncePerSet) {
  const RobustnessResult& result = StudyOnTwoWorkers();
  EXPECT_EQ(result.set_labels, (std::vector<std::string>{"seed-0", "seed-1"}));
  EXPECT_EQ(result.learned, (std::vector<bool>{false, true, false, false}));
  EXPECT_EQ(result.per_set, (std::vector<bool>{false, true, true, false}));
  EXPECT_EQ(result.SetsOf(0), 1u);
  EXPECT_EQ(result.SetsOf(2), 2u);
  EXPECT_THROW(result.At(0, 0, 0, 1, 0), std::out_of_range);
  // pi1's two training seeds are two different actors.
  EXPECT_NE(result.At(0, 0, 1, 0, 0).run.metrics.position_rmse_mm,
            result.At(0, 0, 1, 1, 0).run.metrics.position_rmse_mm);
  EXPECT_EQ(result.divergence_mm, 1000.0 * test::ShippedExperimentConfig().learning.max_position_error_m);
}

// At the nominal level the study is compare: the same runs to the last bit.
TEST(Robustness, TheNominalLevelIsTheComparison) {
  const RobustnessResult& result = StudyOnTwoWorkers();
  ComparisonSpec compare;
  compare.controllers = {"computed-torque", "pi1", "ct-slider-agent"};
  compare.policies_dir = TwoTrainingSeeds()[1].directory;
  compare.references = 2;
  compare.first_seed = 70;
  compare.workers = 1;
  const ComparisonResult comparison = RunComparison(StudyRegistry(), test::ShippedExperimentConfig(), compare);
  for (std::size_t c = 0; c < 3; ++c) {
    for (std::size_t r = 0; r < 2; ++r) {
      const std::size_t set = result.per_set[c] ? 1 : 0;
      EXPECT_EQ(result.At(0, 0, c, set, r).run.metrics.position_rmse_mm,
                comparison.runs[c][r].metrics.position_rmse_mm);
      EXPECT_EQ(result.At(0, 0, c, set, r).run.metrics.orientation_rms_deg,
                comparison.runs[c][r].metrics.orientation_rms_deg);
    }
  }
  // A heavier platform and a lagging actuator both cost computed torque accuracy.
  for (std::size_t r = 0; r < 2; ++r) {
    EXPECT_GT(result.At(0, 1, 0, 0, r).run.metrics.position_rmse_mm,
              result.At(0, 0, 0, 0, r).run.metrics.position_rmse_mm);
    EXPECT_GT(result.At(1, 0, 0, 0, r).run.metrics.position_rmse_mm,
              result.At(0, 0, 0, 0, r).run.metrics.position_rmse_mm);
  }
}

TEST(Robustness, ResultsDoNotDependOnTheWorkers) {
  const RobustnessResult one =
      RunRobustness(StudyRegistry(), test::ShippedExperimentConfig(), StudySpec(1), TwoTrainingSeeds());
  const RobustnessResult& two = StudyOnTwoWorkers();
  for (std::size_t a = 0; a < 2; ++a) {
    for (std::size_t l = 0; l < one.study.axes[a].levels.size(); ++l) {
      for (std::size_t c = 0; c < one.controllers.size(); ++c) {
        for (std::size_t s = 0; s < one.SetsOf(c); ++s) {
          for (std::size_t r = 0; r < 2; ++r) {
            EXPECT_EQ(one.At(a, l, c, s, r).outcome, two.At(a, l, c, s, r).outcome);
            EXPECT_EQ(one.At(a, l, c, s, r).run.metrics.position_rmse_mm,
                      two.At(a, l, c, s, r).run.metrics.position_rmse_mm);
          }
        }
      }
    }
  }
}

// The slack controller loses the platform: its runs are counted as diverged or failed, never
// averaged, and it cannot be the best model-based controller of a level.
TEST(Robustness, RunsThatDoNotCompleteAreCounted) {
  const RobustnessResult& result = StudyOnTwoWorkers();
  const LevelSummary slack = SummarizeLevel(result, 0, 0, 3, "rmse_mm");
  EXPECT_EQ(slack.completed, 0);
  EXPECT_EQ(slack.diverged + slack.failed, 2);
  EXPECT_FALSE(slack.AllCompleted());
  const LevelSummary ct = SummarizeLevel(result, 0, 0, 0, "rmse_mm");
  EXPECT_TRUE(ct.AllCompleted());
  EXPECT_EQ(ct.completed, 2);
  EXPECT_EQ(ct.value.n, 1);  // one set: no interval
  const std::string report = FormatRobustnessReport(result, EvaluateRobustness(result));
  EXPECT_THAT(report, HasSubstr("axis mass_scale:"));
  EXPECT_THAT(report, testing::ContainsRegex("slack +- +[0-9]* ?(diverged|failed)"));
}

// A synthetic study: one level, a learned controller over five sets, two model-based ones.
RobustnessResult SyntheticStudy(double learned_rmse, double model_rmse, double costly_rmse, double costly_us) {
  RobustnessResult result;
  RobustnessAxis axis;
  axis.name = axis.field = "mass_scale";
  axis.levels = {1.0};
  result.study.axes = {axis};
  result.controllers = {"learned", "model", "costly"};
  result.descriptions = {"a", "b", "c"};
  result.learned = {true, false, false};
  result.per_set = {true, false, false};
  result.set_labels = {"seed-0", "seed-1", "seed-2", "seed-3", "seed-4"};
  result.seeds = {1, 2, 3};
  result.Allocate();
  for (std::size_t s = 0; s < 5; ++s) {
    for (std::size_t r = 0; r < 3; ++r) {
      ControllerRun& run = result.At(0, 0, 0, s, r).run;
      run.metrics.position_rmse_mm = learned_rmse + 0.01 * static_cast<double>(s) + 0.001 * static_cast<double>(r);
      run.compute_us_per_step = 2.0;
    }
  }
  for (std::size_t r = 0; r < 3; ++r) {
    result.At(0, 0, 1, 0, r).run.metrics.position_rmse_mm = model_rmse + 0.002 * static_cast<double>(r);
    result.At(0, 0, 1, 0, r).run.compute_us_per_step = 2.1;  // within kEqualCostFactor of 2
    result.At(0, 0, 2, 0, r).run.metrics.position_rmse_mm = costly_rmse;
    result.At(0, 0, 2, 0, r).run.compute_us_per_step = costly_us;
  }
  return result;
}

RobustnessVerdict PositionVerdictOf(const std::vector<RobustnessVerdict>& verdicts) {
  return *std::find_if(verdicts.begin(), verdicts.end(), [](const auto& v) { return v.column == "rmse_mm"; });
}

TEST(RobustnessVerdicts, LearningPaysWhenItsIntervalIsBelowTheModelBased) {
  const auto verdicts = EvaluateRobustness(SyntheticStudy(1.0, 2.0, 0.5, 300.0));
  const RobustnessVerdict v = PositionVerdictOf(verdicts);
  EXPECT_EQ(v.learned, "learned");
  EXPECT_EQ(v.model_based, "model");  // "costly" tracks better but costs 150 times more
  EXPECT_EQ(v.verdict, "holds");
  EXPECT_EQ(v.basis, "5 training seeds");
  // Per set s the mean difference is (1 + 0.01 s + 0.001) - (2 + 0.002): their mean and t interval.
  EXPECT_NEAR(v.difference.mean, 1.02 + 0.001 - 2.002, 1e-12);
  EXPECT_NEAR(v.difference.half_width, 2.776445 * 0.01 * std::sqrt(2.5) / std::sqrt(5.0), 1e-6);
}

TEST(RobustnessVerdicts, ReversedAndAtEqualCost) {
  EXPECT_EQ(PositionVerdictOf(EvaluateRobustness(SyntheticStudy(2.0, 1.0, 0.5, 300.0))).verdict, "reversed");
  // A model-based controller at most 10% dearer counts as equal cost, and is the best.
  const RobustnessVerdict cheap = PositionVerdictOf(EvaluateRobustness(SyntheticStudy(1.0, 2.0, 0.5, 2.2)));
  EXPECT_EQ(cheap.model_based, "costly");
  EXPECT_EQ(cheap.verdict, "reversed");
  EXPECT_EQ(PositionVerdictOf(EvaluateRobustness(SyntheticStudy(1.0, 1.0 + 0.021, 5.0, 300.0))).verdict,
            "not distinguishable");
}

TEST(RobustnessVerdicts, ControllersWithFailedRunsAreNotCandidates) {
  RobustnessResult result = SyntheticStudy(1.0, 2.0, 0.5, 2.0);
  result.At(0, 0, 2, 0, 1).outcome = RunOutcome::kDiverged;
  EXPECT_EQ(PositionVerdictOf(EvaluateRobustness(result)).model_based, "model");
  result.At(0, 0, 1, 0, 0).outcome = RunOutcome::kFailed;
  const RobustnessVerdict none = PositionVerdictOf(EvaluateRobustness(result));
  EXPECT_EQ(none.verdict, "untestable");
  EXPECT_EQ(none.reason, "no model-based controller of equal or lower cost completed every run");
  result.At(0, 0, 0, 3, 2).outcome = RunOutcome::kFailed;
  EXPECT_EQ(PositionVerdictOf(EvaluateRobustness(result)).reason, "no learned controller completed every run");
}

TEST(RobustnessReport, TheCsvHasARowPerRun) {
  const RobustnessResult& result = StudyOnTwoWorkers();
  const std::string path = (std::filesystem::temp_directory_path() / "rcdpr_robustness_test.csv").string();
  WriteRobustnessCsv(result, path);
  std::ifstream file(path);
  std::string header, line;
  std::getline(file, header);
  EXPECT_THAT(header, testing::StartsWith("controller,learned,axis,level,reference,training_seed,outcome,rmse_mm,"));
  int rows = 0;
  std::string first;
  while (std::getline(file, line)) {
    if (rows == 0) first = line;
    ++rows;
  }
  // (2 + 1 levels) x 2 references x (computed-torque 1 + pi1 2 + ct-slider-agent 2 + slack 1).
  EXPECT_EQ(rows, 3 * 2 * 6);
  EXPECT_THAT(first, testing::StartsWith("computed-torque,0,mass_scale,1,70,none,completed,"));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace rcdpr::experiments
