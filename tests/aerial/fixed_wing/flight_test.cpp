// Fixed-wing flight runs (FixedWingFlight): open-loop trim hold, autopilot steps, logging,
// allocation-free steps, bad input.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "rodyn/aerial/fixed_wing/flight.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/math/angle.hpp"
#include "support/no_alloc.hpp"
#include "support/record.hpp"

namespace rodyn {
namespace {


struct Aerosonde {
  FixedWing ac = fixed_wing_preset("aerosonde");
};

TEST(FixedWingFlight, OpenLoopFromTrimKeepsTheTrimDerivativeFor10s) {
  const Aerosonde a;
  for (double R : {std::numeric_limits<double>::infinity(), 200.0}) {
    const FixedWingTrim trim = fixed_wing_trim(a.ac, 25.0, 0.0, R);
    FixedWingFlightOptions o;
    o.duration = 10.0;
    o.dt = 0.01;
    FixedWingFlight sim(a.ac, trim, 100.0, 0.3, FixedWingControlMode::OpenLoop, {}, {}, o);
    MemoryLogger log;
    const FlightResult r = sim.run(log);
    ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
    const std::string turn = std::isfinite(R) ? "turn_200m_" : "straight_";
    test::record(turn + "max_trim_derivative_deviation", sim.max_trim_deviation());
    test::record(turn + "altitude_change_m", altitude(sim.state()) - 100.0);
    EXPECT_LT(sim.max_trim_deviation(), 1e-6);
    EXPECT_NEAR(altitude(sim.state()), 100.0, 1e-5);
    EXPECT_EQ(log.rows.size(), 1001u);
    EXPECT_EQ(log.columns.size(), sim.columns().size());
    if (std::isfinite(R)) {  // the course turned by V_a t / R (course = heading + crab, constant)
      const double chi0 = log.rows.front()[log.column("chi")];
      const double chi = course_angle(sim.state());
      EXPECT_NEAR(std::remainder(chi - chi0 - 25.0 * 10.0 / R, 2 * kPi), 0.0, 1e-6);
    }
  }
}

TEST(FixedWingFlight, AutopilotFollowsAltitudeCourseAndAirspeedSteps) {
  const Aerosonde a;
  const FixedWingTrim trim = fixed_wing_trim(a.ac, 25.0);
  FixedWingFlightOptions o;
  o.duration = 70.0;
  o.dt = 0.005;
  AutopilotStep s1, s2, s3;
  s1.t = 2.0;
  s1.h = 120.0;
  s2.t = 25.0;
  s2.chi = kPi / 2;
  s3.t = 45.0;
  s3.V_a = 30.0;
  FixedWingFlight sim(a.ac, trim, 100.0, 0.0, FixedWingControlMode::Autopilot, {s1, s2, s3}, {}, o);
  MemoryLogger log;
  const FlightResult r = sim.run(log);
  ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
  const int ih = log.column("h"), iV = log.column("V_a"), ic = log.column("chi");
  const std::vector<double>& at25 = log.rows[5000];  // t = 25 s
  const std::vector<double>& end = log.rows.back();
  test::record("altitude_at_25s_m", at25[ih]);
  test::record("course_at_70s_rad", end[ic]);
  test::record("airspeed_at_70s_m_per_s", end[iV]);
  test::record("saturated_time_s", r.saturation_time);
  EXPECT_NEAR(at25[ih], 120.0, 0.5);
  EXPECT_NEAR(end[ih], 120.0, 0.5);
  EXPECT_NEAR(end[ic], kPi / 2, 0.5 * kPi / 180);
  EXPECT_NEAR(end[iV], 30.0, 0.1);
}

TEST(FixedWingFlight, StepIsAllocationFree) {
  const Aerosonde a;
  const FixedWingTrim trim = fixed_wing_trim(a.ac, 25.0);
  FixedWingFlight sim(a.ac, trim, 100.0, 0.0, FixedWingControlMode::Autopilot,
                      {{0.5, 28.0, 110.0, 0.5}});
  sim.step();
  {
    test::NoAllocGuard guard;
    for (int k = 0; k < 500; ++k) sim.step();
  }
  EXPECT_EQ(sim.result().status, RunStatus::Running);
}

TEST(FixedWingFlight, BadInputAndGroundImpactAreNamed) {
  const Aerosonde a;
  const FixedWingTrim trim = fixed_wing_trim(a.ac, 25.0);
  AutopilotStep late, early;
  late.t = 5.0;
  early.t = 2.0;
  EXPECT_THROW(FixedWingFlight(a.ac, trim, 100.0, 0.0, FixedWingControlMode::Autopilot,
                               {late, early}),
               DomainError);
  FixedWingFlightOptions o;
  o.dt = -1.0;
  EXPECT_THROW(FixedWingFlight(a.ac, trim, 100.0, 0.0, FixedWingControlMode::Autopilot, {}, {}, o),
               DomainError);
  // a dive command far below the ground: the run stops at the ground with the cause
  FixedWingFlightOptions g;
  g.duration = 60.0;
  g.min_altitude = 50.0;
  AutopilotStep dive;
  dive.t = 0.0;
  dive.h = -500.0;
  FixedWingFlight sim(a.ac, trim, 100.0, 0.0, FixedWingControlMode::Autopilot, {dive}, {}, g);
  MemoryLogger log;
  const FlightResult r = sim.run(log);
  EXPECT_EQ(r.status, RunStatus::Diverged);
  EXPECT_NE(r.message.find("ground"), std::string::npos) << r.message;
  EXPECT_LT(log.rows.back()[log.column("h")], 50.0);  // the offending state is logged last
}

}  // namespace
}  // namespace rodyn
