// Fixed-wing parameter files (YAML, layout of data/vehicles/aerosonde.yaml).
#include <cmath>

#include "rodyn/io/fixed_wing_file.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/math/angle.hpp"
#include "rodyn/io/config_node.hpp"

namespace rodyn {
namespace {


double num(const ConfigNode& map, const char* key) { return map.at(key).as_double(); }

Vector3 quadratic(const ConfigNode& map, const char* key) {
  const ConfigNode& n = map.at(key);
  const Eigen::VectorXd v = n.as_vector(3, "quadratic coefficients c0 + c1 J + c2 J²");
  return Vector3(v[0], v[1], v[2]);
}

}  // namespace

FixedWing fixed_wing_from_yaml(const ConfigNode& root) {
  root.check_keys({"name", "mass", "inertia", "gravity", "air_density", "geometry", "longitudinal",
                   "lateral", "propulsion", "limits", "initial_state"});
  FixedWing a;
  a.name = root.at("name").as_string();
  a.mass = num(root, "mass");
  const ConfigNode& J = root.at("inertia");
  J.check_keys({"Jx", "Jy", "Jz", "Jxz"});
  a.Jx = num(J, "Jx");
  a.Jy = num(J, "Jy");
  a.Jz = num(J, "Jz");
  a.Jxz = num(J, "Jxz");
  a.gravity = num(root, "gravity");
  a.rho = num(root, "air_density");

  const ConfigNode& g = root.at("geometry");
  g.check_keys({"wing_area", "span", "chord", "oswald", "prop_area"});
  a.S = num(g, "wing_area");
  a.b = num(g, "span");
  a.c = num(g, "chord");
  a.e = num(g, "oswald");
  a.S_prop = num(g, "prop_area");

  const ConfigNode& lo = root.at("longitudinal");
  lo.check_keys({"C_L_0", "C_D_0", "C_m_0", "C_L_alpha", "C_D_alpha", "C_m_alpha", "C_L_q", "C_D_q",
                 "C_m_q", "C_L_delta_e", "C_D_delta_e", "C_m_delta_e", "M", "alpha0", "epsilon",
                 "C_D_p"});
  a.C_L_0 = num(lo, "C_L_0");
  a.C_D_0 = num(lo, "C_D_0");
  a.C_m_0 = num(lo, "C_m_0");
  a.C_L_alpha = num(lo, "C_L_alpha");
  a.C_D_alpha = num(lo, "C_D_alpha");
  a.C_m_alpha = num(lo, "C_m_alpha");
  a.C_L_q = num(lo, "C_L_q");
  a.C_D_q = num(lo, "C_D_q");
  a.C_m_q = num(lo, "C_m_q");
  a.C_L_delta_e = num(lo, "C_L_delta_e");
  a.C_D_delta_e = num(lo, "C_D_delta_e");
  a.C_m_delta_e = num(lo, "C_m_delta_e");
  a.M = num(lo, "M");
  a.alpha0 = num(lo, "alpha0");
  a.epsilon = num(lo, "epsilon");
  a.C_D_p = num(lo, "C_D_p");

  const ConfigNode& la = root.at("lateral");
  la.check_keys({"C_Y_0", "C_ell_0", "C_n_0", "C_Y_beta", "C_ell_beta", "C_n_beta", "C_Y_p",
                 "C_ell_p", "C_n_p", "C_Y_r", "C_ell_r", "C_n_r", "C_Y_delta_a", "C_ell_delta_a",
                 "C_n_delta_a", "C_Y_delta_r", "C_ell_delta_r", "C_n_delta_r"});
  a.C_Y_0 = num(la, "C_Y_0");
  a.C_ell_0 = num(la, "C_ell_0");
  a.C_n_0 = num(la, "C_n_0");
  a.C_Y_beta = num(la, "C_Y_beta");
  a.C_ell_beta = num(la, "C_ell_beta");
  a.C_n_beta = num(la, "C_n_beta");
  a.C_Y_p = num(la, "C_Y_p");
  a.C_ell_p = num(la, "C_ell_p");
  a.C_n_p = num(la, "C_n_p");
  a.C_Y_r = num(la, "C_Y_r");
  a.C_ell_r = num(la, "C_ell_r");
  a.C_n_r = num(la, "C_n_r");
  a.C_Y_delta_a = num(la, "C_Y_delta_a");
  a.C_ell_delta_a = num(la, "C_ell_delta_a");
  a.C_n_delta_a = num(la, "C_n_delta_a");
  a.C_Y_delta_r = num(la, "C_Y_delta_r");
  a.C_ell_delta_r = num(la, "C_ell_delta_r");
  a.C_n_delta_r = num(la, "C_n_delta_r");

  const ConfigNode& p = root.at("propulsion");
  p.check_keys({"prop_diameter", "motor_kv_rpm_per_volt", "motor_resistance", "no_load_current",
                "battery_cells", "C_Q", "C_T"});
  a.D_prop = num(p, "prop_diameter");
  const ConfigNode& kv = p.at("motor_kv_rpm_per_volt");
  const double kv_rpm = kv.as_double();
  if (!(kv_rpm > 0.0)) kv.fail("must be positive (rpm/V)");
  // K_V (V s/rad) = 1 / (KV (rpm/V) · 2π/60); K_Q = K_V in SI units.
  a.K_V = 60.0 / (2.0 * kPi * kv_rpm);
  a.K_Q = a.K_V;
  a.R_motor = num(p, "motor_resistance");
  a.i0 = num(p, "no_load_current");
  const ConfigNode& cells = p.at("battery_cells");
  const int n_cells = cells.as_int();
  if (n_cells < 1) cells.fail("must be at least 1");
  a.V_max = 3.7 * n_cells;  // 3.7 V nominal per lithium-polymer cell
  a.C_Q = quadratic(p, "C_Q");
  a.C_T = quadratic(p, "C_T");

  const ConfigNode lim = root["limits"];
  if (!lim.is_null()) {
    lim.check_keys({"delta_e_max_deg", "delta_a_max_deg", "delta_r_max_deg", "delta_t_min",
                    "delta_t_max"});
    const double deg = kPi / 180.0;
    a.delta_e_max = lim.get("delta_e_max_deg", a.delta_e_max / deg) * deg;
    a.delta_a_max = lim.get("delta_a_max_deg", a.delta_a_max / deg) * deg;
    a.delta_r_max = lim.get("delta_r_max_deg", a.delta_r_max / deg) * deg;
    a.delta_t_min = lim.get("delta_t_min", a.delta_t_min);
    a.delta_t_max = lim.get("delta_t_max", a.delta_t_max);
  }
  const ConfigNode init = root["initial_state"];
  if (!init.is_null()) {
    init.check_keys({"down_position", "airspeed_u"});
    a.initial_p_d = init.get("down_position", a.initial_p_d);
    a.initial_u = init.get("airspeed_u", a.initial_u);
  }
  try {
    finalize_fixed_wing(a);
  } catch (const DomainError& err) {
    throw DomainError(root.source() + ": " + err.what());
  }
  return a;
}

FixedWing load_fixed_wing(const std::string& path) { return fixed_wing_from_yaml(load_yaml(path)); }

}  // namespace rodyn
