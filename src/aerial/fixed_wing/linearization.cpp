// Linearization of the fixed-wing dynamics and the classical modes.
//
//   A = ∂f/∂x, B = ∂f/∂u at (x*, u*): forward-mode AutoDiff with a fixed-size 16-entry
//   derivative (12 states + 4 controls), i.e. exact to rounding; a central-difference version
//   is the independent check.
//   Longitudinal x_lon = (u, w, q, θ, h) = rows/cols (3, 5, 10, 7, 2) with h = −p_d, so the
//   h row and column change sign; lateral x_lat = (v, p, r, φ, ψ) = (4, 9, 11, 6, 8).
//   Modes: λ = −ζ ω_n ± i ω_n √(1 − ζ²)  [Beard & McLain 2012, ch. 5.5].
#include "rodyn/aerial/fixed_wing/linearization.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <unsupported/Eigen/AutoDiff>

#include "aerial/fixed_wing/internal/dynamics.hpp"
#include "rodyn/core/error.hpp"

namespace rodyn {
namespace {

using AdScalar = Eigen::AutoDiffScalar<Eigen::Matrix<double, 16, 1>>;
constexpr int kLonIdx[5] = {3, 5, 10, 7, 2};
constexpr double kLonSign[5] = {1.0, 1.0, 1.0, 1.0, -1.0};
constexpr int kLatIdx[5] = {4, 9, 11, 6, 8};
constexpr int kLonU[2] = {0, 3};
constexpr int kLatU[2] = {1, 2};

void check_point(const FixedWingEulerState& x, const FixedWingControls& u) {
  if (!x.vector().allFinite() || !u.vector().allFinite())
    throw DomainError("fixed_wing_linearize: non-finite state or controls");
}

using Eig5 = Eigen::Matrix<std::complex<double>, 5, 1>;

Eig5 sorted_eigenvalues(const Eigen::Matrix<double, 5, 5>& A) {
  Eigen::EigenSolver<Eigen::Matrix<double, 5, 5>> es(A, false);
  Eig5 ev = es.eigenvalues();
  std::sort(ev.data(), ev.data() + 5,
            [](const std::complex<double>& a, const std::complex<double>& b) {
              return std::abs(a) < std::abs(b) ||
                     (std::abs(a) == std::abs(b) && a.imag() > b.imag());
            });
  return ev;
}

FixedWingMode make_mode(const std::complex<double>& l) {
  FixedWingMode m;
  m.found = true;
  m.lambda = std::complex<double>(l.real(), std::abs(l.imag()));
  m.omega_n = std::abs(l);
  m.zeta = m.omega_n > 0.0 ? -l.real() / m.omega_n : 0.0;
  m.time_constant = l.real() != 0.0 ? 1.0 / std::abs(l.real())
                                    : std::numeric_limits<double>::infinity();
  m.period = l.imag() != 0.0 ? 2.0 * 3.14159265358979323846 / std::abs(l.imag()) : 0.0;
  return m;
}

}  // namespace

void fixed_wing_split_lon_lat(FixedWingLinearization& lin) {
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) {
      lin.A_lon(i, j) = kLonSign[i] * kLonSign[j] * lin.A(kLonIdx[i], kLonIdx[j]);
      lin.A_lat(i, j) = lin.A(kLatIdx[i], kLatIdx[j]);
    }
    for (int k = 0; k < 2; ++k) {
      lin.B_lon(i, k) = kLonSign[i] * lin.B(kLonIdx[i], kLonU[k]);
      lin.B_lat(i, k) = lin.B(kLatIdx[i], kLatU[k]);
    }
  }
}

FixedWingLinearization fixed_wing_linearize(const FixedWing& ac, const FixedWingEulerState& x,
                                            const FixedWingControls& controls,
                                            const FixedWingWind& wind) {
  check_point(x, controls);
  const Vector12 x0 = x.vector();
  const Vector4 u0 = controls.vector();
  Eigen::Matrix<AdScalar, 12, 1> xa;
  Eigen::Matrix<AdScalar, 4, 1> ua;
  for (int i = 0; i < 12; ++i) xa[i] = AdScalar(x0[i], 16, i);
  for (int j = 0; j < 4; ++j) ua[j] = AdScalar(u0[j], 16, 12 + j);
  Eigen::Matrix<AdScalar, 12, 1> dx;
  internal::euler_rhs_t<AdScalar>(ac, xa, ua, wind, dx);
  FixedWingLinearization lin;
  for (int i = 0; i < 12; ++i) {
    lin.A.row(i) = dx[i].derivatives().head<12>().transpose();
    lin.B.row(i) = dx[i].derivatives().tail<4>().transpose();
  }
  fixed_wing_split_lon_lat(lin);
  return lin;
}

FixedWingLinearization fixed_wing_linearize(const FixedWing& ac, const FixedWingTrim& trim) {
  return fixed_wing_linearize(ac, trim.state, trim.controls);
}

FixedWingLinearization fixed_wing_linearize_fd(const FixedWing& ac, const FixedWingEulerState& x,
                                               const FixedWingControls& controls, double step,
                                               const FixedWingWind& wind) {
  check_point(x, controls);
  if (!(step > 0.0) || !std::isfinite(step))
    throw DomainError("fixed_wing_linearize_fd: step must be positive and finite");
  const Vector12 x0 = x.vector();
  const Vector4 u0 = controls.vector();
  FixedWingLinearization lin;
  Vector12 fp, fm;
  for (int j = 0; j < 12; ++j) {
    const double h = step * std::max(1.0, std::abs(x0[j]));
    Vector12 xp = x0, xm = x0;
    xp[j] += h;
    xm[j] -= h;
    internal::euler_rhs_t<double>(ac, xp, u0, wind, fp);
    internal::euler_rhs_t<double>(ac, xm, u0, wind, fm);
    lin.A.col(j) = (fp - fm) / (2.0 * h);
  }
  for (int j = 0; j < 4; ++j) {
    const double h = step * std::max(1.0, std::abs(u0[j]));
    Vector4 up = u0, um = u0;
    up[j] += h;
    um[j] -= h;
    internal::euler_rhs_t<double>(ac, x0, up, wind, fp);
    internal::euler_rhs_t<double>(ac, x0, um, wind, fm);
    lin.B.col(j) = (fp - fm) / (2.0 * h);
  }
  fixed_wing_split_lon_lat(lin);
  return lin;
}

FixedWingModes fixed_wing_modes(const FixedWingLinearization& lin) {
  FixedWingModes m;
  m.lon_eigenvalues = sorted_eigenvalues(lin.A_lon);
  m.lat_eigenvalues = sorted_eigenvalues(lin.A_lat);
  // longitudinal: complex pairs (Im > 0 representative), largest |λ| = short period
  {
    const double scale = std::abs(m.lon_eigenvalues[4]);
    std::complex<double> pairs[2];
    int np = 0;
    for (int i = 0; i < 5; ++i) {
      const std::complex<double> l = m.lon_eigenvalues[i];
      if (std::abs(l) < 1e-6 * scale) continue;  // altitude (neutral)
      if (l.imag() > 1e-9 * scale && np < 2) pairs[np++] = l;
    }
    if (np == 2) {
      m.phugoid = make_mode(pairs[0]);
      m.short_period = make_mode(pairs[1]);
    } else if (np == 1) {
      // one pair: classify by |λ| against the slowest real root
      (std::abs(pairs[0]) > 1.0 ? m.short_period : m.phugoid) = make_mode(pairs[0]);
    }
  }
  // lateral: complex pair = dutch roll; real roots: largest |λ| roll, smallest spiral
  {
    const double scale = std::abs(m.lat_eigenvalues[4]);
    std::complex<double> reals[5];
    int nr = 0;
    for (int i = 0; i < 5; ++i) {
      const std::complex<double> l = m.lat_eigenvalues[i];
      if (std::abs(l) < 1e-6 * scale) continue;  // heading (neutral)
      if (std::abs(l.imag()) <= 1e-9 * scale) reals[nr++] = l;
      else if (l.imag() > 0.0 && !m.dutch_roll.found) m.dutch_roll = make_mode(l);
    }
    if (nr >= 2) {
      m.spiral = make_mode(reals[0]);
      m.roll = make_mode(reals[nr - 1]);
    }
  }
  return m;
}

}  // namespace rodyn
