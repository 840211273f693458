#pragma once
/// Position parametrizations χ_P of a point r = (x, y, z) and their maps E_P with
/// ṙ = E_P(χ_P) χ̇_P, χ̇_P = E_P⁻¹(χ_P) ṙ.
///
/// Cartesian:   χ = (x, y, z),  E_P = I.
/// Cylindrical: χ = (ρ, θ, z),  r = (ρ cos θ, ρ sin θ, z); ρ ≥ 0, θ ∈ (−π, π].
/// Spherical (physics / ISO 80000-2 convention): χ = (r, θ, φ) with θ the polar angle from +z
///   and φ the azimuth from +x in the xy plane, r = r (sin θ cos φ, sin θ sin φ, cos θ);
///   r ≥ 0, θ ∈ [0, π], φ ∈ (−π, π].
/// At the axis (ρ = 0, resp. sin θ = 0) the angles are undetermined; the inverse maps return
/// θ = 0 resp. φ = 0 (and θ = 0 at r = 0) deterministically, and E_P⁻¹ throws there.
/// The course notes' spherical block is garbled (r = (r cos θ sin φ, r sin θ cos φ, z) mixes
/// conventions and E_P, E_P⁻¹ are merged into one 6×3 array with wrong entries); the formulas
/// here are derived from r(χ) and checked by finite differences (see docs/math.md).
/// Ref: [RD: 1.1 Position and velocity].

#include <Eigen/Core>
#include <string>

#include "rodyn/math/types.hpp"

namespace rodyn {

/// Position of cylindrical coordinates χ = (ρ, θ, z):
///   r = (ρ cos θ, ρ sin θ, z)
/// Ref: [RD: 1.1]. No heap allocation.
/// @throws DomainError if χ is not finite.
Vector3 position_from_cylindrical(const Vector3& chi);

/// Cylindrical coordinates of a position, ρ ≥ 0, θ ∈ (−π, π] (θ = 0 on the z axis):
///   χ = (√(x² + y²), atan2(y, x), z)
/// Ref: [RD: 1.1]. No heap allocation.
/// @throws DomainError if r is not finite.
Vector3 cylindrical_from_position(const Vector3& r);

/// E_P of cylindrical coordinates, ṙ = E_P χ̇:
///   E_P = [cos θ  −ρ sin θ  0; sin θ  ρ cos θ  0; 0  0  1]
/// Ref: [RD: 1.1]. No heap allocation.
/// @throws DomainError if χ is not finite.
Matrix3 E_P_cylindrical(const Vector3& chi);

/// Inverse of E_P of cylindrical coordinates, χ̇ = E_P⁻¹ ṙ:
///   E_P⁻¹ = [cos θ  sin θ  0; −sin θ/ρ  cos θ/ρ  0; 0  0  1]
/// Ref: [RD: 1.1]. No heap allocation unless throwing.
/// @throws DomainError naming ρ when |ρ| ≤ tol (on the z axis), or if χ is not finite.
Matrix3 E_P_cylindrical_inverse(const Vector3& chi, double tol = 1e-12);

/// Position of spherical coordinates χ = (r, θ, φ), θ polar from +z, φ azimuth:
///   r = r (sin θ cos φ, sin θ sin φ, cos θ)
/// Ref: [RD: 1.1] (corrected; see header). No heap allocation.
/// @throws DomainError if χ is not finite.
Vector3 position_from_spherical(const Vector3& chi);

/// Spherical coordinates of a position, r ≥ 0, θ ∈ [0, π], φ ∈ (−π, π]:
///   χ = (‖r‖, atan2(√(x² + y²), z), atan2(y, x))
/// Ref: [RD: 1.1]. No heap allocation.
/// @throws DomainError if r is not finite.
Vector3 spherical_from_position(const Vector3& r);

/// E_P of spherical coordinates, ṙ = E_P χ̇:
///   E_P = [sθcφ  r cθcφ  −r sθsφ;  sθsφ  r cθsφ  r sθcφ;  cθ  −r sθ  0]
/// Ref: [RD: 1.1] (corrected). No heap allocation.
/// @throws DomainError if χ is not finite.
Matrix3 E_P_spherical(const Vector3& chi);

/// Inverse of E_P of spherical coordinates, χ̇ = E_P⁻¹ ṙ:
///   E_P⁻¹ = [sθcφ  sθsφ  cθ;  cθcφ/r  cθsφ/r  −sθ/r;  −sφ/(r sθ)  cφ/(r sθ)  0]
/// Ref: [RD: 1.1] (corrected). No heap allocation unless throwing.
/// @throws DomainError naming r and θ when |r| ≤ tol or |sin θ| ≤ tol, or if χ is not finite.
Matrix3 E_P_spherical_inverse(const Vector3& chi, double tol = 1e-12);

// ---- uniform interface -------------------------------------------------------------------

/// Every position parametrization.
enum class PositionParametrization { Cartesian, Cylindrical, Spherical };

/// Number of parameters of χ_P (always 3).
///   n = dim χ_P
/// Ref: [RD: 1.1]. Never throws.
int parametrization_size(PositionParametrization p);

/// Parameters of a position:
///   χ_P = χ_P(r)
/// Ref: [RD: 1.1]. No heap allocation.
/// @throws DomainError if r is not finite.
Vector3 parametrize(PositionParametrization p, const Vector3& r);

/// Position of parameters:
///   r = r(χ_P)
/// Ref: [RD: 1.1]. No heap allocation.
/// @throws DomainError if χ is not finite.
Vector3 position_from_parameters(PositionParametrization p, const Vector3& chi);

/// E_P of any position parametrization:
///   ṙ = E_P(χ_P) χ̇_P
/// Ref: [RD: 1.1]. No heap allocation.
/// @throws DomainError if χ is not finite.
Matrix3 E_P(PositionParametrization p, const Vector3& chi);

/// Inverse E_P of any position parametrization:
///   χ̇_P = E_P⁻¹(χ_P) ṙ
/// Ref: [RD: 1.1]. No heap allocation unless throwing.
/// @throws DomainError at the singularity (cylindrical ρ = 0; spherical r = 0 or sin θ = 0).
Matrix3 E_P_inverse(PositionParametrization p, const Vector3& chi, double tol = 1e-12);

/// Name of a position parametrization: "cartesian", "cylindrical", "spherical".
///   position_parametrization_from_string(to_string(p)) = p
/// Ref: this header. Never throws (except std::bad_alloc).
std::string to_string(PositionParametrization p);

/// The position parametrization of a name "cartesian", "cylindrical" or "spherical".
///   p = position_parametrization_from_string(name)
/// Ref: this header.
/// @throws NameError naming the unknown string and listing the valid names.
PositionParametrization position_parametrization_from_string(const std::string& name);

}  // namespace rodyn
