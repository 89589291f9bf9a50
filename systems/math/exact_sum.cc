#include "systems/math/exact_sum.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rcdpr::systems {
namespace {

constexpr int kHalfBits = 40;  // a term is split into its multiples of 2^-40 and the rest's of 2^-80
constexpr int kTermBits = 23;  // |term| < 2^23: its multiples of 2^-40 fit an int64

}  // namespace

void ExactSum::Add(double term) {
  if (!std::isfinite(term) || std::abs(term) >= std::ldexp(1.0, kTermBits)) {
    throw std::invalid_argument("ExactSum::Add: a term must be finite with magnitude below 2^23 (got " +
                                std::to_string(term) + ")");
  }
  // term * 2^40 = high + rest with high an integer and |rest| < 1, both exact in double; the rest
  // times 2^40 is rounded to an integer: the term in units of 2^-80.
  const double scaled = std::ldexp(term, kHalfBits);
  const double high = std::trunc(scaled);
  const double low = std::nearbyint(std::ldexp(scaled - high, kHalfBits));
  // (A multiplication, not a shift: shifting a negative value left is undefined before C++20.)
  constexpr Int128 kHalfUnit = Int128{1} << kHalfBits;
  units_ += static_cast<Int128>(static_cast<int64_t>(high)) * kHalfUnit + static_cast<int64_t>(low);
}

ExactSum& ExactSum::operator+=(const ExactSum& other) {
  units_ += other.units_;
  return *this;
}

ExactSum ExactSum::operator-(const ExactSum& other) const {
  ExactSum difference;
  difference.units_ = units_ - other.units_;
  return difference;
}

double ExactSum::value() const {
  // The two 64-bit halves, each converted to double and scaled exactly: a deterministic function of
  // the integer sum, within a few parts in 2^53 of it.
  const Int128 magnitude = units_ < 0 ? -units_ : units_;
  const auto high = static_cast<uint64_t>(magnitude >> 64);
  const auto low = static_cast<uint64_t>(magnitude);
  const double value =
      std::ldexp(static_cast<double>(high), 64 - 2 * kHalfBits) + std::ldexp(static_cast<double>(low), -2 * kHalfBits);
  return units_ < 0 ? -value : value;
}

}  // namespace rcdpr::systems
