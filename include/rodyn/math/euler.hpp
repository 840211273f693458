#pragma once
/// Euler angles χ = (χ1, χ2, χ3) of all 12 sequences (6 Tait-Bryan, 6 proper Euler).
///
/// Naming: a sequence "ABC" means the product of elementary rotations in that order about the
/// successively rotated (intrinsic) axes,
///   C(χ) = C_A(χ1) · C_B(χ2) · C_C(χ3),
/// e.g. ZYX (yaw-pitch-roll, Tait-Bryan): C = C_z(ψ) C_y(θ) C_x(φ) with χ = (ψ, θ, φ);
/// XYZ (Cardan): C = C_x C_y C_z; ZYZ (proper): C = C_z C_y C_z. (The same matrix read as
/// extrinsic rotations about fixed axes has the reversed sequence.)
///
/// Ranges returned by euler_from_rotation: χ1, χ3 ∈ (−π, π]; χ2 ∈ [−π/2, π/2] for Tait-Bryan
/// sequences, χ2 ∈ [0, π] for proper Euler sequences.
///
/// Gimbal lock (Tait-Bryan |cos χ2| = 0, proper sin χ2 = 0): only χ1 ± χ3 is determined.
/// rodyn's deterministic choice: χ3 = 0 and χ1 absorbs the whole rotation about the locked axis.
/// Ref: [RD: 1.2 Euler angles], [Diebel 2006, "Representing attitude"].

#include <string>

#include "rodyn/math/rotation.hpp"
#include "rodyn/math/types.hpp"

namespace rodyn {

/// The 12 Euler sequences; Tait-Bryan (three distinct axes) first, then proper (first = last).
enum class EulerSequence { XYZ, XZY, YXZ, YZX, ZXY, ZYX, XYX, XZX, YXY, YZY, ZXZ, ZYZ };

/// Threshold of euler_from_rotation's gimbal-lock branch: the lock is taken when
/// |cos χ2| (Tait-Bryan) or |sin χ2| (proper), computed from C, is ≤ 1e-14 — above the
/// rounding noise (≲ 5e-16) of a matrix built at the lock. Setting χ3 = 0 there costs at most
/// 1e-14·|χ3| in C; outside the branch C(χ) reproduces C to rounding error (χ3 is computed
/// from the residual).
constexpr double kEulerGimbalLockTol = 1e-14;

/// Default singularity tolerance for is_gimbal_lock and the inverse E_R maps: |cos χ2| or
/// |sin χ2| ≤ 1e-9 (E_R⁻¹ entries would exceed 1e9).
constexpr double kEulerSingularityTol = 1e-9;

/// All 12 sequences, in enum order (for loops in tests and tools).
constexpr EulerSequence kAllEulerSequences[12] = {
    EulerSequence::XYZ, EulerSequence::XZY, EulerSequence::YXZ, EulerSequence::YZX,
    EulerSequence::ZXY, EulerSequence::ZYX, EulerSequence::XYX, EulerSequence::XZX,
    EulerSequence::YXY, EulerSequence::YZY, EulerSequence::ZXZ, EulerSequence::ZYZ};

/// The three axes (first, second, third) of a sequence, e.g. ZYX → (Z, Y, X).
///   C(χ) = C_{a1}(χ1) C_{a2}(χ2) C_{a3}(χ3)
/// Ref: [RD: 1.2 Euler angles]. No heap allocation.
void euler_axes(EulerSequence seq, Axis axes[3]);

/// Whether the sequence is a proper Euler sequence (first axis = third axis, e.g. ZYZ).
///   proper ⇔ a1 = a3
/// Ref: [RD: 1.2 Euler angles]. No heap allocation.
bool is_proper_euler(EulerSequence seq);

/// Rotation matrix of Euler angles χ = (χ1, χ2, χ3) of the given sequence:
///   C(χ) = C_{a1}(χ1) · C_{a2}(χ2) · C_{a3}(χ3)
/// Ref: [RD: 1.2 Euler angles]. No heap allocation.
/// @throws DomainError if χ is not finite.
Matrix3 rotation_from_euler(EulerSequence seq, const Vector3& chi);

/// Euler angles of a rotation matrix, ranges and gimbal-lock choice as in this header's top:
///   χ = argmin over the documented range with C(χ) = C (χ3 = 0 at gimbal lock)
/// e.g. ZYX: χ = (atan2(c21, c11), atan2(−c31, √(c32² + c33²)), atan2(c32, c33)).
/// χ3 is computed from the residual C_{a2}(χ2)ᵀ C_{a1}(χ1)ᵀ C so that C(χ) reproduces C to
/// rounding error even arbitrarily close to gimbal lock.
/// Ref: [RD: 1.2 Euler angles], [Diebel 2006]. No heap allocation.
/// @throws DomainError if C is not a rotation matrix (check_rotation_matrix, kRotationMatrixTol).
Vector3 euler_from_rotation(EulerSequence seq, const Matrix3& C);

/// Whether χ is at (within tol of) the sequence's singularity, where E_R is rank 2:
///   Tait-Bryan: |cos χ2| ≤ tol;   proper: |sin χ2| ≤ tol
/// Ref: [RD: 1.3 gimbal lock]. No heap allocation; never throws.
bool is_gimbal_lock(EulerSequence seq, const Vector3& chi, double tol = kEulerSingularityTol);

/// The sequence's name: "XYZ", ..., "ZYZ".
///   to_string(EulerSequence::ZYX) = "ZYX"
/// Ref: this header. Never throws (except std::bad_alloc).
std::string to_string(EulerSequence seq);

/// The sequence of a name "XYZ", ..., "ZYZ" (upper case, exactly three letters).
///   euler_sequence_from_string(to_string(s)) = s
/// Ref: this header.
/// @throws NameError naming the unknown string and listing the 12 valid names.
EulerSequence euler_sequence_from_string(const std::string& name);

}  // namespace rodyn
