#pragma once
/// Rotation vector φ = θ n ∈ ℝ³ and the exponential/logarithm maps of SO(3), with the
/// right and left Jacobians of SO(3).
///
/// Conventions: C = exp(φ) = exp(S(φ)); log_so3 returns θ = |φ| ∈ [0, π]. At exactly θ = π
/// both ±φ are valid; log_so3 returns the one whose quaternion (Shepperd, w ≥ 0) has its largest
/// vector component positive — deterministic, and exp(log(C)) = C always.
/// Jacobians (Ref: [Barfoot 2017, §7.1.5], [Sola 2018, (143)-(146)]):
///   I_ω = J_l(φ) φ̇  (world/inertial frame),   B_ω = J_r(φ) φ̇  (body frame),  J_r(φ) = J_l(−φ).
/// Ref: [RD: 1.2 Rotation vector].

#include "rodyn/math/types.hpp"

namespace rodyn {

/// Exponential map (Rodrigues' formula); Taylor series for small θ = |φ|:
///   C = exp(S(φ)) = I + (sin θ / θ) S(φ) + ((1 − cos θ) / θ²) S(φ)²
/// Ref: [RD: 1.2 Rotation vector], [Barfoot 2017, (7.14)]. No heap allocation.
/// @throws DomainError if φ is not finite.
Matrix3 exp_so3(const Vector3& phi);

/// Logarithm map: the rotation vector φ = θ n of C with θ ∈ [0, π], exact near 0 and near π
/// (computed from the Shepperd quaternion, θ = 2 atan2(‖ξ̌‖, ξ₀), φ = θ ξ̌/‖ξ̌‖):
///   S(φ) = log(C),  θ = acos((tr C − 1)/2),  n = (c32 − c23, c13 − c31, c21 − c12)/(2 sin θ)
/// Ref: [RD: 1.2 Angle-axis]; notes' n has c31 − c13 (sign error), see docs/math.md.
/// No heap allocation.
/// @throws DomainError if C is not a rotation matrix (kRotationMatrixTol).
Vector3 log_so3(const Matrix3& C);

/// Right Jacobian of SO(3): exp(φ + δφ) ≈ exp(φ) exp(J_r(φ) δφ); B_ω = J_r(φ) φ̇.
///   J_r(φ) = I − ((1 − cos θ)/θ²) S(φ) + ((θ − sin θ)/θ³) S(φ)²
/// Ref: [Barfoot 2017, (7.77)], [Sola 2018, (143)]. No heap allocation.
/// @throws DomainError if φ is not finite.
Matrix3 J_r_so3(const Vector3& phi);

/// Left Jacobian of SO(3): exp(φ + δφ) ≈ exp(J_l(φ) δφ) exp(φ); I_ω = J_l(φ) φ̇.
///   J_l(φ) = I + ((1 − cos θ)/θ²) S(φ) + ((θ − sin θ)/θ³) S(φ)² = J_r(−φ)
/// Ref: [Barfoot 2017, (7.77)], [Sola 2018, (145)]. No heap allocation.
/// @throws DomainError if φ is not finite.
Matrix3 J_l_so3(const Vector3& phi);

/// Inverse right Jacobian; singular at θ = 2πk, k ≥ 1:
///   J_r⁻¹(φ) = I + ½ S(φ) + (1/θ² − (1 + cos θ)/(2θ sin θ)) S(φ)²
/// Ref: [Barfoot 2017, (7.79)], [Sola 2018, (144)]. No heap allocation.
/// @throws DomainError if φ is not finite or |θ − 2πk| ≤ tol for some k ≥ 1 (names θ).
Matrix3 J_r_so3_inverse(const Vector3& phi, double tol = 1e-9);

/// Inverse left Jacobian; singular at θ = 2πk, k ≥ 1:
///   J_l⁻¹(φ) = I − ½ S(φ) + (1/θ² − (1 + cos θ)/(2θ sin θ)) S(φ)²
/// Ref: [Barfoot 2017, (7.79)], [Sola 2018, (146)]. No heap allocation.
/// @throws DomainError if φ is not finite or |θ − 2πk| ≤ tol for some k ≥ 1 (names θ).
Matrix3 J_l_so3_inverse(const Vector3& phi, double tol = 1e-9);

}  // namespace rodyn
