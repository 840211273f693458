#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <memory>

#include "rodyn/control/operational_space.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/aba.hpp"
#include "rodyn/dynamics/rnea.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/math/rotation.hpp"
#include "rodyn/model/urdf.hpp"
#include "support/no_alloc.hpp"
#include "support/closed_loop.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::sci;
using test::panda;
using test::panda_home;

// A frictionless table z = z_table touching the frame origin P (the TCP): a stiff
// spring-damper F_n = max(0, k δ − d ż_P), δ = z_table − z_P, acting upward on the robot at
// P. The closed loop q̇ = u, u̇ = aba(q, u, τ, f_ext) is integrated by RK4, the controller
// evaluated at each stage with the measured contact wrench (moment about P is zero).
class TableLoop {
 public:
  TableLoop(const Model& m, Controller& c, int frame, double z_table, double k, double d)
      : m_(m),
        d_(m),
        c_(c),
        frame_(frame),
        z_(z_table),
        k_(k),
        c_d_(d),
        f_(m.nbodies, Force{Vector3::Zero(), Vector3::Zero()}) {}

  double normal_force(const Eigen::VectorXd& q, const Eigen::VectorXd& u) {
    forward_kinematics(m_, d_, q, u);
    const Transform T = frame_placement(m_, d_, frame_);
    const Vector6 w = frame_velocity(m_, d_, frame_, ReferenceFrame::World);
    const double delta = z_ - T.r.z();
    return delta > 0.0 ? std::max(0.0, k_ * delta - c_d_ * w[2]) : 0.0;
  }

  Eigen::VectorXd accel(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& u) {
    const double Fn = normal_force(q, u);  // leaves FK(q, u) in d_
    const Transform T = frame_placement(m_, d_, frame_);
    const int body = m_.frames[frame_].body;
    for (auto& f : f_) f = Force{Vector3::Zero(), Vector3::Zero()};
    f_[body] = body_wrench_from_world(m_, d_, body, Vector3(0, 0, Fn), Vector3::Zero(), T.r);
    x_.t = t;
    x_.q = q;
    x_.u = u;
    x_.I_F_contact.setZero();
    x_.I_F_contact[2] = Fn;
    const Eigen::VectorXd tau = c_.compute(x_);
    return aba(m_, d_, q, u, tau, f_);
  }

  void step(double& t, Eigen::VectorXd& q, Eigen::VectorXd& u, double h) {
    const Eigen::VectorXd k1q = u, k1u = accel(t, q, u);
    const Eigen::VectorXd k2q = u + 0.5 * h * k1u;
    const Eigen::VectorXd k2u = accel(t + 0.5 * h, q + 0.5 * h * k1q, k2q);
    const Eigen::VectorXd k3q = u + 0.5 * h * k2u;
    const Eigen::VectorXd k3u = accel(t + 0.5 * h, q + 0.5 * h * k2q, k3q);
    const Eigen::VectorXd k4q = u + h * k3u;
    const Eigen::VectorXd k4u = accel(t + h, q + h * k3q, k4q);
    q += h / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
    u += h / 6.0 * (k1u + 2.0 * k2u + 2.0 * k3u + k4u);
    t += h;
  }

 private:
  const Model& m_;
  Data d_;
  Controller& c_;
  int frame_;
  double z_, k_, c_d_;
  std::vector<Force> f_;
  RobotState x_;
};

TEST(HybridForceMotion, SelectionMatricesAreRotatedComplementaryProjectors) {
  const Model& m = panda();
  const Matrix3 C = (Eigen::AngleAxisd(0.4, Vector3(1, 2, 3).normalized())).toRotationMatrix();
  HybridForceMotionController c(m, "panda_hand_tcp", C, Vector3(1, 1, 0), Vector3(1, 1, 1),
                                Vector6::Zero(), HybridGains());
  const Matrix6& S_M = c.S_M();
  EXPECT_LT((S_M * S_M - S_M).cwiseAbs().maxCoeff(), 1e-14);                   // projector
  EXPECT_LT((S_M * c.S_F()).cwiseAbs().maxCoeff(), 1e-14);                     // complementary
  EXPECT_LT((S_M.topLeftCorner<3, 3>() * C.col(2)).norm(), 1e-14);             // normal: force
  EXPECT_LT((S_M.topLeftCorner<3, 3>() * C.col(0) - C.col(0)).norm(), 1e-14);  // tangent: motion
  EXPECT_THROW(HybridForceMotionController(m, "panda_hand_tcp", C, Vector3(2, 1, 0),
                                           Vector3::Ones(), Vector6::Zero(), HybridGains()),
               DomainError);
}

TEST(HybridForceMotion, PressesOnATableWithinFivePercentWhileTrackingTheTangentialLine) {
  const Model& m = panda();
  const int frame = m.frame_id("panda_hand_tcp");
  Data d(m);
  forward_kinematics(m, d, panda_home());
  const Transform T0 = frame_placement(m, d, frame);
  const double z_table = T0.r.z();  // the TCP starts touching the table
  // contact frame = world axes, z the table normal: motion in x, y and all rotations,
  // force along z; push down with 10 N (the wrench the TCP exerts on the table).
  HybridGains gains;
  gains.motion = TaskGains::from_frequency(20.0);
  gains.K_f.setConstant(1.0);
  gains.K_fi.setConstant(10.0);
  gains.D_f.setConstant(30.0);
  Vector6 F_d = Vector6::Zero();
  F_d[2] = -10.0;
  PostureTask posture;
  posture.q0 = panda_home();
  HybridForceMotionController c(m, "panda_hand_tcp", Matrix3::Identity(), Vector3(1, 1, 0),
                                Vector3(1, 1, 1), F_d, gains, posture);
  auto line = std::make_shared<LinePath>(T0, Transform(T0.C, T0.r + Vector3(0.1, 0.05, 0.0)), 3.0);
  c.reference().set_trajectory(line);
  TableLoop loop(m, c, frame, z_table, 1e4, 100.0);
  Eigen::VectorXd q = panda_home(), u = Eigen::VectorXd::Zero(m.nv);
  double t = 0.0, worst_force = 0.0, worst_tangent = 0.0;
  while (t < 4.0) {
    loop.step(t, q, u, 5e-4);
    if (t > 1.0) {
      worst_force = std::max(worst_force, std::abs(loop.normal_force(q, u) - 10.0));
      forward_kinematics(m, d, q);
      const Vector3 err = line->sample(t).T.r - frame_placement(m, d, frame).r;
      worst_tangent = std::max(worst_tangent, err.head<2>().norm());
    }
  }
  RecordProperty("worst_force_error_N", sci(worst_force));
  RecordProperty("worst_tangential_error_m", sci(worst_tangent));
  EXPECT_LT(worst_force, 0.5);  // 5% of 10 N
  EXPECT_LT(worst_tangent, 1e-3);
  const auto diag = diagnostic_snapshot(c);
  EXPECT_EQ(diag.back().first, "force_error_norm");
  EXPECT_LT(diag.back().second, 0.5);
}

TEST(HybridForceMotion, ComputeDoesNotAllocate) {
  const Model& m = panda();
  HybridForceMotionController c(m, "panda_hand_tcp", Matrix3::Identity(), Vector3(1, 1, 0),
                                Vector3::Ones(), Vector6::Zero(), HybridGains());
  RobotState x;
  x.q = panda_home();
  x.u = Eigen::VectorXd::Constant(m.nv, 0.1);
  c.compute(x);
  x.t = 1e-3;
  const test::NoAllocGuard guard;
  c.compute(x);
}

}  // namespace
}  // namespace rodyn
