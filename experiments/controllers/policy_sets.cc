#include "experiments/controllers/policy_sets.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <stdexcept>

namespace rcdpr::experiments {
namespace {

// n of a folder named seed-<n> (decimal digits only), or -1.
long SeedNumber(const std::string& name) {
  const std::string prefix = "seed-";
  if (name.rfind(prefix, 0) != 0 || name.size() == prefix.size() || name.size() > prefix.size() + 9) return -1;
  for (std::size_t i = prefix.size(); i < name.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(name[i]))) return -1;
  }
  return std::stol(name.substr(prefix.size()));
}

}  // namespace

std::vector<PolicySet> FindPolicySets(const std::string& directory) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (fs::exists(directory, error) && !fs::is_directory(directory, error)) {
    throw std::runtime_error(directory + ": the policies are a folder, not a file");
  }
  std::vector<std::pair<long, PolicySet>> seeds;
  if (fs::is_directory(directory, error)) {
    for (const fs::directory_entry& entry : fs::directory_iterator(directory)) {
      const std::string name = entry.path().filename().string();
      const long seed = SeedNumber(name);
      if (seed >= 0 && entry.is_directory()) seeds.push_back({seed, {name, entry.path().string()}});
    }
  }
  std::sort(seeds.begin(), seeds.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<PolicySet> sets;
  for (auto& [seed, set] : seeds) sets.push_back(std::move(set));
  if (sets.empty()) {
    fs::path path = fs::path(directory).lexically_normal();
    if (path.filename().empty()) path = path.parent_path();  // "policies/"
    sets.push_back({path.filename().string(), directory});
  }
  return sets;
}

}  // namespace rcdpr::experiments
