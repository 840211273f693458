#include "rodyn/control/qp_inverse_dynamics.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <cstdio>
#include <string>
#include <memory>

#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/aba.hpp"
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/dynamics/rnea.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/model/urdf.hpp"
#include "support/closed_loop.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::sci;
using test::panda;
using test::panda_home;

Transform tcp_pose(const Eigen::VectorXd& q) {
  const Model& m = panda();
  Data d(m);
  forward_kinematics(m, d, q);
  return frame_placement(m, d, m.frame_id("panda_hand_tcp"));
}

RobotState state(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& u) {
  RobotState x;
  x.t = t;
  x.q = q;
  x.u = u;
  return x;
}

double value(const Controller& c, const std::string& key) {
  const auto diag = diagnostic_snapshot(c);
  for (const auto& kv : diag)
    if (kv.first == key) return kv.second;
  ADD_FAILURE() << "no diagnostic " << key;
  return std::nan("");
}

// Semi-implicit Euler closed loop (controller once per step), returns the max over steps
// of max_i |τ_i| / τ_max,i and counts steps with a saturated joint.
template <class C>
double run_and_check_limits(C& c, const Eigen::VectorXd& tau_max, double T, int& saturated,
                            bool& all_optimal) {
  const Model& m = panda();
  Data d(m);
  Eigen::VectorXd q = panda_home(), u = Eigen::VectorXd::Zero(m.nv);
  double worst = 0.0;
  saturated = 0;
  all_optimal = true;
  const double h = 1e-3;
  for (double t = 0.0; t < T; t += h) {
    const Eigen::VectorXd tau = c.compute(state(t, q, u));
    worst = std::max(worst, (tau.cwiseAbs().array() / tau_max.array()).maxCoeff());
    if ((tau.cwiseAbs().array() >= tau_max.array() * (1 - 1e-9)).any()) ++saturated;
    if (all_optimal && c.status() != QpStatus::Optimal)
      ADD_FAILURE() << "t = " << t << ": QP status " << to_string(c.status());
    all_optimal = all_optimal && c.status() == QpStatus::Optimal;
    u += h * aba(m, d, q, u, tau);
    q += h * u;
  }
  return worst;
}

TEST(QpInverseDynamics, EqualsTheUnconstrainedInverseDynamicsWhenNoLimitIsActive) {
  // Oracle: the same cost with τ eliminated (τ = M u̇ + h) and no limits, by one linear
  // solve:  (JᵀWJ + w₀ I + ε M²) u̇ = JᵀW (ẇ* − J̇u) + w₀ ü₀ − ε M h,  τ = rnea(q, u, u̇).
  const Model& m = panda();
  QpInverseDynamicsSettings s;
  QpInverseDynamicsController c(m, "panda_hand_tcp", TaskGains::from_frequency(10.0), PostureTask(),
                                s);
  c.reference().set_point(Transform(tcp_pose(panda_home()).C,
                                    tcp_pose(panda_home()).r + Vector3(0.02, -0.01, 0.01)));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(-0.2, 0.2);
  Data d(m);
  double worst = 0.0;
  for (int k = 0; k < 10; ++k) {
    Eigen::VectorXd q = panda_home(), u(m.nv);
    for (int i = 0; i < 7; ++i) q[i] += U(rng);
    for (int i = 0; i < m.nv; ++i) u[i] = U(rng);
    const Eigen::VectorXd tau = c.compute(state(0.0, q, u));
    ASSERT_EQ(c.status(), QpStatus::Optimal);
    EXPECT_EQ(value(c, "active_torque_limits"), 0.0);
    EXPECT_EQ(value(c, "fallback"), 0.0);
    const TaskSpaceDynamics& tsd = c.task_dynamics();
    const Eigen::MatrixXd M = crba(m, d, q);
    const Eigen::VectorXd h = rnea(m, d, q, u, Eigen::VectorXd::Zero(m.nv));
    const Eigen::MatrixXd WJ = s.task_weight.asDiagonal() * tsd.J;
    const double eps = s.torque_regularization, w0 = s.posture_weight;
    const Eigen::MatrixXd K = tsd.J.transpose() * WJ + w0 * Eigen::MatrixXd::Identity(m.nv, m.nv) +
                              eps * M * M;
    const Eigen::VectorXd du = K.ldlt().solve(WJ.transpose() * (c.task_acceleration() - tsd.dJu) +
                                              w0 * c.posture_acceleration() - eps * M * h);
    worst = std::max(worst, test::rel_err(tau, rnea(m, d, q, u, du)));
  }
  RecordProperty("worst_rel_err", sci(worst));
  EXPECT_LT(worst, 1e-7);
}

TEST(QpInverseDynamics, NeverExceedsTheTorqueLimitsInAnAggressiveMove) {
  const Model& m = panda();
  QpInverseDynamicsSettings s;
  s.tau_max = 0.5 * m.effort_limit;  // above gravity (the arm can hold itself), below the move
  QpInverseDynamicsController c(m, "panda_hand_tcp", TaskGains::from_frequency(30.0), PostureTask(),
                                s);
  const Transform T0 = tcp_pose(panda_home());
  c.reference().set_point(Transform(T0.C, T0.r + Vector3(0.15, 0.15, -0.1)));
  int saturated = 0;
  bool optimal = false;
  const double worst = run_and_check_limits(c, s.tau_max, 1.0, saturated, optimal);
  RecordProperty("worst_ratio", sci(worst));
  RecordProperty("saturated_steps", saturated);
  EXPECT_TRUE(optimal);
  EXPECT_LE(worst, 1.0 + 1e-9);
  EXPECT_GT(saturated, 10);  // the limits were really active
}

TEST(QpInverseDynamics, FallsBackWithinLimitsAndReportsWhenTheQpStopsEarly) {
  const Model& m = panda();
  QpInverseDynamicsSettings s;
  s.tau_max = 0.05 * m.effort_limit;
  s.qp.max_iterations = 1;  // several limits must become active: 1 iteration is not enough
  QpInverseDynamicsController c(m, "panda_hand_tcp", TaskGains::from_frequency(40.0), PostureTask(),
                                s);
  const Transform T0 = tcp_pose(panda_home());
  c.reference().set_point(Transform(T0.C, T0.r + Vector3(0.2, 0.2, -0.2)));
  const Eigen::VectorXd tau = c.compute(state(0.0, panda_home(), Eigen::VectorXd::Zero(m.nv)));
  EXPECT_EQ(c.status(), QpStatus::MaxIterations);
  EXPECT_TRUE(c.fallback());
  EXPECT_EQ(value(c, "fallback"), 1.0);
  EXPECT_EQ(value(c, "qp_status"), static_cast<double>(static_cast<int>(QpStatus::MaxIterations)));
  EXPECT_TRUE(((tau.cwiseAbs() - s.tau_max).array() <= 1e-12).all());
}

TEST(HierarchicalInverseDynamics, MeetsTheFirstTaskExactlyAndThePostureOnlyAfterIt) {
  const Model& m = panda();
  PostureTask posture;
  posture.q0 = panda_home();
  posture.q0.head<7>().array() += 0.3;
  HierarchicalInverseDynamicsController c(m, "panda_hand_tcp", TaskGains::from_frequency(10.0),
                                          posture);
  QpInverseDynamicsController weighted(m, "panda_hand_tcp", TaskGains::from_frequency(10.0),
                                       posture);
  const Transform T0 = tcp_pose(panda_home());
  const Transform target(T0.C, T0.r + Vector3(0.03, 0.02, -0.02));
  c.reference().set_point(target);
  weighted.reference().set_point(target);
  Data d(m);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> U(-0.2, 0.2);
  double worst_task = 0.0, worst_dyn = 0.0, min_posture = 1e9, min_weighted = 1e9;
  for (int k = 0; k < 5; ++k) {
    Eigen::VectorXd q = panda_home(), u(m.nv);
    for (int i = 0; i < 7; ++i) q[i] += U(rng);
    for (int i = 0; i < m.nv; ++i) u[i] = U(rng);
    const RobotState x = state(0.0, q, u);
    const Eigen::VectorXd tau = c.compute(x);
    ASSERT_EQ(c.status(), QpStatus::Optimal) << c.result().message;
    const TaskSpaceDynamics& tsd = c.task_dynamics();
    const Vector6 r = tsd.J * c.acceleration() + tsd.dJu - c.task_acceleration();
    worst_task = std::max(worst_task, r.norm() / c.task_acceleration().norm());
    // the dynamics hold: τ = M u̇ + b + g
    worst_dyn = std::max(worst_dyn, test::rel_err(tau, rnea(m, d, q, u, c.acceleration())));
    min_posture = std::min(min_posture, (c.acceleration() - c.posture_acceleration()).norm());
    weighted.compute(x);
    const TaskSpaceDynamics& tw = weighted.task_dynamics();
    min_weighted =
        std::min(min_weighted,
                 (tw.J * weighted.acceleration() + tw.dJu - weighted.task_acceleration()).norm() /
                     weighted.task_acceleration().norm());
  }
  RecordProperty("worst_task_residual_rel", sci(worst_task));
  RecordProperty("weighted_task_residual_rel_min", sci(min_weighted));
  EXPECT_LT(worst_task, 1e-9);
  EXPECT_LT(worst_dyn, 1e-9);
  EXPECT_GT(min_posture, 1e-2);               // level 2 is not met: it only uses what is left
  EXPECT_GT(min_weighted, 1e3 * worst_task);  // a weighted QP trades the task for posture
}

TEST(HierarchicalInverseDynamics, NeverExceedsTheTorqueLimits) {
  const Model& m = panda();
  QpInverseDynamicsSettings s;
  s.tau_max = 0.5 * m.effort_limit;
  HierarchicalInverseDynamicsController c(m, "panda_hand_tcp", TaskGains::from_frequency(30.0),
                                          PostureTask(), s);
  const Transform T0 = tcp_pose(panda_home());
  c.reference().set_point(Transform(T0.C, T0.r + Vector3(0.15, 0.15, -0.1)));
  int saturated = 0;
  bool optimal = false;
  const double worst = run_and_check_limits(c, s.tau_max, 0.5, saturated, optimal);
  RecordProperty("worst_ratio", sci(worst));
  RecordProperty("saturated_steps", saturated);
  EXPECT_TRUE(optimal);
  EXPECT_LE(worst, 1.0 + 1e-9);
  EXPECT_GT(saturated, 10);
}

TEST(QpInverseDynamics, RejectsBadSettings) {
  const Model& m = panda();
  QpInverseDynamicsSettings s;
  s.posture_weight = 0.0;
  EXPECT_THROW(QpInverseDynamicsController(m, "panda_hand_tcp", TaskGains(), PostureTask(), s),
               DomainError);
  s = QpInverseDynamicsSettings();
  s.tau_max = Eigen::VectorXd::Ones(3);
  EXPECT_THROW(QpInverseDynamicsController(m, "panda_hand_tcp", TaskGains(), PostureTask(), s),
               SizeError);
}

}  // namespace
}  // namespace rodyn
