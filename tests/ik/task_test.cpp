#include "rodyn/ik/task.hpp"

#include <gtest/gtest.h>

#include <random>

#include "rodyn/core/error.hpp"
#include "rodyn/kinematics/jacobian.hpp"
#include "rodyn/math/rotation_vector.hpp"
#include "rodyn/model/configuration.hpp"
#include "rodyn/model/urdf.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::rel_err;

Model panda() { return load_urdf(test::shared_model_path("panda")); }

TEST(TaskEquation, FramePoseRowsAreTheWorldJacobianAndTheGainTimesTheError) {
  const Model m = panda();
  Data d(m);
  std::mt19937_64 rng(41);
  const int f = m.frame_id("panda_hand");
  const Eigen::VectorXd q = random_configuration(m, rng);
  compute_joint_jacobians(m, d, q);
  Matrix6X J(6, m.nv);
  frame_jacobian(m, d, f, ReferenceFrame::World, J);
  const Transform T = frame_placement(m, d, f);
  const Vector3 r_star = T.r + Vector3(0.1, -0.2, 0.05);
  const Matrix3 C_star = exp_so3(Vector3(0.3, -0.1, 0.2)) * T.C;
  const TaskEquation pose = task_equation(m, d, Task::frame_pose(f, r_star, C_star, 2.0), q);
  EXPECT_LT(rel_err(pose.J, J), 1e-15);
  EXPECT_LT(rel_err(pose.w_star.head<3>(), 2.0 * Vector3(0.1, -0.2, 0.05)), 1e-14);
  EXPECT_LT(rel_err(pose.w_star.tail<3>(), 2.0 * Vector3(0.3, -0.1, 0.2)), 1e-12);
  const TaskEquation pos = task_equation(m, d, Task::frame_position(f, r_star), q);
  EXPECT_LT(rel_err(pos.J, J.topRows<3>()), 1e-15);
  const TaskEquation ori = task_equation(m, d, Task::frame_orientation(f, C_star), q);
  EXPECT_LT(rel_err(ori.J, J.bottomRows<3>()), 1e-15);
}

TEST(TaskEquation, OrientationErrorIsWorldRotationVector) {
  // exp(Δφ) C_IF = C*  (the notes' C_GI(φ*) C_SI(φᵗ) is a typo for C* C_IFᵀ)
  const Model m = panda();
  Data d(m);
  std::mt19937_64 rng(42);
  const int f = m.frame_id("panda_link8");
  const Eigen::VectorXd q = random_configuration(m, rng);
  compute_joint_jacobians(m, d, q);
  const Matrix3 C_star = frame_placement(m, d, f).C * exp_so3(Vector3(0.2, 0.4, -0.3));
  const Eigen::VectorXd e = task_error(m, d, Task::frame_orientation(f, C_star), q);
  EXPECT_LT(rel_err(exp_so3(e) * frame_placement(m, d, f).C, C_star), 1e-12);
}

TEST(TaskEquation, RequiresTheJacobiansAndAValidFrame) {
  const Model m = panda();
  Data d(m);
  const Eigen::VectorXd q = neutral(m);
  EXPECT_THROW(task_equation(m, d, Task::frame_position(0, Vector3::Zero()), q), StateError);
  compute_joint_jacobians(m, d, q);
  EXPECT_THROW(task_equation(m, d, Task::frame_position(-3, Vector3::Zero()), q), SizeError);
  EXPECT_THROW(task_equation(m, d, Task::joint_posture(Eigen::VectorXd::Zero(2)), q), SizeError);
}

// H(q) of the joint-limit criterion, written out independently.
double limit_cost(const Model& m, const Eigen::VectorXd& q) {
  double h = 0.0;
  int n = 0;
  for (int i = 0; i < m.nq; ++i) {
    const double lo = m.lower_position_limit[i], hi = m.upper_position_limit[i];
    if (!std::isfinite(lo) || !std::isfinite(hi)) continue;
    const double s = (q[i] - 0.5 * (lo + hi)) / (hi - lo);
    h += s * s;
    ++n;
  }
  return h / (2.0 * n);
}

TEST(JointLimitGradient, MatchesCentralFiniteDifferencesOfTheCriterion) {
  const Model m = panda();
  std::mt19937_64 rng(43);
  const Eigen::VectorXd q = random_configuration(m, rng);
  const Eigen::VectorXd g = joint_limit_gradient(m, q);
  Eigen::VectorXd g_fd(m.nv);
  const double h = 1e-6;
  for (int k = 0; k < m.nv; ++k) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(m.nv);
    e[k] = h;
    g_fd[k] = (limit_cost(m, q + e) - limit_cost(m, q - e)) / (2 * h);
  }
  EXPECT_LT(rel_err(g, g_fd), 1e-8);
}

TEST(PrioritizedTasks, ClosedLoopMeetsThePoseWhileTheLimitGradientActsInTheNullSpace) {
  // Task 1: hand pose; task 2: joint-limit avoidance. Integrating u = prioritized IK:
  // the pose error decays as exp(−k t) and H decreases along the null-space motion at the goal.
  // (gain 0.5: explicit Euler on the 4 cm finger range is stable for k dt / (n Δq²) < 2)
  const Model m = panda();
  Data d(m);
  std::mt19937_64 rng(44);
  const int f = m.frame_id("panda_hand");
  const Eigen::VectorXd q_goal = random_configuration(m, rng);
  compute_joint_jacobians(m, d, q_goal);
  const Transform T_star = frame_placement(m, d, f);
  Eigen::VectorXd q = q_goal;
  for (int i = 0; i < 7; ++i) q[i] += 0.05;  // start near the goal
  q = clamp_to_limits(m, q);
  const double H0 = limit_cost(m, q_goal);
  const double dt = 0.05;
  for (int step = 0; step < 400; ++step) {
    compute_joint_jacobians(m, d, q);
    std::vector<TaskEquation> eqs{
        task_equation(m, d, Task::frame_pose(f, T_star.r, T_star.C, 2.0), q),
        task_equation(m, d, Task::joint_limit_avoidance(0.5), q)};
    const Eigen::VectorXd u = prioritized_differential_ik(eqs, m.nv);
    // the secondary task never changes the hand twist: J₁ u = w₁* exactly
    EXPECT_LT((eqs[0].J * u - eqs[0].w_star).norm(), 1e-9);
    q = integrate(m, q, u, dt);
  }
  compute_joint_jacobians(m, d, q);
  EXPECT_LT(task_error(m, d, Task::frame_pose(f, T_star.r, T_star.C), q).norm(), 1e-6);
  EXPECT_LT(limit_cost(m, q), H0);  // the self-motion moved towards mid-range
}

TEST(PrioritizedTasks, PostureTaskBelowThePoseMovesOnlyTheSelfMotion) {
  const Model m = panda();
  Data d(m);
  std::mt19937_64 rng(45);
  const int f = m.frame_id("panda_hand");
  const Eigen::VectorXd q = random_configuration(m, rng), q_rest = random_configuration(m, rng);
  compute_joint_jacobians(m, d, q);
  const Transform T = frame_placement(m, d, f);
  std::vector<TaskEquation> eqs{task_equation(m, d, Task::frame_pose(f, T.r, T.C), q),
                                task_equation(m, d, Task::joint_posture(q_rest), q)};
  const Eigen::VectorXd u = prioritized_differential_ik(eqs, m.nv);
  EXPECT_LT((eqs[0].J * u).norm(), 1e-10);          // hand stays put
  EXPECT_GT(u.dot(difference(m, q, q_rest)), 0.0);  // but the posture error decreases
}

}  // namespace
}  // namespace rodyn
