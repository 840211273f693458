#pragma once
/// Multirotor flight controllers (axes as multirotor.hpp: world z up, body z = thrust axis):
/// geometric attitude control on SO(3), the Tait-Bryan (ZYX) attitude controller of the
/// lecture with J_r, altitude control, cascaded position control and flat-output references
/// (quintic rest-to-rest, JointTrajectory samples on (x, y, z, ψ)).
/// Gains are inertia/mass-normalized (units 1/s², 1/s), so one set suits vehicles of any size:
///   B_M = Θ (−k_R e_R − k_ω e_ω) + B_ω × Θ B_ω,    a_cmd = a_d + K_p e_r + K_d e_v
/// Ref: [Lee, Leok, McClamroch 2010], [notes §6 Rotorcraft], [Mellinger, Kumar 2011].

#include "rodyn/aerial/multirotor/allocation.hpp"
#include "rodyn/aerial/multirotor/dynamics.hpp"

namespace rodyn {

struct JointSample;

/// Attitude error of Lee et al. (R = C_IB, R_d the desired attitude):
///   e_R = ½ vee(R_dᵀ R − Rᵀ R_d)   (= sin θ n for a rotation by θ about n, |e_R| ≤ 1)
/// Ref: [Lee, Leok, McClamroch 2010, (10)]. No heap allocation.
Vector3 attitude_error_so3(const Matrix3& R, const Matrix3& R_d);

/// Geometric SO(3) attitude controller (ω_d = ω̇_d = 0 unless given; desired rates body axes):
///   e_ω = B_ω − Rᵀ R_d ω_d,  B_M = Θ (−k_R e_R − k_ω e_ω) + B_ω × Θ B_ω
/// Ref: [Lee, Leok, McClamroch 2010, (11)] (inertia-scaled gains). No heap allocation.
Vector3 attitude_control_so3(const Multirotor& vehicle, const MultirotorState& x,
                             const Matrix3& R_d, const Vector3& k_R, const Vector3& k_w,
                             const Vector3& w_d = Vector3::Zero());

/// Lecture's Tait-Bryan body map for roll-pitch-yaw χ_r = (φ, θ, ψ), C = C_z(ψ) C_y(θ) C_x(φ):
///   B_ω = J_r χ̇_r,   J_r = [1 0 −sθ; 0 cφ sφcθ; 0 −sφ cφcθ]
/// (the notes print sφcθ in the (3,3) entry: a typo, it is cφcθ). Equals E_R_euler(ZYX,
/// (ψ, θ, φ), Body) with its columns reversed. Ref: [notes §6], [RD: 1.3]. No heap allocation.
Matrix3 tait_bryan_J_r(const Vector3& rpy);

/// Outcome flag of the Tait-Bryan controller.
enum class TaitBryanStatus { Ok, GimbalLock };

/// Tait-Bryan attitude controller: PD on the wrapped roll-pitch-yaw error through J_r (no
/// inverse needed) — ω_cmd = J_r (K_p (χ_d − χ)),  B_M = Θ K_d (ω_cmd − B_ω) + B_ω × Θ B_ω.
/// Near θ = ±90° (|cos θ| ≤ gimbal_tol) χ is ill-defined: *status = GimbalLock (the moment is
/// still computed from the Euler angles euler_from_rotation returns there).
/// Ref: [notes §6 Rotorcraft]. No heap allocation.
Vector3 attitude_control_tait_bryan(const Multirotor& vehicle, const MultirotorState& x,
                                    const Vector3& rpy_d, const Vector3& k_p, const Vector3& k_d,
                                    TaitBryanStatus* status = nullptr, double gimbal_tol = 1e-3);

/// Altitude controller with tilt compensation (R₃₃ = (C_IB)_zz, floored at 0.2):
///   T = m (|g| + z̈_d + k_p (z_d − z) + k_d (ż_d − ż)) / R₃₃
/// Ref: [notes §6], [Mahony, Kumar, Corke 2012]. No heap allocation.
double altitude_control(const Multirotor& vehicle, const MultirotorState& x, double z_d,
                        double dz_d, double ddz_d, double k_p, double k_d);

/// Flat-output reference: position, velocity, acceleration, jerk (world), yaw ψ and rate.
struct FlatOutput {
  Vector3 r = Vector3::Zero(), v = Vector3::Zero(), a = Vector3::Zero();
  Vector3 j = Vector3::Zero();  ///< jerk, used for the body-rate feed-forward
  double yaw = 0.0, yaw_rate = 0.0;
};

/// Rest-to-rest quintic from (r0, ψ0) to (r1, ψ1) over T (zero end velocities/accelerations):
///   s(τ) = 10τ³ − 15τ⁴ + 6τ⁵, τ = clamp(t/T, 0, 1),  p(t) = p0 + (p1 − p0) s(τ)  (and ṗ, p̈, p⃛)
/// Ref: [Siciliano 2009, (4.5)]. No heap allocation.
/// @throws DomainError if T ≤ 0.
FlatOutput quintic_flat_output(const Vector3& r0, double yaw0, const Vector3& r1, double yaw1,
                               double T, double t);

/// Flat output of a JointTrajectory sample on the 4 coordinates (x, y, z, ψ), with the jerk
/// for the body-rate feed-forward when the sample carries it (s.ddu of size 4; else zero):
///   r = q[0:3], ψ = q[3], v = u[0:3], a = u̇[0:3], j = u⃛[0:3]
/// Ref: include/rodyn/ik/trajectory.hpp. No heap allocation.
/// @throws SizeError if the sample is not of size 4.
FlatOutput flat_output_from_sample(const JointSample& s);

/// Gains of the cascaded position controller (all mass/inertia-normalized).
struct PositionControlGains {
  Vector3 k_p{6.0, 6.0, 8.0};       ///< position (1/s²)
  Vector3 k_d{4.5, 4.5, 5.0};       ///< velocity (1/s)
  Vector3 k_R{120.0, 120.0, 40.0};  ///< attitude (1/s²)
  Vector3 k_w{22.0, 22.0, 12.0};    ///< body rate (1/s)
  double max_tilt = 0.8;            ///< limit on the angle of the thrust direction (rad)
};

/// Output of the position controller.
struct MultirotorCommand {
  Vector4 wrench = Vector4::Zero();   ///< requested (T, M_x, M_y, M_z)
  Matrix3 R_d = Matrix3::Identity();  ///< desired attitude
  Allocation allocation;              ///< rotor speeds and achieved wrench
};

/// Cascaded position controller (Lee et al.): desired force, then attitude, then allocation:
///   F_d = m (a_d + K_p (r_d − r) + K_d (v_d − I_v) − I_g)  (tilt limited),  T = F_d · R e₃
///   b₃ = F_d/|F_d|,  b₂ = b₃ × (cψ_d, sψ_d, 0) / |·|,  b₁ = b₂ × b₃,  R_d = [b₁ b₂ b₃]
///   h_ω = m (j_d − (b₃·j_d) b₃)/|F_d|,  ω_d = (−h_ω·b₂, h_ω·b₁, ψ̇_d b₃·e_z)  (desired axes)
///   B_M = attitude_control_so3(R_d, ω_d),  ω = allocate(T, B_M)
/// Ref: [Lee, Leok, McClamroch 2010, (12)-(16)], [Mellinger, Kumar 2011, (7)] (ω_d). No heap allocation.
MultirotorCommand position_control(const Multirotor& vehicle, const MultirotorState& x,
                                   const FlatOutput& ref, const PositionControlGains& gains = {});

}  // namespace rodyn
