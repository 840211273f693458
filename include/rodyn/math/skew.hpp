#pragma once
/// Skew-symmetric matrix of the cross product.

#include "rodyn/math/types.hpp"

namespace rodyn {

/// S(a) with S(a) b = a × b:
///   S(a) = [0 −a_z a_y; a_z 0 −a_x; −a_y a_x 0]
/// Ref: [RD: 1.3]. The lecture's Ċ = S(ω) C.
inline Matrix3 skew(const Vector3& a) {
  Matrix3 S;
  S << 0.0, -a.z(), a.y(),  //
      a.z(), 0.0, -a.x(),   //
      -a.y(), a.x(), 0.0;
  return S;
}

/// The vector a of a skew-symmetric matrix S(a) (inverse of skew; uses the antisymmetric part).
inline Vector3 unskew(const Matrix3& S) {
  return 0.5 * Vector3(S(2, 1) - S(1, 2), S(0, 2) - S(2, 0), S(1, 0) - S(0, 1));
}

}  // namespace rodyn
