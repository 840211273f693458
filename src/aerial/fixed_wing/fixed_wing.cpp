// Fixed-wing description: derived constants, validation, compiled-in presets.
#include "rodyn/aerial/fixed_wing/fixed_wing.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "rodyn/core/error.hpp"
#include "rodyn/math/angle.hpp"

namespace rodyn {
namespace {


[[noreturn]] void bad(const FixedWing& a, const char* field, double value, const char* why) {
  std::ostringstream os;
  os.precision(9);
  os << "fixed wing '" << a.name << "': " << field << " = " << value << ": " << why;
  throw DomainError(os.str());
}

void positive(const FixedWing& a, const char* field, double v) {
  if (!std::isfinite(v)) bad(a, field, v, "must be finite");
  if (!(v > 0.0)) bad(a, field, v, "must be positive");
}

void finite(const FixedWing& a, const char* field, double v) {
  if (!std::isfinite(v)) bad(a, field, v, "must be finite");
}

FixedWingGamma gamma_constants(const FixedWing& a) {
  // Γ constants of the rotational equations, [Beard & McLain 2012, eq. 3.13].
  FixedWingGamma g;
  g.G = a.Jx * a.Jz - a.Jxz * a.Jxz;
  g.G1 = a.Jxz * (a.Jx - a.Jy + a.Jz) / g.G;
  g.G2 = (a.Jz * (a.Jz - a.Jy) + a.Jxz * a.Jxz) / g.G;
  g.G3 = a.Jz / g.G;
  g.G4 = a.Jxz / g.G;
  g.G5 = (a.Jz - a.Jx) / a.Jy;
  g.G6 = a.Jxz / a.Jy;
  g.G7 = ((a.Jx - a.Jy) * a.Jx + a.Jxz * a.Jxz) / g.G;
  g.G8 = a.Jx / g.G;
  return g;
}

}  // namespace

void check_fixed_wing(const FixedWing& a) {
  positive(a, "mass", a.mass);
  positive(a, "inertia.Jx", a.Jx);
  positive(a, "inertia.Jy", a.Jy);
  positive(a, "inertia.Jz", a.Jz);
  finite(a, "inertia.Jxz", a.Jxz);
  if (!(a.Jx * a.Jz > a.Jxz * a.Jxz))
    bad(a, "inertia.Jxz", a.Jxz, "inertia not positive definite (needs Jx Jz > Jxz²)");
  // Principal moments must satisfy the triangle inequality (a physical mass distribution).
  {
    const double tr = a.Jx + a.Jz, det = a.Jx * a.Jz - a.Jxz * a.Jxz;
    const double disc = std::sqrt(std::max(0.0, 0.25 * tr * tr - det));
    const double I1 = 0.5 * tr + disc, I3 = 0.5 * tr - disc, I2 = a.Jy;
    const double tol = 1e-12 * (I1 + I2 + I3);
    if (I1 > I2 + I3 + tol || I2 > I1 + I3 + tol || I3 > I1 + I2 + tol)
      bad(a, "inertia.Jy", a.Jy, "principal moments violate the triangle inequality");
  }
  positive(a, "gravity", a.gravity);
  positive(a, "air_density", a.rho);
  positive(a, "geometry.wing_area", a.S);
  positive(a, "geometry.span", a.b);
  positive(a, "geometry.chord", a.c);
  positive(a, "geometry.oswald", a.e);
  if (!std::isfinite(a.S_prop) || a.S_prop < 0.0)
    bad(a, "geometry.prop_area", a.S_prop, "must be finite and non-negative");
  const double coeffs[] = {
      a.C_L_0,         a.C_D_0,      a.C_m_0,       a.C_L_alpha,     a.C_D_alpha,   a.C_m_alpha,
      a.C_L_q,         a.C_D_q,      a.C_m_q,       a.C_L_delta_e,   a.C_D_delta_e, a.C_m_delta_e,
      a.epsilon,       a.C_D_p,      a.C_Y_0,       a.C_ell_0,       a.C_n_0,       a.C_Y_beta,
      a.C_ell_beta,    a.C_n_beta,   a.C_Y_p,       a.C_ell_p,       a.C_n_p,       a.C_Y_r,
      a.C_ell_r,       a.C_n_r,      a.C_Y_delta_a, a.C_ell_delta_a, a.C_n_delta_a, a.C_Y_delta_r,
      a.C_ell_delta_r, a.C_n_delta_r};
  for (double v : coeffs) finite(a, "aerodynamic coefficient", v);
  positive(a, "longitudinal.M", a.M);
  positive(a, "longitudinal.alpha0", a.alpha0);
  if (a.C_D_p < 0.0) bad(a, "longitudinal.C_D_p", a.C_D_p, "must be non-negative");
  positive(a, "propulsion.prop_diameter", a.D_prop);
  positive(a, "propulsion.K_V", a.K_V);
  positive(a, "propulsion.K_Q", a.K_Q);
  positive(a, "propulsion.motor_resistance", a.R_motor);
  finite(a, "propulsion.no_load_current", a.i0);
  if (a.i0 < 0.0) bad(a, "propulsion.no_load_current", a.i0, "must be non-negative");
  positive(a, "propulsion.V_max", a.V_max);
  for (int i = 0; i < 3; ++i) {
    finite(a, "propulsion.C_T", a.C_T[i]);
    finite(a, "propulsion.C_Q", a.C_Q[i]);
  }
  positive(a, "limits.delta_e_max", a.delta_e_max);
  positive(a, "limits.delta_a_max", a.delta_a_max);
  positive(a, "limits.delta_r_max", a.delta_r_max);
  finite(a, "limits.delta_t_min", a.delta_t_min);
  finite(a, "limits.delta_t_max", a.delta_t_max);
  if (!(a.delta_t_min < a.delta_t_max))
    bad(a, "limits.delta_t_max", a.delta_t_max, "must exceed delta_t_min");
  finite(a, "initial_state.down_position", a.initial_p_d);
  finite(a, "initial_state.airspeed_u", a.initial_u);
  // Derived fields must match (finalize_fixed_wing computes them).
  const double AR = a.b * a.b / a.S;
  if (!(std::abs(a.AR - AR) <= 1e-12 * AR))
    bad(a, "AR", a.AR, "not b²/S (call finalize_fixed_wing)");
  // Relative, not exact: with FMA contraction (-march=native) the same expression may round
  // differently where it is inlined.
  const FixedWingGamma g = gamma_constants(a);
  const auto near = [](double x, double y) {
    return std::abs(x - y) <= 1e-12 * std::max(std::abs(x), std::abs(y));
  };
  const double stored[] = {a.Gamma.G,  a.Gamma.G1, a.Gamma.G2, a.Gamma.G3, a.Gamma.G4,
                           a.Gamma.G5, a.Gamma.G6, a.Gamma.G7, a.Gamma.G8};
  const double fresh[] = {g.G, g.G1, g.G2, g.G3, g.G4, g.G5, g.G6, g.G7, g.G8};
  for (int i = 0; i < 9; ++i)
    if (!near(stored[i], fresh[i]))
      bad(a, i == 0 ? "Gamma.G" : ("Gamma.G" + std::to_string(i)).c_str(), stored[i],
          "Γ constants stale (call finalize_fixed_wing)");
}

void finalize_fixed_wing(FixedWing& a) {
  if (std::isfinite(a.b) && std::isfinite(a.S) && a.S > 0.0) a.AR = a.b * a.b / a.S;
  if (a.Jx * a.Jz - a.Jxz * a.Jxz > 0.0 && a.Jy > 0.0) a.Gamma = gamma_constants(a);
  check_fixed_wing(a);
}

FixedWing fixed_wing_preset(const std::string& name) {
  if (name != "aerosonde")
    throw NameError("fixed_wing_preset: unknown aircraft '" + name + "' (known: aerosonde)");
  // Aerosonde UAV, R. W. Beard and T. W. McLain, "Small Unmanned Aircraft: Theory and
  // Practice", Princeton University Press, 2012, app. E, with the propeller/motor model of the
  // book's supplement; the values of data/vehicles/aerosonde.yaml.
  FixedWing a;
  a.name = "aerosonde";
  a.mass = 11.0;
  a.Jx = 0.8244;
  a.Jy = 1.135;
  a.Jz = 1.759;
  a.Jxz = 0.1204;
  a.gravity = 9.81;
  a.rho = 1.2682;
  a.S = 0.55;
  a.b = 2.8956;
  a.c = 0.18994;
  a.e = 0.9;
  a.S_prop = 0.2027;
  a.C_L_0 = 0.23;
  a.C_D_0 = 0.043;
  a.C_m_0 = 0.0135;
  a.C_L_alpha = 5.61;
  a.C_D_alpha = 0.03;
  a.C_m_alpha = -2.74;
  a.C_L_q = 7.95;
  a.C_D_q = 0.0;
  a.C_m_q = -38.21;
  a.C_L_delta_e = 0.13;
  a.C_D_delta_e = 0.0135;
  a.C_m_delta_e = -0.99;
  a.M = 50.0;
  a.alpha0 = 0.47;
  a.epsilon = 0.16;
  a.C_D_p = 0.0;
  a.C_Y_0 = 0.0;
  a.C_ell_0 = 0.0;
  a.C_n_0 = 0.0;
  a.C_Y_beta = -0.98;
  a.C_ell_beta = -0.13;
  a.C_n_beta = 0.073;
  a.C_Y_p = 0.0;
  a.C_ell_p = -0.51;
  a.C_n_p = 0.069;
  a.C_Y_r = 0.0;
  a.C_ell_r = 0.25;
  a.C_n_r = -0.095;
  a.C_Y_delta_a = 0.075;
  a.C_ell_delta_a = 0.17;
  a.C_n_delta_a = -0.011;
  a.C_Y_delta_r = 0.19;
  a.C_ell_delta_r = 0.0024;
  a.C_n_delta_r = -0.069;
  a.D_prop = 0.508;
  a.K_V = 60.0 / (2.0 * kPi * 145.0);
  a.K_Q = a.K_V;
  a.R_motor = 0.042;
  a.i0 = 1.5;
  a.V_max = 3.7 * 12;
  a.C_Q = Vector3(0.005230, 0.004970, -0.01664);
  a.C_T = Vector3(0.09357, -0.06044, -0.1079);
  a.initial_p_d = -100.0;
  a.initial_u = 25.0;
  finalize_fixed_wing(a);
  return a;
}

}  // namespace rodyn
