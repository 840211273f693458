// QP inverse dynamics controllers after the allocation-free rewrite: compute() does not
// allocate after its first call (panda, ur5; torque limits free and binding; posture on and
// off), and the in-place update of the solvers gives exactly the τ of a fresh set-up.

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "rodyn/control/qp_inverse_dynamics.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "support/closed_loop.hpp"
#include "support/no_alloc.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

struct Arm {
  const Model* model;
  std::string frame;
  Eigen::VectorXd q_home;
};

std::vector<Arm> arms() {
  const Model& ur5 = test::shared_model("ur5_robot");
  Eigen::VectorXd q_ur5(6);
  q_ur5 << 0.0, -1.2, 1.5, -1.9, -1.57, 0.0;
  return {{&test::panda(), "panda_hand_tcp", test::panda_home()}, {&ur5, "tool0", q_ur5}};
}

// States near home with random velocities, and a target 10 cm away (limits bind when scaled).
std::vector<RobotState> states(const Arm& arm, std::mt19937_64& rng, int count) {
  std::uniform_real_distribution<double> U(-0.3, 0.3);
  std::vector<RobotState> xs;
  for (int k = 0; k < count; ++k) {
    RobotState x;
    x.t = 1e-3 * k;
    x.q = arm.q_home;
    x.u = Eigen::VectorXd::Zero(arm.model->nv);
    for (int i = 0; i < arm.model->nv; ++i) {
      x.q[i] += U(rng);
      x.u[i] = 3.0 * U(rng);
    }
    xs.push_back(x);
  }
  return xs;
}

Transform target_of(const Arm& arm) {
  Data d(*arm.model);
  forward_kinematics(*arm.model, d, arm.q_home);
  const Transform T0 = frame_placement(*arm.model, d, arm.model->frame_id(arm.frame));
  return Transform(T0.C, T0.r + Vector3(0.1, -0.05, 0.05));
}

QpInverseDynamicsSettings limits(const Model& m, double scale) {
  QpInverseDynamicsSettings s;
  s.tau_max = scale * m.effort_limit;
  return s;
}

PostureTask posture_of(const Arm& arm, bool enabled) {
  PostureTask p;
  p.enabled = enabled;
  p.q0 = arm.q_home;
  return p;
}

template <class Ctrl>
void expect_compute_does_not_allocate(const Arm& arm, double scale, bool posture) {
  std::mt19937_64 rng(11);
  Ctrl c(*arm.model, arm.frame, TaskGains::from_frequency(20.0), posture_of(arm, posture),
         limits(*arm.model, scale));
  c.reference().set_point(target_of(arm));
  const std::vector<RobotState> xs = states(arm, rng, 4);
  c.compute(xs[0]);  // warm-up: sets the solvers up
  int limited = 0;
  for (std::size_t k = 1; k < xs.size(); ++k) {
    {
      const test::NoAllocGuard guard;
      c.compute(xs[k]);
    }
    EXPECT_EQ(c.status(), QpStatus::Optimal) << arm.frame;
    const Eigen::VectorXd tau = c.compute(xs[k]);
    if (((tau.cwiseAbs().array() >= (scale * arm.model->effort_limit.array()) * (1 - 1e-9))).any())
      ++limited;
  }
  if (scale < 0.2) {
    EXPECT_GT(limited, 0) << arm.frame << ": the torque limits should bind";
  } else {
    EXPECT_EQ(limited, 0) << arm.frame;
  }
}

TEST(QpInverseDynamicsAlloc, WeightedComputeDoesNotAllocateAfterTheFirstCall) {
  for (const Arm& arm : arms())
    for (const double scale : {0.05, 100.0})
      for (const bool posture : {true, false})
        expect_compute_does_not_allocate<QpInverseDynamicsController>(arm, scale, posture);
}

TEST(QpInverseDynamicsAlloc, HierarchicalComputeDoesNotAllocateAfterTheFirstCall) {
  for (const Arm& arm : arms())
    for (const double scale : {0.05, 100.0})
      for (const bool posture : {true, false})
        expect_compute_does_not_allocate<HierarchicalInverseDynamicsController>(arm, scale,
                                                                                posture);
}

// One controller stepping through states (solver updated in place, the hierarchical one warm
// started from the previous state's active sets) against a fresh controller per state (solver
// set up from scratch): the same τ and u̇ to rounding (1e-12 relative).
template <class Ctrl>
void expect_update_equals_fresh_setup(const Arm& arm, double scale) {
  std::mt19937_64 rng(12);
  const TaskGains gains = TaskGains::from_frequency(20.0);
  Ctrl c(*arm.model, arm.frame, gains, posture_of(arm, true), limits(*arm.model, scale));
  c.reference().set_point(target_of(arm));
  for (const RobotState& x : states(arm, rng, 6)) {
    const Eigen::VectorXd tau = c.compute(x);
    Ctrl fresh(*arm.model, arm.frame, gains, posture_of(arm, true), limits(*arm.model, scale));
    fresh.reference().set_point(target_of(arm));
    const Eigen::VectorXd tau_fresh = fresh.compute(x);
    EXPECT_LE((tau - tau_fresh).lpNorm<Eigen::Infinity>(),
              1e-12 * std::max(1.0, tau_fresh.lpNorm<Eigen::Infinity>()))
        << arm.frame << " t = " << x.t;
    const Eigen::VectorXd du = c.acceleration(), du_fresh = fresh.acceleration();
    EXPECT_LE((du - du_fresh).lpNorm<Eigen::Infinity>(),
              1e-12 * std::max(1.0, du_fresh.lpNorm<Eigen::Infinity>()))
        << arm.frame;
  }
}

TEST(QpInverseDynamicsAlloc, InPlaceUpdateGivesTheTorqueOfAFreshSetup) {
  for (const Arm& arm : arms())
    for (const double scale : {0.05, 100.0}) {
      expect_update_equals_fresh_setup<QpInverseDynamicsController>(arm, scale);
      expect_update_equals_fresh_setup<HierarchicalInverseDynamicsController>(arm, scale);
    }
}

}  // namespace
}  // namespace rodyn
