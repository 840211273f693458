#pragma once
/// Fixed-wing aerodynamics: air data (V_a, α, β), stability and wind axes, the lift/drag model
/// with post-stall blending, body forces and moments (aero + gravity + propeller; the electric
/// motor / propeller model is propulsion.hpp).
///
/// Frames: N = NED inertial, B = body FRD (fixed_wing.hpp). Stability axes S (x along the
/// projection of the relative wind on the B x–z plane) and wind axes W (x along the relative
/// wind), written out below; B_v_r = C_BW(α, β) (V_a, 0, 0).
/// Wind (Beard ch. 4): steady wind N_w_s in NED plus a gust B_w_g in body axes,
///   B_w = C_NBᵀ N_w_s + B_w_g,   B_v_r = B_v − B_w = (u_r, v_r, w_r)
///   V_a = ‖B_v_r‖,  α = atan2(w_r, u_r),  β = asin(v_r / V_a)
/// Ref: [Beard & McLain 2012, ch. 2.3–2.4, 4], propeller supplement (2019 update of ch. 4).

#include "rodyn/aerial/fixed_wing/fixed_wing.hpp"
#include "rodyn/aerial/fixed_wing/propulsion.hpp"

namespace rodyn {

/// Control inputs: elevator, aileron, rudder (rad, book sign conventions) and throttle (0..1).
/// Vector order everywhere (B matrices, trim): u = (δ_e, δ_a, δ_r, δ_t).
struct FixedWingControls {
  double delta_e = 0.0;
  double delta_a = 0.0;
  double delta_r = 0.0;
  double delta_t = 0.0;
  Vector4 vector() const { return {delta_e, delta_a, delta_r, delta_t}; }
  static FixedWingControls from_vector(const Vector4& u) { return {u[0], u[1], u[2], u[3]}; }
};

/// Wind: steady part in NED axes and gust in body axes (m/s).
struct FixedWingWind {
  Vector3 N_w_s = Vector3::Zero();  ///< steady wind (w_n, w_e, w_d), NED
  Vector3 B_w_g = Vector3::Zero();  ///< gust (u_wg, v_wg, w_wg), body FRD
};

/// Air data relative to the air mass.
struct AirData {
  double V_a = 0.0;                 ///< airspeed (m/s)
  double alpha = 0.0;               ///< angle of attack α (rad)
  double beta = 0.0;                ///< sideslip β (rad)
  Vector3 B_v_r = Vector3::Zero();  ///< air-relative velocity (u_r, v_r, w_r), body FRD
};

/// Everything the force model produces, in body FRD axes about the CoM.
struct FixedWingForces {
  Vector3 F = Vector3::Zero();  ///< total force (f_x, f_y, f_z) (N): gravity + aero + thrust
  Vector3 M = Vector3::Zero();  ///< total moment (ℓ, m, n) (N m): aero + propeller torque
  double V_a = 0.0, alpha = 0.0, beta = 0.0;  ///< air data (m/s, rad, rad)
  double T_p = 0.0;                           ///< propeller thrust (N), along +B_x
  double Q_p = 0.0;    ///< propeller torque (N m); the body feels −Q_p about B_x
  double Omega = 0.0;  ///< propeller speed Ω (rad/s)
};

/// Body-from-stability rotation: B_x = C_BS(α) S_x.
///   C_BS(α) = [cα 0 −sα; 0 1 0; sα 0 cα]
/// Ref: [Beard & McLain 2012, eq. 2.4]. No heap allocation.
Matrix3 C_BS(double alpha);

/// Body-from-wind rotation: B_x = C_BW(α, β) W_x, so B_v_r = C_BW (V_a, 0, 0).
///   C_BW(α, β) = C_BS(α) C_SW(β),  C_SW(β) = [cβ −sβ 0; sβ cβ 0; 0 0 1]
/// Ref: [Beard & McLain 2012, eq. 2.5–2.6]. No heap allocation.
Matrix3 C_BW(double alpha, double beta);

/// Air data from the body velocity, attitude and wind (header equations).
///   B_v_r = B_v − (C_NBᵀ N_w_s + B_w_g),  V_a = ‖B_v_r‖, α = atan2(w_r, u_r), β = asin(v_r/V_a)
/// Ref: [Beard & McLain 2012, eq. 2.8, 4.20]. No heap allocation unless throwing.
/// @param B_v  body velocity (u, v, w) w.r.t. N, body axes (m/s)
/// @param C_NB attitude (body FRD → NED)
/// @throws DomainError when V_a ≤ 1e-6 m/s (α, β undefined).
AirData air_data(const Vector3& B_v, const Matrix3& C_NB, const FixedWingWind& wind = {});

/// Lift coefficient with Beard's sigmoid blend between the linear model and a flat plate:
///   C_L(α) = (1 − σ(α)) (C_L_0 + C_L_α α) + σ(α) 2 sign(α) sin²α cos α
///   σ(α) = (1 + e^{−M(α−α0)} + e^{M(α+α0)}) / ((1 + e^{−M(α−α0)}) (1 + e^{M(α+α0)}))
/// Continuous (and smooth) in α; σ ≈ 0 for |α| ≪ α0. Exponents are clamped at ±700 (no
/// overflow; σ is then 1 to rounding).
/// Ref: [Beard & McLain 2012, eq. 4.9–4.10]. No heap allocation.
double lift_coefficient(const FixedWing& aircraft, double alpha);

/// Stall blending function σ(α) of lift_coefficient (0 attached flow, 1 flat plate).
/// Ref: [Beard & McLain 2012, eq. 4.10]. No heap allocation.
double stall_blending(const FixedWing& aircraft, double alpha);

/// Drag coefficient: rodyn uses the book's quadratic polar (the nonlinear model; the linear
/// C_D_0 + C_D_α α alternative is not used):
///   C_D(α) = C_D_p + (C_L_0 + C_L_α α)² / (π e AR)
/// Ref: [Beard & McLain 2012, eq. 4.11]. No heap allocation.
double drag_coefficient(const FixedWing& aircraft, double alpha);

/// Total body force and moment (gravity + aerodynamics + propeller), body FRD, about the CoM:
///   q̄ = ½ ρ V_a² S
///   f = m C_NBᵀ (0, 0, g) + f_aero + (T_p, 0, 0), per axis:
///   f_x = −mg sθ + q̄ [C_X(α) + C_X_q(α) c q/(2V_a) + C_X_δe(α) δ_e] + T_p
///   f_y = mg cθ sφ + q̄ [C_Y_0 + C_Y_β β + C_Y_p b p/(2V_a) + C_Y_r b r/(2V_a) + C_Y_δa δ_a + C_Y_δr δ_r]
///   f_z = mg cθ cφ + q̄ [C_Z(α) + C_Z_q(α) c q/(2V_a) + C_Z_δe(α) δ_e]
///   C_X = −C_D cα + C_L sα, C_Z = −C_D sα − C_L cα (likewise the q and δ_e terms)
///   ℓ = q̄ b [C_ℓ_0 + C_ℓ_β β + C_ℓ_p b p/(2V_a) + C_ℓ_r b r/(2V_a) + C_ℓ_δa δ_a + C_ℓ_δr δ_r] − Q_p
///   m = q̄ c [C_m_0 + C_m_α α + C_m_q c q/(2V_a) + C_m_δe δ_e]
///   n = q̄ b [C_n_0 + C_n_β β + C_n_p b p/(2V_a) + C_n_r b r/(2V_a) + C_n_δa δ_a + C_n_δr δ_r]
/// (gravity written with Euler angles; computed as m C_NBᵀ (0, 0, g)). Controls are used as
/// given (no clamping: limits are the autopilot's and the trim's business).
/// Ref: [Beard & McLain 2012, eq. 4.18–4.20], propeller supplement. No heap allocation.
/// @param B_v     body velocity (u, v, w) (m/s), body axes
/// @param B_omega body rates (p, q, r) (rad/s)
/// @param C_NB    attitude (body → NED)
/// @throws DomainError as air_data.
FixedWingForces fixed_wing_forces(const FixedWing& aircraft, const Vector3& B_v,
                                  const Vector3& B_omega, const Matrix3& C_NB,
                                  const FixedWingControls& controls,
                                  const FixedWingWind& wind = {});

}  // namespace rodyn
