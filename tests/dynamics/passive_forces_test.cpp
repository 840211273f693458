// Joint passive forces (dynamics/passive_forces.hpp): values in closed form and the
// Jacobians against finite differences.
#include "rodyn/dynamics/passive_forces.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "rodyn/model/builder.hpp"

namespace rodyn {
namespace {

Model two_joints() {
  ModelBuilder b("two");
  JointLimits lim;
  lim.lower = -1.0;
  lim.upper = 1.0;
  JointDynamics dyn;
  dyn.damping = 0.3;
  dyn.friction = 0.7;
  const SpatialInertia I =
      SpatialInertia::from_com(1.0, Vector3(0.5, 0, 0), Matrix3::Identity() * 0.01);
  const int b1 =
      b.add_joint(0, JointType::Revolute, "a", Transform(), Vector3::UnitZ(), "l1", I, lim, dyn);
  b.add_joint(b1, JointType::Prismatic, "b", Transform(), Vector3::UnitX(), "l2", I, lim, dyn);
  return b.build();
}

TEST(PassiveForces, DampingFrictionAndLimitSpringsInClosedForm) {
  const Model m = two_joints();
  JointPassiveForces p;
  p.friction = true;
  p.friction_velocity = 0.01;
  p.limit_stiffness = Eigen::Vector2d(100.0, 200.0);
  p.limit_damping = Eigen::Vector2d(5.0, 0.0);
  Eigen::VectorXd q(2), u(2), tau = Eigen::VectorXd::Zero(2);
  q << 1.1, -1.05;  // beyond the upper limit of a, the lower of b
  u << 0.2, -0.3;
  add_joint_passive_forces(m, p, q, u, tau, nullptr, nullptr);
  const double ta = -0.3 * 0.2 - 0.7 * std::tanh(0.2 / 0.01) - (100.0 * 0.1 + 5.0 * 0.2);
  const double tb = -0.3 * -0.3 - 0.7 * std::tanh(-0.3 / 0.01) + (200.0 * 0.05 - 0.0);
  EXPECT_NEAR(tau[0], ta, 1e-12);
  EXPECT_NEAR(tau[1], tb, 1e-12);
  EXPECT_NEAR(limit_spring_energy(m, p, q), 0.5 * 100 * 0.01 + 0.5 * 200 * 0.0025, 1e-12);
  // a limit spring never pulls: separating fast enough gives no force
  u << -10.0, 0.0;
  tau.setZero();
  p.damping = p.friction = false;
  add_joint_passive_forces(m, p, q, u, tau, nullptr, nullptr);
  EXPECT_EQ(tau[0], 0.0);
}

TEST(PassiveForces, JacobiansMatchFiniteDifferences) {
  const Model m = two_joints();
  JointPassiveForces p;
  p.limit_stiffness = Eigen::Vector2d(100.0, 200.0);
  p.limit_damping = Eigen::Vector2d(5.0, 3.0);
  Eigen::VectorXd q(2), u(2);
  q << 1.1, 0.2;
  u << 0.2, -0.3;
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(2);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(2, 2), D = Eigen::MatrixXd::Zero(2, 2);
  add_joint_passive_forces(m, p, q, u, tau, &K, &D);
  const double h = 1e-7;
  for (int k = 0; k < 2; ++k) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(2), tp = e, tm = e;
    e[k] = h;
    add_joint_passive_forces(m, p, q + e, u, tp, nullptr, nullptr);
    add_joint_passive_forces(m, p, q - e, u, tm, nullptr, nullptr);
    EXPECT_LT(((tp - tm) / (2 * h) - K.col(k)).norm(), 1e-6) << k;
    tp.setZero();
    tm.setZero();
    add_joint_passive_forces(m, p, q, u + e, tp, nullptr, nullptr);
    add_joint_passive_forces(m, p, q, u - e, tm, nullptr, nullptr);
    EXPECT_LT(((tp - tm) / (2 * h) - D.col(k)).norm(), 1e-6) << k;
  }
  EXPECT_DOUBLE_EQ(K(0, 0), -100.0);
  EXPECT_DOUBLE_EQ(D(0, 0), -0.3 - 5.0);
}

}  // namespace
}  // namespace rodyn
