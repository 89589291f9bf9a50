#pragma once

#include <string>
#include <vector>

namespace rcdpr::experiments {

// One set of trained actors: a folder holding the policy files the controllers declare, e.g. the
// actors of one training seed.
struct PolicySet {
  std::string label;  // "seed-0", or the folder's name for a lone set
  std::string directory;
};

// The sets of trained actors in `directory`: its subfolders named seed-<n> (one per training
// seed, in increasing n) when it has any, else `directory` itself as the one set. Throws
// std::runtime_error when `directory` exists but is not a folder.
std::vector<PolicySet> FindPolicySets(const std::string& directory);

}  // namespace rcdpr::experiments
