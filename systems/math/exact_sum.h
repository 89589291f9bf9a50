#pragma once

#include <cstdint>

namespace rcdpr::systems {

// A running sum of doubles whose value does not depend on the order of its terms or on what was
// summed before: each term is rounded to a multiple of 2^-80 (below 1e-24) and the multiples are
// added as 128-bit integers, so (S + a) - S is a, exactly, however large S grew. For statistics
// taken as differences of running sums (the held-out evaluations' RMSE from an environment's
// lifetime sums), which must not change with the history before them (a resumed run has none).
// Terms must be finite with |term| < 2^23, and the sum must stay below 2^46 in magnitude (a
// billion steps of squared errors up to 2^16).
class ExactSum {
 public:
  // Throws std::invalid_argument for a term outside the range above.
  void Add(double term);
  ExactSum& operator+=(const ExactSum& other);
  ExactSum operator-(const ExactSum& other) const;
  // The sum as a double (a function of the integer sum alone).
  double value() const;

 private:
  __extension__ using Int128 = __int128;  // a GCC and Clang extension
  Int128 units_ = 0;                      // the sum in units of 2^-80
};

}  // namespace rcdpr::systems
