// `rodyn prop PROP.yaml --rpm N[,N...] [--airspeed V[,V...]] [--json]`: blade element momentum
// theory of a propeller at the given speeds, with momentum theory alongside.

#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "rodyn/aerial/rotor/bemt_forward.hpp"
#include "rodyn/io/propeller_description.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/math/angle.hpp"

namespace rodyn {
namespace cli {

namespace {}  // namespace

int prop_command(const PropOptions& opt) {
  const PropellerDescription d = load_propeller(opt.propeller);
  if (opt.rpm.empty()) throw ParseError("--rpm: give at least one rotor speed (rev/min)");
  for (double n : opt.rpm)
    if (!(n > 0.0) || !std::isfinite(n)) throw ParseError("--rpm: speeds must be positive");
  const std::vector<double> speeds = opt.airspeed.empty() ? std::vector<double>{0.0} : opt.airspeed;
  for (double v : speeds)
    if (!(v >= 0.0) || !std::isfinite(v))
      throw ParseError("--airspeed: axial speeds must be >= 0 (m/s; descent is not modelled)");
  const double R = d.geometry.R, rho = d.air_density;
  nlohmann::json out = nlohmann::json::array();
  if (!opt.json) {
    std::printf(
        "rodyn prop: %s (R = %.4g m, %d blades, rho = %.4g kg/m^3, %d annuli, tip loss %s)\n",
        d.name.c_str(), R, d.geometry.B, rho, d.options.n_annuli,
        d.options.tip_loss ? "on" : "off");
    std::printf(
        "coefficients: C_T = T/(rho/2 A (wR)^2), C_Q = Q/(rho/2 A (wR)^2 R); C_t = T/(rho n^2 D^4)\n\n");
    std::printf("%8s %7s %6s %9s %9s %9s %9s %9s %8s %6s %6s %9s %6s\n", "rpm", "V[m/s]", "J",
                "T[N]", "Q[N m]", "P[W]", "C_T", "C_Q", "C_t", "FM", "eta", "P_mom[W]", "P/Pm");
  }
  bool all_converged = true;
  for (double rpm : opt.rpm)
    for (double V : speeds) {
      const double omega = rpm * 2.0 * kPi / 60.0;
      const BemtResult r = bemt_solve(d.geometry, d.airfoil, omega, V, d.options, rho);
      all_converged = all_converged && r.converged;
      // momentum theory for the same thrust: P = T (V + v_i), v_i from the axial balance
      double P_mom = 0.0;
      if (r.T > 0.0) P_mom = r.T * (V + axial_induced_velocity(r.T, V, R, rho));
      const double Ct = propeller_ct_from_lecture(r.C_T);
      if (opt.json) {
        out.push_back({{"rpm", rpm},
                       {"omega_rad_s", omega},
                       {"V_m_s", V},
                       {"J", r.J},
                       {"mu", r.mu},
                       {"T_N", r.T},
                       {"Q_Nm", r.Q},
                       {"P_W", r.P},
                       {"P_induced_W", r.P_induced},
                       {"P_profile_W", r.P_profile},
                       {"C_T", r.C_T},
                       {"C_Q", r.C_Q},
                       {"C_t", Ct},
                       {"C_q", propeller_cq_from_lecture(r.C_Q)},
                       {"FM", r.FM},
                       {"efficiency", r.efficiency},
                       {"P_momentum_W", P_mom},
                       {"converged", r.converged}});
      } else {
        std::printf(
            "%8.0f %7.3g %6.3f %9.4g %9.4g %9.4g %9.4g %9.4g %8.4g %6.3f %6.3f %9.4g %6.3f%s\n",
            rpm, V, r.J, r.T, r.Q, r.P, r.C_T, r.C_Q, Ct, r.FM, r.efficiency, P_mom,
            P_mom > 0.0 ? r.P / P_mom : 0.0, r.converged ? "" : "  (not converged)");
      }
    }
  // forward (edgewise) flight: blade elements over the azimuth, Glauert inflow
  nlohmann::json fwd = nlohmann::json::array();
  if (!opt.inplane.empty()) {
    for (double v : opt.inplane)
      if (!(v >= 0.0) || !std::isfinite(v))
        throw ParseError("--inplane: speeds must be >= 0 (m/s)");
    if (!opt.json) {
      std::printf(
          "\nforward flight (rigid blades, Glauert uniform inflow, axial speed %.3g m/s): "
          "C_H = H/(rho/2 A (wR)^2), C_R = R_m/(rho/2 A (wR)^2 R)\n",
          speeds.front());
      std::printf("%8s %7s %6s %7s %9s %9s %9s %9s %9s %9s %9s %9s\n", "rpm", "Vx[m/s]", "mu",
                  "lambda", "T[N]", "H[N]", "Q[N m]", "R_m[N m]", "C_T", "C_H", "C_Q", "C_R");
    }
    for (double rpm : opt.rpm)
      for (double Vx : opt.inplane) {
        const double omega = rpm * 2.0 * kPi / 60.0;
        const ForwardFlightResult f =
            bemt_forward_flight(d.geometry, d.airfoil, omega, Vx, speeds.front(), {}, rho);
        all_converged = all_converged && f.converged;
        if (opt.json) {
          fwd.push_back({{"rpm", rpm},
                         {"V_x_m_s", Vx},
                         {"V_z_m_s", speeds.front()},
                         {"mu", f.mu},
                         {"lambda", f.lambda},
                         {"v_i_m_s", f.v_i},
                         {"T_N", f.T},
                         {"H_N", f.H},
                         {"Y_N", f.Y},
                         {"Q_Nm", f.Q},
                         {"P_W", f.P},
                         {"R_m_Nm", f.R_m},
                         {"M_p_Nm", f.M_p},
                         {"C_T", f.C_T},
                         {"C_H", f.C_H},
                         {"C_Q", f.C_Q},
                         {"C_R", f.C_R},
                         {"converged", f.converged}});
        } else {
          std::printf("%8.0f %7.3g %6.3f %7.4f %9.4g %9.4g %9.4g %9.4g %9.4g %9.4g %9.4g %9.4g%s\n",
                      rpm, Vx, f.mu, f.lambda, f.T, f.H, f.Q, f.R_m, f.C_T, f.C_H, f.C_Q, f.C_R,
                      f.converged ? "" : "  (not converged)");
        }
      }
  }
  if (opt.json) {
    nlohmann::json j = {{"propeller", d.name},
                        {"radius_m", R},
                        {"blades", d.geometry.B},
                        {"air_density", rho},
                        {"results", out}};
    if (!opt.inplane.empty()) j["forward_flight"] = fwd;
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf(
        "\nFM: figure of merit T^1.5/(sqrt(2 rho A) P) (hover); eta = T V / P; P_mom: ideal "
        "momentum-theory power T (V + v_i) for the same thrust.\n");
  }
  return all_converged ? 0 : 3;
}

}  // namespace cli
}  // namespace rodyn
