#pragma once
/// Fixed-wing aircraft description: mass properties, geometry, aerodynamic stability and
/// control derivatives, electric motor + propeller, control-surface limits.
///
/// Frames (as the book, so published coefficients keep their signs; docs/fixed_wing.md):
///   N  inertial NED frame: x north, y east, z down; gravity N_g = (0, 0, +g)
///   B  body FRD frame: origin at the CoM, x forward (nose), y right (wing), z down
/// rodyn's world frame W is z-up: W = P·N with P = diag(1, −1, −1) (x north, y west, z up),
/// and the FLU body frame is P·B (conversions in dynamics.hpp).
/// Inertia: Jx, Jy, Jz, Jxz of the book, J_B = [Jx 0 −Jxz; 0 Jy 0; −Jxz 0 Jz] (FRD axes).
/// Ref: [Beard & McLain 2012, ch. 3–4, app. E], the propeller supplement (2019 update of ch. 4).

#include <string>

#include "rodyn/math/types.hpp"

namespace rodyn {


/// Beard's inertia constants Γ, Γ1..Γ8 (computed once from Jx, Jy, Jz, Jxz):
///   Γ = JxJz − Jxz², Γ1 = Jxz(Jx − Jy + Jz)/Γ, Γ2 = (Jz(Jz − Jy) + Jxz²)/Γ, Γ3 = Jz/Γ,
///   Γ4 = Jxz/Γ, Γ5 = (Jz − Jx)/Jy, Γ6 = Jxz/Jy, Γ7 = ((Jx − Jy)Jx + Jxz²)/Γ, Γ8 = Jx/Γ
struct FixedWingGamma {
  double G = 0.0, G1 = 0.0, G2 = 0.0, G3 = 0.0, G4 = 0.0, G5 = 0.0, G6 = 0.0, G7 = 0.0, G8 = 0.0;
};

/// A fixed-wing aircraft. Units SI; angles in rad; coefficients dimensionless (per rad).
/// Fields named as the book's symbols (C_ell = C_l, the rolling-moment coefficient).
struct FixedWing {
  std::string name;
  // ---- mass properties -----------------------------------------------------------------
  double mass = 0.0;                               ///< m (kg)
  double Jx = 0.0, Jy = 0.0, Jz = 0.0, Jxz = 0.0;  ///< (kg m²), body FRD axes, as published
  double gravity = 9.81;                           ///< g (m/s²), along +N_z (down)
  double rho = 1.2682;                             ///< ρ air density (kg/m³), constant
  // ---- geometry ------------------------------------------------------------------------
  double S = 0.0;       ///< wing area (m²)
  double b = 0.0;       ///< span (m)
  double c = 0.0;       ///< mean chord (m)
  double e = 0.9;       ///< Oswald efficiency factor
  double AR = 0.0;      ///< aspect ratio b²/S (derived by finalize_fixed_wing)
  double S_prop = 0.0;  ///< propeller disc area (m²), informative
  // ---- longitudinal coefficients ---------------------------------------------------------
  double C_L_0 = 0.0, C_D_0 = 0.0, C_m_0 = 0.0;
  double C_L_alpha = 0.0, C_D_alpha = 0.0, C_m_alpha = 0.0;
  double C_L_q = 0.0, C_D_q = 0.0, C_m_q = 0.0;
  double C_L_delta_e = 0.0, C_D_delta_e = 0.0, C_m_delta_e = 0.0;
  double M = 50.0;        ///< stall blending sharpness of σ(α) (1/rad)
  double alpha0 = 0.47;   ///< stall angle α0 (rad)
  double epsilon = 0.16;  ///< ε of the book's parameter table (informative, unused)
  double C_D_p = 0.0;     ///< parasitic drag of the quadratic polar
  // ---- lateral coefficients ----------------------------------------------------------------
  double C_Y_0 = 0.0, C_ell_0 = 0.0, C_n_0 = 0.0;
  double C_Y_beta = 0.0, C_ell_beta = 0.0, C_n_beta = 0.0;
  double C_Y_p = 0.0, C_ell_p = 0.0, C_n_p = 0.0;
  double C_Y_r = 0.0, C_ell_r = 0.0, C_n_r = 0.0;
  double C_Y_delta_a = 0.0, C_ell_delta_a = 0.0, C_n_delta_a = 0.0;
  double C_Y_delta_r = 0.0, C_ell_delta_r = 0.0, C_n_delta_r = 0.0;
  // ---- propulsion: electric motor + fixed-pitch propeller -------------------------------
  double D_prop = 0.0;            ///< propeller diameter D (m)
  double K_V = 0.0;               ///< motor back-EMF constant (V s/rad) = 60/(2π·KV_rpm_per_V)
  double K_Q = 0.0;               ///< motor torque constant (N m/A) = K_V
  double R_motor = 0.0;           ///< winding resistance (Ω)
  double i0 = 0.0;                ///< no-load current (A)
  double V_max = 0.0;             ///< battery voltage (V) = 3.7 V × cells; V_in = V_max δ_t
  Vector3 C_T = Vector3::Zero();  ///< C_T(J) = C_T[0] + C_T[1] J + C_T[2] J²
  Vector3 C_Q = Vector3::Zero();  ///< C_Q(J) = C_Q[0] + C_Q[1] J + C_Q[2] J²
  // ---- control limits (defaults: ±30° surfaces, throttle [0, 1]) -------------------------
  double delta_e_max = 0.5235987755982988;      ///< |δ_e| ≤ 30° (rad)
  double delta_a_max = 0.5235987755982988;      ///< |δ_a| ≤ 30° (rad)
  double delta_r_max = 0.5235987755982988;      ///< |δ_r| ≤ 30° (rad)
  double delta_t_min = 0.0, delta_t_max = 1.0;  ///< δ_t ∈ [0, 1]
  // ---- optional initial state of the parameter file (informative) -------------------------
  double initial_p_d = -100.0;  ///< p_d (m) (h = 100 m)
  double initial_u = 25.0;      ///< u (m/s)
  // ---- derived ---------------------------------------------------------------------------
  FixedWingGamma Gamma;  ///< set by finalize_fixed_wing
};

/// Computes the derived fields (AR = b²/S and the Γ constants) and validates (check_fixed_wing).
///   AR = b²/S,  Γ = JxJz − Jxz², Γ1..Γ8 (see FixedWingGamma)
/// Ref: [Beard & McLain 2012, eq. 3.13]. No heap allocation unless throwing.
/// @throws DomainError naming the field (as check_fixed_wing).
void finalize_fixed_wing(FixedWing& aircraft);

/// Validates a description; every field finite, and
///   m > 0, Jx, Jy, Jz > 0, JxJz > Jxz², Jx + Jy ≥ Jz (and cyclic; triangle inequality),
///   S, b, c, e > 0, ρ > 0, g > 0, D, K_V, K_Q, R, V_max > 0, i0 ≥ 0, M > 0, α0 > 0,
///   control limits > 0, δ_t_min < δ_t_max, AR and Γ consistent with the other fields.
/// Ref: this header. No heap allocation unless throwing.
/// @throws DomainError "fixed wing 'NAME': FIELD = VALUE: reason".
void check_fixed_wing(const FixedWing& aircraft);

/// A compiled-in parameter set: "aerosonde" (the values of data/vehicles/aerosonde.yaml,
/// Beard & McLain 2012 app. E with the propeller supplement), finalized.
/// Ref: [Beard & McLain 2012, app. E]. Allocates the name only.
/// @throws NameError for an unknown name, listing the known ones.
FixedWing fixed_wing_preset(const std::string& name);

}  // namespace rodyn
