#include "learning/random_generator.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rcdpr::learning {
namespace {

uint64_t SplitMix64(uint64_t* x) {
  uint64_t z = (*x += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

uint64_t RotateLeft(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

}  // namespace

RandomGenerator::RandomGenerator(uint64_t seed) {
  uint64_t x = seed;
  for (uint64_t& word : state_) word = SplitMix64(&x);
}

uint64_t RandomGenerator::DeriveSeed(uint64_t seed, uint64_t stream) {
  uint64_t x = seed;
  const uint64_t a = SplitMix64(&x);
  uint64_t y = stream ^ 0xD1B54A32D192ED03ULL;
  return a ^ SplitMix64(&y);
}

uint64_t RandomGenerator::NextU64() {
  const uint64_t result = RotateLeft(state_[1] * 5, 7) * 9;
  const uint64_t t = state_[1] << 17;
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

uint32_t RandomGenerator::UniformIndex(uint32_t n) {
  if (n == 0) throw std::invalid_argument("RandomGenerator::UniformIndex: n must be positive (got 0)");
  uint64_t product = (NextU64() >> 32) * static_cast<uint64_t>(n);
  auto low = static_cast<uint32_t>(product);
  if (low < n) {
    const uint32_t threshold = static_cast<uint32_t>(-n) % n;
    while (low < threshold) {
      product = (NextU64() >> 32) * static_cast<uint64_t>(n);
      low = static_cast<uint32_t>(product);
    }
  }
  return static_cast<uint32_t>(product >> 32);
}

double RandomGenerator::Normal() {
  constexpr double kTwoPi = 6.283185307179586476925286766559;
  // 1 - U lies in (0, 1], so the logarithm is finite.
  const double u1 = 1.0 - Uniform();
  const double u2 = Uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

void RandomGenerator::FillNormal(float* data, int count) {
  constexpr double kTwoPi = 6.283185307179586476925286766559;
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

void RandomGenerator::WriteTo(BinaryWriter* writer) const {
  for (uint64_t word : state_) writer->WriteU64(word);
}

void RandomGenerator::ReadFrom(BinaryReader* reader, const char* what) {
  State state;
  for (uint64_t& word : state) word = reader->ReadU64(what);
  if (state[0] == 0 && state[1] == 0 && state[2] == 0 && state[3] == 0) {
    reader->Fail(std::string("corrupt payload: ") + what + " is the invalid all-zero state");
  }
  state_ = state;
}

}  // namespace rcdpr::learning
