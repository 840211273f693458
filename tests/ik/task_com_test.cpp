// Centre-of-mass task: its Jacobian and error against the dynamics module's CoM, and a
// closed loop that moves the CoM while a higher-priority task holds the feet.
#include <gtest/gtest.h>

#include "rodyn/dynamics/centroidal.hpp"
#include "rodyn/ik/differential_ik.hpp"
#include "rodyn/ik/task.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/jacobian.hpp"
#include "rodyn/model/configuration.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

TEST(CenterOfMassTask, JacobianAndErrorMatchTheDynamicsModule) {
  std::mt19937_64 rng(21);
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m), dc(m);
    const test::State x = test::random_state(m, rng);
    compute_joint_jacobians(m, d, x.q);
    const Vector3 target(0.1, -0.2, 0.3);
    const TaskEquation eq = task_equation(m, d, Task::center_of_mass(target, 2.0), x.q);
    const Vector3 com = center_of_mass(m, dc, x.q);
    com_jacobian(m, dc, x.q);
    EXPECT_LT(test::rel_err(eq.J, dc.J_com), 1e-12) << nm.name;
    EXPECT_LT(test::rel_err(eq.w_star, 2.0 * (target - com)), 1e-12) << nm.name;
  }
}

TEST(CenterOfMassTask, PrioritizedBelowFixedFeetMovesTheCoMOfAQuadruped) {
  const Model& m = test::shared_models()[3].model;  // solo12, floating base
  Data d(m), dc(m);
  Eigen::VectorXd q = neutral(m);
  // bend the knees a little so that the legs are not singular
  for (const char* j : {"FL_KFE", "FR_KFE", "HL_KFE", "HR_KFE"}) q[m.idx_q[m.joint_id(j)]] = 0.8;
  for (const char* j : {"FL_HFE", "FR_HFE", "HL_HFE", "HR_HFE"}) q[m.idx_q[m.joint_id(j)]] = -0.4;
  compute_joint_jacobians(m, d, q);
  std::vector<Task> feet;
  for (const char* f : {"FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"}) {
    const int id = m.frame_id(f);
    feet.push_back(Task::frame_position(id, frame_placement(m, d, id).r, 10.0));
  }
  const Vector3 target = center_of_mass(m, dc, q) + Vector3(0.02, -0.01, -0.015);
  const double dt = 0.01;
  for (int k = 0; k < 400; ++k) {
    compute_joint_jacobians(m, d, q);
    // level 1: the four feet stacked; level 2: the CoM
    TaskEquation level1;
    level1.J.resize(12, m.nv);
    level1.w_star.resize(12);
    for (int i = 0; i < 4; ++i) {
      const TaskEquation e = task_equation(m, d, feet[i], q);
      level1.J.middleRows(3 * i, 3) = e.J;
      level1.w_star.segment(3 * i, 3) = e.w_star;
    }
    const TaskEquation level2 = task_equation(m, d, Task::center_of_mass(target, 10.0), q);
    const Eigen::VectorXd u = prioritized_differential_ik({level1, level2}, m.nv);
    q = integrate(m, q, u, dt);
  }
  forward_kinematics(m, d, q);
  EXPECT_LT((center_of_mass(m, dc, q) - target).norm(), 1e-6);
  for (const Task& f : feet)
    EXPECT_LT((frame_placement(m, d, f.frame).r - f.I_r_star).norm(), 1e-6);
}

}  // namespace
}  // namespace rodyn
