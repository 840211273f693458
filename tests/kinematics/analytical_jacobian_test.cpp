#include "rodyn/kinematics/analytical_jacobian.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "rodyn/core/error.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/jacobian.hpp"
#include "rodyn/math/angle.hpp"
#include "rodyn/model/builder.hpp"
#include "rodyn/model/configuration.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::sci;

using test::rel_err;

// x(t) = [I_r_IF; χ(C_IF)] at q(t) = integrate(q, u, t).
Eigen::VectorXd pose_at(const Model& m, Data& d, const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                        double t, int f, RotationParametrization p) {
  forward_kinematics(m, d, integrate(m, q, u, t));
  return frame_pose_parameters(m, d, f, p);
}

// Whether χ is far enough from the parametrization's singularity and branch cuts for a
// central difference with step h to be meaningful.
bool well_inside(RotationParametrization p, const Eigen::VectorXd& chi) {
  EulerSequence seq;
  if (is_euler(p, &seq)) return !is_gimbal_lock(seq, Vector3(chi), 0.05);
  if (p == RotationParametrization::RotationVector) return chi.norm() < kPi - 0.05;
  return true;  // quaternion: signs are aligned below
}

// x(+h) − x(−h) with Euler angles wrapped to (−π, π] and the quaternion sign aligned.
Eigen::VectorXd difference(RotationParametrization p, Eigen::VectorXd xp,
                           const Eigen::VectorXd& xm) {
  if (p == RotationParametrization::Quaternion && xp.tail<4>().dot(xm.tail<4>()) < 0)
    xp.tail<4>() = -xp.tail<4>();
  Eigen::VectorXd dx = xp - xm;
  if (is_euler(p))
    for (int i = 3; i < 6; ++i) dx[i] = std::remainder(dx[i], 2 * kPi);
  return dx;
}

TEST(AnalyticalJacobian, TimesUMatchesFiniteDifferenceOfPoseParametersAlongIntegratedPath) {
  const RotationParametrization params[] = {
      RotationParametrization::EulerZYX, RotationParametrization::EulerXYZ,
      RotationParametrization::EulerZYZ, RotationParametrization::RotationVector,
      RotationParametrization::Quaternion};
  std::mt19937_64 rng(1);
  double worst = 0.0;
  int checked = 0;
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m), dt(m);
    for (int trial = 0; trial < 3; ++trial) {
      const test::State x = test::random_state(m, rng);
      compute_joint_jacobians(m, d, x.q);
      for (int f = 0; f < static_cast<int>(m.frames.size()); f += 5) {
        if (m.frames[f].body == 0) continue;
        for (RotationParametrization p : params) {
          const Eigen::VectorXd x0 = frame_pose_parameters(m, d, f, p);
          if (!well_inside(p, x0.tail(x0.size() - 3))) continue;
          const Eigen::VectorXd v = analytical_velocity(m, d, f, p, x.u);
          const double h = 1e-6;
          const Eigen::VectorXd fd =
              difference(p, pose_at(m, dt, x.q, x.u, h, f, p), pose_at(m, dt, x.q, x.u, -h, f, p)) /
              (2 * h);
          const double e = rel_err(v, fd);
          worst = std::max(worst, e);
          ++checked;
          EXPECT_LT(e, 1e-6) << nm.name << " frame " << m.frames[f].name << " " << to_string(p)
                             << "\n J_A u = " << v.transpose() << "\n fd    = " << fd.transpose();
          // J_A's shape and its position rows are the geometric J_P
          const Eigen::MatrixXd J_A = analytical_jacobian(m, d, f, p);
          EXPECT_EQ(J_A.rows(), 3 + parametrization_size(p));
          EXPECT_EQ(J_A.cols(), m.nv);
          Matrix6X J(6, m.nv);
          frame_jacobian(m, d, f, ReferenceFrame::World, J);
          EXPECT_EQ(J_A.topRows<3>(), J.topRows<3>());
          // and E_R(χ) maps the χ rows back to the angular rows: E_R E_R⁻¹ J_R = J_R
          const Eigen::MatrixXd E = E_R(p, x0.tail(x0.size() - 3), ReferenceFrame::World);
          EXPECT_LT(rel_err(E * J_A.bottomRows(J_A.rows() - 3), J.bottomRows<3>()), 1e-9);
        }
      }
    }
  }
  EXPECT_GT(checked, 100);
  RecordProperty("worst_rel_err", sci(worst));
  RecordProperty("checked", std::to_string(checked));
}

TEST(AnalyticalJacobian, EveryParametrizationMatchesFiniteDifferencesOnPanda) {
  const Model& m = test::shared_models()[1].model;  // panda
  ASSERT_EQ(test::shared_models()[1].name, "panda");
  std::mt19937_64 rng(2);
  Data d(m), dt(m);
  const int f = m.frame_id("panda_hand");
  double worst = 0.0;
  for (int trial = 0; trial < 10; ++trial) {
    const test::State x = test::random_state(m, rng);
    compute_joint_jacobians(m, d, x.q);
    for (RotationParametrization p : kAllRotationParametrizations) {
      const Eigen::VectorXd x0 = frame_pose_parameters(m, d, f, p);
      if (!well_inside(p, x0.tail(x0.size() - 3))) continue;
      const double h = 1e-6;
      const Eigen::VectorXd fd =
          difference(p, pose_at(m, dt, x.q, x.u, h, f, p), pose_at(m, dt, x.q, x.u, -h, f, p)) /
          (2 * h);
      const double e = rel_err(analytical_velocity(m, d, f, p, x.u), fd);
      worst = std::max(worst, e);
      EXPECT_LT(e, 1e-6) << to_string(p);
    }
  }
  RecordProperty("worst_rel_err", sci(worst));
}

// One revolute joint about y: C_IF = C_y(q). ZYX = (ψ, θ, φ) = (0, q, 0) is at gimbal lock for
// q = π/2 (cos θ = 0); ZYZ = (0, q, 0) is at its lock for q = 0 (sin θ = 0).
TEST(AnalyticalJacobian, ReportsDomainErrorAtTheParametrizationSingularity) {
  ModelBuilder b("pitch");
  const int b1 = b.add_joint(0, JointType::Revolute, "pitch", Transform(), Vector3::UnitY(), "link",
                             SpatialInertia::from_com(1.0, Vector3::Zero(), Matrix3::Identity()));
  b.add_frame("tip", b1, Transform(Matrix3::Identity(), Vector3(0.5, 0, 0)));
  const Model m = b.build();
  const int f = m.frame_id("tip");
  Data d(m);
  Eigen::VectorXd q(1);
  q << kPi / 2;
  compute_joint_jacobians(m, d, q);
  EXPECT_THROW(analytical_jacobian(m, d, f, RotationParametrization::EulerZYX), DomainError);
  EXPECT_NO_THROW(analytical_jacobian(m, d, f, RotationParametrization::EulerZYZ));
  EXPECT_NO_THROW(analytical_jacobian(m, d, f, RotationParametrization::Quaternion));
  q << 0.0;
  compute_joint_jacobians(m, d, q);
  EXPECT_THROW(analytical_jacobian(m, d, f, RotationParametrization::EulerZYZ), DomainError);
  EXPECT_NO_THROW(analytical_jacobian(m, d, f, RotationParametrization::EulerZYX));
  // the rotation vector is parametrized with |φ| ≤ π, away from its singular shells 2πk
  EXPECT_NO_THROW(analytical_jacobian(m, d, f, RotationParametrization::RotationVector));
  // away from the lock the ZYX rows are exact: χ = (0, q, 0), χ̇ = (0, u, 0)
  q << 0.3;
  compute_joint_jacobians(m, d, q);
  const Eigen::MatrixXd J_A = analytical_jacobian(m, d, f, RotationParametrization::EulerZYX);
  EXPECT_LT((J_A.bottomRows<3>() - Eigen::Vector3d(0, 1, 0)).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(AnalyticalJacobian, ChecksStageFrameAndVelocitySize) {
  const Model& m = test::shared_models()[1].model;
  Data d(m);
  const int f = m.frame_id("panda_hand");
  EXPECT_THROW(analytical_jacobian(m, d, f, RotationParametrization::EulerZYX), StateError);
  compute_joint_jacobians(m, d, neutral(m));
  EXPECT_THROW(analytical_jacobian(m, d, -1, RotationParametrization::EulerZYX), NameError);
  EXPECT_THROW(analytical_velocity(m, d, f, RotationParametrization::EulerZYX,
                                   Eigen::VectorXd::Zero(m.nv + 1)),
               SizeError);
}

}  // namespace
}  // namespace rodyn
