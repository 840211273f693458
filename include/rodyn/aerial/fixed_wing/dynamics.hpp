#pragma once
/// Six-degree-of-freedom equations of motion of a fixed-wing aircraft (Beard ch. 3), NED
/// inertial frame N and body FRD frame B (fixed_wing.hpp), state
///   x = (p_n, p_e, p_d, u, v, w, attitude, p, q, r)
///   N_ṗ = C_NB (u, v, w)                                   (position, NED)
///   u̇ = r v − q w + f_x/m,  v̇ = p w − r u + f_y/m,  ẇ = q u − p v + f_z/m
///   ṗ = Γ1 p q − Γ2 q r + Γ3 ℓ + Γ4 n
///   q̇ = Γ5 p r − Γ6 (p² − r²) + m_y/Jy
///   ṙ = Γ7 p q − Γ1 q r + Γ4 ℓ + Γ8 n
/// Attitude, two forms:
///   Euler (φ, θ, ψ), C_NB = C_z(ψ) C_y(θ) C_x(φ):
///     φ̇ = p + (q sφ + r cφ) tθ,  θ̇ = q cφ − r sφ,  ψ̇ = (q sφ + r cφ)/cθ   (singular at θ = ±90°)
///   quaternion ξ_NB [w, x, y, z]:  ξ̇ = ½ ξ ⊗ (0, B_ω)
/// rodyn's world frame W (z up): W_r = P N_r, C_WF = P C_NB P with P = diag(1, −1, −1)
/// (x north, y west, z up; F = body FLU = P·B); altitude h = −p_d.
/// Ref: [Beard & McLain 2012, eq. 3.14–3.17, app. B (quaternions)].

#include "rodyn/aerial/fixed_wing/aero.hpp"
#include "rodyn/math/quaternion.hpp"

namespace rodyn {

constexpr int kFixedWingNx = 12;  ///< Euler-form state size
constexpr int kFixedWingNu = 4;   ///< control size (δ_e, δ_a, δ_r, δ_t)
using Vector12 = Eigen::Matrix<double, 12, 1>;

/// |cos θ| below which the Euler kinematic equation is refused (θ = ±90° gimbal lock).
constexpr double kFixedWingEulerSingularityTol = 1e-6;

/// Flight state, quaternion attitude (the simulation form).
struct FixedWingState {
  Vector3 N_p = Vector3::Zero();      ///< (p_n, p_e, p_d) (m), NED
  Vector3 B_v = Vector3::Zero();      ///< (u, v, w) (m/s): CoM velocity w.r.t. N, body FRD
  Quaternion xi_NB;                   ///< attitude ξ_NB [w, x, y, z] (body FRD → NED)
  Vector3 B_omega = Vector3::Zero();  ///< (p, q, r) (rad/s), body FRD
};

/// Flight state, Euler-angle attitude; vector layout (Beard's order)
///   x = (p_n, p_e, p_d, u, v, w, φ, θ, ψ, p, q, r).
struct FixedWingEulerState {
  Vector3 N_p = Vector3::Zero();      ///< (p_n, p_e, p_d) (m)
  Vector3 B_v = Vector3::Zero();      ///< (u, v, w) (m/s), body FRD
  Vector3 Theta = Vector3::Zero();    ///< (φ, θ, ψ) roll, pitch, yaw (rad)
  Vector3 B_omega = Vector3::Zero();  ///< (p, q, r) (rad/s)
  Vector12 vector() const;
  static FixedWingEulerState from_vector(const Vector12& x);
};

/// Derivative of a FixedWingState.
struct FixedWingStateDot {
  Vector3 dp = Vector3::Zero();      ///< N_ṗ (m/s)
  Vector3 dv = Vector3::Zero();      ///< (u̇, v̇, ẇ) (m/s²)
  Vector4 dxi = Vector4::Zero();     ///< ξ̇ [w, x, y, z]
  Vector3 domega = Vector3::Zero();  ///< (ṗ, q̇, ṙ) (rad/s²)
};

/// Derivative of a FixedWingEulerState (same vector layout).
struct FixedWingEulerStateDot {
  Vector3 dp = Vector3::Zero();
  Vector3 dv = Vector3::Zero();
  Vector3 dTheta = Vector3::Zero();  ///< (φ̇, θ̇, ψ̇)
  Vector3 domega = Vector3::Zero();
  Vector12 vector() const;
};

/// Attitude matrix of roll-pitch-yaw angles Θ = (φ, θ, ψ):
///   C_NB = C_z(ψ) C_y(θ) C_x(φ)
/// Ref: [Beard & McLain 2012, eq. 2.3]. No heap allocation.
Matrix3 C_NB_from_euler(const Vector3& Theta);

/// Euler-angle rates from body rates:
///   (φ̇, θ̇, ψ̇) = [1 sφtθ cφtθ; 0 cφ −sφ; 0 sφ/cθ cφ/cθ] (p, q, r)
/// Ref: [Beard & McLain 2012, eq. 3.3]. No heap allocation unless throwing.
/// @throws DomainError "θ = … : Euler kinematics singular" when |cos θ| < 1e-6.
Vector3 euler_rates(const Vector3& Theta, const Vector3& B_omega);

/// Equations of motion, quaternion attitude (header equations). The quaternion is used
/// normalized (a copy; DomainError when ‖ξ‖ is off by more than 1e-6).
///   ẋ = f(x, δ, wind)
/// Ref: this header. No heap allocation unless throwing.
/// @throws DomainError as air_data (V_a = 0) or for a non-unit quaternion.
FixedWingStateDot fixed_wing_dynamics(const FixedWing& aircraft, const FixedWingState& x,
                                      const FixedWingControls& controls,
                                      const FixedWingWind& wind = {});

/// Equations of motion, Euler attitude (header equations). Ref: this header.
/// No heap allocation unless throwing.
/// @throws DomainError at θ = ±90° (euler_rates) or V_a = 0.
FixedWingEulerStateDot fixed_wing_dynamics(const FixedWing& aircraft, const FixedWingEulerState& x,
                                           const FixedWingControls& controls,
                                           const FixedWingWind& wind = {});

/// One classical RK4 step of length dt, controls held; the quaternion is renormalized after
/// the step (a change of O(dt⁵)):
///   x(t + dt) = RK4(f, x(t), δ, dt),  ξ ← ξ/‖ξ‖
/// Ref: [Hairer, Nørsett, Wanner, I.1]. No heap allocation.
/// @throws DomainError if dt ≤ 0 or not finite, as fixed_wing_dynamics otherwise.
void fixed_wing_rk4_step(const FixedWing& aircraft, FixedWingState& x,
                         const FixedWingControls& controls, double dt,
                         const FixedWingWind& wind = {});

/// One classical RK4 step of the Euler-angle form (same contract; ψ is not wrapped).
void fixed_wing_rk4_step(const FixedWing& aircraft, FixedWingEulerState& x,
                         const FixedWingControls& controls, double dt,
                         const FixedWingWind& wind = {});

/// Euler form of a quaternion state: (φ, θ, ψ) = ZYX angles of C(ξ_NB). No heap allocation.
FixedWingEulerState to_euler_state(const FixedWingState& x);
/// Quaternion form of an Euler state: ξ_NB = quaternion of C_NB_from_euler(Θ).
FixedWingState to_quaternion_state(const FixedWingEulerState& x);

/// rodyn world position (z up) of a NED position: W_r = P N_p, P = diag(1, −1, −1).
Vector3 world_from_ned(const Vector3& N_p);
/// NED position of a world position: N_p = P W_r.
Vector3 ned_from_world(const Vector3& W_r);
/// World attitude of the FLU body: C_WF = P C_NB P. No heap allocation.
Matrix3 world_attitude(const Matrix3& C_NB);
/// World attitude as a quaternion: ξ_WF = (w, x, −y, −z) of ξ_NB (conjugation by P = C_x(π)).
Quaternion world_attitude(const Quaternion& xi_NB);
/// Altitude h = −p_d (m).
inline double altitude(const FixedWingState& x) { return -x.N_p.z(); }
/// Course angle χ = atan2(ṗ_e, ṗ_n) of the ground velocity (rad).
double course_angle(const FixedWingState& x);

}  // namespace rodyn
