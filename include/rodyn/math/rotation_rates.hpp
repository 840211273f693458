#pragma once
/// The maps E_R(χ) between the time derivative of a rotation parametrization χ of C_IB and the
/// angular velocity, ω = E_R(χ) χ̇, and their inverses χ̇ = E_R⁻¹(χ) ω, in the inertial frame
/// (I_ω_IB, S(I_ω) = Ċ Cᵀ) or the body frame (B_ω_IB, S(B_ω) = Cᵀ Ċ); B_E_R = Cᵀ · I_E_R.
///
/// Singularities: Euler angles at gimbal lock (is_gimbal_lock), the rotation vector at
/// |φ| = 2πk (k ≥ 1), angle-axis at θ = 0 (mod 2π); there the inverse maps throw DomainError
/// naming the parametrization and the angle — test first with is_gimbal_lock where needed.
/// Quaternions have no singularity: E_R is 3×4 and E_R⁻¹ is 4×3 with E_R E_R⁻¹ = I₃ and
/// E_R ξ = 0 (a radial ξ̇ does not rotate).
/// The uniform interface (RotationParametrization) serves analytical Jacobians,
/// J_A = [J_P; E_R⁻¹ J_R].
/// Ref: [RD: 1.3 Angular velocity, 2.4 Analytical Jacobian].

#include <Eigen/Core>
#include <string>

#include "rodyn/math/angle_axis.hpp"
#include "rodyn/math/reference_frame.hpp"
#include "rodyn/math/euler.hpp"
#include "rodyn/math/quaternion.hpp"
#include "rodyn/math/types.hpp"

namespace rodyn {

using Matrix34 = Eigen::Matrix<double, 3, 4>;
using Matrix43 = Eigen::Matrix<double, 4, 3>;

// ---- Euler angles ------------------------------------------------------------------------

/// E_R of Euler angles, ω = E_R(χ) χ̇, for C = C_{a1}(χ1) C_{a2}(χ2) C_{a3}(χ3):
///   Inertial: E_R = [e_{a1},  C_{a1}(χ1) e_{a2},  C_{a1}(χ1) C_{a2}(χ2) e_{a3}]
///   Body:     E_R = [(C_{a2}(χ2) C_{a3}(χ3))ᵀ e_{a1},  C_{a3}(χ3)ᵀ e_{a2},  e_{a3}]
/// e.g. ZYX body, χ = (ψ, θ, φ): E_R = [−sθ 0 1; sφcθ cφ 0; cφcθ −sφ 0]. The notes' Tait-Bryan
/// J_r (columns ordered φ̇, θ̇, ψ̇) has sφcθ as its (3,3) entry: wrong, it is cφcθ (see
/// TEST(EulerRates, TaitBryanBodyJrHasCosPhiCosThetaNotTheNotesSinPhiCosTheta)).
/// Ref: [RD: 1.3], [Diebel 2006, §5]. No heap allocation.
/// @throws DomainError if χ is not finite.
Matrix3 E_R_euler(EulerSequence seq, const Vector3& chi, ReferenceFrame frame);

/// Inverse map χ̇ = E_R(χ)⁻¹ ω of Euler angles; det E_R = ±cos χ2 (Tait-Bryan), ±sin χ2 (proper).
///   E_R⁻¹ = (E_R_euler(seq, χ, frame))⁻¹
/// Ref: [RD: 1.3]. No heap allocation unless throwing.
/// @throws DomainError naming the sequence and χ2 when is_gimbal_lock(seq, χ, tol), or if χ is
///         not finite.
Matrix3 E_R_euler_inverse(EulerSequence seq, const Vector3& chi, ReferenceFrame frame,
                          double tol = kEulerSingularityTol);

// ---- rotation vector ---------------------------------------------------------------------

/// E_R of the rotation vector φ (C = exp(φ)): the left/right Jacobians of SO(3),
///   Inertial: I_ω = J_l(φ) φ̇      Body: B_ω = J_r(φ) φ̇
/// Ref: [Barfoot 2017, (7.77)], [Sola 2018, (143),(145)]. No heap allocation.
/// @throws DomainError if φ is not finite.
Matrix3 E_R_rotation_vector(const Vector3& phi, ReferenceFrame frame);

/// Inverse map of the rotation vector, singular at |φ| = 2πk (k ≥ 1):
///   Inertial: φ̇ = J_l⁻¹(φ) I_ω     Body: φ̇ = J_r⁻¹(φ) B_ω
/// Ref: [Barfoot 2017, (7.79)]. No heap allocation unless throwing.
/// @throws DomainError naming |φ| when ||φ| − 2πk| ≤ tol, or if φ is not finite.
Matrix3 E_R_rotation_vector_inverse(const Vector3& phi, ReferenceFrame frame, double tol = 1e-9);

// ---- quaternion --------------------------------------------------------------------------

/// E_R of the unit quaternion ξ (3×4), from ξ̇ = ½ ξ ⊗ (0, B_ω) = ½ (0, I_ω) ⊗ ξ:
///   Body:     B_ω = 2 [0 I₃] M_l(ξ)ᵀ ξ̇   (= 2 vec(ξ* ⊗ ξ̇))
///   Inertial: I_ω = 2 [0 I₃] M_r(ξ)ᵀ ξ̇   (= 2 vec(ξ̇ ⊗ ξ*))
/// Ref: [RD: 1.5], [Sola 2017, (214)]. No heap allocation.
/// @throws DomainError if ξ fails normalize_checked.
Matrix34 E_R_quaternion(const Quaternion& xi, ReferenceFrame frame);

/// Inverse map of the unit quaternion (4×3), ξ̇ = E_R⁻¹ ω, never singular:
///   Body: E_R⁻¹ = ½ M_l(ξ) [0; I₃]      Inertial: E_R⁻¹ = ½ M_r(ξ) [0; I₃]
/// Ref: [RD: 1.5]. No heap allocation.
/// @throws DomainError if ξ fails normalize_checked.
Matrix43 E_R_quaternion_inverse(const Quaternion& xi, ReferenceFrame frame);

// ---- angle-axis --------------------------------------------------------------------------

/// E_R of angle-axis χ = (θ, n) (3×4, ṅ ⊥ n; the component of ṅ along n is ignored):
///   Inertial: I_ω = n θ̇ + sin θ ṅ + (1 − cos θ) n × ṅ
///   Body:     B_ω = n θ̇ + sin θ ṅ − (1 − cos θ) n × ṅ
/// Ref: [RD: 1.3], [Sola 2017]. No heap allocation.
/// @throws DomainError if the axis fails normalize_checked.
Matrix34 E_R_angle_axis(const AngleAxis& aa, ReferenceFrame frame);

/// Inverse map of angle-axis (4×3), giving θ̇ and ṅ ⊥ n; singular at θ = 0 (mod 2π):
///   θ̇ = nᵀω,  ṅ = (sin θ (I − n nᵀ) ω ∓ (1 − cos θ) n × ω) / (2 (1 − cos θ))  (− inertial, + body)
/// Ref: [RD: 1.3]. No heap allocation unless throwing.
/// @throws DomainError naming θ when |sin(θ/2)| ≤ tol, or if the axis fails normalize_checked.
Matrix43 E_R_angle_axis_inverse(const AngleAxis& aa, ReferenceFrame frame, double tol = 1e-9);

// ---- uniform interface -------------------------------------------------------------------

/// Every rotation parametrization rodyn offers through the uniform interface.
enum class RotationParametrization {
  EulerXYZ,
  EulerXZY,
  EulerYXZ,
  EulerYZX,
  EulerZXY,
  EulerZYX,
  EulerXYX,
  EulerXZX,
  EulerYXY,
  EulerYZY,
  EulerZXZ,
  EulerZYZ,
  RotationVector,
  Quaternion
};

/// All 14 parametrizations, in enum order.
constexpr RotationParametrization kAllRotationParametrizations[14] = {
    RotationParametrization::EulerXYZ,       RotationParametrization::EulerXZY,
    RotationParametrization::EulerYXZ,       RotationParametrization::EulerYZX,
    RotationParametrization::EulerZXY,       RotationParametrization::EulerZYX,
    RotationParametrization::EulerXYX,       RotationParametrization::EulerXZX,
    RotationParametrization::EulerYXY,       RotationParametrization::EulerYZY,
    RotationParametrization::EulerZXZ,       RotationParametrization::EulerZYZ,
    RotationParametrization::RotationVector, RotationParametrization::Quaternion};

/// Number of parameters n of χ: 3 (Euler angles, rotation vector) or 4 (quaternion [w,x,y,z]).
///   n = dim χ
/// Ref: [RD: 1.2]. Never throws.
int parametrization_size(RotationParametrization p);

/// Whether p is one of the 12 Euler sequences; sets *seq to it if so (seq may be null).
///   p = Euler<seq>
/// Ref: this header. Never throws.
bool is_euler(RotationParametrization p, EulerSequence* seq = nullptr);

/// The parameters of a rotation matrix: Euler angles (euler_from_rotation), rotation vector
/// (log_so3, |φ| ≤ π) or the Shepperd quaternion [w, x, y, z] with w ≥ 0.
///   χ = χ(C)
/// Ref: [RD: 1.2]. Allocates the result (n).
/// @throws DomainError if C is not a rotation matrix.
Eigen::VectorXd parametrize(RotationParametrization p, const Matrix3& C);

/// The rotation matrix of parameters χ (a quaternion is normalized within 1e-6):
///   C = C(χ)
/// Ref: [RD: 1.2]. No heap allocation.
/// @throws SizeError if χ.size() ≠ n; DomainError if χ is not finite or a quaternion is off unit.
Matrix3 rotation_from_parameters(RotationParametrization p,
                                 const Eigen::Ref<const Eigen::VectorXd>& chi);

/// E_R (3×n) of any parametrization in the given frame:
///   ω = E_R(χ) χ̇
/// Ref: [RD: 1.3]. Allocates the result.
/// @throws SizeError if χ.size() ≠ n; DomainError if χ is not finite or a quaternion is off unit.
Eigen::MatrixXd E_R(RotationParametrization p, const Eigen::Ref<const Eigen::VectorXd>& chi,
                    ReferenceFrame f);

/// Inverse map (n×3) of any parametrization in the given frame:
///   χ̇ = E_R⁻¹(χ) ω
/// Ref: [RD: 1.3, 2.4 Analytical Jacobian J_A = [J_P; E_R⁻¹ J_R]]. Allocates the result.
/// @throws SizeError if χ.size() ≠ n; DomainError at a singularity (Euler gimbal lock with
///         kEulerSingularityTol, |φ| = 2πk within 1e-9), naming the parametrization and angle.
Eigen::MatrixXd E_R_inverse(RotationParametrization p, const Eigen::Ref<const Eigen::VectorXd>& chi,
                            ReferenceFrame f);

/// The name of a parametrization: "XYZ", ..., "ZYZ", "rotation_vector", "quaternion".
///   rotation_parametrization_from_string(to_string(p)) = p
/// Ref: this header. Never throws (except std::bad_alloc).
std::string to_string(RotationParametrization p);

/// The parametrization of a name: an Euler sequence "XYZ", ..., "ZYZ" (also "EulerZYX"),
/// "rotation_vector" or "quaternion".
///   p = rotation_parametrization_from_string(name)
/// Ref: this header.
/// @throws NameError naming the unknown string and listing the valid names.
RotationParametrization rotation_parametrization_from_string(const std::string& name);

}  // namespace rodyn
