#include "rodyn/aerial/rotor/bemt_forward.hpp"

#include <cmath>
#include <string>

#include "aerial/rotor/internal/blade.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/math/angle.hpp"

namespace rodyn {
namespace {


struct Loads {
  double T = 0, H = 0, Y = 0, Q = 0, R_m = 0, M_p = 0;
};

// Blade-element integration at a given total normal velocity U_P = V_z + v_i (header sums).
Loads integrate(const RotorGeometry& g, const Airfoil& af, double omega, double V_x, double U_P,
                const ForwardFlightOptions& o, double rho) {
  Loads L;
  const double dr = (g.R - g.r_hub) / o.n_radial;
  const double dpsi = 2.0 * kPi / o.n_azimuth;
  for (int i = 0; i < o.n_radial; ++i) {
    const double r = g.r_hub + (i + 0.5) * dr;
    const double c = blade::interp(g.r, g.chord, r);
    const double theta = blade::interp(g.r, g.twist, r);
    for (int k = 0; k < o.n_azimuth; ++k) {
      const double psi = k * dpsi;
      const double s = std::sin(psi), co = std::cos(psi);
      const double U_T = omega * r + V_x * s;
      const double phi = std::atan2(U_P, U_T);
      const double alpha = theta - phi;
      const double q = 0.5 * rho * (U_T * U_T + U_P * U_P) * c;
      const double dL = q * airfoil_cl(af, alpha), dD = q * airfoil_cd(af, alpha);
      const double dT = dL * std::cos(phi) - dD * std::sin(phi);
      const double dF = dL * std::sin(phi) + dD * std::cos(phi);
      L.T += dT;
      L.Q += r * dF;
      L.H += dF * s;
      L.Y -= dF * co;
      L.R_m += r * dT * s;
      L.M_p -= r * dT * co;
    }
  }
  const double w = g.B * dr / o.n_azimuth;  // B blades, ⟨·⟩ over ψ, ∫ dr
  L.T *= w;
  L.H *= w;
  L.Y *= w;
  L.Q *= w;
  L.R_m *= w;
  L.M_p *= w;
  return L;
}

}  // namespace

ForwardFlightResult bemt_forward_flight(const RotorGeometry& g, const Airfoil& af, double omega,
                                        double V_x, double V_z, const ForwardFlightOptions& o,
                                        double rho) {
  blade::check_geometry(g);
  if (!(std::isfinite(omega) && omega > 0.0))
    throw DomainError("bemt_forward_flight: omega must be positive and finite");
  if (!(std::isfinite(V_x) && V_x >= 0.0))
    throw DomainError("bemt_forward_flight: in-plane speed V_x must be >= 0 and finite");
  if (!std::isfinite(V_z)) throw DomainError("bemt_forward_flight: V_z must be finite");
  if (!(std::isfinite(rho) && rho > 0.0)) throw DomainError("bemt_forward_flight: rho must be > 0");
  if (o.n_radial < 1 || o.n_azimuth < 4)
    throw DomainError("bemt_forward_flight: need n_radial >= 1 and n_azimuth >= 4");
  const bool prescribed = !std::isnan(o.inflow_ratio);
  if (prescribed && !std::isfinite(o.inflow_ratio))
    throw DomainError("bemt_forward_flight: inflow_ratio must be finite (or NaN for Glauert)");
  if (!prescribed && V_z < 0.0)
    throw DomainError(
        "bemt_forward_flight: V_z < 0 (descent) is outside Glauert's momentum "
        "theory; prescribe inflow_ratio");
  const double R = g.R, A = kPi * R * R, tip = omega * R;
  ForwardFlightResult res;
  res.omega = omega;
  res.V_x = V_x;
  res.V_z = V_z;
  res.mu = V_x / tip;
  res.mu_z = V_z / tip;
  double v = 0.0;
  if (prescribed) {
    v = o.inflow_ratio * tip - V_z;
    res.converged = true;
  } else {
    // f(v) = v − T(v)/(2ρA√(V_x² + (V_z + v)²)) is increasing in v (T decreases with inflow).
    auto f = [&](double vi) {
      const Loads L = integrate(g, af, omega, V_x, V_z + vi, o, rho);
      return vi - L.T / (2.0 * rho * A * std::sqrt(V_x * V_x + (V_z + vi) * (V_z + vi)) + 1e-300);
    };
    if (f(0.0) < 0.0) {
      double lo = 0.0, hi = 0.05 * tip;
      int grow = 0;
      while (f(hi) < 0.0 && grow++ < 60) {
        lo = hi;
        hi *= 2.0;
      }
      if (grow <= 60) {
        for (int it = 0; it < o.max_iter && hi - lo > o.tol * tip; ++it) {
          const double mid = 0.5 * (lo + hi);
          (f(mid) < 0.0 ? lo : hi) = mid;
        }
        v = 0.5 * (lo + hi);
        res.converged = hi - lo <= 10.0 * o.tol * tip;
      }
    } else {
      res.converged = true;  // no positive thrust at zero inflow: v_i = 0
    }
  }
  res.v_i = v;
  res.lambda = (V_z + v) / tip;
  const Loads L = integrate(g, af, omega, V_x, V_z + v, o, rho);
  res.T = L.T;
  res.H = L.H;
  res.Y = L.Y;
  res.Q = L.Q;
  res.P = L.Q * omega;
  res.R_m = L.R_m;
  res.M_p = L.M_p;
  const double qA = 0.5 * rho * A * tip * tip;
  res.C_T = L.T / qA;
  res.C_H = L.H / qA;
  res.C_Q = L.Q / (qA * R);
  res.C_R = L.R_m / (qA * R);
  return res;
}

}  // namespace rodyn
