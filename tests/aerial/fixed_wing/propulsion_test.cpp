#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "rodyn/aerial/fixed_wing/propulsion.hpp"
#include "rodyn/math/angle.hpp"

namespace rodyn {
namespace {

TEST(FixedWingPropulsion, SpeedBalancesMotorAndPropellerTorque) {
  const FixedWing a = fixed_wing_preset("aerosonde");
  for (double V : {0.0, 15.0, 25.0, 35.0}) {
    for (double dt : {0.3, 0.6, 1.0}) {
      const Propulsion p = propulsion(a, V, dt);
      ASSERT_GT(p.Omega, 0.0);
      const double Q_m = a.K_Q * ((a.V_max * dt - a.K_V * p.Omega) / a.R_motor - a.i0);
      EXPECT_NEAR(Q_m, p.Q_p, 1e-10 * std::max(1.0, std::abs(p.Q_p))) << V << " " << dt;
      const double n = p.Omega / (2 * kPi), J = V / (n * a.D_prop);
      const double C_T = a.C_T[0] + a.C_T[1] * J + a.C_T[2] * J * J;
      EXPECT_NEAR(p.T_p, a.rho * n * n * std::pow(a.D_prop, 4) * C_T, 1e-10 * std::abs(p.T_p));
      EXPECT_NEAR(p.J, J, 1e-14);
    }
  }
  // more throttle, more thrust; more airspeed at full throttle, less thrust
  EXPECT_LT(propulsion(a, 25, 0.5).T_p, propulsion(a, 25, 0.8).T_p);
  EXPECT_GT(propulsion(a, 20, 1.0).T_p, propulsion(a, 30, 1.0).T_p);
}

}  // namespace
}  // namespace rodyn
