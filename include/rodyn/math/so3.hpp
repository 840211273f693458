#pragma once
/// Box-plus / box-minus on SO(3): perturbing a rotation by a rotation vector and the
/// rotation-vector difference of two rotations (the orientation error of IK).
///
/// World (left) perturbation, the default: the rotation vector is expressed in the world
/// frame I of C_IB, C ⊞ φ = exp(φ) C; then C* ⊟ C = log(C* Cᵀ) = I_Δφ and
/// (C ⊞ φ) ⊟ C = φ for |φ| < π. Body (right) versions, with φ in B, are the *_body functions.
/// Ref: [Hertzberg 2013, "Integrating generic sensor fusion ... manifolds"], [Sola 2018, §IV],
/// [RD: 3 Inverse kinematics, orientation error].

#include "rodyn/math/quaternion.hpp"
#include "rodyn/math/types.hpp"

namespace rodyn {

/// World-frame box-plus of a rotation matrix:
///   C ⊞ φ = exp(S(I_φ)) · C
/// Ref: [Sola 2018, (25) left-⊕]. No heap allocation.
/// @throws DomainError if C is not a rotation matrix or φ is not finite.
Matrix3 boxplus(const Matrix3& C, const Vector3& phi);

/// World-frame box-minus: the rotation vector (in I) that rotates C into C*, |Δφ| ≤ π:
///   C* ⊟ C = log(C* · Cᵀ) = I_Δφ
/// Ref: [Sola 2018, (26) left-⊖], [RD: IK rotation-vector error]. No heap allocation.
/// @throws DomainError if C* or C is not a rotation matrix.
Vector3 boxminus(const Matrix3& C_star, const Matrix3& C);

/// Body-frame box-plus:
///   C ⊞_B φ = C · exp(S(B_φ))
/// Ref: [Sola 2018, (25) right-⊕]. No heap allocation.
/// @throws DomainError if C is not a rotation matrix or φ is not finite.
Matrix3 boxplus_body(const Matrix3& C, const Vector3& phi);

/// Body-frame box-minus:
///   C* ⊟_B C = log(Cᵀ · C*) = B_Δφ = Cᵀ · I_Δφ
/// Ref: [Sola 2018, (26) right-⊖]. No heap allocation.
/// @throws DomainError if C* or C is not a rotation matrix.
Vector3 boxminus_body(const Matrix3& C_star, const Matrix3& C);

/// World-frame box-plus of a unit quaternion:
///   ξ ⊞ φ = exp(I_φ) ⊗ ξ
/// Ref: [Sola 2018, (25)]. No heap allocation.
/// @throws DomainError if ξ fails normalize_checked or φ is not finite.
Quaternion boxplus(const Quaternion& xi, const Vector3& phi);

/// World-frame box-minus of unit quaternions (shorter arc, |Δφ| ≤ π; ξ and −ξ agree):
///   ξ* ⊟ ξ = log(ξ* ⊗ ξ⁻¹) = I_Δφ
/// Ref: [Sola 2018, (26)]. No heap allocation.
/// @throws DomainError if ξ* or ξ fails normalize_checked.
Vector3 boxminus(const Quaternion& xi_star, const Quaternion& xi);

/// Body-frame box-plus of a unit quaternion:
///   ξ ⊞_B φ = ξ ⊗ exp(B_φ)
/// Ref: [Sola 2018, (25)]. No heap allocation.
/// @throws DomainError if ξ fails normalize_checked or φ is not finite.
Quaternion boxplus_body(const Quaternion& xi, const Vector3& phi);

/// Body-frame box-minus of unit quaternions:
///   ξ* ⊟_B ξ = log(ξ⁻¹ ⊗ ξ*) = B_Δφ
/// Ref: [Sola 2018, (26)]. No heap allocation.
/// @throws DomainError if ξ* or ξ fails normalize_checked.
Vector3 boxminus_body(const Quaternion& xi_star, const Quaternion& xi);

}  // namespace rodyn
