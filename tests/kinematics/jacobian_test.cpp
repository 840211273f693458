#include "rodyn/kinematics/jacobian.hpp"

#include <gtest/gtest.h>

#include "rodyn/core/error.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/math/skew.hpp"
#include "rodyn/model/configuration.hpp"
#include "support/no_alloc.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::rel_err;

// Rotation-vector of C1 C0ᵀ (small), for finite differences of orientation.
Vector3 small_rotation(const Matrix3& C0, const Matrix3& C1) {
  const Matrix3 D = C1 * C0.transpose();
  return unskew(D - D.transpose());  // = 2 sin θ n ≈ 2 θ n for small θ
}

// Frames to check per model: every 3rd frame plus the last one (all bodies in practice).
std::vector<int> some_frames(const Model& m) {
  std::vector<int> f;
  for (int k = 0; k < static_cast<int>(m.frames.size()); k += 3) f.push_back(k);
  f.push_back(static_cast<int>(m.frames.size()) - 1);
  return f;
}

TEST(FrameJacobian, MatchesCentralFiniteDifferencesOfForwardKinematics) {
  std::mt19937_64 rng(1);
  double worst = 0.0;
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m), dp(m), dm(m);
    const test::State x = test::random_state(m, rng);
    compute_joint_jacobians(m, d, x.q);
    const double h = 1e-6;
    Matrix6X J(6, m.nv), Jb(6, m.nv);
    for (int f : some_frames(m)) {
      frame_jacobian(m, d, f, ReferenceFrame::World, J);
      frame_jacobian(m, d, f, ReferenceFrame::Body, Jb);
      const Transform T = frame_placement(m, d, f);
      Matrix6X Jfd(6, m.nv);
      for (int k = 0; k < m.nv; ++k) {
        Eigen::VectorXd e = Eigen::VectorXd::Zero(m.nv);
        e[k] = h;
        forward_kinematics(m, dp, integrate(m, x.q, e));
        forward_kinematics(m, dm, integrate(m, x.q, -e));
        const Transform Tp = frame_placement(m, dp, f), Tm = frame_placement(m, dm, f);
        Jfd.col(k).head<3>() = (Tp.r - Tm.r) / (2 * h);
        Jfd.col(k).tail<3>() = small_rotation(Tm.C, Tp.C) / (4 * h);
      }
      const double e = rel_err(J, Jfd);
      worst = std::max(worst, e);
      EXPECT_LT(e, 1e-7) << nm.name << " frame " << m.frames[f].name;
      // Body axes: the same twist rotated into the frame
      Matrix6X Jw_from_b(6, m.nv);
      Jw_from_b.topRows<3>() = T.C * Jb.topRows<3>();
      Jw_from_b.bottomRows<3>() = T.C * Jb.bottomRows<3>();
      EXPECT_LT(rel_err(Jw_from_b, J), 1e-13) << nm.name;
    }
  }
  RecordProperty("worst_rel_err", std::to_string(worst));
}

TEST(FrameJacobian, TimesUEqualsFrameTwist) {
  std::mt19937_64 rng(2);
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    const test::State x = test::random_state(m, rng);
    compute_joint_jacobians(m, d, x.q);
    forward_kinematics(m, d, x.q, x.u);
    d.stage |= kStageJacobians;  // the same q: J is still valid
    Matrix6X J(6, m.nv);
    for (int f : some_frames(m))
      for (ReferenceFrame rf : {ReferenceFrame::World, ReferenceFrame::Body}) {
        frame_jacobian(m, d, f, rf, J);
        EXPECT_LT(rel_err(J * x.u, frame_velocity(m, d, f, rf)), 1e-13) << nm.name;
      }
  }
}

TEST(FrameJacobianTimeVariation, MatchesFiniteDifferencesAlongTheMotion) {
  std::mt19937_64 rng(3);
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m), dp(m), dm(m);
    const test::State x = test::random_state(m, rng);
    compute_joint_jacobian_rates(m, d, x.q, x.u);
    const double h = 1e-6;
    // q(t) = q ⊕ u t keeps u constant (free-flyer: I_v and B_ω constant), so d/dt J = J̇.
    compute_joint_jacobians(m, dp, integrate(m, x.q, x.u, h));
    compute_joint_jacobians(m, dm, integrate(m, x.q, x.u, -h));
    Matrix6X dJ(6, m.nv), Jp(6, m.nv), Jm(6, m.nv);
    for (int f : some_frames(m))
      for (ReferenceFrame rf : {ReferenceFrame::World, ReferenceFrame::Body}) {
        frame_jacobian_rate(m, d, f, rf, dJ);
        frame_jacobian(m, dp, f, rf, Jp);
        frame_jacobian(m, dm, f, rf, Jm);
        EXPECT_LT(rel_err(dJ, (Jp - Jm) / (2 * h)), 1e-7) << nm.name << " " << m.frames[f].name;
        EXPECT_LT(rel_err(dJ * x.u, frame_jacobian_rate_times_u(m, d, f, rf)), 1e-12) << nm.name;
      }
  }
}

TEST(FrameAcceleration, EqualsJduPlusJdotU) {
  std::mt19937_64 rng(4);
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m), dk(m);
    const test::State x = test::random_state(m, rng);
    compute_joint_jacobian_rates(m, dk, x.q, x.u);
    forward_kinematics(m, d, x.q, x.u, x.du);
    Matrix6X J(6, m.nv), dJ(6, m.nv);
    for (int f : some_frames(m)) {
      frame_jacobian(m, dk, f, ReferenceFrame::World, J);
      frame_jacobian_rate(m, dk, f, ReferenceFrame::World, dJ);
      EXPECT_LT(rel_err(frame_acceleration(m, d, f, ReferenceFrame::World), J * x.du + dJ * x.u),
                1e-12)
          << nm.name << " " << m.frames[f].name;
    }
  }
}

TEST(PointKinematics, PointVelocityAndAccelerationMatchFiniteDifferences) {
  std::mt19937_64 rng(5);
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m), dp(m), dm(m);
    const test::State x = test::random_state(m, rng);
    const int body = m.nbodies - 1;
    const Vector3 r(0.1, -0.2, 0.3);
    forward_kinematics(m, d, x.q, x.u, x.du);
    const double h = 1e-5;
    // q(±h) = q ⊕ (±h u + ½h² u̇), u(±h) = u ± h u̇ (second order along the path)
    const Eigen::VectorXd qp = integrate(m, x.q, h * x.u + 0.5 * h * h * x.du);
    const Eigen::VectorXd qm = integrate(m, x.q, -h * x.u + 0.5 * h * h * x.du);
    forward_kinematics(m, dp, qp, x.u + h * x.du);
    forward_kinematics(m, dm, qm, x.u - h * x.du);
    const Vector3 v_fd = (point_position(m, dp, body, r) - point_position(m, dm, body, r)) /
                         (2 * h);
    EXPECT_LT(rel_err(point_velocity(m, d, body, r), v_fd), 1e-8) << nm.name;
    const Vector3 a_fd = (point_velocity(m, dp, body, r) - point_velocity(m, dm, body, r)) /
                         (2 * h);
    EXPECT_LT(rel_err(point_acceleration(m, d, body, r), a_fd), 1e-6) << nm.name;
  }
}

TEST(Kinematics, DoesNotAllocate) {
  std::mt19937_64 rng(6);
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    const test::State x = test::random_state(m, rng);
    Matrix6X J(6, m.nv);
    const int f = static_cast<int>(m.frames.size()) - 1;
    compute_joint_jacobians(m, d, x.q);
    const test::NoAllocGuard guard;
    forward_kinematics(m, d, x.q);
    forward_kinematics(m, d, x.q, x.u);
    forward_kinematics(m, d, x.q, x.u, x.du);
    compute_joint_jacobians(m, d, x.q);
    update_frame_placements(m, d);
    frame_jacobian(m, d, f, ReferenceFrame::World, J);
    compute_joint_jacobian_rates(m, d, x.q, x.u);
    frame_jacobian_rate(m, d, f, ReferenceFrame::Body, J);
  }
}

TEST(Kinematics, CallsInTheWrongOrderThrowStateError) {
  const Model& m = test::shared_models()[1].model;
  Data d(m);
  Matrix6X J(6, m.nv);
  EXPECT_THROW(frame_jacobian(m, d, 1, ReferenceFrame::World, J), StateError);
  forward_kinematics(m, d, neutral(m));
  EXPECT_THROW(frame_velocity(m, d, 1, ReferenceFrame::World), StateError);
  EXPECT_THROW(frame_jacobian(m, d, 1, ReferenceFrame::World, J), StateError);
}

TEST(Kinematics, BadInputsThrowTypedErrors) {
  const Model& m = test::shared_models()[3].model;  // solo12, free-flyer
  Data d(m);
  Eigen::VectorXd q = neutral(m);
  EXPECT_THROW(forward_kinematics(m, d, q.head(m.nq - 1)), SizeError);
  q[0] = std::nan("");
  EXPECT_THROW(forward_kinematics(m, d, q), DomainError);
  q = neutral(m);
  q[3] = 2.0;  // quaternion far from unit
  EXPECT_THROW(forward_kinematics(m, d, q), DomainError);
  q = neutral(m);
  q[3] = 1.0 + 1e-9;  // within tolerance: accepted, normalized internally
  EXPECT_NO_THROW(forward_kinematics(m, d, q));
  EXPECT_LT((d.T_IB[1].C.transpose() * d.T_IB[1].C - Matrix3::Identity()).norm(), 1e-15);
}

}  // namespace
}  // namespace rodyn

namespace rodyn {
namespace {

TEST(RelativeTwist, MatchesFiniteDifferencesOfTheRelativePose) {
  // A_w_AB = [d/dt (C_IAᵀ (r_B − r_A)); C_IAᵀ(ω_B − ω_A)]: linear part by central differences
  // of the relative position in A, angular part from C_AB(t) = C_IAᵀ C_IB.
  std::mt19937_64 rng(8);
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m), dp(m), dm(m);
    const test::State x = test::random_state(m, rng);
    const int A = 1, B = static_cast<int>(m.frames.size()) - 1;
    forward_kinematics(m, d, x.q, x.u);
    const double h = 1e-6;
    forward_kinematics(m, dp, integrate(m, x.q, x.u, h));
    forward_kinematics(m, dm, integrate(m, x.q, x.u, -h));
    auto rel = [&](const Data& dd) {
      const Transform TA = frame_placement(m, dd, A), TB = frame_placement(m, dd, B);
      return Transform(TA.C.transpose() * TB.C, TA.C.transpose() * (TB.r - TA.r));
    };
    const Transform Tp = rel(dp), Tm = rel(dm);
    Vector6 fd;
    fd.head<3>() = (Tp.r - Tm.r) / (2 * h);
    // A_ω_AB from Ċ_AB C_ABᵀ (in A axes)
    fd.tail<3>() = small_rotation(Tm.C, Tp.C) / (4 * h);
    EXPECT_LT(rel_err(relative_twist(m, d, A, B), fd), 1e-7) << nm.name;
  }
}

}  // namespace
}  // namespace rodyn
