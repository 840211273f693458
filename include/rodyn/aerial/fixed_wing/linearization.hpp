#pragma once
/// Linearization of the fixed-wing dynamics about an operating point (a trim) and the dynamic
/// modes.
///
/// Linearization: x = (p_n, p_e, p_d, u, v, w, φ, θ, ψ, p, q, r), u = (δ_e, δ_a, δ_r, δ_t);
/// A = ∂f/∂x, B = ∂f/∂u at the trim, exact (forward-mode AutoDiff of the scalar-generic
/// dynamics, Eigen/unsupported AutoDiff), and a central finite-difference version as check.
/// Sub-models (rows/columns of the full A, B; h = −p_d):
///   longitudinal x_lon = (u, w, q, θ, h), u_lon = (δ_e, δ_t)
///   lateral      x_lat = (v, p, r, φ, ψ), u_lat = (δ_a, δ_r)
/// Ref: [Beard & McLain 2012, ch. 5.3–5.5], [Stevens, Lewis, Johnson 2016, ch. 3.6–3.7].

#include <complex>

#include "rodyn/aerial/fixed_wing/dynamics.hpp"
#include "rodyn/aerial/fixed_wing/trim.hpp"

namespace rodyn {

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
FixedWingLinearization fixed_wing_linearize(const FixedWing& aircraft, const FixedWingEulerState& x,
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
                                               double step = 1e-6, const FixedWingWind& wind = {});

/// The longitudinal and lateral sub-models of a full (A, B) (header index maps; the h row
/// and column carry the sign of h = −p_d). No heap allocation.
void fixed_wing_split_lon_lat(FixedWingLinearization& lin);

/// One dynamic mode.
struct FixedWingMode {
  bool found = false;
  std::complex<double> lambda{0.0, 0.0};  ///< eigenvalue (the one with Im ≥ 0 of a pair)
  double omega_n = 0.0;                   ///< natural frequency |λ| (rad/s)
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
    return short_period.found && phugoid.found && roll.found && spiral.found && dutch_roll.found;
  }
};

/// Eigenvalues of A_lon and A_lat and their classification (the altitude and heading
/// eigenvalues, |λ| < 1e-6·max|λ|, are set aside: they are the neutral modes of h and ψ):
///   λ = −ζ ω_n ± i ω_n √(1 − ζ²)
/// Ref: [Beard & McLain 2012, ch. 5.5], [Stevens, Lewis, Johnson 2016, ch. 4.4]. No heap
/// allocation.
FixedWingModes fixed_wing_modes(const FixedWingLinearization& lin);

}  // namespace rodyn
