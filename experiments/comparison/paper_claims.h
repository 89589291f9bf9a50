#pragma once

#include <string>
#include <vector>

#include "experiments/comparison/comparison.h"
#include "experiments/reporting/statistics.h"

namespace rcdpr::experiments {

// One finding of the paper as a testable statement about a comparison column:
//  - a paired claim: controller `a`'s column is lower (or higher) than controller `b`'s (times
//    `factor`, 1 unless the claim is "within 1.3 times of"), tested on the difference a - factor b
//    over the same references;
//  - a bound: controller `a`'s column is below (or above) `bound`.
struct Claim {
  enum class Kind { kLowerThan, kHigherThan, kBelow, kAbove };
  // The heading the claim is printed under: the paper's findings, or ours.
  enum class Source { kPaper, kBaselines, kImitation };
  std::string finding;  // in words, e.g. "pi3 tracks better than pi2"
  std::string column;   // of RunColumns()
  std::string a;
  Kind kind;
  std::string b;       // paired claims
  double bound = 0.0;  // bounds
  Source source = Source::kPaper;
  double factor = 1.0;  // paired claims: b's column is scaled by it
};

// The paper's findings that a comparison of pi0-pi4 can test (Section VI; examples/RESULTS.md):
// pi3 tracks best of the learned policies; pi2's tensions fluctuate more than the decoupled
// policies'; pi4's kappa is higher than pi3's; pi3's and pi4's kappa and lambda are higher than
// pi1's; every learned policy tracks below 5 mm; and issue 13's bar for the orientation, which
// the paper's eq. (2) makes part of the pose: every learned policy holds phi below 1 deg RMS.
const std::vector<Claim>& PaperClaims();

// Each learned tension policy against the model-based controller of the same cost on the same
// sliders (what a user choosing a controller asks first): pi1 against computed torque with the
// sliders fixed at 0, pi4 against computed torque on pi4's slider agent, in position and in
// orientation. Stated as learning's claim: "holds" means the policy tracks better.
const std::vector<Claim>& BaselineClaims();
// The students of DAgger (pi1-dagger, pi4-dagger) against TD3's policies in their slots (pi1, pi4)
// and against their teachers (computed-torque, ct-slider-agent): better than TD3's, within 1.3
// times the teacher's position error, and pi4-dagger as a learned full stand-in for pi0 below 0.8 mm
// and 0.3 deg.
const std::vector<Claim>& ImitationClaims();
// PaperClaims, BaselineClaims, then ImitationClaims: what compare tests.
std::vector<Claim> ComparisonClaims();

// A claim tested on a comparison. With several training seeds the statistic is, per seed, the
// mean over the references (of a - b for a paired claim), and the interval is a 95% t interval
// across the seeds; with one seed it is a 95% t interval across the references (paired), which
// says nothing about another training seed (`basis` says which).
struct ClaimVerdict {
  Claim claim;
  MeanInterval statistic;  // of the difference a - b, or of a's column
  std::string basis;       // "3 training seeds" or "1 training seed: 100 references"
  std::string verdict;     // "holds", "reversed", "not distinguishable"
};

// The claims whose controllers are all in `per_seed` (one ComparisonResult per training seed, the
// same controllers and references in each).
std::vector<ClaimVerdict> EvaluateClaims(const std::vector<ComparisonResult>& per_seed,
                                         const std::vector<Claim>& claims);

// The verdicts as printed by compare, and as claims.csv (finding, column, a, relation, b or
// bound, mean, ci_low, ci_high, n, basis, verdict).
std::string FormatClaimVerdicts(const std::vector<ClaimVerdict>& verdicts);
void WriteClaimVerdictsCsv(const std::vector<ClaimVerdict>& verdicts, const std::string& path);

}  // namespace rcdpr::experiments
