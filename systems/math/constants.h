#pragma once

namespace rcdpr::systems {

// pi in double precision, for angle conversions and ranges.
constexpr double kPi = 3.14159265358979323846;

}  // namespace rcdpr::systems
