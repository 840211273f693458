#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "rodyn/aerial/rotor/bemt.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/math/angle.hpp"
#include "support/record.hpp"

namespace rodyn {
namespace {


Airfoil no_drag() {
  Airfoil af;
  af.cd0 = 0.0;
  af.cd2 = 0.0;
  af.stall = StallModel::None;
  return af;
}

BemtOptions opts(int n, bool tip_loss) {
  BemtOptions o;
  o.n_annuli = n;
  o.tip_loss = tip_loss;
  return o;
}

// Exact optimum hovering rotor (no small-angle approximation) for uniform inflow v at ω:
// θ(r) = α_d + atan(v/(ωr)), c(r) = 8π v²/(B ω c_l U), U = √((ωr)² + v²); then with zero drag
// and F = 1 the blade-element thrust equals 4πρ r v² dr at every radius. Stations at the
// annulus midpoints so the interpolation is exact there.
RotorGeometry optimum_rotor(double R, double r_hub, int B, double omega, double v, double alpha_d,
                            int n, const Airfoil& af) {
  RotorGeometry g;
  g.R = R;
  g.r_hub = r_hub;
  g.B = B;
  const double cl = af.lift_slope * (alpha_d - af.alpha0);
  const double dr = (R - r_hub) / n;
  auto add = [&](double r) {
    const double U = std::hypot(omega * r, v);
    g.r.push_back(r);
    g.chord.push_back(8 * kPi * v * v / (B * omega * cl * U));
    g.twist.push_back(alpha_d + std::atan2(v, omega * r));
  };
  add(r_hub);
  for (int k = 0; k < n; ++k) add(r_hub + (k + 0.5) * dr);
  add(R);
  return g;
}

// A small 10-inch-class propeller: R = 0.1 m, linear taper and twist.
RotorGeometry small_prop() { return linear_blade(0.1, 0.015, 2, 0.02, 0.012, 0.35, 0.12); }

TEST(Bemt, IdealRotorWithoutDragOrTipLossReachesMomentumTheory) {
  const Airfoil af = no_drag();
  const double R = 0.1, xh = 0.05, w = 1000.0, v = 8.0;
  const int n = 80;
  const RotorGeometry g = optimum_rotor(R, xh * R, 2, w, v, 0.08, n, af);
  const BemtResult r = bemt_solve(g, af, w, 0.0, opts(n, false));
  ASSERT_TRUE(r.converged);
  for (const BemtStation& s : r.stations) EXPECT_NEAR(s.v_i, v, 1e-9 * v);
  // Induced power = ideal power of the loaded annulus, T^{3/2}/√(2ρA(1 − x_h²)).
  const double P_ideal_annulus = std::pow(r.T, 1.5) /
                                 std::sqrt(2 * kAirDensity * kPi * R * R * (1 - xh * xh));
  EXPECT_NEAR(r.P_induced / P_ideal_annulus, 1.0, 1e-9);
  EXPECT_NEAR(r.P / r.P_induced, 1.0, 1e-12);  // zero drag: all power is induced
  EXPECT_NEAR(r.FM, std::sqrt(1 - xh * xh), 1e-9);
  EXPECT_GT(r.FM, 0.99);  // FM → 1 within 1 % (the remaining 0.125 % is the hub cut-out)
  test::record("figure_of_merit", r.FM);
  test::record("thrust_n", r.T);
}

TEST(Bemt, HyperbolicTwistConstantChordIsNearIdealInHover) {
  const Airfoil af = no_drag();
  const RotorGeometry g = ideal_twist_blade(0.1, 0.01, 2, 0.01, 0.08, 400);
  const BemtResult r = bemt_solve(g, af, 1000.0, 0.0, opts(200, false));
  ASSERT_TRUE(r.converged);
  test::record("figure_of_merit", r.FM);
  EXPECT_GT(r.FM, 0.99);
  EXPECT_LE(r.FM, 1.0);
}

TEST(Bemt, DragAndTipLossLowerFigureOfMerit) {
  const Airfoil ideal = no_drag();
  Airfoil real;  // defaults: c_d0 = 0.01, c_d2 = 1, saturating stall at 0.25 rad
  const RotorGeometry g = small_prop();
  const double w = 1000.0;
  const BemtResult a = bemt_solve(g, ideal, w, 0.0, opts(60, false));
  const BemtResult b = bemt_solve(g, ideal, w, 0.0, opts(60, true));
  const BemtResult c = bemt_solve(g, real, w, 0.0, opts(60, true));
  ASSERT_TRUE(a.converged && b.converged && c.converged);
  EXPECT_LT(a.FM, 1.0);
  EXPECT_LT(b.FM, a.FM);
  EXPECT_LT(c.FM, b.FM);
  EXPECT_GT(c.P_profile, 0.0);
  EXPECT_LT(b.T, a.T);  // tip loss reduces thrust
  test::record("ideal_figure_of_merit", a.FM);
  test::record("tip_loss_figure_of_merit", b.FM);
  test::record("tip_loss_and_drag_figure_of_merit", c.FM);
  test::record("ideal_thrust_n", a.T);
  test::record("tip_loss_thrust_n", b.T);
  test::record("tip_loss_and_drag_thrust_n", c.T);
  test::record("tip_loss_and_drag_thrust_coefficient", c.C_T);
  test::record("tip_loss_and_drag_torque_coefficient", c.C_Q);
}

TEST(Bemt, ThrustCoefficientIncreasesWithCollectiveBelowStall) {
  const Airfoil af;
  double prev = -1e9;
  for (double d = -0.1; d <= 0.0501; d += 0.025) {
    const BemtResult r = bemt_solve(with_collective(small_prop(), d), af, 1000.0, 0.0);
    ASSERT_TRUE(r.converged) << d;
    for (const BemtStation& s : r.stations) ASSERT_LT(s.alpha, af.alpha_stall) << d;
    EXPECT_GT(r.C_T, 0.0) << d;
    EXPECT_GT(r.C_Q, 0.0) << d;
    EXPECT_GT(r.C_T, prev) << d;
    prev = r.C_T;
  }
}

TEST(Bemt, DoublingOmegaInHoverQuadruplesThrust) {
  const Airfoil af;
  const BemtResult a = bemt_solve(small_prop(), af, 600.0, 0.0);
  const BemtResult b = bemt_solve(small_prop(), af, 1200.0, 0.0);
  EXPECT_NEAR(b.T / a.T, 4.0, 4e-9);
  EXPECT_NEAR(b.Q / a.Q, 4.0, 4e-9);
  EXPECT_NEAR(b.P / a.P, 8.0, 8e-9);
  EXPECT_NEAR(b.C_T / a.C_T, 1.0, 1e-9);
}

TEST(Bemt, ThrustScalesWithOmegaSquaredAtFixedAdvanceRatio) {
  const Airfoil af;
  const RotorGeometry g = small_prop();
  const double mu = 0.05;
  const BemtResult a = bemt_solve(g, af, 700.0, mu * 700.0 * g.R);
  const BemtResult b = bemt_solve(g, af, 1400.0, mu * 1400.0 * g.R);
  EXPECT_NEAR(a.mu, mu, 1e-15);
  EXPECT_NEAR(b.T / a.T, 4.0, 4e-9);
  EXPECT_NEAR(b.Q / a.Q, 4.0, 4e-9);
}

TEST(Bemt, DoublingRadiusWithSamePlanformScalesThrustBy16AtFixedOmega) {
  // Same c/R, r_hub/R, twist: C_T unchanged, T ∝ R² (ωR)² = R⁴, Q ∝ R⁵.
  const Airfoil af;
  const RotorGeometry g1 = linear_blade(0.1, 0.015, 2, 0.02, 0.012, 0.35, 0.12);
  const RotorGeometry g2 = linear_blade(0.2, 0.030, 2, 0.04, 0.024, 0.35, 0.12);
  const BemtResult a = bemt_solve(g1, af, 900.0, 0.0);
  const BemtResult b = bemt_solve(g2, af, 900.0, 0.0);
  EXPECT_NEAR(b.T / a.T, 16.0, 16e-9);
  EXPECT_NEAR(b.Q / a.Q, 32.0, 32e-9);
  EXPECT_NEAR(b.C_T / a.C_T, 1.0, 1e-9);
}

TEST(Bemt, ClimbReducesThrustCoefficientAtFixedPitch) {
  const Airfoil af;
  const std::vector<double> mus = {0.0, 0.02, 0.05, 0.1, 0.15};
  const std::vector<BemtResult> s = bemt_sweep_advance(small_prop(), af, 1000.0, mus);
  ASSERT_EQ(s.size(), mus.size());
  for (std::size_t k = 1; k < s.size(); ++k) {
    EXPECT_TRUE(s[k].converged);
    EXPECT_NEAR(s[k].V, mus[k] * 1000.0 * 0.1, 1e-12);
    EXPECT_LT(s[k].C_T, s[k - 1].C_T) << k;
  }
  for (std::size_t k = 0; k < s.size(); ++k) {
    char mu[32];  // "_mu_0_05": the advance ratio in the key
    std::snprintf(mu, sizeof mu, "_mu_%d_%02d", static_cast<int>(mus[k]),
                  static_cast<int>(std::lround(100 * mus[k])) % 100);
    test::record(std::string("thrust_coefficient") + mu, s[k].C_T);
    test::record(std::string("propulsive_efficiency") + mu, s[k].efficiency);
  }
}

TEST(Bemt, HoverInflowMatchesMomentumTheoryAndTipLossLoadsInboard) {
  const Airfoil af;
  const BemtResult r = bemt_solve(small_prop(), af, 1000.0, 0.0);
  // Mean thrust-weighted induced velocity is within 20 % of the ideal v_h (non-uniform inflow).
  const double vh = hover_induced_velocity(r.T, 0.1);
  const double v_mean = r.P_induced / r.T;
  EXPECT_NEAR(v_mean / vh, 1.0, 0.2);
  EXPECT_LT(r.stations.back().F, 0.7);
  EXPECT_NEAR(r.stations.front().F, 1.0, 1e-6);
  test::record("mean_to_ideal_induced_velocity_ratio", v_mean / vh);
  test::record("tip_loss_factor_at_tip", r.stations.back().F);
}

TEST(Bemt, SpeedSweepIsConsistentWithSingleSolves) {
  const Airfoil af;
  const std::vector<double> w = {400.0, 800.0, 1200.0};
  const std::vector<BemtResult> s = bemt_sweep_speed(small_prop(), af, w, 2.0);
  ASSERT_EQ(s.size(), 3u);
  for (std::size_t k = 0; k < w.size(); ++k) {
    const BemtResult r = bemt_solve(small_prop(), af, w[k], 2.0);
    EXPECT_EQ(s[k].T, r.T);
    EXPECT_GT(s[k].T, k > 0 ? s[k - 1].T : 0.0);
  }
}

TEST(Bemt, AirfoilModelsAndStall) {
  Airfoil af;
  af.alpha0 = -0.03;
  EXPECT_NEAR(airfoil_cl(af, 0.1), af.lift_slope * 0.13, 1e-15);
  EXPECT_NEAR(airfoil_cl(af, 0.5), af.lift_slope * (0.25 + 0.03), 1e-15);  // saturated
  EXPECT_NEAR(airfoil_cd(af, 0.1), 0.01 + 0.01, 1e-15);
  af.stall = StallModel::FlatPlate;
  EXPECT_NEAR(airfoil_cl(af, 0.6), 2 * std::sin(0.6) * std::cos(0.6), 1e-15);
  EXPECT_NEAR(airfoil_cd(af, 1.2), 2 * std::sin(1.2) * std::sin(1.2), 1e-15);
}

TEST(Bemt, BadInputThrowsDomainError) {
  const Airfoil af;
  EXPECT_THROW(bemt_solve(small_prop(), af, 0.0, 0.0), DomainError);
  EXPECT_THROW(bemt_solve(small_prop(), af, 100.0, -1.0), DomainError);
  EXPECT_THROW(bemt_solve(small_prop(), af, 100.0, 0.0, {}, 0.0), DomainError);
  EXPECT_THROW(linear_blade(-0.1, 0.0, 2, 0.01, 0.01, 0.1, 0.1), DomainError);
  EXPECT_THROW(linear_blade(0.1, 0.1, 2, 0.01, 0.01, 0.1, 0.1), DomainError);
  EXPECT_THROW(linear_blade(0.1, 0.01, 0, 0.01, 0.01, 0.1, 0.1), DomainError);
  RotorGeometry g = small_prop();
  g.chord.pop_back();
  EXPECT_THROW(bemt_solve(g, af, 100.0, 0.0), DomainError);
  EXPECT_THROW(bemt_sweep_advance(small_prop(), af, 100.0, {-0.1}), DomainError);
}

}  // namespace
}  // namespace rodyn
