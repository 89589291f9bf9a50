#include "systems/framework/random_generator.h"

#include <cmath>
#include <stdexcept>

#include "systems/framework/split_mix64.h"

namespace rcdpr::systems {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

std::uint64_t RotateLeft(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

}  // namespace

RandomGenerator::RandomGenerator(std::uint64_t seed) {
  SplitMix64 mixer(seed);
  for (std::uint64_t& word : state_) word = mixer.Next();
}

std::uint64_t RandomGenerator::DeriveSeed(std::uint64_t seed, std::uint64_t stream) {
  return SplitMix64(seed).Next() ^ SplitMix64(stream ^ 0xD1B54A32D192ED03ULL).Next();
}

std::uint64_t RandomGenerator::NextU64() {
  const std::uint64_t result = RotateLeft(state_[1] * 5, 7) * 9;
  const std::uint64_t t = state_[1] << 17;
  state_[2] ^= state_[0];
  state_[3] ^= state_[1];
  state_[1] ^= state_[2];
  state_[0] ^= state_[3];
  state_[2] ^= t;
  state_[3] = RotateLeft(state_[3], 45);
  return result;
}

double RandomGenerator::Uniform() { return static_cast<double>(NextU64() >> 11) * 0x1.0p-53; }

double RandomGenerator::Uniform(double low, double high) { return low + (high - low) * Uniform(); }

std::uint32_t RandomGenerator::UniformIndex(std::uint32_t n) {
  if (n == 0) throw std::invalid_argument("RandomGenerator::UniformIndex: n must be positive (got 0)");
  std::uint64_t product = (NextU64() >> 32) * static_cast<std::uint64_t>(n);
  auto low = static_cast<std::uint32_t>(product);
  if (low < n) {
    const std::uint32_t threshold = static_cast<std::uint32_t>(-n) % n;
    while (low < threshold) {
      product = (NextU64() >> 32) * static_cast<std::uint64_t>(n);
      low = static_cast<std::uint32_t>(product);
    }
  }
  return static_cast<std::uint32_t>(product >> 32);
}

double RandomGenerator::Normal() {
  const double u1 = 1.0 - Uniform();
  const double u2 = Uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

void RandomGenerator::FillNormal(float* data, int count) {
  int i = 0;
  for (; i + 1 < count; i += 2) {
    const double radius = std::sqrt(-2.0 * std::log(1.0 - Uniform()));
    const double angle = kTwoPi * Uniform();
    data[i] = static_cast<float>(radius * std::cos(angle));
    data[i + 1] = static_cast<float>(radius * std::sin(angle));
  }
  if (i < count) data[i] = static_cast<float>(Normal());
}

void RandomGenerator::set_state(const State& state) {
  if (state[0] == 0 && state[1] == 0 && state[2] == 0 && state[3] == 0) {
    throw std::invalid_argument("RandomGenerator::set_state: the all-zero state is invalid for xoshiro256**");
  }
  state_ = state;
}

}  // namespace rcdpr::systems
