// Fixed-wing successive-loop-closure autopilot (Beard & McLain 2012, ch. 6); equations and
// gain formulas in the header, numbered (6.1)–(6.6).
#include "rodyn/aerial/fixed_wing/autopilot.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <string>

#include "rodyn/aerial/fixed_wing/linearization.hpp"
#include "rodyn/aerial/fixed_wing/propulsion.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/math/angle.hpp"

namespace rodyn {
namespace {


double clamp(double x, double lo, double hi) { return std::min(hi, std::max(lo, x)); }

// PI loop u = u0 + kp e + ki ∫e on [lo, hi] with conditional integration (the trapezoidal
// increment is rejected while the output is saturated and the error pushes further into the
// limit) and the integral term clamped to the output range.
double pi_loop(double e, double& I, double& e_prev, double dt, double kp, double ki, double u0,
               double lo, double hi) {
  const double I_try = I + 0.5 * dt * (e + e_prev);
  const double u_try = u0 + kp * e + ki * I_try;
  const bool windup = (u_try > hi && ki * e > 0.0) || (u_try < lo && ki * e < 0.0);
  if (!windup) I = I_try;
  if (ki != 0.0) {
    const double a = (lo - u0) / ki, b = (hi - u0) / ki;
    I = clamp(I, std::min(a, b), std::max(a, b));
  }
  e_prev = e;
  return clamp(u0 + kp * e + ki * I, lo, hi);
}

void require(double v, const char* what) {
  if (!std::isfinite(v) || !(v > 0.0))
    throw DomainError(std::string("FixedWingAutopilot: ") + what + " = " + std::to_string(v) +
                      " must be positive and finite");
}

void nonzero(double v, const char* what) {
  if (!std::isfinite(v) || v == 0.0)
    throw DomainError(std::string("FixedWingAutopilot: transfer-function coefficient ") + what +
                      " = " + std::to_string(v) + " (zero or non-finite): gains undefined");
}

// Airspeed rate along the trim flight path for airspeed V and throttle δ_t (α, δ_e at trim):
//   V̇ = (T_p(V, δ_t) − q̄ S (C_D(α*) + C_D_δe δ_e*)) / m − g sin γ
double airspeed_rate(const FixedWing& ac, const FixedWingTrim& t, double V, double dt) {
  const double D = 0.5 * ac.rho * V * V * ac.S *
                   (drag_coefficient(ac, t.alpha) + ac.C_D_delta_e * t.controls.delta_e);
  return (propulsion(ac, V, dt).T_p - D) / ac.mass - ac.gravity * std::sin(t.gamma);
}

}  // namespace

AutopilotModel autopilot_model(const FixedWing& ac, const FixedWingTrim& t) {
  const double V = t.V_a;
  require(V, "trim.V_a");
  const double qbar = 0.5 * ac.rho * V * V;
  const FixedWingGamma& G = ac.Gamma;
  AutopilotModel m;
  // roll: φ̈ = −a_φ1 φ̇ + a_φ2 δ_a  [Beard 5.26]
  const double C_p_p = G.G3 * ac.C_ell_p + G.G4 * ac.C_n_p;
  const double C_p_da = G.G3 * ac.C_ell_delta_a + G.G4 * ac.C_n_delta_a;
  m.a_phi1 = -qbar * ac.S * ac.b * C_p_p * ac.b / (2.0 * V);
  m.a_phi2 = qbar * ac.S * ac.b * C_p_da;
  // sideslip: β̇ = −a_β1 β + a_β2 δ_r  [Beard 5.28]
  m.a_beta1 = -ac.rho * V * ac.S * ac.C_Y_beta / (2.0 * ac.mass);
  m.a_beta2 = ac.rho * V * ac.S * ac.C_Y_delta_r / (2.0 * ac.mass);
  // pitch: θ̈ = −a_θ1 θ̇ − a_θ2 θ + a_θ3 δ_e  [Beard 5.29]
  const double k = ac.rho * V * V * ac.c * ac.S / (2.0 * ac.Jy);
  m.a_theta1 = -k * ac.C_m_q * ac.c / (2.0 * V);
  m.a_theta2 = -k * ac.C_m_alpha;
  m.a_theta3 = k * ac.C_m_delta_e;
  // airspeed: V̇ = −a_V1 V + a_V2 δ_t (linearized at the trim, central differences)
  const double hV = 1e-4 * V, ht = 1e-5;
  m.a_V1 = -(airspeed_rate(ac, t, V + hV, t.controls.delta_t) -
             airspeed_rate(ac, t, V - hV, t.controls.delta_t)) /
           (2.0 * hV);
  m.a_V2 = (airspeed_rate(ac, t, V, t.controls.delta_t + ht) -
            airspeed_rate(ac, t, V, t.controls.delta_t - ht)) /
           (2.0 * ht);
  return m;
}

FixedWingAutopilot::FixedWingAutopilot(const FixedWing& aircraft, const FixedWingTrim& trim,
                                       const AutopilotGains& gains)
    : ac_(aircraft), trim_(trim), design_(gains) {
  if (!trim.converged)
    throw DomainError("FixedWingAutopilot: the trim did not converge (" + trim.message + ")");
  const AutopilotGains& d = gains;
  require(d.omega_phi, "gains.omega_phi");
  require(d.zeta_phi, "gains.zeta_phi");
  require(d.W_chi, "gains.W_chi");
  require(d.zeta_chi, "gains.zeta_chi");
  require(d.omega_beta, "gains.omega_beta");
  require(d.zeta_beta, "gains.zeta_beta");
  require(d.omega_theta, "gains.omega_theta");
  require(d.zeta_theta, "gains.zeta_theta");
  require(d.W_h, "gains.W_h");
  require(d.zeta_h, "gains.zeta_h");
  require(d.omega_V, "gains.omega_V");
  require(d.zeta_V, "gains.zeta_V");
  require(d.phi_max, "gains.phi_max");
  require(d.dtheta_max, "gains.dtheta_max");
  require(d.h_zone, "gains.h_zone");
  if (!std::isfinite(d.T_hdot) || d.T_hdot < 0.0)
    throw DomainError("FixedWingAutopilot: gains.T_hdot = " + std::to_string(d.T_hdot) +
                      " must be finite and non-negative");
  model_ = autopilot_model(aircraft, trim);
  const AutopilotModel& m = model_;
  nonzero(m.a_phi2, "a_phi2");
  nonzero(m.a_beta2, "a_beta2");
  nonzero(m.a_theta3, "a_theta3");
  nonzero(m.a_V2, "a_V2");
  const double g = aircraft.gravity, V = trim.V_a, Vg = V * std::cos(trim.gamma);
  // roll (6.1)
  k_.kp_phi = d.omega_phi * d.omega_phi / m.a_phi2;
  k_.kd_phi = (2.0 * d.zeta_phi * d.omega_phi - m.a_phi1) / m.a_phi2;
  // course (6.2), ω_χ = ω_φ / W_χ
  const double w_chi = d.omega_phi / d.W_chi;
  k_.kp_chi = 2.0 * d.zeta_chi * w_chi * Vg / g;
  k_.ki_chi = w_chi * w_chi * Vg / g;
  // sideslip (6.3)
  k_.kp_beta = (2.0 * d.zeta_beta * d.omega_beta - m.a_beta1) / m.a_beta2;
  k_.ki_beta = d.omega_beta * d.omega_beta / m.a_beta2;
  // pitch (6.4)
  k_.kp_theta = (d.omega_theta * d.omega_theta - m.a_theta2) / m.a_theta3;
  k_.kd_theta = (2.0 * d.zeta_theta * d.omega_theta - m.a_theta1) / m.a_theta3;
  model_.K_theta_DC = k_.kp_theta * m.a_theta3 / (m.a_theta2 + k_.kp_theta * m.a_theta3);
  nonzero(model_.K_theta_DC, "K_theta_DC");
  // altitude (6.5), ω_h = ω_θ / W_h. The pitch loop's DC gain is taken from the linearized
  // longitudinal model (w, q, θ at constant u; ẇ = q̇ = 0, q = 0) instead of Beard's K_θDC,
  // which ignores the α dynamics and underestimates it (0.31 vs ≈ 1 for the Aerosonde):
  //   [A_ww  A_wθ − B_we k_pθ] [w]   [−B_we k_pθ θ_c]
  //   [A_qw  A_qθ − B_qe k_pθ] [θ] = [−B_qe k_pθ θ_c]
  const FixedWingLinearization lin = fixed_wing_linearize(aircraft, trim);
  Eigen::Matrix2d Kss;
  Kss << lin.A_lon(1, 1), lin.A_lon(1, 3) - lin.B_lon(1, 0) * k_.kp_theta, lin.A_lon(2, 1),
      lin.A_lon(2, 3) - lin.B_lon(2, 0) * k_.kp_theta;
  const Eigen::Vector2d rhs(-lin.B_lon(1, 0) * k_.kp_theta, -lin.B_lon(2, 0) * k_.kp_theta);
  model_.K_theta_ss = Kss.fullPivLu().solve(rhs)[1];
  nonzero(model_.K_theta_ss, "K_theta_ss");
  const double w_h = d.omega_theta / d.W_h;
  k_.kp_h = 2.0 * d.zeta_h * w_h / (model_.K_theta_ss * V);
  k_.ki_h = w_h * w_h / (model_.K_theta_ss * V);
  // airspeed (6.6)
  k_.kp_V = (2.0 * d.zeta_V * d.omega_V - m.a_V1) / m.a_V2;
  k_.ki_V = d.omega_V * d.omega_V / m.a_V2;
}

void FixedWingAutopilot::reset() {
  started_ = false;
  t_prev_ = 0.0;
  I_chi_ = I_beta_ = I_h_ = I_V_ = 0.0;
  e_chi_prev_ = e_beta_prev_ = e_h_prev_ = e_V_prev_ = 0.0;
  phi_c_ = theta_c_ = 0.0;
}

FixedWingControls FixedWingAutopilot::compute(double t, const FixedWingState& x,
                                              const AutopilotCommand& cmd,
                                              const FixedWingWind& wind) {
  if (!std::isfinite(t) || !std::isfinite(cmd.V_a) || !std::isfinite(cmd.h) ||
      !std::isfinite(cmd.chi))
    throw DomainError("FixedWingAutopilot::compute: non-finite time or command");
  if (started_ && t < t_prev_)
    throw DomainError("FixedWingAutopilot::compute: t = " + std::to_string(t) +
                      " earlier than the previous call " + std::to_string(t_prev_));
  const Matrix3 C = normalize_checked(x.xi_NB, 1e-6, "FixedWingAutopilot: xi_NB").rotation_matrix();
  const AirData air = air_data(x.B_v, C, wind);
  const double phi = std::atan2(C(2, 1), C(2, 2));
  const double theta = -std::asin(clamp(C(2, 0), -1.0, 1.0));
  const Vector3 N_v = C * x.B_v;
  const double chi = std::atan2(N_v.y(), N_v.x());
  const double h = -x.N_p.z();
  const double p = x.B_omega.x(), q = x.B_omega.y();

  const double dt = started_ ? t - t_prev_ : 0.0;
  const double e_chi = wrap_angle(cmd.chi - chi), e_beta = -air.beta, e_h = cmd.h - h,
               e_V = cmd.V_a - air.V_a;
  if (!started_) {
    e_chi_prev_ = e_chi;
    e_beta_prev_ = e_beta;
    e_h_prev_ = e_h;
    e_V_prev_ = e_V;
    started_ = true;
  }
  t_prev_ = t;
  const FixedWingControls& u0 = trim_.controls;
  const AutopilotGains& d = design_;
  FixedWingControls u;
  // course (6.2) → roll (6.1)
  phi_c_ = pi_loop(e_chi, I_chi_, e_chi_prev_, dt, k_.kp_chi, k_.ki_chi, trim_.phi, -d.phi_max,
                   d.phi_max);
  u.delta_a = clamp(u0.delta_a + k_.kp_phi * (phi_c_ - phi) - k_.kd_phi * p, -ac_.delta_a_max,
                    ac_.delta_a_max);
  // sideslip (6.3)
  u.delta_r = pi_loop(e_beta, I_beta_, e_beta_prev_, dt, k_.kp_beta, k_.ki_beta, u0.delta_r,
                      -ac_.delta_r_max, ac_.delta_r_max);
  // altitude (6.5) → pitch (6.4)
  // climb/descend zone: the integrator is frozen outside the altitude-hold zone
  const double dt_h = std::abs(e_h) < d.h_zone ? dt : 0.0;
  const double h_dot = -N_v.z();
  theta_c_ = pi_loop(e_h, I_h_, e_h_prev_, dt_h, k_.kp_h, k_.ki_h,
                     trim_.theta - k_.kp_h * d.T_hdot * h_dot, trim_.theta - d.dtheta_max,
                     trim_.theta + d.dtheta_max);
  u.delta_e = clamp(u0.delta_e + k_.kp_theta * (theta_c_ - theta) - k_.kd_theta * q,
                    -ac_.delta_e_max, ac_.delta_e_max);
  // airspeed (6.6)
  u.delta_t = pi_loop(e_V, I_V_, e_V_prev_, dt, k_.kp_V, k_.ki_V, u0.delta_t, ac_.delta_t_min,
                      ac_.delta_t_max);
  return u;
}

}  // namespace rodyn
