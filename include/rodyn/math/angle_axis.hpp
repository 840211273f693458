#pragma once
/// Angle-axis (θ, n): rotation by angle θ about the unit axis n; χ_AA = (θ, n) ∈ ℝ⁴.
/// Ref: [RD: 1.2 Angle-axis].

#include "rodyn/math/types.hpp"

namespace rodyn {

/// Rotation by `angle` (radians) about the unit vector `axis` (expressed in both frames).
struct AngleAxis {
  double angle = 0.0;               ///< θ
  Vector3 axis = Vector3::UnitX();  ///< n, ‖n‖ = 1
};

/// Rotation matrix of an angle-axis pair (Rodrigues), axis normalized within tolerance:
///   C = I + sin θ S(n) + (1 − cos θ) S(n)²
/// Ref: [RD: 1.2 Angle-axis]. No heap allocation.
/// @throws DomainError if not finite or |‖n‖ − 1| > tol (axis named in the message).
Matrix3 rotation_from_angle_axis(const AngleAxis& aa, double tol = 1e-6);

/// Angle-axis of a rotation matrix with θ ∈ [0, π]; at θ = 0 the axis is e_x (deterministic):
///   θ = acos((tr C − 1)/2),  n = (c32 − c23, c13 − c31, c21 − c12)/(2 sin θ)
/// (computed robustly from log_so3, exact near 0 and π).
/// Ref: [RD: 1.2 Angle-axis]; the notes' second component c31 − c13 is a sign error.
/// No heap allocation.
/// @throws DomainError if C is not a rotation matrix.
AngleAxis angle_axis_from_rotation(const Matrix3& C);

/// Rotation vector of an angle-axis pair:  φ = θ n.
/// Ref: [RD: 1.2 Rotation vector]. No heap allocation.
/// @throws DomainError if not finite or |‖n‖ − 1| > tol.
Vector3 rotation_vector_from_angle_axis(const AngleAxis& aa, double tol = 1e-6);

/// Angle-axis of a rotation vector, θ = |φ| ≥ 0, n = φ/|φ| (e_x when φ = 0):
///   (θ, n) = (|φ|, φ/|φ|)
/// Ref: [RD: 1.2 Rotation vector]. No heap allocation.
/// @throws DomainError if φ is not finite.
AngleAxis angle_axis_from_rotation_vector(const Vector3& phi);

/// Checks the axis: returns n/‖n‖ when |‖n‖ − 1| ≤ tol, θ and n finite.
///   n ← n/‖n‖
/// Ref: DESIGN.md "Bad input". No heap allocation unless throwing.
/// @throws DomainError naming `what`, the norm and the tolerance otherwise.
AngleAxis normalize_checked(const AngleAxis& aa, double tol = 1e-6,
                            const char* what = "angle-axis");

}  // namespace rodyn
