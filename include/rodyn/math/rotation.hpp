#pragma once
/// Rotation matrices C_AB ∈ SO(3): elementary rotations, validity test and projection.
///
/// Passive use (the convention of all of rodyn): C_AB re-expresses a vector given in frame B
/// in frame A, A_r = C_AB · B_r. Active use: the same matrix applied to a vector of A rotates
/// that vector (about the same axis, by the same angle) within A.
/// Composition is the matrix product, C_AC = C_AB · C_BC; the inverse is the transpose,
/// C_BA = C_AB⁻¹ = C_ABᵀ (use `.transpose()`, never a general inverse).
/// Ref: [RD: 1.2 Rotation].

#include "rodyn/math/types.hpp"

namespace rodyn {

/// Coordinate axis of an elementary rotation.
enum class Axis { X, Y, Z };

/// Default tolerance of rodyn's rotation-matrix input checks: ‖CᵀC − I‖_max ≤ 1e-6, det C > 0.
constexpr double kRotationMatrixTol = 1e-6;

/// Elementary rotation about x by angle a (radians):
///   C_x(a) = [1 0 0; 0 cos a −sin a; 0 sin a cos a]
/// Ref: [RD: 1.2 Elementary rotations]. No heap allocation.
Matrix3 C_x(double a);

/// Elementary rotation about y by angle a:
///   C_y(a) = [cos a 0 sin a; 0 1 0; −sin a 0 cos a]
/// Ref: [RD: 1.2 Elementary rotations]. No heap allocation.
Matrix3 C_y(double a);

/// Elementary rotation about z by angle a:
///   C_z(a) = [cos a −sin a 0; sin a cos a 0; 0 0 1]
/// Ref: [RD: 1.2 Elementary rotations]. No heap allocation.
Matrix3 C_z(double a);

/// Elementary rotation about the given axis: C_x(a), C_y(a) or C_z(a).
///   C_axis(a) = exp(a S(e_axis))
/// Ref: [RD: 1.2 Elementary rotations]. No heap allocation.
Matrix3 elementary_rotation(Axis axis, double a);

/// Whether C is a proper rotation: finite, ‖CᵀC − I‖_max ≤ tol and |det C − 1| ≤ tol.
///   C ∈ SO(3) ⇔ CᵀC = I, det C = +1
/// Ref: [RD: 1.2]. No heap allocation; never throws.
bool is_rotation_matrix(const Matrix3& C, double tol = kRotationMatrixTol);

/// Nearest rotation matrix in the Frobenius norm (orthogonal polar factor, via SVD):
///   C = U diag(1, 1, det(U Vᵀ)) Vᵀ  for  M = U Σ Vᵀ
/// Ref: [Higham 1986, polar decomposition]. No heap allocation (fixed-size JacobiSVD).
/// @throws DomainError if M has a non-finite entry or rank < 2 (the projection is not unique).
Matrix3 project_to_rotation(const Matrix3& M);

/// Throws DomainError "<what>: not a rotation matrix (...)" unless is_rotation_matrix(C, tol);
/// the message names the orthogonality error or the determinant, or the non-finite entry.
/// Ref: DESIGN.md "Bad input". Allocation only when throwing.
void check_rotation_matrix(const char* what, const Matrix3& C, double tol = kRotationMatrixTol);

}  // namespace rodyn
