#include "systems/framework/split_mix64.h"

namespace rcdpr::systems {

std::uint64_t SplitMix64::Mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

std::uint64_t SplitMix64::Next() { return Mix(state_ += kIncrement); }

std::uint64_t SplitMix64::NthOutput(std::uint64_t seed, std::uint64_t n) { return Mix(seed + kIncrement * (n + 1)); }

}  // namespace rcdpr::systems
