#pragma once
/// Homogeneous transforms T_AB = [C_AB  A_r_AB; 0 1] (rigid placements, SE(3)).

#include "rodyn/math/types.hpp"

namespace rodyn {

/// Rigid transform T_AB: maps coordinates in B to coordinates in A,
///   A_r_AP = C_AB · B_r_BP + A_r_AB.
/// Stored as rotation C and translation r (no 4×4 multiply on the hot path).
/// Passive use: T_AB re-expresses a point given in B in A. Active use: applied to a point
/// of A it moves the point by the rotation C and translation r.
struct Transform {
  Matrix3 C = Matrix3::Identity();  ///< C_AB, rotation from B to A
  Vector3 r = Vector3::Zero();      ///< A_r_AB, origin of B in A

  Transform() = default;
  Transform(const Matrix3& C_, const Vector3& r_) : C(C_), r(r_) {}

  static Transform Identity() { return Transform(); }

  /// T_AC = T_AB · T_BC.
  Transform operator*(const Transform& T_BC) const { return {C * T_BC.C, C * T_BC.r + r}; }

  /// A_r_AP = T_AB · B_r_BP (point).
  Vector3 act(const Vector3& B_r_BP) const { return C * B_r_BP + r; }

  /// B_r_BP = T_AB⁻¹ · A_r_AP (point).
  Vector3 act_inv(const Vector3& A_r_AP) const { return C.transpose() * (A_r_AP - r); }

  /// T_BA = T_AB⁻¹ = [C_ABᵀ  −C_ABᵀ A_r_AB; 0 1].
  Transform inverse() const { return {C.transpose(), -(C.transpose() * r)}; }

  /// T_AB⁻¹ · T_AC = T_BC without forming the inverse.
  Transform inv_times(const Transform& T_AC) const {
    return {C.transpose() * T_AC.C, C.transpose() * (T_AC.r - r)};
  }

  /// 4×4 homogeneous matrix.
  Matrix4 matrix() const {
    Matrix4 T = Matrix4::Identity();
    T.topLeftCorner<3, 3>() = C;
    T.topRightCorner<3, 1>() = r;
    return T;
  }

  /// From a 4×4 homogeneous matrix (the last row is not checked; see is_homogeneous).
  static Transform from_matrix(const Matrix4& T) {
    return {T.topLeftCorner<3, 3>(), T.topRightCorner<3, 1>()};
  }
};

}  // namespace rodyn
