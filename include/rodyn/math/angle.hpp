#pragma once
/// Plane angles: π and the wrap of an angle to one turn.

#include <cmath>

namespace rodyn {

/// π to double precision.
constexpr double kPi = 3.14159265358979323846;

/// The angle equal to a modulo 2π in (−π, π]:
///   wrap_angle(a) = a − 2π k,  k = round(a / 2π)  (−π mapped to π)
/// Ref: this header. No heap allocation.
inline double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * kPi);
  return a <= -kPi ? a + 2.0 * kPi : a;
}

}  // namespace rodyn
