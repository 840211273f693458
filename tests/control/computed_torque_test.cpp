#include "rodyn/control/computed_torque.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <memory>

#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/aba.hpp"
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/dynamics/nonlinear_effects.hpp"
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

// The same robot with every body's inertia (mass, first moment, rotational inertia) × s.
Model scaled_inertia(const Model& m, double s) {
  Model out = m;
  for (int i = 1; i < out.nbodies; ++i)
    out.inertia[i] = SpatialInertia::from_parameters(s * out.inertia[i].parameters());
  return out;
}

// Solution of ë + 2ζω ė + ω² e = 0 with e(0) = e0, ė(0) = 0.
double error_ode_solution(double e0, double omega, double zeta, double t) {
  if (std::abs(zeta - 1.0) < 1e-12) return e0 * (1.0 + omega * t) * std::exp(-omega * t);
  const double wd = omega * std::sqrt(1.0 - zeta * zeta);  // ζ < 1
  return e0 * std::exp(-zeta * omega * t) *
         (std::cos(wd * t) + zeta * omega / wd * std::sin(wd * t));
}

TEST(ComputedTorqueGains, CriticalDampingIsTwoOmega) {
  const ComputedTorqueGains g = ComputedTorqueGains::from_frequency(3, 5.0);
  EXPECT_EQ(g.K_p[1], 25.0);
  EXPECT_EQ(g.K_d[2], 10.0);
  EXPECT_THROW(ComputedTorqueGains::from_frequency(3, 0.0), DomainError);
  EXPECT_THROW(ComputedTorqueGains::from_frequency(3, 1.0, -0.1), DomainError);
}

// Exact model: each joint error obeys ë + K_d ė + K_p e = 0, for ζ = 1 and ζ = 0.5.
TEST(ComputedTorque, ExactModelErrorFollowsTheAnalyticSolutionOfTheErrorOde) {
  const Model& m = panda();
  for (double zeta : {1.0, 0.5}) {
    const double omega = 8.0;
    ComputedTorqueController c(m, ComputedTorqueGains::from_frequency(m.nv, omega, zeta));
    Eigen::VectorXd qs = panda_home();
    qs.head<7>() += Eigen::VectorXd::LinSpaced(7, 0.3, -0.3);
    qs.tail<2>().setConstant(0.03);
    c.reference().set_point(qs);
    ClosedLoop loop(m, c);
    Eigen::VectorXd q = panda_home(), u = Eigen::VectorXd::Zero(m.nv);
    const Eigen::VectorXd e0 = qs - q;
    double t = 0.0, worst = 0.0, min_ratio = 1.0;
    while (t < 2.0) {
      loop.step(t, q, u, 1e-3);
      for (int j = 0; j < m.nv; ++j) {
        const double e = qs[j] - q[j];
        worst = std::max(worst, std::abs(e - error_ode_solution(e0[j], omega, zeta, t)));
        if (std::abs(e0[j]) > 0) min_ratio = std::min(min_ratio, e / e0[j]);
      }
    }
    RecordProperty("worst_zeta_" + std::to_string(zeta), sci(worst));
    RecordProperty("min_ratio_zeta_" + std::to_string(zeta), sci(min_ratio));
    EXPECT_LT(worst, 1e-7 * e0.cwiseAbs().maxCoeff()) << "zeta " << zeta;
    if (zeta == 1.0) EXPECT_GE(min_ratio, 0.0) << "critically damped: the error never changes sign";
    else EXPECT_LT(min_ratio, -0.1) << "ζ = 0.5 overshoots by e^(−πζ/√(1−ζ²)) ≈ 16%";
  }
}

TEST(ComputedTorque, TracksAQuinticTrajectoryFromRest) {
  const Model& m = panda();
  ComputedTorqueController c(m, ComputedTorqueGains::from_frequency(m.nv, 10.0));
  Eigen::VectorXd q1 = panda_home();
  q1.head<7>().array() += 0.5;
  c.reference().set_trajectory(
      std::make_shared<JointTrajectory>(JointTrajectory::quintic(panda_home(), q1, 1.5)));
  ClosedLoop loop(m, c);
  Eigen::VectorXd q = panda_home(), u = Eigen::VectorXd::Zero(m.nv);
  double t = 0.0, worst = 0.0;
  JointSample ref(m.nv);
  while (t < 2.0) {
    loop.step(t, q, u, 1e-3);
    JointTrajectory::quintic(panda_home(), q1, 1.5).sample(t, ref);
    worst = std::max(worst, (ref.q - q).cwiseAbs().maxCoeff());
  }
  RecordProperty("worst", sci(worst));
  EXPECT_LT(worst, 1e-8);
}

TEST(ComputedTorque, TenPercentMassErrorStillConvergesToThePredictedOffset) {
  // Controller built on a model with every inertia 10% too large. At rest the true
  // dynamics g(q) = τ = M̂ K_p e + ĝ give the steady-state offset  K_p e = M̂⁻¹ (g − ĝ),
  // which shrinks as 1/ω_n². The loop must settle (u → 0) onto exactly that offset.
  const Model& m = panda();
  const Model wrong = scaled_inertia(m, 1.1);
  Eigen::VectorXd qs = panda_home();
  qs.head<7>().array() += 0.3;
  double offset_prev = 0.0;
  for (double omega : {8.0, 16.0}) {
    ComputedTorqueController c(wrong, ComputedTorqueGains::from_frequency(m.nv, omega));
    c.reference().set_point(qs);
    ClosedLoop loop(m, c);
    Eigen::VectorXd q = panda_home(), u = Eigen::VectorXd::Zero(m.nv);
    double t = 0.0;
    while (t < 5.0) loop.step(t, q, u, 1e-3);
    EXPECT_LT(u.cwiseAbs().maxCoeff(), 1e-6) << "omega " << omega;
    Data d(m), dw(wrong);
    const Eigen::VectorXd g = generalized_gravity(m, d, q);
    const Eigen::VectorXd g_hat = generalized_gravity(wrong, dw, q);
    const Eigen::MatrixXd M_hat = crba(wrong, dw, q);
    const Eigen::VectorXd e_pred = M_hat.ldlt().solve(g - g_hat) / (omega * omega);
    EXPECT_LT(test::rel_err(qs - q, e_pred), 1e-6) << "omega " << omega;
    const double offset = (qs - q).cwiseAbs().maxCoeff();
    RecordProperty("offset_omega_" + std::to_string(omega), sci(offset));
    RecordProperty("pred_err_omega_" + std::to_string(omega), sci(test::rel_err(qs - q, e_pred)));
    EXPECT_LT(offset, 0.1);
    if (offset_prev > 0.0) {
      EXPECT_NEAR(offset_prev / offset, 4.0, 0.4);  // ∝ 1/ω_n²
    }
    offset_prev = offset;
  }
}

TEST(ComputedTorque, ComputeDoesNotAllocateAndRejectsFloatingBase) {
  const Model& m = panda();
  ComputedTorqueController c(m, ComputedTorqueGains::from_frequency(m.nv, 8.0));
  RobotState x;
  x.q = panda_home();
  x.u = Eigen::VectorXd::Constant(m.nv, 0.2);
  c.compute(x);
  {
    const test::NoAllocGuard guard;
    c.compute(x);
  }
  const Model ff = load_urdf(test::shared_model_path("solo12"), RootJoint::FreeFlyer);
  EXPECT_THROW(ComputedTorqueController(ff, ComputedTorqueGains::from_frequency(ff.nv, 1.0)),
               ModelError);
}

}  // namespace
}  // namespace rodyn
