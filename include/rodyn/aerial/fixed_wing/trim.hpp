#pragma once
/// Trim (steady flight) of the fixed wing.
///
/// A trim for airspeed V_a, flight-path angle γ and turn radius R (R = ∞: straight; R > 0 turn
/// to the right, R < 0 to the left, no wind) is a state and control with
///   ẋ* = (·, ·, −V_a sin γ, 0, 0, 0, 0, 0, V_a cos γ / R, 0, 0, 0)
/// i.e. constant body velocity and rates, φ̇ = θ̇ = 0, climb rate V_a sin γ, turn rate
/// ψ̇* = V_a cos γ / R. Unknowns z = (α, β, φ, θ, δ_e, δ_a, δ_r, δ_t) with
///   (u, v, w) = C_BW(α, β) (V_a, 0, 0),   (p, q, r) = ψ̇* (−sθ, sφ cθ, cφ cθ)
/// and the 8 equations
///   u̇ = v̇ = ẇ = ṗ = q̇ = ṙ = 0,   ṗ_d = −V_a sin γ,   Y_aero = 0   ("coordinated": zero
/// lateral aerodynamic force, i.e. no side acceleration felt; wings level when straight)
/// solved by Newton / Levenberg–Marquardt with a central-difference Jacobian.
/// Ref: [Beard & McLain 2012, ch. 5.3–5.5], [Stevens, Lewis, Johnson 2016, ch. 3.6–3.7].

#include <limits>
#include <string>

#include "rodyn/aerial/fixed_wing/dynamics.hpp"

namespace rodyn {

/// Solver settings of fixed_wing_trim.
struct FixedWingTrimSettings {
  double tolerance = 1e-12;  ///< stop when ‖ẋ − ẋ*‖∞ (and the Y_aero equation, in N/(m g)) < tol
  int max_iterations = 100;
  double fd_step = 1e-7;  ///< central-difference step of the Jacobian
  double lambda0 = 1e-8;  ///< initial Levenberg–Marquardt damping (0 → pure Newton)
  /// true: throw DomainError for a non-converged or infeasible trim; false: return it with
  /// converged/feasible false and the reason in `message`.
  bool throw_on_failure = true;
};

/// A trim solution.
struct FixedWingTrim {
  double V_a = 0.0, gamma = 0.0;                           ///< requested (m/s, rad)
  double R = std::numeric_limits<double>::infinity();      ///< requested turn radius (m)
  double alpha = 0.0, beta = 0.0, phi = 0.0, theta = 0.0;  ///< solved (rad)
  FixedWingControls controls;                              ///< solved (δ_e, δ_a, δ_r, δ_t)
  double psi_dot = 0.0;                                    ///< ψ̇* = V_a cos γ / R (rad/s)
  FixedWingEulerState state;                               ///< trim state, N_p = 0, ψ = 0
  Vector12 xdot_star = Vector12::Zero();  ///< desired derivative ẋ* (p_n, p_e entries: C_NB B_v)
  Vector12 xdot = Vector12::Zero();       ///< f(state, controls) at the solution
  double residual = 0.0;                  ///< ‖ẋ − ẋ*‖∞ at the solution
  int iterations = 0;
  bool converged = false;
  bool feasible = false;  ///< converged, controls within limits, |α| < α0 (attached flow)
  std::string message;    ///< why not feasible ("" when feasible)
};

/// Trim for (V_a, γ, R) (header equations) in still air; starts from α = 0.05, δ_t = 0.5,
/// θ = α + γ, φ = atan(V_a² cos γ/(g R)), the rest 0. Infeasible trims are reported, never
/// clamped.
/// Ref: [Beard & McLain 2012, ch. 5.3]. Allocates only the message.
/// @throws DomainError "V_a …" for V_a ≤ 0 or non-finite arguments, "gamma" for |γ| ≥ 90°,
///         "R" for R = 0 or NaN; after the solve,
///         "trim infeasible: delta_t = … outside [min, max]" (likewise δ_e, δ_a, δ_r limits,
///         |α| ≥ α0 "stall"), or "trim did not converge (residual …)" when Newton fails.
FixedWingTrim fixed_wing_trim(const FixedWing& aircraft, double V_a, double gamma = 0.0,
                              double R = std::numeric_limits<double>::infinity(),
                              const FixedWingTrimSettings& settings = {});

/// The trim state in the quaternion form (N_p = 0, ψ = 0). No heap allocation.
FixedWingState trim_state(const FixedWingTrim& trim);

}  // namespace rodyn
