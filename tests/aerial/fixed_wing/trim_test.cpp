#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "rodyn/aerial/fixed_wing/trim.hpp"
#include "rodyn/core/error.hpp"

namespace rodyn {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(FixedWingTrim, AerosondeLevelAt25IsSensibleAndTight) {
  const FixedWing ac = fixed_wing_preset("aerosonde");
  const FixedWingTrim t = fixed_wing_trim(ac, 25.0);
  ASSERT_TRUE(t.converged);
  ASSERT_TRUE(t.feasible) << t.message;
  EXPECT_LT(t.residual, 1e-12);
  EXPECT_LT(t.iterations, 20);
  // measured: α = 2.871°, δ_e = −7.164°, δ_t = 0.6768 (docs/fixed_wing.md)
  EXPECT_NEAR(t.alpha / kDeg, 2.871, 0.01);
  EXPECT_NEAR(t.controls.delta_e / kDeg, -7.164, 0.01);
  EXPECT_NEAR(t.controls.delta_t, 0.6768, 1e-3);
  EXPECT_GT(t.controls.delta_t, 0.0);
  EXPECT_LT(t.controls.delta_t, 1.0);
  EXPECT_NEAR(t.phi, 0.0, 1e-12);       // straight and coordinated: wings level
  EXPECT_NEAR(t.theta, t.alpha, 1e-6);  // γ = 0 and β ≈ 0
  EXPECT_LT(std::abs(t.beta), 0.001);   // small sideslip balances the prop torque
  EXPECT_NEAR(t.state.B_v.norm(), 25.0, 1e-12);
}

TEST(FixedWingTrim, SimulatingFromTrimKeepsEveryStateDerivativeAtTrimFor10s) {
  const FixedWing ac = fixed_wing_preset("aerosonde");
  const FixedWingTrim t = fixed_wing_trim(ac, 25.0);
  FixedWingEulerState xe = t.state;
  FixedWingState xq = trim_state(t);
  double dev_e = 0.0, dev_q = 0.0;
  for (int k = 0; k <= 1000; ++k) {  // 10 s at 10 ms, both attitude forms
    const Vector12 de = fixed_wing_dynamics(ac, xe, t.controls).vector();
    const Vector12 dq = fixed_wing_dynamics(ac, to_euler_state(xq), t.controls).vector();
    dev_e = std::max(dev_e, (de - t.xdot_star).lpNorm<Eigen::Infinity>());
    dev_q = std::max(dev_q, (dq - t.xdot_star).lpNorm<Eigen::Infinity>());
    if (k == 1000) break;
    fixed_wing_rk4_step(ac, xe, t.controls, 0.01);
    fixed_wing_rk4_step(ac, xq, t.controls, 0.01);
  }
  EXPECT_LT(dev_e, 1e-6);
  EXPECT_LT(dev_q, 1e-6);
  EXPECT_NEAR(xe.N_p.x(), 250.0, 1e-3);  // 10 s at 25 m/s
}

TEST(FixedWingTrim, AlphaDecreasesAndElevatorRisesWithAirspeed) {
  // Level trims 20…35 m/s: α decreases and δ_e increases (less nose-up, negative, elevator).
  const FixedWing ac = fixed_wing_preset("aerosonde");
  double prev_alpha = 1.0, prev_de = -1.0, prev_dt = 0.0;
  for (double V = 20.0; V <= 35.0 + 1e-9; V += 2.5) {
    const FixedWingTrim t = fixed_wing_trim(ac, V);
    EXPECT_LT(t.residual, 1e-12);
    EXPECT_LT(t.alpha, prev_alpha) << V;
    EXPECT_GT(t.controls.delta_e, prev_de) << V;
    EXPECT_GT(t.controls.delta_t, prev_dt) << V;  // more drag, more throttle
    prev_alpha = t.alpha;
    prev_de = t.controls.delta_e;
    prev_dt = t.controls.delta_t;
  }
}

TEST(FixedWingTrim, ClimbMeetsFlightPathAngle) {
  const FixedWing ac = fixed_wing_preset("aerosonde");
  const double gamma = 5.0 * kDeg;
  const FixedWingTrim t = fixed_wing_trim(ac, 25.0, gamma);
  EXPECT_LT(t.residual, 1e-12);
  EXPECT_NEAR(t.xdot[2], -25.0 * std::sin(gamma), 1e-12);  // ṗ_d = −V_a sin γ
  EXPECT_NEAR(t.theta - t.alpha, gamma, 1e-4);
  EXPECT_GT(t.controls.delta_t, fixed_wing_trim(ac, 25.0).controls.delta_t);
}

TEST(FixedWingTrim, CoordinatedTurnMeetsTurnRateAndBankAngle) {
  const FixedWing ac = fixed_wing_preset("aerosonde");
  for (double R : {150.0, -150.0, 400.0}) {
    const FixedWingTrim t = fixed_wing_trim(ac, 25.0, 0.0, R);
    EXPECT_LT(t.residual, 1e-12) << R;
    EXPECT_NEAR(t.xdot[8], 25.0 / R, 1e-12);  // ψ̇ = V_a cos γ / R
    EXPECT_NEAR(t.xdot[2], 0.0, 1e-12);
    EXPECT_NEAR(t.xdot.head<2>().norm(), 25.0, 1e-12);
    // coordinated turn: tan φ ≈ V ψ̇ / g (exact for β = 0, θ = 0; here within 0.5°)
    EXPECT_NEAR(t.phi, std::atan(25.0 * 25.0 / (ac.gravity * R)), 0.5 * kDeg) << R;
    // and flying it for 10 s keeps the turn rate
    FixedWingEulerState x = t.state;
    for (int k = 0; k < 1000; ++k) fixed_wing_rk4_step(ac, x, t.controls, 0.01);
    EXPECT_NEAR(x.Theta[2], 10.0 * 25.0 / R, 1e-6);
    EXPECT_NEAR(x.N_p.z(), 0.0, 1e-6);
  }
}

TEST(FixedWingTrim, InfeasibleTrimThrowsDomainErrorNamingTheControl) {
  const FixedWing ac = fixed_wing_preset("aerosonde");
  try {
    fixed_wing_trim(ac, 25.0, 30.0 * kDeg);  // 30° climb: needs δ_t > 1
    FAIL() << "no throw";
  } catch (const DomainError& e) {
    EXPECT_NE(std::string(e.what()).find("delta_t"), std::string::npos) << e.what();
  }
  FixedWingTrimSettings s;
  s.throw_on_failure = false;
  const FixedWingTrim t = fixed_wing_trim(ac, 25.0, 30.0 * kDeg, kInf, s);
  EXPECT_TRUE(t.converged);  // the equations are solved …
  EXPECT_FALSE(t.feasible);  // … with throttle beyond 1, reported, not clamped
  EXPECT_GT(t.controls.delta_t, 1.0);
  EXPECT_THROW(fixed_wing_trim(ac, -5.0), DomainError);
  EXPECT_THROW(fixed_wing_trim(ac, 25.0, 0.0, 0.0), DomainError);
  EXPECT_THROW(fixed_wing_trim(ac, 8.0), DomainError);  // too slow: stall or elevator limit
}

}  // namespace
}  // namespace rodyn
