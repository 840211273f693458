// `rodyn trim AIRCRAFT.yaml|PRESET --airspeed V [--gamma DEG] [--radius M] [--json]`: the
// fixed-wing trim (α, β, φ, θ, controls, propeller), its residual, the exact linearization's
// longitudinal and lateral eigenvalues and the classified modes.

#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "rodyn/io/fixed_wing_file.hpp"
#include "rodyn/aerial/fixed_wing/fixed_wing.hpp"
#include "rodyn/aerial/fixed_wing/linearization.hpp"
#include "rodyn/aerial/fixed_wing/propulsion.hpp"
#include "rodyn/aerial/fixed_wing/trim.hpp"
#include "rodyn/core/error.hpp"

namespace rodyn {
namespace cli {

namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

nlohmann::json mode_json(const FixedWingMode& m) {
  return {{"found", m.found},     {"re", m.lambda.real()}, {"im", m.lambda.imag()},
          {"omega_n", m.omega_n}, {"zeta", m.zeta},        {"time_constant_s", m.time_constant},
          {"period_s", m.period}};
}

void print_mode(const char* name, const FixedWingMode& m) {
  if (!m.found) {
    std::printf("  %-13s not found\n", name);
    return;
  }
  if (m.lambda.imag() != 0.0)
    std::printf("  %-13s %10.5f ± %9.5fi   omega_n %8.4f rad/s  zeta %7.4f  period %8.3f s\n", name,
                m.lambda.real(), m.lambda.imag(), m.omega_n, m.zeta, m.period);
  else
    std::printf("  %-13s %10.5f                time constant %8.3f s (%s)\n", name, m.lambda.real(),
                m.time_constant, m.lambda.real() > 0.0 ? "unstable" : "stable");
}

}  // namespace

int trim_command(const TrimOptions& opt) {
  std::error_code ec;
  const FixedWing ac = std::filesystem::is_regular_file(opt.aircraft, ec)
                           ? load_fixed_wing(opt.aircraft)
                           : fixed_wing_preset(opt.aircraft);  // NameError lists the presets
  if (!(opt.airspeed > 0.0) || !std::isfinite(opt.airspeed))
    throw ParseError("--airspeed: expected a positive speed in m/s");
  const double gamma = opt.gamma_deg / kDeg;
  const FixedWingTrim t = fixed_wing_trim(ac, opt.airspeed, gamma, opt.radius);
  const FixedWingLinearization lin = fixed_wing_linearize(ac, t);
  const FixedWingModes modes = fixed_wing_modes(lin);
  const Propulsion p = propulsion(ac, t.V_a, t.controls.delta_t);
  if (opt.json) {
    nlohmann::json lon = nlohmann::json::array(), lat = nlohmann::json::array();
    for (int i = 0; i < 5; ++i) {
      lon.push_back({modes.lon_eigenvalues[i].real(), modes.lon_eigenvalues[i].imag()});
      lat.push_back({modes.lat_eigenvalues[i].real(), modes.lat_eigenvalues[i].imag()});
    }
    const nlohmann::json j = {
        {"aircraft", ac.name},
        {"airspeed_m_s", t.V_a},
        {"gamma_deg", opt.gamma_deg},
        {"radius_m", std::isinf(t.R) ? nlohmann::json("inf") : nlohmann::json(t.R)},
        {"alpha_deg", t.alpha * kDeg},
        {"beta_deg", t.beta * kDeg},
        {"phi_deg", t.phi * kDeg},
        {"theta_deg", t.theta * kDeg},
        {"delta_e_deg", t.controls.delta_e * kDeg},
        {"delta_a_deg", t.controls.delta_a * kDeg},
        {"delta_r_deg", t.controls.delta_r * kDeg},
        {"delta_t", t.controls.delta_t},
        {"propeller", {{"Omega_rad_s", p.Omega}, {"thrust_N", p.T_p}, {"torque_Nm", p.Q_p}}},
        {"residual", t.residual},
        {"iterations", t.iterations},
        {"converged", t.converged},
        {"feasible", t.feasible},
        {"lon_eigenvalues", lon},
        {"lat_eigenvalues", lat},
        {"modes",
         {{"short_period", mode_json(modes.short_period)},
          {"phugoid", mode_json(modes.phugoid)},
          {"roll", mode_json(modes.roll)},
          {"spiral", mode_json(modes.spiral)},
          {"dutch_roll", mode_json(modes.dutch_roll)}}}};
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::printf("rodyn trim: %s at V_a = %g m/s, gamma = %g deg, R = %s\n", ac.name.c_str(), t.V_a,
              opt.gamma_deg,
              std::isinf(t.R) ? "inf (straight)" : (std::to_string(t.R) + " m").c_str());
  std::printf("  alpha   %9.4f deg     beta    %9.4f deg\n", t.alpha * kDeg, t.beta * kDeg);
  std::printf("  phi     %9.4f deg     theta   %9.4f deg     psi_dot %9.5f rad/s\n", t.phi * kDeg,
              t.theta * kDeg, t.psi_dot);
  std::printf("  delta_e %9.4f deg     delta_a %9.4f deg     delta_r %9.4f deg     delta_t %.5f\n",
              t.controls.delta_e * kDeg, t.controls.delta_a * kDeg, t.controls.delta_r * kDeg,
              t.controls.delta_t);
  std::printf("  propeller: Omega %.2f rad/s, thrust %.4f N, torque %.5f N m\n", p.Omega, p.T_p,
              p.Q_p);
  std::printf("  residual |xdot - xdot*|_inf = %.3g after %d iterations (%s)\n", t.residual,
              t.iterations, t.feasible ? "feasible" : t.message.c_str());
  std::printf(
      "modes (exact linearization, longitudinal (u, w, q, theta, h), lateral (v, p, r, phi, psi)):\n");
  print_mode("short period", modes.short_period);
  print_mode("phugoid", modes.phugoid);
  print_mode("roll", modes.roll);
  print_mode("spiral", modes.spiral);
  print_mode("dutch roll", modes.dutch_roll);
  auto list = [](const char* what, const Eigen::Matrix<std::complex<double>, 5, 1>& e) {
    std::printf("  %s eigenvalues:", what);
    for (int i = 0; i < 5; ++i) std::printf("  %.5g%+.5gi", e[i].real(), e[i].imag());
    std::printf("\n");
  };
  list("lon", modes.lon_eigenvalues);
  list("lat", modes.lat_eigenvalues);
  return 0;
}

}  // namespace cli
}  // namespace rodyn
