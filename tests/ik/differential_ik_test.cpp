#include "rodyn/ik/differential_ik.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>

#include "rodyn/core/error.hpp"
#include "rodyn/kinematics/jacobian.hpp"
#include "rodyn/model/builder.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::rel_err;

Eigen::MatrixXd random_matrix(int m, int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd A(m, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < m; ++i) A(i, j) = u(rng);
  return A;
}

TaskEquation task(const Eigen::MatrixXd& J, const Eigen::VectorXd& w) { return {J, w, {}}; }

PrioritizedOptions exact() {
  PrioritizedOptions o;
  o.lower_damping = Damping::fixed(0.0);
  return o;
}

TEST(RedundancyResolution, MeetsTheTaskForEveryNullSpaceVelocity) {
  std::mt19937_64 rng(21);
  const Eigen::MatrixXd J = random_matrix(3, 7, rng);
  const Eigen::VectorXd w = random_matrix(3, 1, rng);
  for (int k = 0; k < 10; ++k) {
    const Eigen::VectorXd u0 = 5.0 * random_matrix(7, 1, rng);
    const Eigen::VectorXd u = redundancy_resolution(J, w, u0);
    EXPECT_LT((J * u - w).norm(), 1e-12);
    // the null-space part is the orthogonal projection of u₀ onto ker J
    const Eigen::VectorXd u_min = redundancy_resolution(J, w, Eigen::VectorXd());
    EXPECT_LT(std::abs((u - u_min).dot(u_min)), 1e-12);
  }
}

TEST(PrioritizedIk, TwoTasksEqualTheLectureClosedForm) {
  // u = J₁⁺w₁ + N₁(J₂N₁)⁺(w₂ − J₂J₁⁺w₁)
  std::mt19937_64 rng(22);
  for (int trial = 0; trial < 20; ++trial) {
    const int m1 = 1 + trial % 4, m2 = 1 + (trial / 4) % 5;
    const Eigen::MatrixXd J1 = random_matrix(m1, 7, rng), J2 = random_matrix(m2, 7, rng);
    const Eigen::VectorXd w1 = random_matrix(m1, 1, rng), w2 = random_matrix(m2, 1, rng);
    const Eigen::MatrixXd J1p = pseudo_inverse(J1);
    const Eigen::MatrixXd N1 = Eigen::MatrixXd::Identity(7, 7) - J1p * J1;
    const Eigen::VectorXd ref = J1p * w1 + N1 * pseudo_inverse(J2 * N1) * (w2 - J2 * J1p * w1);
    const Eigen::VectorXd u = prioritized_differential_ik({task(J1, w1), task(J2, w2)}, 7, exact());
    EXPECT_LT(rel_err(u, ref), 1e-10) << m1 << " " << m2;
  }
}

TEST(PrioritizedIk, HigherPriorityTasksAreMetExactlyWhateverTheLowerOnesAsk) {
  std::mt19937_64 rng(23);
  for (int trial = 0; trial < 20; ++trial) {
    // three tasks of 3 + 2 + 6 rows on 7 joints: the third conflicts with the first two
    const Eigen::MatrixXd J1 = random_matrix(3, 7, rng), J2 = random_matrix(2, 7, rng),
                          J3 = random_matrix(6, 7, rng);
    const Eigen::VectorXd w1 = random_matrix(3, 1, rng), w2 = random_matrix(2, 1, rng),
                          w3 = 100.0 * random_matrix(6, 1, rng);
    for (const PrioritizedOptions& o : {exact(), PrioritizedOptions{}}) {
      std::vector<PinvInfo> info;
      const Eigen::VectorXd u =
          prioritized_differential_ik({task(J1, w1), task(J2, w2), task(J3, w3)}, 7, o, &info);
      EXPECT_LT((J1 * u - w1).norm(), 1e-10);
      EXPECT_LT((J2 * u - w2).norm(), 1e-10 * std::max(1.0, w2.norm()) + 1e-9);
      ASSERT_EQ(info.size(), 3u);
      EXPECT_EQ(info[0].rank, 3);
      EXPECT_EQ(info[2].rank, 2);  // only 7 − 5 directions left for task 3
    }
  }
}

TEST(PrioritizedIk, LowerPriorityTaskIsMetWhenCompatible) {
  std::mt19937_64 rng(24);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::MatrixXd J1 = random_matrix(3, 7, rng), J2 = random_matrix(2, 7, rng),
                          J3 = random_matrix(2, 7, rng);
    const Eigen::VectorXd w1 = random_matrix(3, 1, rng), w2 = random_matrix(2, 1, rng),
                          w3 = random_matrix(2, 1, rng);
    const std::vector<TaskEquation> tasks{task(J1, w1), task(J2, w2), task(J3, w3)};
    const Eigen::VectorXd u = prioritized_differential_ik(tasks, 7, exact());
    EXPECT_LT((J3 * u - w3).norm(), 1e-10);
    // compatible tasks: the recursion gives the min-norm solution of the stacked system
    EXPECT_LT(rel_err(u, stacked_differential_ik(tasks, 7)), 1e-10);
  }
}

TEST(PrioritizedIk, InfeasibleLowerTaskIsSolvedInTheLeastSquaresSenseInTheNullSpace) {
  std::mt19937_64 rng(25);
  const Eigen::MatrixXd J1 = random_matrix(4, 6, rng), J2 = random_matrix(4, 6, rng);
  const Eigen::VectorXd w1 = random_matrix(4, 1, rng), w2 = random_matrix(4, 1, rng);
  const Eigen::VectorXd u = prioritized_differential_ik({task(J1, w1), task(J2, w2)}, 6, exact());
  // optimality among J₁u = w₁: the task-2 residual is orthogonal to J₂ N₁
  const Eigen::MatrixXd N1 = null_space_projector(J1);
  EXPECT_LT(((J2 * N1).transpose() * (w2 - J2 * u)).norm(), 1e-10);
  EXPECT_LT((J1 * u - w1).norm(), 1e-10);
}

TEST(StackedIk, WeightedStackMinimizesTheWeightedResidual) {
  std::mt19937_64 rng(26);
  const Eigen::MatrixXd J1 = random_matrix(3, 4, rng), J2 = random_matrix(3, 4, rng);
  const Eigen::VectorXd w1 = random_matrix(3, 1, rng), w2 = random_matrix(3, 1, rng);
  const Eigen::VectorXd wt1 = Eigen::Vector3d(1.0, 2.0, 3.0), wt2 = Eigen::Vector3d(10.0, 0.5, 4.0);
  const Eigen::VectorXd u = stacked_differential_ik({{J1, w1, wt1}, {J2, w2, wt2}}, 4);
  Eigen::MatrixXd J(6, 4);
  J << J1, J2;
  Eigen::VectorXd w(6), wt(6);
  w << w1, w2;
  wt << wt1, wt2;
  const Eigen::MatrixXd W = wt.asDiagonal();
  // normal equations JᵀWJ u = JᵀW w
  EXPECT_LT(rel_err(u, (J.transpose() * W * J).inverse() * J.transpose() * W * w), 1e-10);
  // a heavier weight pulls the solution towards that task
  const Eigen::VectorXd u_heavy = stacked_differential_ik({{J1, w1, 1e6 * wt1}, {J2, w2, wt2}}, 4);
  EXPECT_LT((J1 * u_heavy - w1).norm(), (J1 * u - w1).norm());
}

TEST(StackedIk, RejectsMismatchedSizesAndNonPositiveWeights) {
  const Eigen::MatrixXd J = Eigen::MatrixXd::Identity(2, 3);
  EXPECT_THROW(stacked_differential_ik({{J, Eigen::VectorXd::Zero(3), {}}}, 3), SizeError);
  EXPECT_THROW(stacked_differential_ik({{J, Eigen::VectorXd::Zero(2), {}}}, 4), SizeError);
  EXPECT_THROW(stacked_differential_ik({{J, Eigen::VectorXd::Zero(2), Eigen::Vector2d(1, 0)}}, 3),
               DomainError);
  EXPECT_THROW(prioritized_differential_ik({{J, Eigen::VectorXd::Zero(3), {}}}, 3), SizeError);
}

// Planar 2R, l1 = 1, l2 = 0.8, joints about z; frame "ee" at the tip.
Model planar_2r() {
  ModelBuilder b("planar_2r");
  const SpatialInertia I =
      SpatialInertia::from_com(1.0, Vector3::Zero(), Matrix3::Identity() * 0.01);
  const int b1 = b.add_joint(0, JointType::Revolute, "j1", Transform(), Vector3::UnitZ(), "l1", I);
  const int b2 = b.add_joint(b1, JointType::Revolute, "j2",
                             Transform(Matrix3::Identity(), Vector3(1.0, 0, 0)), Vector3::UnitZ(),
                             "l2", I);
  b.add_frame("ee", b2, Transform(Matrix3::Identity(), Vector3(0.8, 0, 0)));
  return b.build();
}

TEST(DampedLeastSquares, VelocitiesStayBoundedThroughTheSingularityWhilePseudoInverseBlowsUp) {
  const Model m = planar_2r();
  Data d(m);
  const Eigen::Vector2d w(0.1, 0.0);  // radial velocity at q1 = 0: the lost direction at q2 = 0
  const double lambda = 0.05;
  double pinv_max = 0.0, dls_max = 0.0;
  for (double q2 : {0.5, 0.1, 1e-2, 1e-3, 1e-4, 1e-5}) {
    const Eigen::MatrixXd J =
        compute_frame_jacobian(m, d, Eigen::Vector2d(0.0, q2), m.frame_id("ee")).topRows<2>();
    // analytic 2R Jacobian at q1 = 0 (independent check of the model Jacobian)
    Eigen::Matrix2d J_ref;
    J_ref << -0.8 * std::sin(q2), -0.8 * std::sin(q2), 1.0 + 0.8 * std::cos(q2), 0.8 * std::cos(q2);
    ASSERT_LT(rel_err(J, J_ref), 1e-12);
    pinv_max = std::max(pinv_max, (pseudo_inverse(J) * w).norm());
    const double dls = (damped_pseudo_inverse(J, Damping::fixed(lambda)) * w).norm();
    dls_max = std::max(dls_max, dls);
    EXPECT_LE(dls, w.norm() / (2 * lambda) + 1e-12);
    const double adaptive = (damped_pseudo_inverse(J, Damping::adaptive(lambda, 0.1)) * w).norm();
    EXPECT_LE(adaptive, w.norm() / (2 * lambda) * 1.0001 + 1.0);  // bounded as well
  }
  EXPECT_GT(pinv_max, 1e3);  // ~ ‖w‖ / σ_min → ∞ as q2 → 0
  EXPECT_LT(dls_max, 1.0 + w.norm() / (2 * lambda));
}

}  // namespace
}  // namespace rodyn
