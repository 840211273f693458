#include "rodyn/aerial/rotor/bemt.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "aerial/rotor/internal/blade.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/math/angle.hpp"

namespace rodyn {
namespace {


struct Annulus {
  double r, dr, c, theta, omega, V, rho, R;
  int B;
  bool tip_loss;
};

struct Eval {
  double phi, alpha, F, dT_blade, dQ, f;
};

Eval evaluate(const Annulus& a, const Airfoil& af, double v) {
  Eval e{};
  const double UT = a.omega * a.r;
  const double UP = a.V + v;
  e.phi = std::atan2(UP, UT);
  e.alpha = a.theta - e.phi;
  e.F = 1.0;
  if (a.tip_loss && e.phi > 1e-12) {
    // Notes/brief form F = (2/π) acos(exp(−f)), f = B (R − r)/(2 r φ) (small-angle Prandtl).
    const double f = a.B * (a.R - a.r) / (2.0 * a.r * e.phi);
    e.F = 2.0 / kPi * std::acos(std::exp(-f));
  }
  const double U2 = UT * UT + UP * UP;
  const double cl = airfoil_cl(af, e.alpha);
  const double cd = airfoil_cd(af, e.alpha);
  const double q = a.B * 0.5 * a.rho * U2 * a.c * a.dr;
  e.dT_blade = q * (cl * std::cos(e.phi) - cd * std::sin(e.phi));
  e.dQ = q * (cl * std::sin(e.phi) + cd * std::cos(e.phi)) * a.r;
  const double dT_mom = 4.0 * kPi * a.rho * e.F * a.r * UP * v * a.dr;
  e.f = dT_mom - e.dT_blade;
  return e;
}

}  // namespace

double airfoil_cl(const Airfoil& af, double alpha) {
  if (af.stall == StallModel::Saturate) {
    const double a = std::clamp(alpha, -af.alpha_stall, af.alpha_stall);
    return af.lift_slope * (a - af.alpha0);
  }
  if (af.stall == StallModel::FlatPlate && std::abs(alpha) > af.alpha_stall)
    return 2.0 * std::sin(alpha) * std::cos(alpha);
  return af.lift_slope * (alpha - af.alpha0);
}

double airfoil_cd(const Airfoil& af, double alpha) {
  const double d = alpha - af.alpha_dmin;
  const double polar = af.cd0 + af.cd2 * d * d;
  if (af.stall == StallModel::FlatPlate && std::abs(alpha) > af.alpha_stall) {
    const double s = std::sin(alpha);
    return std::max(polar, 2.0 * s * s);
  }
  return polar;
}

RotorGeometry linear_blade(double R, double r_hub, int B, double c_root, double c_tip,
                           double theta_root, double theta_tip) {
  blade::check_basic(R, r_hub, B);
  if (!(c_root > 0.0) || !(c_tip > 0.0)) throw DomainError("chord: must be > 0");
  RotorGeometry g;
  g.R = R;
  g.r_hub = r_hub;
  g.B = B;
  g.r = {r_hub, R};
  g.chord = {c_root, c_tip};
  g.twist = {theta_root, theta_tip};
  return g;
}

RotorGeometry ideal_twist_blade(double R, double r_hub, int B, double c, double theta_tip, int n) {
  blade::check_basic(R, r_hub, B);
  if (!(c > 0.0)) throw DomainError("c: chord must be > 0");
  if (n < 2) throw DomainError("n: need at least 2 stations");
  if (!(r_hub > 0.0)) throw DomainError("r_hub: ideal twist θ_tip R/r needs r_hub > 0");
  RotorGeometry g;
  g.R = R;
  g.r_hub = r_hub;
  g.B = B;
  for (int k = 0; k < n; ++k) {
    const double r = r_hub + (R - r_hub) * k / (n - 1);
    g.r.push_back(r);
    g.chord.push_back(c);
    g.twist.push_back(theta_tip * R / r);
  }
  return g;
}

RotorGeometry with_collective(const RotorGeometry& geom, double delta_theta) {
  RotorGeometry g = geom;
  for (double& t : g.twist) t += delta_theta;
  return g;
}

BemtResult bemt_solve(const RotorGeometry& geom, const Airfoil& af, double omega, double V,
                      const BemtOptions& opt, double rho) {
  blade::check_geometry(geom);
  if (!(omega > 0.0) || !std::isfinite(omega))
    throw DomainError("omega: must be finite and > 0, got " + std::to_string(omega));
  if (!(V >= 0.0) || !std::isfinite(V))
    throw DomainError("V: axial speed must be finite and >= 0 (descent not modelled)");
  if (!(rho > 0.0) || !std::isfinite(rho)) throw DomainError("rho: must be finite and > 0");
  if (opt.n_annuli < 1) throw DomainError("n_annuli: must be >= 1");

  BemtResult res;
  res.omega = omega;
  res.V = V;
  res.converged = true;
  const double R = geom.R;
  const double vtip = omega * R;
  const double dr = (R - geom.r_hub) / opt.n_annuli;
  const double vtol = opt.tol * vtip;
  double P_useful = 0.0;
  res.stations.reserve(static_cast<std::size_t>(opt.n_annuli));
  for (int k = 0; k < opt.n_annuli; ++k) {
    Annulus a{};
    a.r = geom.r_hub + (k + 0.5) * dr;
    a.dr = dr;
    a.c = blade::interp(geom.r, geom.chord, a.r);
    a.theta = blade::interp(geom.r, geom.twist, a.r);
    a.omega = omega;
    a.V = V;
    a.rho = rho;
    a.R = R;
    a.B = geom.B;
    a.tip_loss = opt.tip_loss;

    double lo = 0.0, hi = 0.0;
    bool ok = true;
    const Eval e0 = evaluate(a, af, 0.0);
    if (e0.f <= 0.0) {
      // Positive blade loading: root at v_i ≥ 0; expand hi until momentum exceeds blade thrust.
      hi = std::max(vtip, V) * 0.1 + 1e-9;
      int expand = 0;
      while (evaluate(a, af, hi).f < 0.0 && expand < 80) {
        lo = hi;
        hi *= 2.0;
        ++expand;
      }
      ok = expand < 80;
    } else {
      // Negative loading: a root with −V/2 ≤ v_i < 0 exists only if the blade's negative
      // thrust does not exceed the momentum minimum at v_i = −V/2.
      lo = -0.5 * V;
      hi = 0.0;
      ok = evaluate(a, af, lo).f <= 0.0;
    }
    double v = ok ? 0.5 * (lo + hi) : 0.0;
    if (ok) {
      for (int it = 0; it < opt.max_iter && hi - lo > vtol; ++it) {
        v = 0.5 * (lo + hi);
        if (evaluate(a, af, v).f < 0.0) lo = v;
        else hi = v;
      }
      v = 0.5 * (lo + hi);
      ok = hi - lo <= vtol || hi - lo <= 1e-15;
    }
    const Eval e = evaluate(a, af, v);
    BemtStation s;
    s.r = a.r;
    s.v_i = v;
    s.lambda = (V + v) / vtip;
    s.phi = e.phi;
    s.alpha = e.alpha;
    s.F = e.F;
    s.dT = e.dT_blade;
    s.dQ = e.dQ;
    s.converged = ok;
    res.converged = res.converged && ok;
    res.T += s.dT;
    res.Q += s.dQ;
    res.P_induced += s.dT * v;
    P_useful += s.dT * (V + v);
    res.stations.push_back(s);
  }
  res.P = res.Q * omega;
  res.P_profile = res.P - P_useful;
  res.C_T = thrust_coefficient(res.T, omega, R, rho);
  res.C_Q = torque_coefficient(res.Q, omega, R, rho);
  res.FM = (res.T > 0.0 && res.P > 0.0) ? figure_of_merit(res.T, res.P, R, rho) : 0.0;
  res.mu = advance_ratio(V, omega, R);
  res.J = propeller_advance_ratio(V, omega, R);
  res.efficiency = res.P > 0.0 ? res.T * V / res.P : 0.0;
  return res;
}

std::vector<BemtResult> bemt_sweep_speed(const RotorGeometry& geom, const Airfoil& af,
                                         const std::vector<double>& omegas, double V,
                                         const BemtOptions& opt, double rho) {
  std::vector<BemtResult> out;
  out.reserve(omegas.size());
  for (double w : omegas) out.push_back(bemt_solve(geom, af, w, V, opt, rho));
  return out;
}

std::vector<BemtResult> bemt_sweep_advance(const RotorGeometry& geom, const Airfoil& af,
                                           double omega, const std::vector<double>& mus,
                                           const BemtOptions& opt, double rho) {
  std::vector<BemtResult> out;
  out.reserve(mus.size());
  for (double mu : mus) {
    if (!(mu >= 0.0)) throw DomainError("mus: advance ratios must be >= 0");
    out.push_back(bemt_solve(geom, af, omega, mu * omega * geom.R, opt, rho));
  }
  return out;
}

}  // namespace rodyn
