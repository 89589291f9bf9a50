#pragma once

#include <array>
#include <cstdint>

namespace rcdpr::systems {

// The project's random engine and its distributions, for systems (reference trajectories,
// measurement noise, random sources) and learning alike: xoshiro256** (Blackman and Vigna 2018)
// with its four words seeded by SplitMix64. Unlike std::mt19937_64 with std::*_distribution, whose
// distributions are implementation-defined (libstdc++ and libc++ turn the same engine output into
// different numbers), every draw here is specified below, so a seed gives the same numbers with
// every standard library (the normal draws use std::log, std::cos and std::sin: they agree to the
// last bit wherever the C library's functions round alike, as glibc's do on every platform).
//
// The state is the four words and nothing else (no distribution caches a second sample): a copy,
// or state() restored with set_state(), continues the identical sequence. A block keeps its
// generator in the Context's scratch (it is copyable, so Context::Clone copies it).
class RandomGenerator {
 public:
  using State = std::array<std::uint64_t, 4>;

  // The four words are the first four outputs of SplitMix64(seed).
  explicit RandomGenerator(std::uint64_t seed = 0);

  // A seed for an independent stream `stream` of a run seeded with `seed`: the first output of
  // SplitMix64(seed) xor the first output of SplitMix64(stream ^ 0xD1B54A32D192ED03), so that e.g.
  // the actor initialisation, the replay sampling and episode k's reset never share bits.
  static std::uint64_t DeriveSeed(std::uint64_t seed, std::uint64_t stream);

  // The next 64 bits of xoshiro256**.
  std::uint64_t NextU64();
  // Uniform on [0, 1): the top 53 bits of NextU64() times 2^-53 (every multiple of 2^-53 equally likely).
  double Uniform();
  // Uniform on [low, high): low + (high - low) * Uniform() (one NextU64()).
  double Uniform(double low, double high);
  // Uniform integer in [0, n), unbiased (Lemire's multiply-and-reject on the top 32 bits of
  // NextU64()); throws std::invalid_argument for n = 0.
  std::uint32_t UniformIndex(std::uint32_t n);
  // Standard normal N(0, 1) by the Box-Muller transform, two Uniform() draws per call: with
  // u1 = 1 - Uniform() in (0, 1] (so the logarithm is finite) and then u2 = Uniform(), it returns
  // sqrt(-2 ln u1) cos(2 pi u2). The partner sample sqrt(-2 ln u1) sin(2 pi u2) is discarded, not
  // cached: each call costs exactly two NextU64().
  double Normal();
  // Fills data[0, count) with standard normal floats using both Box-Muller outputs of each pair
  // (u1, u2) as above: data[2k] = r cos(2 pi u2), data[2k+1] = r sin(2 pi u2); an odd last entry
  // takes one Normal().
  void FillNormal(float* data, int count);

  const State& state() const { return state_; }
  // Throws std::invalid_argument for the all-zero state (xoshiro256** would stay at zero).
  void set_state(const State& state);

 private:
  State state_;
};

}  // namespace rcdpr::systems
