// Forward-flight blade element theory (bemt_forward.hpp): closed-form small-angle coefficients,
// symmetry in hover, Glauert's inflow, the exact power balance, signs and errors.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "rodyn/aerial/rotor/bemt.hpp"
#include "rodyn/aerial/rotor/bemt_forward.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/math/angle.hpp"
#include "support/record.hpp"

namespace rodyn {
namespace {


Airfoil linear_airfoil(double a, double cd0) {
  Airfoil af;
  af.lift_slope = a;
  af.alpha0 = 0.0;
  af.cd0 = cd0;
  af.cd2 = 0.0;
  af.stall = StallModel::None;
  return af;
}

TEST(BemtForward, SmallAngleCoefficientsMatchTheClosedForm) {
  const double R = 0.15, c = 0.02, th0 = 0.04, a = 5.7, cd0 = 0.01, lam = 0.01;
  const int B = 2;
  const double xh = 0.25;  // root cut-out beyond μR: no reverse flow on the blade
  const RotorGeometry g = linear_blade(R, xh * R, B, c, c, th0, th0);
  const Airfoil af = linear_airfoil(a, cd0);
  const double sigma = B * c / (kPi * R), omega = 600.0;
  ForwardFlightOptions o;
  o.n_radial = 800;
  o.n_azimuth = 64;
  o.inflow_ratio = lam;
  double worst = 0.0;
  for (double mu : {0.05, 0.1, 0.2}) {
    const ForwardFlightResult r = bemt_forward_flight(g, af, omega, mu * omega * R, 0.0, o);
    // the header's closed form integrated from x_h = r_hub/R to 1
    const double x1 = 1 - xh, x2 = 1 - xh * xh, x3 = 1 - xh * xh * xh, x4 = 1 - std::pow(xh, 4);
    const double CT = sigma * a * (th0 * (x3 / 3 + mu * mu * x1 / 2) - lam * x2 / 2);
    const double CH = sigma * mu * (a * th0 * lam * x1 + cd0 * x2) / 2;
    const double CR = sigma * a * mu * (th0 * x3 / 3 - lam * x2 / 4);
    const double CQ = sigma *
                      (a * lam * (th0 * x3 / 3 - lam * x2 / 2) + cd0 * (x4 + mu * mu * x2) / 4);
    const double e[4] = {std::abs(r.C_T / CT - 1), std::abs(r.C_H / CH - 1),
                         std::abs(r.C_R / CR - 1), std::abs(r.C_Q / CQ - 1)};
    char mu_key[32];  // "_mu_0_05": the advance ratio in the key
    std::snprintf(mu_key, sizeof mu_key, "_mu_%d_%02d", static_cast<int>(mu),
                  static_cast<int>(std::lround(100 * mu)) % 100);
    const std::string at = mu_key;
    test::record("thrust_coefficient_rel_dev" + at, e[0]);
    test::record("h_force_coefficient_rel_dev" + at, e[1]);
    test::record("rolling_moment_coefficient_rel_dev" + at, e[2]);
    test::record("torque_coefficient_rel_dev" + at, e[3]);
    for (double x : e) worst = std::max(worst, x);
  }
  test::record("worst_rel_dev", worst);
  EXPECT_LT(worst, 5e-3);  // higher-order angle terms (φ, λ ~ 1e-2) and the reverse-flow root
}

TEST(BemtForward, HoverIsAxisymmetricAndGlauertInflowIsMomentumTheory) {
  const RotorGeometry g = linear_blade(0.1, 0.01, 2, 0.02, 0.012, 0.35, 0.12);
  Airfoil af;
  const ForwardFlightResult h = bemt_forward_flight(g, af, 1000.0, 0.0, 0.0);
  ASSERT_TRUE(h.converged);
  const double scale = std::abs(h.T) * g.R;
  EXPECT_LT(std::abs(h.H) * g.R / scale, 1e-13);
  EXPECT_LT(std::abs(h.Y) * g.R / scale, 1e-13);
  EXPECT_LT(std::abs(h.R_m) / scale, 1e-13);
  EXPECT_LT(std::abs(h.M_p) / scale, 1e-13);
  EXPECT_NEAR(h.v_i, hover_induced_velocity(h.T, g.R), 1e-9 * h.v_i);
  for (double V : {2.0, 8.0, 20.0}) {
    const ForwardFlightResult f = bemt_forward_flight(g, af, 1000.0, V, 1.0);
    ASSERT_TRUE(f.converged);
    const double A = kPi * g.R * g.R;
    const double rhs = 2 * kAirDensity * A * f.v_i * std::hypot(V, 1.0 + f.v_i);
    EXPECT_NEAR(rhs, f.T, 1e-9 * f.T) << V;
  }
}

// Σ dF U_T − Σ dT U_P = Σ dD U exactly per element, hence Q ω + H V_x = T (V_z + v_i) + P_profile;
// with zero drag the profile term vanishes (to rounding).
TEST(BemtForward, PowerBalanceIsExactWithZeroDrag) {
  const RotorGeometry g = linear_blade(0.12, 0.012, 3, 0.02, 0.01, 0.3, 0.1);
  const Airfoil af = linear_airfoil(6.0, 0.0);
  for (double V : {0.0, 3.0, 10.0}) {
    const ForwardFlightResult r = bemt_forward_flight(g, af, 900.0, V, 0.5);
    const double induced = r.T * (r.V_z + r.v_i);
    EXPECT_NEAR(r.P + r.H * r.V_x, induced, 1e-11 * induced) << V;
  }
  Airfoil drag = linear_airfoil(6.0, 0.02);
  const ForwardFlightResult d = bemt_forward_flight(g, drag, 900.0, 5.0, 0.5);
  EXPECT_GT(d.P + d.H * d.V_x - d.T * (d.V_z + d.v_i), 0.0);  // profile power is positive
}

TEST(BemtForward, AdvancingSideLiftsAndHubForceOpposesTheFlight) {
  const RotorGeometry g = linear_blade(0.1, 0.01, 2, 0.02, 0.012, 0.35, 0.12);
  Airfoil af;
  double H_prev = 0.0;
  for (double V : {2.0, 5.0, 10.0}) {
    const ForwardFlightResult r = bemt_forward_flight(g, af, 1000.0, V, 0.0);
    EXPECT_GT(r.R_m, 0.0) << V;
    EXPECT_GT(r.H, H_prev) << V;  // grows with speed
    H_prev = r.H;
  }
}

TEST(BemtForward, BadInputThrows) {
  const RotorGeometry g = linear_blade(0.1, 0.01, 2, 0.02, 0.012, 0.35, 0.12);
  Airfoil af;
  EXPECT_THROW(bemt_forward_flight(g, af, 0.0, 1.0), DomainError);
  EXPECT_THROW(bemt_forward_flight(g, af, 100.0, -1.0), DomainError);
  EXPECT_THROW(bemt_forward_flight(g, af, 100.0, 1.0, -2.0), DomainError);  // descent, Glauert
  ForwardFlightOptions o;
  o.n_azimuth = 2;
  EXPECT_THROW(bemt_forward_flight(g, af, 100.0, 1.0, 0.0, o), DomainError);
  o = ForwardFlightOptions();
  o.inflow_ratio = 0.02;
  EXPECT_NO_THROW(bemt_forward_flight(g, af, 100.0, 1.0, -2.0, o));  // prescribed inflow is fine
}

}  // namespace
}  // namespace rodyn
