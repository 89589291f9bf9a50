#include "experiments/commands/expectations.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "experiments/commands/command_line.h"

namespace rcdpr::experiments {
namespace {

std::string Trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

}  // namespace

std::string ExpectationResult::Describe() const {
  std::ostringstream out;
  out << expectation.metric << " " << expectation.comparison << " " << expectation.bound << ": " << value
      << (passed ? " (ok)" : " (FAILED)");
  return out.str();
}

std::vector<Expectation> ParseExpectations(const std::string& text, const std::vector<std::string>& metric_names) {
  std::vector<Expectation> expectations;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    item = Trim(item);
    if (item.empty()) continue;
    const auto at = item.find_first_of("<>");
    if (at == std::string::npos) throw UsageError("--expect: '" + item + "' has no comparison (<, <=, >, >=)");
    Expectation e;
    e.metric = Trim(item.substr(0, at));
    const bool or_equal = at + 1 < item.size() && item[at + 1] == '=';
    e.comparison = item.substr(at, or_equal ? 2 : 1);
    const std::string number = Trim(item.substr(at + e.comparison.size()));
    std::size_t used = 0;
    try {
      e.bound = std::stod(number, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != number.size() || !std::isfinite(e.bound)) {
      throw UsageError("--expect: '" + item + "' needs a number after '" + e.comparison + "'");
    }
    if (std::find(metric_names.begin(), metric_names.end(), e.metric) == metric_names.end()) {
      std::string names;
      for (const auto& name : metric_names) names += (names.empty() ? "" : ", ") + name;
      throw UsageError("--expect: unknown metric '" + e.metric + "' (known: " + names + ")");
    }
    expectations.push_back(e);
  }
  if (expectations.empty()) throw UsageError("--expect: no bounds given");
  return expectations;
}

std::vector<ExpectationResult> CheckExpectations(const std::vector<Expectation>& expectations,
                                                 const std::vector<std::pair<std::string, double>>& metrics) {
  std::vector<ExpectationResult> results;
  for (const Expectation& e : expectations) {
    ExpectationResult result{e, 0.0, false};
    for (const auto& [name, value] : metrics) {
      if (name == e.metric) result.value = value;
    }
    const double v = result.value;
    result.passed = e.comparison == "<"    ? v < e.bound
                    : e.comparison == "<=" ? v <= e.bound
                    : e.comparison == ">"  ? v > e.bound
                                           : v >= e.bound;
    results.push_back(result);
  }
  return results;
}

}  // namespace rcdpr::experiments
