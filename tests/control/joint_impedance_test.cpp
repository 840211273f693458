#include "rodyn/control/joint_impedance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/aba.hpp"
#include "rodyn/dynamics/nonlinear_effects.hpp"
#include "rodyn/model/configuration.hpp"
#include "rodyn/model/urdf.hpp"
#include "support/no_alloc.hpp"
#include "support/closed_loop.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::sci;
using test::panda;
using test::panda_home;
using test::ClosedLoop;

// Arm joints stiff, fingers (15 g each) soft so that the closed loop is not stiff.
JointImpedanceGains panda_gains(double K_p, double K_d, double K_i = 0.0) {
  JointImpedanceGains g = JointImpedanceGains::uniform(9, K_p, K_d, K_i);
  g.K_p.tail<2>().setConstant(5.0);
  g.K_d.tail<2>().setConstant(0.5);
  g.K_i.tail<2>().setZero();
  return g;
}

RobotState state(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& u) {
  RobotState x;
  x.t = t;
  x.q = q;
  x.u = u;
  return x;
}

TEST(JointImpedance, PdTorqueIsStiffnessTimesErrorPlusDampingTimesRate) {
  const Model& m = panda();
  JointImpedanceController c(m, panda_gains(100.0, 20.0));
  const Eigen::VectorXd qs = panda_home();
  c.reference().set_point(qs);
  Eigen::VectorXd q = qs, u(9);
  q[1] += 0.1;
  u.setLinSpaced(9, -1.0, 1.0);
  const Eigen::VectorXd tau = c.compute(state(0.0, q, u));
  const Eigen::VectorXd expected = c.gains().K_p.cwiseProduct(qs - q) -
                                   c.gains().K_d.cwiseProduct(u);
  EXPECT_LT(test::rel_err(tau, expected), 1e-15);
  EXPECT_EQ(c.name(), "pd");
}

TEST(JointImpedance, PdWithoutGravityCompensationSettlesAtGravityOverStiffness) {
  // Steady state of PD: K_p e = g(q_∞)  (τ = g at rest), so e ≠ 0 under gravity.
  const Model& m = panda();
  JointImpedanceController c(m, panda_gains(100.0, 10.0));
  c.reference().set_point(panda_home());
  ClosedLoop loop(m, c);
  Eigen::VectorXd q = panda_home(), u = Eigen::VectorXd::Zero(9);
  double t = 0.0;
  while (t < 4.0) loop.step(t, q, u, 5e-4);
  Data d(m);
  const Eigen::VectorXd g = generalized_gravity(m, d, q);
  const Eigen::VectorXd Kp_e = c.gains().K_p.cwiseProduct(panda_home() - q);
  EXPECT_LT((Kp_e - g).cwiseAbs().maxCoeff(), 1e-3 * g.cwiseAbs().maxCoeff());
  RecordProperty("pd_offset", sci((panda_home() - q).cwiseAbs().maxCoeff()));
  RecordProperty("pd_law_err", sci((Kp_e - g).cwiseAbs().maxCoeff() / g.cwiseAbs().maxCoeff()));
  EXPECT_GT((panda_home() - q).cwiseAbs().maxCoeff(), 0.02);  // a visible offset
}

TEST(JointImpedance, PidRemovesTheGravityOffset) {
  const Model& m = panda();
  JointImpedanceGains gains = panda_gains(100.0, 10.0, 200.0);
  JointImpedanceController c(m, gains);
  EXPECT_EQ(c.name(), "pid");
  c.reference().set_point(panda_home());
  ClosedLoop loop(m, c);
  Eigen::VectorXd q = panda_home(), u = Eigen::VectorXd::Zero(9);
  double t = 0.0;
  while (t < 10.0) loop.step(t, q, u, 5e-4);
  // arm joints converge to q*; the fingers have no integral and keep their small offset
  RecordProperty("pid_final_err", sci((panda_home() - q).head<7>().cwiseAbs().maxCoeff()));
  EXPECT_LT((panda_home() - q).head<7>().cwiseAbs().maxCoeff(), 1e-3);
}

TEST(PdGravity, ConvergesToTheSetPointOnPanda) {
  const Model& m = panda();
  PdGravityController c(m, panda_gains(100.0, 20.0));
  Eigen::VectorXd qs = panda_home();
  qs.head<7>().array() += 0.3;
  c.reference().set_point(qs);
  ClosedLoop loop(m, c);
  Eigen::VectorXd q = panda_home(), u = Eigen::VectorXd::Zero(9);
  double t = 0.0;
  while (t < 6.0) loop.step(t, q, u, 5e-4);
  RecordProperty("final_err", sci((qs - q).cwiseAbs().maxCoeff()));
  EXPECT_LT((qs - q).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LT(u.cwiseAbs().maxCoeff(), 1e-3);
}

TEST(PdGravity, LyapunovFunctionIsNonIncreasingAndDissipatesUTransposeKdU) {
  // V = ½uᵀMu + ½eᵀK_p e,  V̇ = −uᵀK_d u: V never rises (beyond integration error) and
  // V(T) − V(0) = −∫uᵀK_d u dt (trapezoid quadrature).
  const Model& m = panda();
  PdGravityController c(m, panda_gains(100.0, 10.0));
  Eigen::VectorXd qs = panda_home();
  qs.head<7>().array() -= 0.4;
  c.reference().set_point(qs);
  ClosedLoop loop(m, c);
  Eigen::VectorXd q = panda_home(), u = Eigen::VectorXd::Zero(9);
  const Eigen::VectorXd K_d = panda_gains(100.0, 10.0).K_d;
  double t = 0.0;
  c.compute(state(t, q, u));
  const double V0 = c.lyapunov();
  double V_prev = V0, max_rise = 0.0, dissipated = 0.0;
  double p_prev = u.dot(K_d.cwiseProduct(u));
  const double h = 5e-4;
  while (t < 3.0) {
    loop.step(t, q, u, h);
    c.compute(state(t, q, u));
    const double V = c.lyapunov();
    max_rise = std::max(max_rise, V - V_prev);
    V_prev = V;
    const double p = u.dot(K_d.cwiseProduct(u));
    dissipated += 0.5 * h * (p + p_prev);
    p_prev = p;
  }
  RecordProperty("V0", sci(V0));
  RecordProperty("max_rise", sci(max_rise));
  RecordProperty("VT", sci(V_prev));
  RecordProperty("dissipation_mismatch", sci(std::abs(V0 - V_prev - dissipated)));
  EXPECT_LT(max_rise, 1e-9 * V0);
  EXPECT_LT(V_prev, 1e-3 * V0);
  EXPECT_NEAR(V0 - V_prev, dissipated, 1e-4 * V0);
  const auto diag = diagnostic_snapshot(c);
  ASSERT_EQ(diag.size(), 2u);
  EXPECT_EQ(diag[0].first, "lyapunov_V");
  EXPECT_EQ(diag[0].second, c.lyapunov());
}

TEST(JointControllers, ComputeDoesNotAllocate) {
  const Model& m = panda();
  JointImpedanceController pid(m, panda_gains(100.0, 20.0, 5.0));
  PdGravityController pdg(m, panda_gains(100.0, 20.0));
  RobotState x = state(0.0, panda_home(), Eigen::VectorXd::Constant(9, 0.1));
  pid.compute(x);
  pdg.compute(x);
  x.t = 1e-3;
  const test::NoAllocGuard guard;
  pid.compute(x);
  pdg.compute(x);
}

// On a floating base the law acts on the joints: τ_b = 0, τ_j = K_p (q*_j − q_j) − K_d q̇_j.
TEST(JointControllers, PdOnAFloatingBaseActsOnTheJointsOnly) {
  const Model ff = load_urdf(test::shared_model_path("solo12"), RootJoint::FreeFlyer);
  JointImpedanceController pd(ff, JointImpedanceGains::uniform(ff.nv, 7.0, 0.5));
  Eigen::VectorXd q_ref = neutral(ff);
  q_ref.tail(12).setConstant(0.3);
  pd.reference().set_point(q_ref);
  RobotState x;
  x.q = random_configuration(ff, 3);
  x.u = Eigen::VectorXd::LinSpaced(ff.nv, -1.0, 1.0);
  const Eigen::VectorXd& tau = pd.compute(x);
  EXPECT_EQ(tau.head(6).cwiseAbs().maxCoeff(), 0.0);
  for (int j = 0; j < 12; ++j)
    EXPECT_NEAR(tau[6 + j], 7.0 * (0.3 - x.q[7 + j]) - 0.5 * x.u[6 + j], 1e-14);
}

TEST(JointControllers, RejectBadModelsGainsAndStates) {
  const Model& m = panda();
  const Model ff = load_urdf(test::shared_model_path("solo12"), RootJoint::FreeFlyer);
  EXPECT_THROW(PdGravityController(ff, JointImpedanceGains::uniform(ff.nv, 1, 1)), ModelError);
  JointImpedanceGains bad = panda_gains(1.0, 1.0);
  bad.K_p.resize(3);
  EXPECT_THROW(JointImpedanceController(m, bad), SizeError);
  bad = panda_gains(1.0, 1.0);
  bad.K_d[0] = -1.0;
  EXPECT_THROW(JointImpedanceController(m, bad), DomainError);
  JointImpedanceController c(m, panda_gains(1.0, 1.0));
  EXPECT_THROW(c.compute(state(0.0, Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(9))),
               SizeError);
  Eigen::VectorXd q = panda_home();
  q[0] = std::nan("");
  EXPECT_THROW(c.compute(state(0.0, q, Eigen::VectorXd::Zero(9))), DomainError);
  EXPECT_THROW(c.reference().set_point(Eigen::VectorXd::Zero(4)), SizeError);
}

}  // namespace
}  // namespace rodyn
