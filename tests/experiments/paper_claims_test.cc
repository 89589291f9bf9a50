#include "experiments/comparison/paper_claims.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "cdpr/closed_loop/episode_metrics.h"
#include "experiments/comparison/comparison_report.h"
#include "experiments/controllers/policy_sets.h"

namespace rcdpr::experiments {
namespace {

using ::testing::HasSubstr;

// A comparison of two controllers on three references with the given position RMSEs.
ComparisonResult Result(const std::string& label, const std::vector<double>& a, const std::vector<double>& b) {
  ComparisonResult result;
  result.policy_set = label;
  result.controllers = {"pi3", "pi2"};
  result.descriptions = {"three", "two"};
  result.seeds = {1, 2, 3};
  result.runs.assign(2, std::vector<ControllerRun>(3));
  for (int t = 0; t < 3; ++t) {
    result.runs[0][t].metrics.position_rmse_mm = a[t];
    result.runs[1][t].metrics.position_rmse_mm = b[t];
  }
  return result;
}

const Claim kPi3BetterThanPi2{"pi3 tracks better than pi2", "rmse_mm", "pi3", Claim::Kind::kLowerThan, "pi2"};
const Claim kPi3Below5{"pi3 tracks below 5 mm", "rmse_mm", "pi3", Claim::Kind::kBelow, "", 5.0};

// The baselines' claims name registered controllers and compare on the same sliders; they are
// printed under their own heading, after the paper's.
TEST(PaperClaims, TheBaselinesClaimsFollowThePapersUnderTheirOwnHeading) {
  const std::vector<Claim> all = ComparisonClaims();
  ASSERT_EQ(all.size(), PaperClaims().size() + BaselineClaims().size() + ImitationClaims().size());
  for (const Claim& claim : BaselineClaims()) {
    EXPECT_EQ(claim.source, Claim::Source::kBaselines);
    EXPECT_EQ(claim.kind, Claim::Kind::kLowerThan);
    EXPECT_TRUE((claim.a == "pi1" && claim.b == "computed-torque") ||
                (claim.a == "pi4" && claim.b == "ct-slider-agent"))
        << claim.finding;
  }
  Claim baseline = kPi3BetterThanPi2;
  baseline.finding = "pi3 beats pi2 on the same sliders";
  baseline.source = Claim::Source::kBaselines;
  const auto verdicts = EvaluateClaims({Result("policies", {1, 2, 3}, {2, 4, 6})}, {kPi3BetterThanPi2, baseline});
  const std::string text = FormatClaimVerdicts(verdicts);
  const auto paper = text.find("the paper's findings"), ours = text.find("learned tensions against computed torque");
  ASSERT_NE(paper, std::string::npos);
  ASSERT_NE(ours, std::string::npos);
  EXPECT_LT(paper, text.find("pi3 tracks better than pi2"));
  EXPECT_LT(text.find("pi3 tracks better than pi2"), ours);
  EXPECT_LT(ours, text.find("pi3 beats pi2 on the same sliders"));
}

// "Within 1.3 times the teacher" tests a - 1.3 b, and says so.
TEST(PaperClaims, AFactorScalesTheOtherControllersColumn) {
  Claim within{"pi3 tracks within 1.3x of pi2", "rmse_mm", "pi3", Claim::Kind::kLowerThan, "pi2", 0.0,
               Claim::Source::kImitation,       1.3};
  // pi3 1.2, 1.25, 1.3 against pi2 1: differences -0.1, -0.05, 0 at 1.3x.
  const auto verdicts = EvaluateClaims({Result("policies", {1.2, 1.25, 1.3}, {1, 1, 1})}, {within});
  ASSERT_EQ(verdicts.size(), 1u);
  EXPECT_NEAR(verdicts[0].statistic.mean, -0.05, 1e-12);
  const std::string text = FormatClaimVerdicts(verdicts);
  EXPECT_THAT(text, HasSubstr("students (DAgger) against TD3's policies and their teachers"));
  EXPECT_THAT(text, HasSubstr("rmse_mm pi3 - 1.3*pi2"));
  for (const Claim& claim : ImitationClaims()) {
    EXPECT_EQ(claim.source, Claim::Source::kImitation) << claim.finding;
    EXPECT_TRUE(claim.a == "pi1-dagger" || claim.a == "pi1-finetuned" || claim.a == "pi3-dagger" ||
                claim.a == "pi4-dagger")
        << claim.finding;
  }
}

TEST(PaperClaims, OneSeedIsPairedOverTheReferences) {
  // Differences -1, -2, -3: mean -2, SD 1, half-width t(2) / sqrt(3).
  const auto verdicts = EvaluateClaims({Result("policies", {1, 2, 3}, {2, 4, 6})}, {kPi3BetterThanPi2});
  ASSERT_EQ(verdicts.size(), 1u);
  EXPECT_DOUBLE_EQ(verdicts[0].statistic.mean, -2.0);
  EXPECT_NEAR(verdicts[0].statistic.half_width, 4.30265 / std::sqrt(3.0), 1e-12);
  EXPECT_EQ(verdicts[0].verdict, "not distinguishable");  // [-4.48, 0.48]
  EXPECT_EQ(verdicts[0].basis, "1 training seed: 3 references");
  // Differences -2, -2.1, -1.9: [-2.25, -1.75].
  EXPECT_EQ(EvaluateClaims({Result("policies", {1, 1, 1}, {3, 3.1, 2.9})}, {kPi3BetterThanPi2})[0].verdict, "holds");
}

TEST(PaperClaims, SeveralSeedsUseThePerSeedMeans) {
  // Per-seed mean differences -1, -1.2, -0.8: mean -1, SD 0.2, half-width 4.30265 * 0.2 / sqrt(3) = 0.497.
  const std::vector<ComparisonResult> per_seed = {Result("seed-0", {1, 1, 1}, {2, 2, 2}),
                                                  Result("seed-1", {1, 1, 1}, {2.2, 2.2, 2.2}),
                                                  Result("seed-2", {1, 1, 1}, {1.8, 1.8, 1.8})};
  const auto verdicts = EvaluateClaims(per_seed, {kPi3BetterThanPi2, kPi3Below5});
  ASSERT_EQ(verdicts.size(), 2u);
  EXPECT_NEAR(verdicts[0].statistic.mean, -1.0, 1e-12);
  EXPECT_NEAR(verdicts[0].statistic.half_width, 4.30265 * 0.2 / std::sqrt(3.0), 1e-12);
  EXPECT_EQ(verdicts[0].verdict, "holds");
  EXPECT_EQ(verdicts[0].basis, "3 training seeds");
  EXPECT_DOUBLE_EQ(verdicts[1].statistic.mean, 1.0);  // a's own value for a bound
  EXPECT_EQ(verdicts[1].verdict, "holds");
  // The same differences the other way round: reversed; a spread wider than the mean: not distinguishable.
  const Claim worse{"pi2 tracks better than pi3", "rmse_mm", "pi2", Claim::Kind::kLowerThan, "pi3"};
  EXPECT_EQ(EvaluateClaims(per_seed, {worse})[0].verdict, "reversed");
  const std::vector<ComparisonResult> mixed = {Result("seed-0", {1, 1, 1}, {2, 2, 2}),
                                               Result("seed-1", {1, 1, 1}, {0.5, 0.5, 0.5})};
  EXPECT_EQ(EvaluateClaims(mixed, {kPi3BetterThanPi2})[0].verdict, "not distinguishable");
  // Claims about controllers that are not compared are left out.
  const Claim other{"pi4's kappa", "mean_kappa", "pi4", Claim::Kind::kHigherThan, "pi3"};
  EXPECT_TRUE(EvaluateClaims(per_seed, {other}).empty());
  EXPECT_THAT(FormatClaimVerdicts(verdicts), HasSubstr("pi3 tracks better than pi2"));
}

TEST(PaperClaims, SeededStatisticsAreAcrossTheSeedMeans) {
  const std::vector<ComparisonResult> per_seed = {Result("seed-0", {1, 2, 3}, {2, 2, 2}),
                                                  Result("seed-1", {3, 4, 5}, {2, 2, 2})};
  const SeededStatistics statistics = CalcSeededStatistics(per_seed);
  const MeanInterval& pi3 = statistics[0][RunColumnIndex("rmse_mm")];
  EXPECT_DOUBLE_EQ(pi3.mean, 3.0);  // seed means 2 and 4
  EXPECT_NEAR(pi3.half_width, 12.7062 * std::sqrt(2.0) / std::sqrt(2.0), 1e-9);
  EXPECT_EQ(statistics[1][RunColumnIndex("rmse_mm")].half_width, 0.0);  // the same every seed
  EXPECT_THAT(FormatSeededComparisonTable(per_seed, statistics, "pi0"),
              HasSubstr("3 references (seeds 1..3) x 2 training seeds (seed-0, seed-1)"));
}

TEST(PaperClaims, EveryClaimIsOfAnEpisodeMetric) {
  std::vector<std::string> metrics;
  for (const cdpr::EpisodeMetricInfo& metric : cdpr::EpisodeMetricList()) metrics.push_back(metric.name);
  int orientation_bars = 0;
  for (const Claim& claim : ComparisonClaims()) {
    EXPECT_NE(std::find(metrics.begin(), metrics.end(), claim.column), metrics.end()) << claim.finding;
    if (claim.column == "phi_rms_deg" && claim.kind == Claim::Kind::kBelow && claim.bound == 1.0) ++orientation_bars;
  }
  EXPECT_EQ(orientation_bars, 4);  // pi1-pi4 hold phi below 1 deg RMS (issue 13)
}

TEST(PolicySets, SeedFoldersInNumericOrderElseTheFolder) {
  const std::filesystem::path root = ::testing::TempDir() + "policy_sets";
  std::filesystem::remove_all(root);
  for (const char* name : {"seed-10", "seed-2", "seed-x", "notes"}) std::filesystem::create_directories(root / name);
  std::ofstream(root / "seed-3") << "a file, not a folder";
  const std::vector<PolicySet> sets = FindPolicySets(root.string());
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(sets[0].label, "seed-2");
  EXPECT_EQ(sets[1].label, "seed-10");
  const std::vector<PolicySet> lone = FindPolicySets((root / "notes").string() + "/");
  ASSERT_EQ(lone.size(), 1u);
  EXPECT_EQ(lone[0].label, "notes");
  EXPECT_THROW(FindPolicySets((root / "seed-3").string()), std::runtime_error);
}

}  // namespace
}  // namespace rcdpr::experiments
