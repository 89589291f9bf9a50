#pragma once

#include <array>
#include <cstdint>

#include "learning/binary_reader.h"
#include "learning/binary_writer.h"

namespace rcdpr::learning {

// The one random engine of the learning library: xoshiro256** (Blackman and Vigna) seeded through
// SplitMix64. Its whole state is four 64-bit words, so a checkpoint stores it exactly, and the
// distributions below keep no hidden state (unlike std::normal_distribution, which caches a second
// sample), so saving and restoring `state()` resumes the identical sequence on any platform.
class RandomGenerator {
 public:
  using State = std::array<uint64_t, 4>;

  explicit RandomGenerator(uint64_t seed = 0);

  // A seed for an independent stream `stream` of a run seeded with `seed` (SplitMix64 mixing), so
  // that e.g. the actor initialisation, the replay sampling and episode k's reset never share bits.
  static uint64_t DeriveSeed(uint64_t seed, uint64_t stream);

  uint64_t NextU64();
  // Uniform on [0, 1) with 53 random bits.
  double Uniform();
  // Uniform on [low, high).
  double Uniform(double low, double high);
  // Uniform integer in [0, n), unbiased (Lemire's multiply-and-reject); n must be positive.
  uint32_t UniformIndex(uint32_t n);
  // Standard normal N(0, 1) by Box-Muller, one sample per call (the second one is discarded so the
  // state stays four words).
  double Normal();
  // Fills data[0, count) with standard normal floats, using both outputs of each Box-Muller
  // transform (r cos t, r sin t); an odd last entry takes one Normal().
  void FillNormal(float* data, int count);

  const State& state() const { return state_; }
  void set_state(const State& state);

  void WriteTo(BinaryWriter* writer) const;
  // Restores a state written by WriteTo; `what` names the generator in error messages.
  void ReadFrom(BinaryReader* reader, const char* what);

 private:
  State state_;
};

}  // namespace rcdpr::learning
