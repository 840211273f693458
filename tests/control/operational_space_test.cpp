#include "rodyn/control/operational_space.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <memory>

#include "rodyn/control/task_space_dynamics.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/aba.hpp"
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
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

Transform pose(const Model& m, const Eigen::VectorXd& q, int frame) {
  Data d(m);
  forward_kinematics(m, d, q);
  return frame_placement(m, d, frame);
}

TEST(TaskSpaceDynamics, LambdaIsTheInverseOfJMinvJtAndClosesTheEndEffectorEquation) {
  // Λ ẇ + μ + p = F for τ = Jᵀ F, with ẇ = J u̇ + J̇u and u̇ from ABA (independent oracle).
  std::mt19937_64 rng(7);
  double worst_L = 0.0, worst_F = 0.0, worst_N = 0.0;
  for (const char* stem : {"panda", "ur5_robot"}) {
    const Model m = load_urdf(test::shared_model_path(stem), RootJoint::Fixed);
    const int frame = static_cast<int>(m.frames.size()) - 1;
    Data d(m), d2(m);
    TaskSpaceDynamics tsd(m);
    for (int k = 0; k < 5; ++k) {
      const test::State s = test::random_state(m, rng);
      compute_task_space_dynamics(m, d, frame, s.q, s.u, 0.0, tsd);
      const Eigen::MatrixXd M = crba(m, d2, s.q);
      const Matrix6 L_ref = (tsd.J * M.inverse() * tsd.J.transpose()).inverse();
      worst_L = std::max(worst_L, test::rel_err(tsd.Lambda, L_ref));
      Vector6 F;
      for (int i = 0; i < 6; ++i) F[i] = std::uniform_real_distribution<double>(-5, 5)(rng);
      const Eigen::VectorXd du = aba(m, d2, s.q, s.u, tsd.J.transpose() * F);
      const Vector6 dw = tsd.J * du + tsd.dJu;
      worst_F = std::max(worst_F, test::rel_err(tsd.Lambda * dw + tsd.mu + tsd.p, F));
      // N_Jᵀ τ₀ accelerates nothing in the task: J M⁻¹ N_Jᵀ τ₀ = 0
      Eigen::VectorXd tau0(m.nv), tn(m.nv);
      for (int i = 0; i < m.nv; ++i) tau0[i] = std::uniform_real_distribution<double>(-5, 5)(rng);
      apply_null_space_transpose(tsd, tau0, tn);
      worst_N = std::max(worst_N, (tsd.J * M.ldlt().solve(tn)).cwiseAbs().maxCoeff() /
                                      tau0.cwiseAbs().maxCoeff());
    }
  }
  RecordProperty("L", sci(worst_L));
  RecordProperty("F", sci(worst_F));
  RecordProperty("N", sci(worst_N));
  EXPECT_LT(worst_L, 1e-8);
  EXPECT_LT(worst_F, 1e-8);
  EXPECT_LT(worst_N, 1e-10);
}

TEST(TaskSpaceDynamics, DampedInverseStaysBoundedAtASingularity) {
  // UR5 at q = 0 is stretched out (wrist singular): σ_min(Λ⁻¹) ≈ 0, and the damped
  // Λ = V diag(σ/(σ² + λ²)) Vᵀ is bounded by 1/(2λ).
  const Model m = load_urdf(test::shared_model_path("ur5_robot"), RootJoint::Fixed);
  Data d(m);
  TaskSpaceDynamics tsd(m);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nv), u = Eigen::VectorXd::Zero(m.nv);
  const double lambda = 1e-2;
  compute_task_space_dynamics(m, d, m.frame_id("ee_link"), q, u, lambda, tsd);
  EXPECT_LT(tsd.sigma_min, 1e-10);
  EXPECT_TRUE(tsd.Lambda.allFinite());
  EXPECT_LE(tsd.Lambda.operatorNorm(), 1.0 / (2.0 * lambda) * (1 + 1e-9));
  EXPECT_THROW(compute_task_space_dynamics(m, d, 9999, q, u, lambda, tsd), SizeError);
  EXPECT_THROW(compute_task_space_dynamics(m, d, 1, q, u, -1.0, tsd), DomainError);
}

// RMS of the tracking error of a 10 cm-radius circle (2 turns, period 2 s, 0.5 s ramps),
// starting 5 mm off the path; also returns the final posture error and the per-step
// position errors.
struct CircleRun {
  double rms_after_transient = 0.0;
  double max_after_transient = 0.0;
  double posture_error_end = 0.0;
  std::vector<double> errors;
};

CircleRun run_circle(bool posture_enabled) {
  const Model& m = panda();
  const int frame = m.frame_id("panda_hand_tcp");
  const Eigen::VectorXd q_init = panda_home();
  const Transform T0 = pose(m, q_init, frame);
  const double rho = 0.1;
  const Vector3 e0(-1.0, 0.0, 0.0);
  const Vector3 start = T0.r + Vector3(0.0, 0.0, 0.005);
  auto circle = std::make_shared<CirclePath>(start - rho * e0, Vector3::UnitZ(), e0, rho, 2.0, T0.C,
                                             2.0, 0.5);
  PostureTask posture;
  posture.enabled = posture_enabled;
  posture.q0 = q_init;
  posture.q0[2] += 0.4;  // elbow/redundancy wants to move
  posture.q0[0] -= 0.3;
  OperationalSpaceController osc(m, "panda_hand_tcp", TaskGains::from_frequency(20.0), posture);
  osc.reference().set_trajectory(circle);
  ClosedLoop loop(m, osc);
  Eigen::VectorXd q = q_init, u = Eigen::VectorXd::Zero(m.nv);
  double t = 0.0, sum = 0.0;
  int count = 0;
  CircleRun run;
  while (t < circle->duration()) {
    loop.step(t, q, u, 1e-3);
    const double e = (circle->sample(t).T.r - pose(m, q, frame).r).norm();
    run.errors.push_back(e);
    if (t > 1.0) {
      sum += e * e;
      ++count;
      run.max_after_transient = std::max(run.max_after_transient, e);
    }
  }
  run.rms_after_transient = std::sqrt(sum / count);
  run.posture_error_end = (posture.q0 - q).norm();
  return run;
}

TEST(OperationalSpace, TracksATenCentimetreCircleOnPandaBelowOneMillimetre) {
  const CircleRun run = run_circle(true);
  RecordProperty("rms_m", sci(run.rms_after_transient));
  RecordProperty("max_m", sci(run.max_after_transient));
  EXPECT_LT(run.rms_after_transient, 1e-3);
  EXPECT_LT(run.max_after_transient, 1e-3);
  EXPECT_GT(run.errors.front(), 4e-3);  // the 5 mm initial offset was a real transient
}

TEST(OperationalSpace, NullSpacePostureTaskDoesNotDisturbTheEndEffector) {
  const CircleRun on = run_circle(true), off = run_circle(false);
  ASSERT_EQ(on.errors.size(), off.errors.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < on.errors.size(); ++k)
    worst = std::max(worst, std::abs(on.errors[k] - off.errors[k]));
  RecordProperty("on_off_diff_m", sci(worst));
  RecordProperty("posture_err_on", sci(on.posture_error_end));
  RecordProperty("posture_err_off", sci(off.posture_error_end));
  EXPECT_LT(worst, 1e-5);                                        // same task error, on or off
  EXPECT_LT(on.posture_error_end, 0.8 * off.posture_error_end);  // yet the posture moved
}

TEST(OperationalSpace, ComputeDoesNotAllocate) {
  const Model& m = panda();
  OperationalSpaceController osc(m, "panda_hand_tcp", TaskGains::from_frequency(10.0));
  const Transform T0 = pose(m, panda_home(), m.frame_id("panda_hand_tcp"));
  osc.reference().set_trajectory(
      std::make_shared<LinePath>(T0, Transform(T0.C, T0.r + Vector3(0.1, 0.0, 0.0)), 1.0));
  RobotState x;
  x.q = panda_home();
  x.u = Eigen::VectorXd::Constant(m.nv, 0.1);
  x.t = 0.3;
  osc.compute(x);
  {
    const test::NoAllocGuard guard;
    osc.compute(x);
  }
  EXPECT_THROW(OperationalSpaceController(m, "no_such_frame", TaskGains()), NameError);
}

}  // namespace
}  // namespace rodyn
