#include "experiments/comparison/paper_claims.h"

#include <algorithm>

#include "experiments/reporting/text_format.h"
#include "systems/io/csv_file.h"

namespace rcdpr::experiments {
namespace {

using Kind = Claim::Kind;

bool Paired(const Claim& claim) { return claim.kind == Kind::kLowerThan || claim.kind == Kind::kHigherThan; }

const char* Relation(Kind kind) {
  switch (kind) {
    case Kind::kLowerThan: return "lower than";
    case Kind::kHigherThan: return "higher than";
    case Kind::kBelow: return "below";
    case Kind::kAbove: return "above";
  }
  return "";
}

// A paired claim's other controller, with its factor when there is one: "pi1", "1.3*computed-torque".
std::string ScaledB(const Claim& claim) {
  return claim.factor == 1.0 ? claim.b : systems::FormatShortest(claim.factor) + "*" + claim.b;
}

int IndexOf(const ComparisonResult& result, const std::string& controller) {
  const auto found = std::find(result.controllers.begin(), result.controllers.end(), controller);
  return found == result.controllers.end() ? -1 : static_cast<int>(found - result.controllers.begin());
}

// The claim's per-reference statistic in one result: a - b, or a.
std::vector<double> PerReference(const ComparisonResult& result, const Claim& claim) {
  const RunColumn& column = RunColumns()[RunColumnIndex(claim.column)];
  const int a = IndexOf(result, claim.a), b = Paired(claim) ? IndexOf(result, claim.b) : -1;
  std::vector<double> values;
  for (std::size_t t = 0; t < result.seeds.size(); ++t) {
    const double value = column.value(result.runs[a][t]);
    values.push_back(Paired(claim) ? value - claim.factor * column.value(result.runs[b][t]) : value);
  }
  return values;
}

std::string Verdict(const Claim& claim, const MeanInterval& statistic) {
  // The claim holds when the statistic's interval (of a - b, or of a) lies on the claimed side of
  // 0 (or of the bound), is reversed when it lies on the other side.
  const double reference = Paired(claim) ? 0.0 : claim.bound;
  const bool claims_lower = claim.kind == Kind::kLowerThan || claim.kind == Kind::kBelow;
  const bool below = statistic.high()<reference, above = statistic.low()> reference;
  if (statistic.n < 2) return "not distinguishable";
  if (claims_lower ? below : above) return "holds";
  if (claims_lower ? above : below) return "reversed";
  return "not distinguishable";
}

}  // namespace

const std::vector<Claim>& PaperClaims() {
  static const std::vector<Claim> claims = {
      {"pi3 tracks better than pi2", "rmse_mm", "pi3", Kind::kLowerThan, "pi2"},
      {"pi3 tracks better than pi1", "rmse_mm", "pi3", Kind::kLowerThan, "pi1"},
      {"pi3 tracks better than pi4", "rmse_mm", "pi3", Kind::kLowerThan, "pi4"},
      {"pi2's tensions fluctuate more than pi3's", "tension_rate_rms_n_per_s", "pi2", Kind::kHigherThan, "pi3"},
      {"pi2's tensions fluctuate more than pi4's", "tension_rate_rms_n_per_s", "pi2", Kind::kHigherThan, "pi4"},
      {"pi4's kappa is higher than pi3's", "mean_kappa", "pi4", Kind::kHigherThan, "pi3"},
      {"pi3's kappa is higher than pi1's", "mean_kappa", "pi3", Kind::kHigherThan, "pi1"},
      {"pi4's kappa is higher than pi1's", "mean_kappa", "pi4", Kind::kHigherThan, "pi1"},
      {"pi3's lambda is higher than pi1's", "mean_lambda", "pi3", Kind::kHigherThan, "pi1"},
      {"pi4's lambda is higher than pi1's", "mean_lambda", "pi4", Kind::kHigherThan, "pi1"},
      {"pi1 tracks below 5 mm", "rmse_mm", "pi1", Kind::kBelow, "", 5.0},
      {"pi2 tracks below 5 mm", "rmse_mm", "pi2", Kind::kBelow, "", 5.0},
      {"pi3 tracks below 5 mm", "rmse_mm", "pi3", Kind::kBelow, "", 5.0},
      {"pi4 tracks below 5 mm", "rmse_mm", "pi4", Kind::kBelow, "", 5.0},
      {"pi1 holds phi below 1 deg RMS", "phi_rms_deg", "pi1", Kind::kBelow, "", 1.0},
      {"pi2 holds phi below 1 deg RMS", "phi_rms_deg", "pi2", Kind::kBelow, "", 1.0},
      {"pi3 holds phi below 1 deg RMS", "phi_rms_deg", "pi3", Kind::kBelow, "", 1.0},
      {"pi4 holds phi below 1 deg RMS", "phi_rms_deg", "pi4", Kind::kBelow, "", 1.0}};
  return claims;
}

const std::vector<Claim>& BaselineClaims() {
  static const std::vector<Claim> claims = {{"pi1 tracks better than computed torque", "rmse_mm", "pi1",
                                             Kind::kLowerThan, "computed-torque", 0.0, Claim::Source::kBaselines},
                                            {"pi1 holds phi better than computed torque", "phi_rms_deg", "pi1",
                                             Kind::kLowerThan, "computed-torque", 0.0, Claim::Source::kBaselines},
                                            {"pi4 tracks better than ct-slider-agent", "rmse_mm", "pi4",
                                             Kind::kLowerThan, "ct-slider-agent", 0.0, Claim::Source::kBaselines},
                                            {"pi4 holds phi better than ct-slider-agent", "phi_rms_deg", "pi4",
                                             Kind::kLowerThan, "ct-slider-agent", 0.0, Claim::Source::kBaselines}};
  return claims;
}

const std::vector<Claim>& ImitationClaims() {
  const auto paired = [](const char* finding, const char* column, const char* a, const char* b, double factor = 1.0) {
    return Claim{finding, column, a, Kind::kLowerThan, b, 0.0, Claim::Source::kImitation, factor};
  };
  const auto below = [](const char* finding, const char* column, const char* a, double bound) {
    return Claim{finding, column, a, Kind::kBelow, "", bound, Claim::Source::kImitation};
  };
  static const std::vector<Claim> claims = {
      paired("pi1-dagger tracks better than pi1", "rmse_mm", "pi1-dagger", "pi1"),
      paired("pi1-dagger holds phi better than pi1", "phi_rms_deg", "pi1-dagger", "pi1"),
      paired("pi1-dagger tracks within 1.3x of computed torque", "rmse_mm", "pi1-dagger", "computed-torque", 1.3),
      paired("pi1-dagger tracks better than computed torque", "rmse_mm", "pi1-dagger", "computed-torque"),
      paired("pi1-finetuned holds phi better than pi1-dagger", "phi_rms_deg", "pi1-finetuned", "pi1-dagger"),
      paired("pi1-finetuned tracks better than pi1-dagger", "rmse_mm", "pi1-finetuned", "pi1-dagger"),
      paired("pi1-finetuned holds phi better than computed torque", "phi_rms_deg", "pi1-finetuned", "computed-torque"),
      paired("pi1-finetuned tracks within 1.3x of computed torque", "rmse_mm", "pi1-finetuned", "computed-torque", 1.3),
      paired("pi3-dagger tracks better than pi3", "rmse_mm", "pi3-dagger", "pi3"),
      paired("pi3-dagger holds phi better than pi3", "phi_rms_deg", "pi3-dagger", "pi3"),
      paired("pi3-dagger tracks within 1.3x of pi0", "rmse_mm", "pi3-dagger", "pi0", 1.3),
      paired("pi3-dagger tracks better than pi0", "rmse_mm", "pi3-dagger", "pi0"),
      paired("pi4-dagger tracks better than pi4", "rmse_mm", "pi4-dagger", "pi4"),
      paired("pi4-dagger holds phi better than pi4", "phi_rms_deg", "pi4-dagger", "pi4"),
      paired("pi4-dagger tracks within 1.3x of ct-slider-agent", "rmse_mm", "pi4-dagger", "ct-slider-agent", 1.3),
      paired("pi4-dagger tracks better than ct-slider-agent", "rmse_mm", "pi4-dagger", "ct-slider-agent"),
      below("pi4-dagger tracks below 0.8 mm", "rmse_mm", "pi4-dagger", 0.8),
      below("pi4-dagger holds phi below 0.3 deg RMS", "phi_rms_deg", "pi4-dagger", 0.3)};
  return claims;
}

std::vector<Claim> ComparisonClaims() {
  std::vector<Claim> claims = PaperClaims();
  claims.insert(claims.end(), BaselineClaims().begin(), BaselineClaims().end());
  claims.insert(claims.end(), ImitationClaims().begin(), ImitationClaims().end());
  return claims;
}

std::vector<ClaimVerdict> EvaluateClaims(const std::vector<ComparisonResult>& per_seed,
                                         const std::vector<Claim>& claims) {
  std::vector<ClaimVerdict> verdicts;
  if (per_seed.empty()) return verdicts;
  for (const Claim& claim : claims) {
    if (IndexOf(per_seed.front(), claim.a) < 0 || (Paired(claim) && IndexOf(per_seed.front(), claim.b) < 0)) continue;
    ClaimVerdict verdict{claim, {}, "", ""};
    if (per_seed.size() == 1) {
      verdict.statistic = CalcMeanInterval(PerReference(per_seed.front(), claim));
      verdict.basis = StringPrintf("1 training seed: %d references", verdict.statistic.n);
    } else {
      std::vector<double> means;
      for (const ComparisonResult& result : per_seed)
        means.push_back(CalcMeanInterval(PerReference(result, claim)).mean);
      verdict.statistic = CalcMeanInterval(means);
      verdict.basis = StringPrintf("%d training seeds", verdict.statistic.n);
    }
    verdict.verdict = Verdict(claim, verdict.statistic);
    verdicts.push_back(verdict);
  }
  return verdicts;
}

std::string FormatClaimVerdicts(const std::vector<ClaimVerdict>& verdicts) {
  std::string text;
  const Claim::Source* heading = nullptr;
  for (const ClaimVerdict& v : verdicts) {
    if (heading == nullptr || *heading != v.claim.source) {
      heading = &v.claim.source;
      text += v.claim.source == Claim::Source::kPaper ? "the paper's findings (95% intervals):\n"
              : v.claim.source == Claim::Source::kBaselines
                  ? "learned tensions against computed torque on the same sliders (95% intervals):\n"
                  : "students (DAgger) against TD3's policies and their teachers (95% intervals):\n";
    }
    const std::string what = Paired(v.claim) ? v.claim.column + " " + v.claim.a + " - " + ScaledB(v.claim)
                                             : v.claim.column + " " + v.claim.a;
    text += StringPrintf("  %-42s %-38s %9.4g [%9.4g, %9.4g]  %-19s (%s)\n", v.claim.finding.c_str(), what.c_str(),
                         v.statistic.mean, v.statistic.low(), v.statistic.high(), v.verdict.c_str(), v.basis.c_str());
  }
  return text;
}

void WriteClaimVerdictsCsv(const std::vector<ClaimVerdict>& verdicts, const std::string& path) {
  systems::CsvWriter csv(
      {"finding", "column", "a", "relation", "b_or_bound", "mean", "ci_low", "ci_high", "n", "basis", "verdict"});
  for (const ClaimVerdict& v : verdicts) {
    const std::string other = Paired(v.claim) ? ScaledB(v.claim) : systems::FormatShortest(v.claim.bound);
    std::string finding = v.claim.finding, basis = v.basis;
    std::replace(finding.begin(), finding.end(), ',', ';');
    std::replace(basis.begin(), basis.end(), ',', ';');
    csv.AddRow({finding, v.claim.column, v.claim.a, Relation(v.claim.kind), other, v.statistic.mean, v.statistic.low(),
                v.statistic.high(), v.statistic.n, basis, v.verdict});
  }
  csv.Write(path);
}

}  // namespace rcdpr::experiments
