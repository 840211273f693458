// Fixed-wing trim: steady level flight, climb and coordinated turn.
//
// Unknowns z = (α, β, φ, θ, δ_e, δ_a, δ_r, δ_t); still air; ψ = 0, N_p = 0.
//   B_v = C_BW(α, β) (V_a, 0, 0)                                           (1)
//   B_ω = ψ̇* (−sθ, sφ cθ, cφ cθ),  ψ̇* = V_a cos γ / R                      (2) φ̇ = θ̇ = 0
//   r(z) = (u̇, v̇, ẇ, ṗ, q̇, ṙ, ṗ_d + V_a sin γ, Y_aero/(m g)) = 0            (3)
// Y_aero = f_y − m g cθ sφ is the lateral aerodynamic force: zero means a coordinated
// (ball-centred) flight; straight flight then has φ = 0. (3) is solved by Levenberg–Marquardt
// on a central-difference Jacobian; Newton's quadratic convergence is kept to the FD accuracy.
// Ref: [Beard & McLain 2012, ch. 5.3], [Stevens, Lewis, Johnson 2016, ch. 3.6].
#include "rodyn/core/format.hpp"
#include "rodyn/aerial/fixed_wing/trim.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <sstream>

#include "aerial/fixed_wing/internal/dynamics.hpp"
#include "rodyn/core/error.hpp"

namespace rodyn {
namespace {

using Vector8 = Eigen::Matrix<double, 8, 1>;
using Matrix8 = Eigen::Matrix<double, 8, 8>;

struct TrimProblem {
  const FixedWing& ac;
  double V_a, gamma, psi_dot;

  FixedWingEulerState state(const Vector8& z) const {
    FixedWingEulerState x;
    x.B_v = C_BW(z[0], z[1]) * Vector3(V_a, 0.0, 0.0);  // (1)
    x.Theta = Vector3(z[2], z[3], 0.0);
    x.B_omega = psi_dot * Vector3(-std::sin(z[3]), std::sin(z[2]) * std::cos(z[3]),
                                  std::cos(z[2]) * std::cos(z[3]));  // (2)
    return x;
  }
  static FixedWingControls controls(const Vector8& z) {
    return FixedWingControls{z[4], z[5], z[6], z[7]};
  }
  Vector12 xdot(const Vector8& z) const {
    Vector12 dx;
    internal::euler_rhs_t<double>(ac, state(z).vector(), controls(z).vector(), {}, dx);
    return dx;
  }
  Vector8 residual(const Vector8& z) const {
    // (3)
    const FixedWingEulerState x = state(z);
    const Vector12 dx = xdot(z);
    const FixedWingForces f =
        fixed_wing_forces(ac, x.B_v, x.B_omega, C_NB_from_euler(x.Theta), controls(z));
    const double mg = ac.mass * ac.gravity;
    const double Y = f.F[1] - mg * std::cos(z[3]) * std::sin(z[2]);
    Vector8 r;
    r << dx.segment<3>(3), dx.segment<3>(9), dx[2] + V_a * std::sin(gamma), Y / mg;
    return r;
  }
};

}  // namespace

FixedWingTrim fixed_wing_trim(const FixedWing& ac, double V_a, double gamma, double R,
                              const FixedWingTrimSettings& settings) {
  if (!std::isfinite(V_a) || !(V_a > 0.0))
    throw DomainError("fixed_wing_trim: V_a = " + format_number(V_a) +
                      " m/s must be positive and finite");
  if (!std::isfinite(gamma) || !(std::abs(gamma) < 1.5707963267948966))
    throw DomainError("fixed_wing_trim: gamma = " + format_number(gamma) +
                      " rad must be within ±90°");
  if (std::isnan(R) || R == 0.0)
    throw DomainError("fixed_wing_trim: R = " + format_number(R) +
                      " m: turn radius must be nonzero");
  if (!(settings.tolerance > 0.0) || settings.max_iterations < 1 || !(settings.fd_step > 0.0))
    throw DomainError("fixed_wing_trim: settings.tolerance, max_iterations, fd_step must be > 0");

  FixedWingTrim t;
  t.V_a = V_a;
  t.gamma = gamma;
  t.R = R;
  t.psi_dot = std::isinf(R) ? 0.0 : V_a * std::cos(gamma) / R;
  const TrimProblem prob{ac, V_a, gamma, t.psi_dot};

  Vector8 z;
  const double phi0 = std::atan(V_a * t.psi_dot / ac.gravity);  // V_a² cos γ/(g R)
  z << 0.05, 0.0, phi0, 0.05 + gamma, 0.0, 0.0, 0.0, 0.5;
  Vector8 r = prob.residual(z);
  double lambda = settings.lambda0;
  int it = 0;
  for (; it < settings.max_iterations && !(r.lpNorm<Eigen::Infinity>() < settings.tolerance);
       ++it) {
    // central-difference Jacobian of (3)
    Matrix8 J;
    for (int j = 0; j < 8; ++j) {
      const double h = settings.fd_step * std::max(1.0, std::abs(z[j]));
      Vector8 zp = z, zm = z;
      zp[j] += h;
      zm[j] -= h;
      J.col(j) = (prob.residual(zp) - prob.residual(zm)) / (2.0 * h);
    }
    // Levenberg–Marquardt step (JᵀJ + λ diag(JᵀJ)) Δ = −Jᵀ r, λ adapted
    const Matrix8 JtJ = J.transpose() * J;
    const Vector8 g = J.transpose() * r;
    bool accepted = false;
    for (int k = 0; k < 12 && !accepted; ++k) {
      Matrix8 H = JtJ;
      H.diagonal() += lambda * JtJ.diagonal().cwiseMax(1e-12);
      const Vector8 dz = -H.ldlt().solve(g);
      const Vector8 zn = z + dz;
      Vector8 rn;
      bool ok = zn.allFinite();
      if (ok) {
        try {
          rn = prob.residual(zn);
          ok = rn.allFinite();
        } catch (const DomainError&) {
          ok = false;
        }
      }
      if (ok && rn.norm() < r.norm()) {
        z = zn;
        r = rn;
        lambda = std::max(lambda * 0.1, 1e-14);
        accepted = true;
      } else {
        lambda = std::max(lambda * 10.0, 1e-10);
      }
    }
    if (!accepted) break;
  }
  t.iterations = it;
  t.alpha = z[0];
  t.beta = z[1];
  t.phi = z[2];
  t.theta = z[3];
  t.controls = TrimProblem::controls(z);
  t.state = prob.state(z);
  t.xdot = prob.xdot(z);
  t.xdot_star.setZero();
  t.xdot_star.head<2>() = t.xdot.head<2>();
  t.xdot_star[2] = -V_a * std::sin(gamma);
  t.xdot_star[8] = t.psi_dot;
  t.residual = (t.xdot - t.xdot_star).lpNorm<Eigen::Infinity>();
  t.converged = r.lpNorm<Eigen::Infinity>() < settings.tolerance;

  // feasibility: reported, never clamped
  const FixedWingControls& u = t.controls;
  if (!t.converged) {
    t.message = "trim did not converge (residual " + format_number(r.lpNorm<Eigen::Infinity>()) +
                " after " + std::to_string(it) + " iterations)";
  } else if (u.delta_t < ac.delta_t_min || u.delta_t > ac.delta_t_max) {
    t.message = "trim infeasible: delta_t = " + format_number(u.delta_t) + " outside [" +
                format_number(ac.delta_t_min) + ", " + format_number(ac.delta_t_max) + "]";
  } else if (std::abs(u.delta_e) > ac.delta_e_max) {
    t.message = "trim infeasible: delta_e = " + format_number(u.delta_e) + " rad beyond ±" +
                format_number(ac.delta_e_max);
  } else if (std::abs(u.delta_a) > ac.delta_a_max) {
    t.message = "trim infeasible: delta_a = " + format_number(u.delta_a) + " rad beyond ±" +
                format_number(ac.delta_a_max);
  } else if (std::abs(u.delta_r) > ac.delta_r_max) {
    t.message = "trim infeasible: delta_r = " + format_number(u.delta_r) + " rad beyond ±" +
                format_number(ac.delta_r_max);
  } else if (std::abs(t.alpha) >= ac.alpha0) {
    t.message = "trim infeasible: alpha = " + format_number(t.alpha) +
                " rad at or beyond stall alpha0 = " + format_number(ac.alpha0);
  }
  t.feasible = t.message.empty();
  if (!t.feasible && settings.throw_on_failure)
    throw DomainError("fixed_wing_trim(V_a = " + format_number(V_a) + ", gamma = " +
                      format_number(gamma) + ", R = " + format_number(R) + "): " + t.message);
  return t;
}

FixedWingState trim_state(const FixedWingTrim& trim) { return to_quaternion_state(trim.state); }

}  // namespace rodyn
