#pragma once

#include <cstdint>

namespace rcdpr::systems {

// SplitMix64 (Steele, Lea and Flood 2014; the transcription of Vigna's splitmix64.c): a 64-bit
// state advanced by the golden-ratio increment and mixed by two multiply-xorshift rounds. The one
// implementation in the project: it seeds RandomGenerator's four words, derives stream seeds
// (RandomGenerator::DeriveSeed) and the seeds of a diagram's subcontexts (Context::SetRandomSeed).
// Its outputs are fixed by the algorithm, so they are the same with every compiler and library.
class SplitMix64 {
 public:
  static constexpr std::uint64_t kIncrement = 0x9E3779B97F4A7C15ULL;

  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}

  // The next output (Vigna's next()).
  std::uint64_t Next();
  // The output that Next() returns after `n` earlier calls on a generator seeded with `seed`, in
  // constant time (the state only ever advances by kIncrement).
  static std::uint64_t NthOutput(std::uint64_t seed, std::uint64_t n);

 private:
  static std::uint64_t Mix(std::uint64_t z);

  std::uint64_t state_;
};

}  // namespace rcdpr::systems
