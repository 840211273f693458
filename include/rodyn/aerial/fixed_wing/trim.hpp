#pragma once
/// Trim (steady flight), linearization about a trim and the dynamic modes.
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
///
/// Linearization: x = (p_n, p_e, p_d, u, v, w, φ, θ, ψ, p, q, r), u = (δ_e, δ_a, δ_r, δ_t);
/// A = ∂f/∂x, B = ∂f/∂u at the trim, exact (forward-mode AutoDiff of the scalar-generic
/// dynamics, Eigen/unsupported AutoDiff), and a central finite-difference version as check.
/// Sub-models (rows/columns of the full A, B; h = −p_d):
///   longitudinal x_lon = (u, w, q, θ, h), u_lon = (δ_e, δ_t)
///   lateral      x_lat = (v, p, r, φ, ψ), u_lat = (δ_a, δ_r)
/// Ref: [Beard & McLain 2012, ch. 5.3–5.5], [Stevens, Lewis, Johnson 2016, ch. 3.6–3.7].

#include <complex>
#include <limits>
#include <string>

#include "rodyn/aerial/fixed_wing/dynamics.hpp"

namespace rodyn {

/// Solver settings of fixed_wing_trim.
struct FixedWingTrimSettings {
  double tolerance = 1e-12;  ///< stop when ‖ẋ − ẋ*‖∞ (and the Y_aero equation, in N/(m g)) < tol
  int max_iterations = 100;
  double fd_step = 1e-7;     ///< central-difference step of the Jacobian
  double lambda0 = 1e-8;     ///< initial Levenberg–Marquardt damping (0 → pure Newton)
  /// true: throw DomainError for a non-converged or infeasible trim; false: return it with
  /// converged/feasible false and the reason in `message`.
  bool throw_on_failure = true;
};

/// A trim solution.
struct FixedWingTrim {
  double V_a = 0.0, gamma = 0.0;                             ///< requested (m/s, rad)
  double R = std::numeric_limits<double>::infinity();       ///< requested turn radius (m)
  double alpha = 0.0, beta = 0.0, phi = 0.0, theta = 0.0;   ///< solved (rad)
  FixedWingControls controls;                                ///< solved (δ_e, δ_a, δ_r, δ_t)
  double psi_dot = 0.0;                                      ///< ψ̇* = V_a cos γ / R (rad/s)
  FixedWingEulerState state;                                 ///< trim state, N_p = 0, ψ = 0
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

/// Linear model about an operating point.
struct FixedWingLinearization {
  Eigen::Matrix<double, 12, 12> A = Eigen::Matrix<double, 12, 12>::Zero();
  Eigen::Matrix<double, 12, 4> B = Eigen::Matrix<double, 12, 4>::Zero();
  Eigen::Matrix<double, 5, 5> A_lon = Eigen::Matrix<double, 5, 5>::Zero();  ///< (u, w, q, θ, h)
  Eigen::Matrix<double, 5, 2> B_lon = Eigen::Matrix<double, 5, 2>::Zero();  ///< (δ_e, δ_t)
  Eigen::Matrix<double, 5, 5> A_lat = Eigen::Matrix<double, 5, 5>::Zero();  ///< (v, p, r, φ, ψ)
  Eigen::Matrix<double, 5, 2> B_lat = Eigen::Matrix<double, 5, 2>::Zero();  ///< (δ_a, δ_r)
};

/// Exact Jacobians of the Euler-form dynamics at (x, δ) by forward-mode AutoDiff:
///   A = ∂f/∂x (12×12), B = ∂f/∂u (12×4), plus the longitudinal/lateral sub-models
/// Ref: this header. No heap allocation (fixed-size AutoDiff).
/// @throws DomainError as fixed_wing_dynamics.
FixedWingLinearization fixed_wing_linearize(const FixedWing& aircraft,
                                            const FixedWingEulerState& x,
                                            const FixedWingControls& controls,
                                            const FixedWingWind& wind = {});
/// fixed_wing_linearize at a trim's state and controls.
FixedWingLinearization fixed_wing_linearize(const FixedWing& aircraft, const FixedWingTrim& trim);

/// Central finite-difference Jacobians (the check of fixed_wing_linearize):
///   A_:j = (f(x + h e_j, δ) − f(x − h e_j, δ)) / (2h),  h = step·max(1, |x_j|)   (B likewise)
/// Ref: this header. No heap allocation.
FixedWingLinearization fixed_wing_linearize_fd(const FixedWing& aircraft,
                                               const FixedWingEulerState& x,
                                               const FixedWingControls& controls,
                                               double step = 1e-6,
                                               const FixedWingWind& wind = {});

/// The longitudinal and lateral sub-models of a full (A, B) (header index maps; the h row
/// and column carry the sign of h = −p_d). No heap allocation.
void fixed_wing_split_lon_lat(FixedWingLinearization& lin);

/// One dynamic mode.
struct FixedWingMode {
  bool found = false;
  std::complex<double> lambda{0.0, 0.0};  ///< eigenvalue (the one with Im ≥ 0 of a pair)
  double omega_n = 0.0;        ///< natural frequency |λ| (rad/s)
  double zeta = 0.0;           ///< damping ratio −Re λ / |λ| (1 or −1 for real modes)
  double time_constant = 0.0;  ///< 1/|Re λ| (s); +∞ when Re λ = 0
  double period = 0.0;         ///< 2π/Im λ (s) of an oscillatory mode, 0 for real modes
};

/// The classical modes.
struct FixedWingModes {
  FixedWingMode short_period;  ///< longitudinal complex pair with the larger |λ|
  FixedWingMode phugoid;       ///< longitudinal complex pair with the smaller |λ|
  FixedWingMode roll;          ///< lateral real eigenvalue with the larger |λ| (fast)
  FixedWingMode spiral;        ///< lateral real eigenvalue with the smaller nonzero |λ| (slow)
  FixedWingMode dutch_roll;    ///< lateral complex pair
  Eigen::Matrix<std::complex<double>, 5, 1> lon_eigenvalues;  ///< eig(A_lon), sorted by |λ|
  Eigen::Matrix<std::complex<double>, 5, 1> lat_eigenvalues;  ///< eig(A_lat), sorted by |λ|
  bool all_found() const {
    return short_period.found && phugoid.found && roll.found && spiral.found &&
           dutch_roll.found;
  }
};

/// Eigenvalues of A_lon and A_lat and their classification (the altitude and heading
/// eigenvalues, |λ| < 1e-6·max|λ|, are set aside: they are the neutral modes of h and ψ):
///   λ = −ζ ω_n ± i ω_n √(1 − ζ²)
/// Ref: [Beard & McLain 2012, ch. 5.5], [Stevens, Lewis, Johnson 2016, ch. 4.4]. No heap
/// allocation.
FixedWingModes fixed_wing_modes(const FixedWingLinearization& lin);

}  // namespace rodyn
