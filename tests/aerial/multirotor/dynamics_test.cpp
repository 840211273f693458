#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "support/no_alloc.hpp"
#include "support/record.hpp"
#include "rodyn/aerial/multirotor/control.hpp"
#include "rodyn/aerial/multirotor/dynamics.hpp"
#include "rodyn/math/euler.hpp"

namespace rodyn {
namespace {

TEST(MultirotorDynamics, ZeroRotorSpeedFallsWithG) {
  const Multirotor v = multirotor_preset("hummingbird");
  MultirotorState x(v, 0.0);
  x.xi = quat_from_euler(EulerSequence::ZYX, Vector3(0.3, 0.2, -0.4));  // attitude irrelevant
  const RotorVector cmd = RotorVector::Zero(v.n);
  const double dt = 0.01;
  for (int k = 0; k < 100; ++k) multirotor_rk4_step(v, x, cmd, dt);
  EXPECT_NEAR(x.r.z(), -0.5 * 9.81, 1e-10);
  EXPECT_NEAR(world_velocity(x).z(), -9.81, 1e-10);
  EXPECT_NEAR(x.r.head<2>().norm(), 0.0, 1e-10);
}

TEST(MultirotorDynamics, TorqueFreeRotationConservesAngularMomentumUnderRK4) {
  Multirotor v = multirotor_preset("firefly");
  v.gravity.setZero();
  MultirotorState x(v, 0.0);
  x.w = Vector3(0.4, 3.0, 0.2);  // near the unstable intermediate axis: a hard case
  const Vector3 L0 = x.xi.rotate(v.inertia * x.w);
  const double E0 = 0.5 * x.w.dot(v.inertia * x.w);
  const RotorVector cmd = RotorVector::Zero(v.n);
  double max_dL = 0.0, max_dE = 0.0;
  for (int k = 0; k < 10000; ++k) {  // 10 s at 1 ms
    multirotor_rk4_step(v, x, cmd, 1e-3);
    max_dL = std::max(max_dL, (x.xi.rotate(v.inertia * x.w) - L0).norm() / L0.norm());
    max_dE = std::max(max_dE, std::abs(0.5 * x.w.dot(v.inertia * x.w) - E0) / E0);
  }
  test::record("max_relative_angular_momentum_drift", max_dL);
  test::record("max_relative_energy_drift", max_dE);
  EXPECT_LT(max_dL, 1e-8);
  EXPECT_LT(max_dE, 1e-8);
  EXPECT_NEAR(x.xi.norm(), 1.0, 1e-14);
}

TEST(MultirotorDynamics, HoverAtClosedFormSpeedStaysPut) {
  for (const char* name : {"crazyflie", "hummingbird", "firefly"}) {
    const Multirotor v = multirotor_preset(name);
    const double wh = hover_rotor_speed(v);
    MultirotorState x(v, wh);
    const RotorVector cmd = RotorVector::Constant(v.n, wh);
    for (int k = 0; k < 1000; ++k) multirotor_rk4_step(v, x, cmd, 1e-3);
    EXPECT_LT(x.r.norm(), 1e-9) << name;
    EXPECT_LT(x.w.norm(), 1e-9) << name;
  }
}

TEST(MultirotorDynamics, FirstOrderMotorReaches63PercentAtTimeConstant) {
  const Multirotor v = multirotor_preset("firefly");
  MultirotorState x(v, 0.0);
  const RotorVector cmd = RotorVector::Constant(v.n, 500.0);
  const double dt = 1e-4;
  const int steps = static_cast<int>(std::lround(v.motor_time_constant / dt));
  for (int k = 0; k < steps; ++k) multirotor_rk4_step(v, x, cmd, dt);
  EXPECT_NEAR(x.omega[0], 500.0 * (1.0 - std::exp(-1.0)), 1e-6);
  // Commands beyond the limit saturate at ω_max.
  const RotorVector big = RotorVector::Constant(v.n, 1e4);
  for (int k = 0; k < 20000; ++k) multirotor_rk4_step(v, x, big, dt);
  EXPECT_NEAR(x.omega.maxCoeff(), v.omega_max, 1e-9);
}

TEST(MultirotorDynamics, RK4StepAndControllerDoNotAllocate) {
  const Multirotor v = multirotor_preset("hummingbird");
  MultirotorState x(v, hover_rotor_speed(v));
  FlatOutput ref;
  ref.r = Vector3(1, 0, 1);
  test::NoAllocGuard guard;
  for (int k = 0; k < 10; ++k) {
    const MultirotorCommand c = position_control(v, x, ref);
    multirotor_rk4_step(v, x, c.allocation.omega, 1e-3);
  }
}

}  // namespace
}  // namespace rodyn
