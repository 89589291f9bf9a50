#include "experiments/comparison/comparison.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "experiments/comparison/comparison_report.h"
#include "experiments/controllers/built_in_controllers.h"
#include "experiments/controllers/controller_resources.h"
#include "tests/experiments/experiment_fixtures.h"

namespace rcdpr::experiments {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;
using ::testing::ThrowsMessage;

// The built-in controllers and one of a user's: computed torque with the sliders at 0.1 m.
ControllerRegistry Registry() {
  ControllerRegistry registry = BuiltInControllers();
  registry.Register({"parked", "computed torque, sliders at 0.1 m", {}, [](const ControllerResources& r) {
                       cdpr::ControllerBlocks blocks;
                       blocks.slider = r.MakeFixedSliders(Eigen::Vector4d::Constant(0.1));
                       blocks.tension = r.MakeComputedTorque();
                       return blocks;
                     }});
  return registry;
}

ComparisonSpec Spec(int workers) {
  ComparisonSpec spec;
  spec.controllers = {"computed-torque", "pi1", "parked"};
  spec.policies_dir = test::ShippedPolicies();
  spec.references = 3;
  spec.first_seed = 40;
  spec.workers = workers;
  return spec;
}

const ComparisonResult& TwoWorkers() {
  static const ComparisonResult result = RunComparison(Registry(), test::ShippedExperimentConfig(), Spec(2));
  return result;
}

TEST(Comparison, RunsEveryControllerOnEveryReference) {
  const ComparisonResult& result = TwoWorkers();
  EXPECT_EQ(result.controllers, (std::vector<std::string>{"computed-torque", "pi1", "parked"}));
  EXPECT_EQ(result.descriptions[2], "computed torque, sliders at 0.1 m");
  EXPECT_EQ(result.seeds, (std::vector<std::uint64_t>{40, 41, 42}));
  ASSERT_EQ(result.runs.size(), 3u);
  for (const auto& runs : result.runs) {
    ASSERT_EQ(runs.size(), 3u);
    for (const ControllerRun& run : runs) EXPECT_GT(run.metrics.duration_s, 1.0);
  }
  EXPECT_EQ(result.workers, 2);
  // Computed torque tracks far better than the learned pi1 (sub-millimetre against millimetres).
  EXPECT_LT(result.runs[0][0].metrics.position_rmse_mm, 1.5);
  EXPECT_GT(result.runs[1][0].metrics.position_rmse_mm, result.runs[0][0].metrics.position_rmse_mm);
}

// Each reference is run alone in its own contexts, so how they are spread over processes changes
// nothing but the CPU times.
TEST(Comparison, ResultsDoNotDependOnTheWorkers) {
  const ComparisonResult one = RunComparison(Registry(), test::ShippedExperimentConfig(), Spec(1));
  const ComparisonResult& two = TwoWorkers();
  for (std::size_t c = 0; c < one.runs.size(); ++c) {
    for (std::size_t t = 0; t < one.runs[c].size(); ++t) {
      for (const RunColumn& column : RunColumns()) {
        if (column.name == "compute_us_per_step") continue;
        EXPECT_EQ(column.value(one.runs[c][t]), column.value(two.runs[c][t])) << c << " " << t << " " << column.name;
      }
    }
  }
}

TEST(Comparison, StatisticsAreTheMeanAndSampleDeviation) {
  const ComparisonResult& result = TwoWorkers();
  const ComparisonStatistics statistics = CalcComparisonStatistics(result);
  const std::size_t rmse = RunColumnIndex("rmse_mm");
  for (std::size_t c = 0; c < result.runs.size(); ++c) {
    const double a = result.runs[c][0].metrics.position_rmse_mm, b = result.runs[c][1].metrics.position_rmse_mm,
                 d = result.runs[c][2].metrics.position_rmse_mm;
    const double mean = (a + b + d) / 3.0;
    const double sd = std::sqrt(((a - mean) * (a - mean) + (b - mean) * (b - mean) + (d - mean) * (d - mean)) / 2.0);
    EXPECT_NEAR(statistics[c][rmse].mean, mean, 1e-12);
    EXPECT_NEAR(statistics[c][rmse].sd, sd, 1e-12);
  }
}

TEST(Comparison, TheTableNamesEveryColumnAndController) {
  const ComparisonResult& result = TwoWorkers();
  const std::string table = FormatComparisonTable(result, CalcComparisonStatistics(result), "computed-torque");
  std::istringstream lines(table);
  std::string line;
  std::getline(lines, line);
  EXPECT_THAT(line, StartsWith("3 references (seeds 40..42), 2 worker processes, "));
  std::getline(lines, line);
  EXPECT_THAT(line, StartsWith("policy          "));  // as wide as the longest name
  for (const RunColumn& column : RunColumns()) EXPECT_THAT(line, HasSubstr(column.heading));
  std::getline(lines, line);
  EXPECT_THAT(line, StartsWith("computed-torque"));
  std::getline(lines, line);
  EXPECT_THAT(line, StartsWith("pi1 "));
  std::getline(lines, line);
  EXPECT_THAT(line, StartsWith("parked "));
  EXPECT_THAT(line, HasSubstr("computed torque, sliders at 0.1 m"));
  std::getline(lines, line);
  EXPECT_THAT(line, StartsWith("compute time per control step: pi1 "));
  EXPECT_THAT(line, HasSubstr("computed-torque / pi1 = "));
  EXPECT_THAT(FormatComparisonTable(result, CalcComparisonStatistics(result), "pi0"),
              ::testing::Not(HasSubstr("compute time per control step")));
}

TEST(Comparison, TheCsvHoldsOneRowPerRunWithEveryDigit) {
  const ComparisonResult& result = TwoWorkers();
  const std::string path = ::testing::TempDir() + "comparison_summary.csv";
  WriteComparisonCsv({result}, path);
  std::ifstream file(path);
  std::string header;
  std::getline(file, header);
  EXPECT_EQ(header,
            "policy,trajectory,seed,rmse_mm,velocity_rmse_mm_per_s,max_error_mm,mean_kappa,min_kappa,mean_lambda,"
            "feasible_share,mean_tension_n,tension_rate_rms_n_per_s,phi_rms_deg,max_phi_deg,compute_us_per_step,"
            "policy_seed");
  std::vector<std::string> rows;
  for (std::string row; std::getline(file, row);) rows.push_back(row);
  ASSERT_EQ(rows.size(), 9u);
  std::istringstream cells(rows[4]);  // pi1 on the second reference
  std::string name, index, seed, rmse;
  std::getline(cells, name, ',');
  std::getline(cells, index, ',');
  std::getline(cells, seed, ',');
  std::getline(cells, rmse, ',');
  EXPECT_EQ(name, "pi1");
  EXPECT_EQ(index, "1");
  EXPECT_EQ(seed, "41");
  EXPECT_EQ(std::stod(rmse), result.runs[1][1].metrics.position_rmse_mm);
}

TEST(Comparison, NamesTheControllerAndReferenceOfAFailedRun) {
  ControllerRegistry registry = Registry();
  registry.Register({"broken", "throws when built", {}, [](const ControllerResources&) -> cdpr::ControllerBlocks {
                       throw std::runtime_error("no blocks today");
                     }});
  ComparisonSpec spec = Spec(1);
  spec.controllers = {"computed-torque", "broken"};
  spec.references = 1;
  EXPECT_THAT([&] { RunComparison(registry, test::ShippedExperimentConfig(), spec); },
              ThrowsMessage<std::runtime_error>(HasSubstr("broken, reference 40: no blocks today")));
  spec.controllers = {"pi0", "nobody"};
  EXPECT_THAT([&] { RunComparison(registry, test::ShippedExperimentConfig(), spec); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("no controller 'nobody'")));
}

}  // namespace
}  // namespace rcdpr::experiments
