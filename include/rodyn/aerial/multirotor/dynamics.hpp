#pragma once
/// Rigid-body flight dynamics of a multirotor (body-frame Newton–Euler about the CoM):
///   m B_v̇ + B_ω × m B_v = B_F = (0, 0, Σ T_i) + m C_IBᵀ I_g − D B_v + C_IBᵀ I_F_ext
///   Θ B_ω̇ + B_ω × Θ B_ω = B_M = (M_x, M_y, M_z) of A ω² + B_M_ext
///   I_ṙ = C_IB B_v,   ξ̇_IB = ½ ξ_IB ⊗ (0, B_ω)
///   ω̇_i = (clamp(ω_cmd,i) − ω_i)/τ_m  (τ_m > 0),   ω_i = clamp(ω_cmd,i)  (τ_m = 0)
/// Rotor gyroscopic and blade-flapping effects are not modelled.
/// State convention: B_v in BODY axes (as the equations above); world_velocity() gives I_v.
/// Ref: [notes §6 Rotorcraft], [RD: 4.2 single rigid body], [Mahony, Kumar, Corke 2012].

#include "rodyn/aerial/multirotor/multirotor.hpp"
#include "rodyn/math/quaternion.hpp"

namespace rodyn {

/// Flight state.
struct MultirotorState {
  Vector3 r = Vector3::Zero();  ///< I_r_IB (m): CoM position, world axes
  Quaternion xi;                ///< ξ_IB [w, x, y, z]: attitude
  Vector3 v = Vector3::Zero();  ///< B_v (m/s): CoM velocity, BODY axes
  Vector3 w = Vector3::Zero();  ///< B_ω_IB (rad/s), body axes
  RotorVector omega;            ///< rotor speeds ω_i (rad/s), n entries

  MultirotorState() = default;
  /// At rest at the origin with all rotors at speed omega0.
  explicit MultirotorState(const Multirotor& vehicle, double omega0 = 0.0)
      : omega(RotorVector::Constant(vehicle.n, omega0)) {}
};

/// Time derivative of a MultirotorState (attitude part as B_ω).
struct MultirotorStateDot {
  Vector3 dr = Vector3::Zero();  ///< I_ṙ = C B_v
  Vector3 w = Vector3::Zero();   ///< B_ω (ξ̇ = ½ ξ ⊗ (0, B_ω))
  Vector3 dv = Vector3::Zero();  ///< B_v̇
  Vector3 dw = Vector3::Zero();  ///< B_ω̇
  RotorVector domega;            ///< ω̇_i (zero when τ_m = 0)
};

/// External disturbance: a force in world axes and a moment in body axes, both at the CoM.
struct MultirotorDisturbance {
  Vector3 I_F = Vector3::Zero();
  Vector3 B_M = Vector3::Zero();
};

/// World-frame CoM velocity: I_v = C_IB B_v. No heap allocation.
Vector3 world_velocity(const MultirotorState& x);

/// Right-hand side of the flight dynamics (header equations) for rotor commands ω_cmd (n):
///   ẋ = f(x, ω_cmd)
/// With τ_m = 0 the thrust uses clamp(ω_cmd); with τ_m > 0 it uses the state's ω (clamped).
/// Ref: this header. No heap allocation.
/// @throws SizeError if ω_cmd or x.omega has size ≠ n.
MultirotorStateDot multirotor_dynamics(const Multirotor& vehicle, const MultirotorState& x,
                                       const RotorVector& omega_cmd,
                                       const MultirotorDisturbance& dist = {});

/// One classical RK4 step of length dt, the attitude integrated on SO(3) (RKMK: stages in the
/// local coordinates θ of ξ = ξ₀ ⊗ exp(θ), θ̇ = J_r⁻¹(θ) B_ω, so ξ stays unit exactly):
///   x(t + dt) = RK4(f, x(t), ω_cmd, dt);  rotor speeds clamped to [ω_min, ω_max] after the step
/// Ref: [Munthe-Kaas 1998], [Hairer, Lubich, Wanner 2006, IV.8]. No heap allocation.
/// @throws SizeError as multirotor_dynamics; DomainError if dt ≤ 0 or not finite.
void multirotor_rk4_step(const Multirotor& vehicle, MultirotorState& x,
                         const RotorVector& omega_cmd, double dt,
                         const MultirotorDisturbance& dist = {});

}  // namespace rodyn
