#include <gtest/gtest.h>

#include <cmath>

#include "support/no_alloc.hpp"
#include "support/record.hpp"
#include "rodyn/aerial/fixed_wing/autopilot.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/math/angle.hpp"

namespace rodyn {
namespace {


struct StepFigures {
  double settling_time = 0.0;   // last time outside the ±band around the target (s)
  double overshoot = 0.0;       // beyond the target, fraction of the step
  double max_abs_beta = 0.0;    // rad
  double saturated_time = 0.0;  // s with any surface or throttle at a limit
  double final_error = 0.0;
  double max_h_dev = 0.0, max_V_dev = 0.0;  // of the held variables (m, m/s)
};

// Flies 60 s from the 25 m/s trim at h = 100 m, χ = 0 toward `cmd`; `which` selects the
// stepped variable (0 altitude, 1 course, 2 airspeed), band = 2% of the step.
StepFigures fly(const AutopilotCommand& cmd, int which) {
  const FixedWing ac = fixed_wing_preset("aerosonde");
  const FixedWingTrim trim = fixed_wing_trim(ac, 25.0);
  FixedWingAutopilot ap(ac, trim);
  FixedWingState x = trim_state(trim);
  x.N_p.z() = -100.0;
  const double start[3] = {100.0, course_angle(x), 25.0};
  const double target[3] = {cmd.h, cmd.chi, cmd.V_a};
  const double step = target[which] - start[which], band = 0.02 * std::abs(step);
  StepFigures f;
  const double dt = 0.01;
  for (int k = 0; k <= 6000; ++k) {
    const double t = k * dt;
    const FixedWingControls u = ap.compute(t, x, cmd);
    const double y[3] = {altitude(x), course_angle(x),
                         air_data(x.B_v, x.xi_NB.rotation_matrix()).V_a};
    const double e = target[which] - y[which];
    if (std::abs(e) > band) f.settling_time = t;
    f.overshoot = std::max(f.overshoot, -e / step);
    f.max_abs_beta =
        std::max(f.max_abs_beta, std::abs(air_data(x.B_v, x.xi_NB.rotation_matrix()).beta));
    if (which != 0) f.max_h_dev = std::max(f.max_h_dev, std::abs(y[0] - 100.0));
    if (which != 2) f.max_V_dev = std::max(f.max_V_dev, std::abs(y[2] - 25.0));
    const bool sat = std::abs(u.delta_e) >= ac.delta_e_max ||
                     std::abs(u.delta_a) >= ac.delta_a_max ||
                     std::abs(u.delta_r) >= ac.delta_r_max || u.delta_t <= ac.delta_t_min ||
                     u.delta_t >= ac.delta_t_max;
    if (sat) f.saturated_time += dt;
    f.final_error = e;
    fixed_wing_rk4_step(ac, x, u, dt);
  }
  test::record("settling_time_s", f.settling_time);
  test::record("overshoot_fraction_of_step", f.overshoot);
  test::record("max_abs_sideslip_rad", f.max_abs_beta);
  test::record("saturated_time_s", f.saturated_time);
  if (which != 0) test::record("max_altitude_deviation_m", f.max_h_dev);
  if (which != 2) test::record("max_airspeed_deviation_m_per_s", f.max_V_dev);
  return f;
}

TEST(FixedWingAutopilot, AltitudeStep100To110Settles) {
  // measured figures (2% band = 0.2 m): docs/fixed_wing.md's autopilot table
  const StepFigures f = fly({25.0, 110.0, 0.0}, 0);
  EXPECT_LT(f.settling_time, 8.0);
  EXPECT_LT(f.overshoot, 0.08);
  EXPECT_LT(std::abs(f.final_error), 0.01);
  EXPECT_LT(f.max_abs_beta, 0.5 * kPi / 180);
  EXPECT_LT(f.saturated_time, 1.0);
  EXPECT_LT(f.max_V_dev, 2.0);
}

TEST(FixedWingAutopilot, CourseChange0To90DegSettles) {
  const StepFigures f = fly({25.0, 100.0, kPi / 2}, 1);
  EXPECT_LT(f.settling_time, 15.0);
  EXPECT_LT(f.overshoot, 0.05);
  EXPECT_LT(std::abs(f.final_error), 1e-3);
  EXPECT_LT(f.max_abs_beta, 1.0 * kPi / 180);  // sideslip stays bounded in the turn
  EXPECT_LT(f.saturated_time, 1.0);
  EXPECT_LT(f.max_h_dev, 2.0);
}

TEST(FixedWingAutopilot, AirspeedStep25To30Settles) {
  const StepFigures f = fly({30.0, 100.0, 0.0}, 2);
  EXPECT_LT(f.settling_time, 15.0);
  EXPECT_LT(f.overshoot, 0.05);
  EXPECT_LT(std::abs(f.final_error), 1e-3);
  EXPECT_LT(f.saturated_time, 5.0);  // full throttle at first, not forever
  EXPECT_LT(f.max_h_dev, 2.0);
}

TEST(FixedWingAutopilot, GainsFollowTheTransferFunctionDesign) {
  // closed roll loop φ̈ + (a_φ1 + a_φ2 k_dφ) φ̇ + a_φ2 k_pφ φ = …: ω_n² = a_φ2 k_pφ, 2ζω_n = …
  const FixedWing ac = fixed_wing_preset("aerosonde");
  const FixedWingAutopilot ap(ac, fixed_wing_trim(ac, 25.0));
  const AutopilotModel& m = ap.model();
  const AutopilotLoopGains& k = ap.loop_gains();
  const AutopilotGains d;
  EXPECT_NEAR(m.a_phi2 * k.kp_phi, d.omega_phi * d.omega_phi, 1e-12);
  EXPECT_NEAR(m.a_phi1 + m.a_phi2 * k.kd_phi, 2 * d.zeta_phi * d.omega_phi, 1e-12);
  EXPECT_NEAR(m.a_theta2 + m.a_theta3 * k.kp_theta, d.omega_theta * d.omega_theta, 1e-10);
  EXPECT_NEAR(m.a_theta1 + m.a_theta3 * k.kd_theta, 2 * d.zeta_theta * d.omega_theta, 1e-12);
  EXPECT_GT(m.a_V2, 0.0);  // more throttle accelerates
  EXPECT_GT(m.a_V1, 0.0);  // drag and propeller damp airspeed
}

TEST(FixedWingAutopilot, ComputeDoesNotAllocate) {
  const FixedWing ac = fixed_wing_preset("aerosonde");
  const FixedWingTrim trim = fixed_wing_trim(ac, 25.0);
  FixedWingAutopilot ap(ac, trim);
  const FixedWingState x = trim_state(trim);
  ap.compute(0.0, x, {});
  const test::NoAllocGuard guard;
  for (int k = 1; k < 10; ++k) EXPECT_TRUE(std::isfinite(ap.compute(0.01 * k, x, {}).delta_t));
}

TEST(FixedWingAutopilot, BadInputThrowsDomainError) {
  const FixedWing ac = fixed_wing_preset("aerosonde");
  FixedWingTrimSettings s;
  s.throw_on_failure = false;
  s.max_iterations = 1;
  const FixedWingTrim bad =
      fixed_wing_trim(ac, 25.0, 0.0, std::numeric_limits<double>::infinity(), s);
  EXPECT_THROW(FixedWingAutopilot(ac, bad), DomainError);
  AutopilotGains g;
  g.omega_phi = -1.0;
  try {
    FixedWingAutopilot(ac, fixed_wing_trim(ac, 25.0), g);
    FAIL();
  } catch (const DomainError& e) {
    EXPECT_NE(std::string(e.what()).find("omega_phi"), std::string::npos);
  }
  FixedWingAutopilot ap(ac, fixed_wing_trim(ac, 25.0));
  const FixedWingState x = trim_state(fixed_wing_trim(ac, 25.0));
  ap.compute(1.0, x, {});
  EXPECT_THROW(ap.compute(0.5, x, {}), DomainError);
  EXPECT_THROW(ap.compute(2.0, x, {std::nan(""), 100.0, 0.0}), DomainError);
}

}  // namespace
}  // namespace rodyn
