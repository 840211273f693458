// The periodic gait (wbc/gait.hpp): the swing windows of a trot, the commanded velocity and its
// integral against quadrature and finite differences, the Raibert foothold in closed form.
#include "rodyn/wbc/gait.hpp"

#include <gtest/gtest.h>

#include "rodyn/core/error.hpp"

namespace rodyn {
namespace {

GaitSettings trot() {
  GaitSettings s;
  s.start = 0.5;
  s.end = 4.5;
  s.period = 0.5;
  s.duty = 0.6;
  s.phase = {0.0, 0.5, 0.5, 0.0};
  s.velocity = Vector3(0.4, -0.1, 0.0);
  s.ramp = 1.0;
  return s;
}

TEST(PeriodicGait, TrotSwingsTheDiagonalPairsInTheirWindows) {
  const PeriodicGait g(trot(), 4);
  EXPECT_DOUBLE_EQ(g.swing_duration(), 0.2);
  EXPECT_DOUBLE_EQ(g.stance_duration(), 0.3);
  // swings of feet 0, 3 in [0.5 + 0.5 j, 0.7 + 0.5 j), of feet 1, 2 in [0.75 + 0.5 j, …)
  int swings[4] = {0, 0, 0, 0};
  bool was[4] = {false, false, false, false};
  for (int i = 0; i < 6000; ++i) {
    const double t = 1e-3 * i + 0.5e-3;
    for (int k = 0; k < 4; ++k) {
      double lo = -1.0;
      const bool s = g.swinging(k, t, lo);
      if (s) {
        const double j = (lo - 0.5) / 0.5 - trot().phase[k];
        EXPECT_NEAR(j, std::round(j), 1e-12) << "foot " << k << " t " << t;
        EXPECT_GE(t, lo);
        EXPECT_LT(t, lo + 0.2);
        EXPECT_LT(lo, 4.5);
      }
      swings[k] += s && !was[k];
      was[k] = s;
    }
    // never two feet of a diagonal pair apart, never all four up
    double lo;
    EXPECT_EQ(g.swinging(0, t, lo), g.swinging(3, t, lo));
    EXPECT_EQ(g.swinging(1, t, lo), g.swinging(2, t, lo));
    EXPECT_FALSE(g.swinging(0, t, lo) && g.swinging(1, t, lo));
  }
  EXPECT_EQ(swings[0], 8);  // starts 0.5, 1.0, …, 4.0
  EXPECT_EQ(swings[1], 8);  // starts 0.75, …, 4.25
  EXPECT_DOUBLE_EQ(g.finish(), 4.25 + 0.2);
}

TEST(PeriodicGait, DisplacementIsTheIntegralOfTheRampedVelocity) {
  const GaitSettings s = trot();
  const PeriodicGait g(s, 4);
  // D(t) against the trapezoid rule on v(t), v̇ against central differences of v
  Vector3 D, v, a, D_prev, v_prev, a_prev;
  g.command(0.0, D_prev, v_prev, a_prev);
  Vector3 integral = Vector3::Zero();
  const double h = 1e-4;
  double worst_D = 0, worst_a = 0;
  for (int i = 1; i <= 60000; ++i) {
    const double t = h * i;
    g.command(t, D, v, a);
    integral += 0.5 * h * (v + v_prev);
    worst_D = std::max(worst_D, (D - integral).norm());
    Vector3 Dp, vp, ap, Dm, vm, am;
    g.command(t + 1e-6, Dp, vp, ap);
    g.command(t - 1e-6, Dm, vm, am);
    worst_a = std::max(worst_a, (a - (vp - vm) / 2e-6).norm());
    v_prev = v;
  }
  EXPECT_LT(worst_D, 1e-8);
  EXPECT_LT(worst_a, 1e-6);
  g.command(2.5, D, v, a);  // full speed between the ramps
  EXPECT_DOUBLE_EQ((v - s.velocity).norm(), 0.0);
  g.command(10.0, D, v, a);  // stopped: v* (t₁ − t₀ − T_r)
  EXPECT_LT((D - 3.0 * s.velocity).norm(), 1e-14);
  EXPECT_EQ(v.norm(), 0.0);
}

TEST(PeriodicGait, RaibertFootholdInClosedForm) {
  GaitSettings s = trot();
  s.raibert_gain = 0.2;
  s.max_correction = 0.05;
  const PeriodicGait g(s, 4);
  const Vector3 c(1.0, 2.0, 0.5), nominal(0.3, 0.2, 0.0);
  // at full speed with v_C = v*: p = c + v* (t_td − t) + p_nom + ½ T_st v*
  Vector3 p = g.foothold(2.0, 2.2, c, s.velocity, nominal, 0.03, 9.81);
  Vector3 expected = c + 0.2 * s.velocity + nominal + 0.15 * s.velocity;
  expected.z() = 0.03;
  EXPECT_LT((p - expected).norm(), 1e-14);
  // a CoM faster by 0.1 m/s along x: k · 0.1 = 2 cm further
  p = g.foothold(2.0, 2.2, c, s.velocity + Vector3(0.1, 0, 0), nominal, 0.03, 9.81);
  EXPECT_NEAR((p - expected).x(), 0.02, 1e-14);
  // far faster: the correction stops at max_correction
  p = g.foothold(2.0, 2.2, c, s.velocity + Vector3(0, 5.0, 0), nominal, 0.03, 9.81);
  EXPECT_NEAR((p - expected).y(), 0.05, 1e-14);
  // default gain √(h / g)
  s.raibert_gain = -1.0;
  const PeriodicGait d(s, 4);
  p = d.foothold(2.0, 2.2, c, s.velocity + Vector3(0.1, 0, 0), nominal, 0.03, 9.81);
  EXPECT_NEAR((p - expected).x(), 0.1 * std::sqrt(0.47 / 9.81), 1e-14);
}

TEST(PeriodicGait, BadSettingsAreTypedErrors) {
  EXPECT_FALSE(PeriodicGait(GaitSettings(), 4).on());  // end ≤ start: off, nothing checked
  auto bad = [](auto edit) {
    GaitSettings s = trot();
    edit(s);
    return s;
  };
  EXPECT_THROW(PeriodicGait(bad([](GaitSettings& s) { s.duty = 1.0; }), 4), DomainError);
  EXPECT_THROW(PeriodicGait(bad([](GaitSettings& s) { s.period = 0.0; }), 4), DomainError);
  EXPECT_THROW(PeriodicGait(bad([](GaitSettings& s) { s.phase = {0, 0.5}; }), 4), SizeError);
  EXPECT_THROW(PeriodicGait(bad([](GaitSettings& s) { s.phase[2] = 1.0; }), 4), DomainError);
  EXPECT_THROW(PeriodicGait(bad([](GaitSettings& s) { s.velocity.z() = 0.1; }), 4), DomainError);
  EXPECT_THROW(PeriodicGait(bad([](GaitSettings& s) { s.ramp = 2.5; }), 4), DomainError);
  EXPECT_THROW(PeriodicGait(bad([](GaitSettings& s) { s.height = -0.1; }), 4), DomainError);
  try {
    PeriodicGait(bad([](GaitSettings& s) { s.duty = 1.5; }), 4);
    FAIL();
  } catch (const DomainError& e) {
    EXPECT_NE(std::string(e.what()).find("duty"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rodyn
