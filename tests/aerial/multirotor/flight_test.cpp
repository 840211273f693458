// Closed-loop multirotor flight (MultirotorFlight): faults, logging, errors.

#include <gtest/gtest.h>

#include <cmath>

#include "rodyn/aerial/multirotor/flight_reference.hpp"
#include "rodyn/aerial/multirotor/flight.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/math/angle.hpp"
#include "support/no_alloc.hpp"
#include "support/record.hpp"

namespace rodyn {
namespace {


TEST(MultirotorFlight, HoverStaysPutAtTheClosedFormRotorSpeed) {
  const Multirotor v = multirotor_preset("hummingbird");
  MultirotorFlightOptions o;
  o.duration = 2.0;
  MultirotorFlight sim(v, FlightReference::hover(Vector3(0, 0, 1)), {}, {}, o);
  MemoryLogger log;
  const FlightResult r = sim.run(log);
  ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
  const double w_h = std::sqrt(v.mass * 9.81 / (4 * v.k_thrust));
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(sim.last_command().allocation.omega[i], w_h, 1e-9 * w_h);
  EXPECT_LT(r.tracking[0].settled_max_abs, 1e-12);
  EXPECT_EQ(r.steps, 2000);
  EXPECT_EQ(log.rows.size(), 2001u);
  EXPECT_EQ(log.columns.size(), sim.columns().size());
  EXPECT_NEAR(log.rows.back()[log.column("rotor:2")], w_h, 1e-9 * w_h);
}

TEST(MultirotorFlight, FigureEightMatchesTheStandaloneLoopRms) {
  const Multirotor v = multirotor_preset("hummingbird");
  MultirotorFlightOptions o;
  o.duration = 16.0;
  o.settle_time = 8.0;
  MultirotorFlight sim(v, FlightReference::figure_eight(Vector3(0, 0, 1), 1.0, 8.0), {}, {}, o);
  MemoryLogger log;
  const FlightResult r = sim.run(log);
  ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
  test::record("position_rms_error_m", r.tracking[0].settled_rms);
  test::record("max_position_error_m", r.tracking[0].settled_max_abs);
  EXPECT_LT(r.tracking[0].settled_rms, 0.005);
}

TEST(MultirotorFlight, StepIsAllocationFree) {
  const Multirotor v = multirotor_preset("firefly");
  MultirotorFlight sim(v, FlightReference::figure_eight(Vector3(0, 0, 1), 1.0, 8.0), {},
                       {{0.5, 0, 0.0, true, 0.0}});
  sim.step();
  {
    test::NoAllocGuard guard;
    for (int k = 0; k < 1000; ++k) sim.step();
  }
  EXPECT_EQ(sim.result().status, RunStatus::Running);
}

// Hexa (Firefly, alternating spins) loses rotor 0 while hovering. A lost clockwise rotor leaves
// a yaw imbalance the remaining five cannot cancel while keeping thrust and tilt (rotor limits),
// so the prioritized allocation gives up yaw first: position is held, yaw is not.
TEST(MultirotorFlight, HexaWithOneRotorLostKeepsPositionWithFaultAwareAllocation) {
  const Multirotor v = multirotor_preset("firefly");
  MultirotorFlightOptions o;
  o.duration = 8.0;
  o.settle_time = 4.0;
  MultirotorFlight aware(v, FlightReference::hover(Vector3(0, 0, 2)), {},
                         {{1.0, 0, 0.0, true, 0.0}}, o);
  MemoryLogger log;
  const FlightResult r = aware.run(log);
  ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
  test::record("aware_position_rms_error_m", r.tracking[0].settled_rms);
  test::record("aware_max_position_error_m", r.tracking[0].settled_max_abs);
  test::record("aware_yaw_rms_error_rad", r.tracking[1].settled_rms);
  test::record("aware_saturated_time_s", r.saturation_time);
  for (const RunFigure& f : r.figures) test::record("aware_" + f.name, f.value);
  EXPECT_LT(r.tracking[0].settled_max_abs, 0.05);
  EXPECT_EQ(aware.last_command().allocation.omega[0], 0.0);  // the lost rotor is not used
  EXPECT_EQ(aware.plant().efficiency[0], 0.0);

  MultirotorFlight unaware(v, FlightReference::hover(Vector3(0, 0, 2)), {},
                           {{1.0, 0, 0.0, false, 0.0}}, o);
  MemoryLogger log2;
  const FlightResult r2 = unaware.run(log2);
  // The same fault unknown to the allocation loses the position (measured 16.7 m off after 4 s,
  // against 1.6 mm fault-aware): the fault awareness is what holds it.
  test::record("unaware_max_position_error_m", r2.tracking[0].settled_max_abs);
  EXPECT_GT(r2.tracking[0].settled_max_abs, 1.0) << to_string(r2.status) << " " << r2.message;
}

TEST(MultirotorFlight, BadInputNamesTheField) {
  const Multirotor v = multirotor_preset("hummingbird");
  const FlightReference ref = FlightReference::hover(Vector3::Zero());
  EXPECT_THROW(MultirotorFlight(v, ref, {}, {{0.0, 4, 0.0, true, 0.0}}), SizeError);
  EXPECT_THROW(MultirotorFlight(v, ref, {}, {{0.0, 1, 1.5, true, 0.0}}), DomainError);
  MultirotorFlightOptions o;
  o.dt = 0.0;
  EXPECT_THROW(MultirotorFlight(v, ref, {}, {}, o), DomainError);
  try {
    MultirotorFlight(v, ref, {}, {{0.0, 7, 0.0, true, 0.0}});
    FAIL() << "no SizeError for rotor index 7 of 4";
  } catch (const SizeError& e) {
    EXPECT_NE(std::string(e.what()).find("faults[0]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rodyn
