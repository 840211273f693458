#include "rodyn/kinematics/manipulability.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <random>

#include "rodyn/core/error.hpp"
#include "rodyn/kinematics/jacobian.hpp"
#include "rodyn/math/angle.hpp"
#include "rodyn/model/builder.hpp"
#include "rodyn/model/configuration.hpp"
#include "rodyn/model/urdf.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::sci;

using test::rel_err;

// Planar 2R in the x-y plane: joint 1 about z at the origin, joint 2 about z at (l1, 0, 0),
// end-effector frame "ee" at (l2, 0, 0) on link 2.
Model planar_2r(double l1, double l2) {
  ModelBuilder b("planar_2r");
  const SpatialInertia I =
      SpatialInertia::from_com(1.0, Vector3::Zero(), Matrix3::Identity() * 0.01);
  const int b1 = b.add_joint(0, JointType::Revolute, "j1", Transform(), Vector3::UnitZ(), "l1", I);
  const int b2 = b.add_joint(b1, JointType::Revolute, "j2",
                             Transform(Matrix3::Identity(), Vector3(l1, 0, 0)), Vector3::UnitZ(),
                             "l2", I);
  b.add_frame("ee", b2, Transform(Matrix3::Identity(), Vector3(l2, 0, 0)));
  return b.build();
}

// The x-y rows of the world-axes Jacobian of "ee".
Eigen::MatrixXd jacobian_xy(const Model& m, const Eigen::VectorXd& q) {
  Data d(m);
  compute_joint_jacobians(m, d, q);
  Matrix6X J(6, m.nv);
  frame_jacobian(m, d, m.frame_id("ee"), ReferenceFrame::World, J);
  return J.topRows<2>();
}

TEST(Manipulability, Planar2RMatchesClosedFormL1L2AbsSinQ2) {
  const double l1 = 1.0, l2 = 0.6;
  const Model m = planar_2r(l1, l2);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> U(-kPi, kPi);
  double worst = 0.0;
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector2d q(U(rng), U(rng));
    const ManipulabilityReport r = manipulability(jacobian_xy(m, q));
    const double w = l1 * l2 * std::abs(std::sin(q[1]));
    worst = std::max(worst, std::abs(r.manipulability - w));
    EXPECT_NEAR(r.manipulability, w, 1e-14);
    // w = √det(J Jᵀ) = |det J| for a square J
    const Eigen::MatrixXd J = jacobian_xy(m, q);
    EXPECT_NEAR(r.manipulability, std::sqrt((J * J.transpose()).determinant()), 1e-14);
    EXPECT_EQ(r.rank, 2);
    EXPECT_FALSE(r.singular);
    EXPECT_NEAR(r.condition_number, r.sigma_max / r.sigma_min, 1e-12 * r.condition_number);
    EXPECT_NEAR(r.inverse_condition * r.condition_number, 1.0, 1e-14);
  }
  RecordProperty("worst_abs_err", sci(worst));
}

TEST(Manipulability, Planar2RIsSingularAtStretchedElbowWithRankOne) {
  const Model m = planar_2r(1.0, 0.6);
  for (double q2 : {0.0, kPi}) {
    const ManipulabilityReport r = manipulability(jacobian_xy(m, Eigen::Vector2d(0.3, q2)));
    EXPECT_TRUE(r.singular) << q2;
    EXPECT_EQ(r.rank, 1) << q2;
    EXPECT_LT(r.sigma_min, 1e-15);
    EXPECT_LT(r.manipulability, 1e-15);
    EXPECT_TRUE(std::isinf(r.condition_number));
    EXPECT_EQ(r.inverse_condition, 0.0);
    EXPECT_TRUE(std::isinf(r.force_axis_lengths[1]));
    EXPECT_TRUE(r.force_axes.allFinite());
    // the singular direction is radial: the end effector cannot move along the arm
    const Vector3 radial(std::cos(0.3), std::sin(0.3), 0.0);
    EXPECT_NEAR(std::abs(r.U.col(1).dot(radial.head<2>())), 1.0, 1e-12);
  }
  // a user tolerance turns a near-singularity into a reported singularity
  const ManipulabilityReport near =
      manipulability(jacobian_xy(m, Eigen::Vector2d(0.0, 1e-4)), 1e-3);
  EXPECT_TRUE(near.singular);
  EXPECT_EQ(near.rank, 1);
}

TEST(Manipulability, EllipsoidAxesMatchAnExplicitEigenDecompositionOfJJt) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  double worst = 0.0;
  for (auto [rows, cols] : {std::pair<int, int>{2, 2}, {3, 7}, {6, 7}, {6, 9}, {3, 3}}) {
    Eigen::MatrixXd J(rows, cols);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j) J(i, j) = U(rng);
    const ManipulabilityReport r = manipulability(J);
    // oracle: J Jᵀ = W diag(λ) Wᵀ, λ ascending; semi-axes √λ_i W_i and W_i/√λ_i
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(J * J.transpose());
    for (int i = 0; i < rows; ++i) {
      const int e = rows - 1 - i;  // descending
      const double s = std::sqrt(es.eigenvalues()[e]);
      const Eigen::VectorXd w = es.eigenvectors().col(e);
      const double sign = w.dot(r.U.col(i)) >= 0 ? 1.0 : -1.0;
      const double ev = (r.velocity_axes.col(i) - sign * s * w).cwiseAbs().maxCoeff();
      const double ef = (r.force_axes.col(i) - sign * w / s).cwiseAbs().maxCoeff() * s;
      worst = std::max({worst, ev, ef, std::abs(r.sigma[i] - s)});
      EXPECT_LT(ev, 1e-12);
      EXPECT_LT(ef, 1e-12);
      EXPECT_NEAR(r.sigma[i], s, 1e-12);
      EXPECT_NEAR(r.velocity_axis_lengths[i] * r.force_axis_lengths[i], 1.0, 1e-12);
    }
    EXPECT_NEAR(r.manipulability, std::sqrt((J * J.transpose()).determinant()), 1e-12);
    // every J u with ‖u‖ = 1 lies in the velocity ellipsoid: ‖Σ⁻¹ Uᵀ J u‖ ≤ 1
    for (int k = 0; k < 20; ++k) {
      Eigen::VectorXd u(cols);
      for (int j = 0; j < cols; ++j) u[j] = U(rng);
      u.normalize();
      const Eigen::VectorXd y = r.sigma.cwiseInverse().asDiagonal() * (r.U.transpose() * (J * u));
      EXPECT_LE(y.norm(), 1.0 + 1e-12);
    }
  }
  RecordProperty("worst_abs_err", sci(worst));
}

TEST(Manipulability, MoreTaskRowsThanJointsIsSingularWithZeroManipulability) {
  const Model m = planar_2r(1.0, 0.6);
  Data d(m);
  compute_joint_jacobians(m, d, Eigen::Vector2d(0.2, 1.0));
  const ManipulabilityReport r = frame_manipulability(m, d, m.frame_id("ee"));
  EXPECT_EQ(r.m, 6);
  EXPECT_EQ(r.n, 2);
  EXPECT_EQ(r.rank, 2);     // J has rank 2 ...
  EXPECT_TRUE(r.singular);  // ... but cannot span the 6-D twist space
  EXPECT_EQ(r.sigma.size(), 6);
  EXPECT_EQ(r.manipulability, 0.0);
  EXPECT_TRUE(std::isinf(r.condition_number));
}

TEST(Manipulability, PandaValuesAreInvariantUnderBaseRotation) {
  const Model panda = load_urdf(test::shared_model_path("panda"));
  Model turned = panda;
  // rotate the whole arm about a skewed axis: T_parent_joint of the root joint ← T_rot · T
  const Vector3 n = Vector3(0.3, -0.5, 0.8).normalized();
  const Matrix3 R = Eigen::AngleAxisd(1.1, n).toRotationMatrix();
  ASSERT_EQ(turned.parent[1], 0);
  turned.T_parent_joint[1] = Transform(R, Vector3(0.4, -0.2, 0.1)) * turned.T_parent_joint[1];
  std::mt19937_64 rng(3);
  const int hand = panda.frame_id("panda_hand");
  double worst = 0.0;
  for (int k = 0; k < 10; ++k) {
    const Eigen::VectorXd q = random_configuration(panda, rng);
    Data d0(panda), d1(turned);
    compute_joint_jacobians(panda, d0, q);
    compute_joint_jacobians(turned, d1, q);
    for (JacobianRows rows :
         {JacobianRows::All, JacobianRows::Translational, JacobianRows::Rotational}) {
      const ManipulabilityReport a =
          frame_manipulability(panda, d0, hand, ReferenceFrame::World, rows);
      const ManipulabilityReport b =
          frame_manipulability(turned, d1, hand, ReferenceFrame::World, rows);
      worst = std::max({worst, rel_err(b.sigma, a.sigma),
                        std::abs(b.manipulability - a.manipulability)});
      EXPECT_LT(rel_err(b.sigma, a.sigma), 1e-12);
      EXPECT_NEAR(b.manipulability, a.manipulability, 1e-12);
      EXPECT_NEAR(b.condition_number, a.condition_number, 1e-10 * a.condition_number);
      EXPECT_EQ(b.rank, a.rank);
      // world-axis ellipsoid directions rotate with the base: U_turned = R U up to column signs
      for (int i = 0; i < a.rank; ++i)
        EXPECT_NEAR(std::abs(b.U.col(i).head<3>().dot(R * a.U.col(i).head<3>()) +
                             (a.m == 6 ? b.U.col(i).tail<3>().dot(R * a.U.col(i).tail<3>()) : 0.0)),
                    1.0, 1e-8);
      // and the body-axes analysis has the same singular values
      const ManipulabilityReport c =
          frame_manipulability(panda, d0, hand, ReferenceFrame::Body, rows);
      EXPECT_LT(rel_err(c.sigma, a.sigma), 1e-12);
    }
  }
  RecordProperty("worst_err", sci(worst));
}

TEST(Manipulability, RowSelectionPicksTheTranslationalOrRotationalBlock) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Eigen::MatrixXd J(6, 5);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 5; ++j) J(i, j) = U(rng);
  EXPECT_LT(rel_err(manipulability(J, JacobianRows::Translational).sigma,
                    manipulability(Eigen::MatrixXd(J.topRows(3))).sigma),
            1e-15);
  EXPECT_LT(rel_err(manipulability(J, JacobianRows::Rotational).sigma,
                    manipulability(Eigen::MatrixXd(J.bottomRows(3))).sigma),
            1e-15);
  EXPECT_THROW(manipulability(Eigen::MatrixXd(J.topRows(3)), JacobianRows::All), SizeError);
}

TEST(Manipulability, RejectsEmptyOrNonFiniteJacobians) {
  EXPECT_THROW(manipulability(Eigen::MatrixXd(0, 3)), SizeError);
  Eigen::MatrixXd J = Eigen::MatrixXd::Identity(3, 3);
  J(1, 2) = std::nan("");
  EXPECT_THROW(manipulability(J), DomainError);
  const Model m = planar_2r(1.0, 0.6);
  Data d(m);
  EXPECT_THROW(frame_manipulability(m, d, m.frame_id("ee")), StateError);
  compute_joint_jacobians(m, d, Eigen::Vector2d(0.1, 0.2));
  EXPECT_THROW(frame_manipulability(m, d, 999), NameError);
}

TEST(Manipulability, ZeroJacobianHasRankZero) {
  const ManipulabilityReport r = manipulability(Eigen::MatrixXd::Zero(3, 4));
  EXPECT_EQ(r.rank, 0);
  EXPECT_TRUE(r.singular);
  EXPECT_EQ(r.manipulability, 0.0);
  EXPECT_TRUE(r.force_axes.allFinite());
}

}  // namespace
}  // namespace rodyn
