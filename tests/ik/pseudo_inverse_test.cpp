#include "rodyn/ik/pseudo_inverse.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <random>

#include "rodyn/core/error.hpp"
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

// m×n of rank r (product of random m×r and r×n factors)
Eigen::MatrixXd random_rank(int m, int n, int r, std::mt19937_64& rng) {
  return random_matrix(m, r, rng) * random_matrix(r, n, rng);
}

Eigen::MatrixXd random_spd(int n, std::mt19937_64& rng) {
  const Eigen::MatrixXd A = random_matrix(n, n, rng);
  return A * A.transpose() + 0.5 * Eigen::MatrixXd::Identity(n, n);
}

TEST(PseudoInverse, SatisfiesThePenroseConditionsAndReportsRank) {
  std::mt19937_64 rng(11);
  double worst = 0.0;
  for (int m = 1; m <= 7; ++m)
    for (int n = 1; n <= 7; ++n)
      for (int r = 1; r <= std::min(m, n); ++r) {
        const Eigen::MatrixXd J = random_rank(m, n, r, rng);
        PinvInfo info;
        const Eigen::MatrixXd X = pseudo_inverse(J, kPinvRankTolerance, &info);
        EXPECT_EQ(info.rank, r) << m << "x" << n;
        worst =
            std::max({worst, rel_err(J * X * J, J), rel_err(X * J * X, X),
                      rel_err((J * X).transpose(), J * X), rel_err((X * J).transpose(), X * J)});
      }
  EXPECT_LT(worst, 1e-9);
}

TEST(PseudoInverse, EqualsTheFullRankClosedForms) {
  std::mt19937_64 rng(12);
  const Eigen::MatrixXd Jw = random_matrix(3, 7, rng);  // wide: Jᵀ(JJᵀ)⁻¹
  EXPECT_LT(rel_err(pseudo_inverse(Jw), Jw.transpose() * (Jw * Jw.transpose()).inverse()), 1e-12);
  const Eigen::MatrixXd Jt = random_matrix(7, 3, rng);  // tall: (JᵀJ)⁻¹Jᵀ
  EXPECT_LT(rel_err(pseudo_inverse(Jt), (Jt.transpose() * Jt).inverse() * Jt.transpose()), 1e-12);
}

TEST(PseudoInverse, OfZeroAndEmptyMatricesIsZeroWithRankZero) {
  PinvInfo info;
  EXPECT_TRUE(pseudo_inverse(Eigen::MatrixXd::Zero(3, 4), kPinvRankTolerance, &info).isZero(0.0));
  EXPECT_EQ(info.rank, 0);
  EXPECT_EQ(pseudo_inverse(Eigen::MatrixXd(0, 4)).rows(), 4);
}

TEST(PseudoInverse, RejectsNonFiniteInput) {
  Eigen::MatrixXd J = Eigen::MatrixXd::Identity(2, 2);
  J(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(pseudo_inverse(J), DomainError);
  EXPECT_THROW(pseudo_inverse(Eigen::MatrixXd::Identity(2, 2), -1.0), DomainError);
}

TEST(DampedPseudoInverse, EqualsJtTimesInverseOfJJtPlusLambdaSquared) {
  std::mt19937_64 rng(13);
  for (int r : {1, 2, 3}) {
    const Eigen::MatrixXd J = random_rank(3, 6, r, rng);
    const double lambda = 0.3;
    const Eigen::MatrixXd ref =
        J.transpose() *
        (J * J.transpose() + lambda * lambda * Eigen::MatrixXd::Identity(3, 3)).inverse();
    PinvInfo info;
    EXPECT_LT(rel_err(damped_pseudo_inverse(J, Damping::fixed(lambda), kPinvRankTolerance, &info),
                      ref),
              1e-12);
    EXPECT_DOUBLE_EQ(info.lambda, lambda);
  }
}

TEST(DampedPseudoInverse, MinimizesResidualPlusDampedNorm) {
  // Normal equations of min ‖w − J u‖² + λ²‖u‖²: (JᵀJ + λ² I) u = Jᵀ w
  std::mt19937_64 rng(14);
  const Eigen::MatrixXd J = random_matrix(6, 4, rng);
  const Eigen::VectorXd w = random_matrix(6, 1, rng);
  const double lambda = 0.2;
  const Eigen::VectorXd u = damped_pseudo_inverse(J, Damping::fixed(lambda)) * w;
  const Eigen::VectorXd ref =
      (J.transpose() * J + lambda * lambda * Eigen::MatrixXd::Identity(4, 4))
          .ldlt()
          .solve(J.transpose() * w);
  EXPECT_LT(rel_err(u, ref), 1e-12);
}

TEST(DampedPseudoInverse, AdaptiveDampingIsZeroOutsideAndGrowsInsideTheSingularRegion) {
  const Damping d = Damping::adaptive(0.1, 0.05);
  EXPECT_EQ(damping_lambda(d, 0.2), 0.0);
  EXPECT_EQ(damping_lambda(d, 0.05), 0.0);
  EXPECT_NEAR(damping_lambda(d, 0.03), 0.1 * std::sqrt(1.0 - 0.36), 1e-15);
  EXPECT_NEAR(damping_lambda(d, 0.0), 0.1, 1e-15);
  // far from singular: identical to the Moore–Penrose inverse
  const Eigen::Matrix2d J = Eigen::Vector2d(1.0, 0.5).asDiagonal();
  EXPECT_LT(rel_err(damped_pseudo_inverse(J, d), pseudo_inverse(J)), 1e-15);
}

TEST(DampedPseudoInverse, NormIsBoundedByOneOverTwoLambda) {
  for (double s : {1.0, 1e-1, 1e-2, 1e-4, 1e-8}) {
    const Eigen::Matrix2d J = Eigen::Vector2d(1.0, s).asDiagonal();
    const double lambda = 0.05;
    const Eigen::MatrixXd X = damped_pseudo_inverse(J, Damping::fixed(lambda));
    EXPECT_LE(X.norm(), std::sqrt(2.0) / (2 * lambda) + 1e-12);  // Frobenius ≤ √2 · spectral bound
  }
}

// KKT system of min ½ uᵀWu s.t. J u = w (full row rank):  [W Jᵀ; J 0][u; μ] = [0; w]
Eigen::VectorXd kkt_min_weighted_norm(const Eigen::MatrixXd& J, const Eigen::MatrixXd& W,
                                      const Eigen::VectorXd& w) {
  const int m = J.rows(), n = J.cols();
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m, n + m);
  K.topLeftCorner(n, n) = W;
  K.topRightCorner(n, m) = J.transpose();
  K.bottomLeftCorner(m, n) = J;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + m);
  rhs.tail(m) = w;
  return K.fullPivLu().solve(rhs).head(n);
}

TEST(WeightedPseudoInverse, MinimizesTheWeightedJointNormLikeTheKktSolve) {
  std::mt19937_64 rng(15);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::MatrixXd J = random_matrix(3, 7, rng);
    const Eigen::MatrixXd W = random_spd(7, rng);
    const Eigen::VectorXd w = random_matrix(3, 1, rng);
    const Eigen::MatrixXd X = weighted_pseudo_inverse(J, W);
    EXPECT_LT(rel_err(X * w, kkt_min_weighted_norm(J, W, w)), 1e-10);
    const Eigen::MatrixXd Winv = W.inverse();
    EXPECT_LT(rel_err(X, Winv * J.transpose() * (J * Winv * J.transpose()).inverse()), 1e-10);
  }
}

TEST(WeightedPseudoInverse, RejectsANonPositiveDefiniteOrMisSizedWeight) {
  const Eigen::MatrixXd J = Eigen::MatrixXd::Identity(2, 3);
  EXPECT_THROW(weighted_pseudo_inverse(J, -Eigen::MatrixXd::Identity(3, 3)), DomainError);
  EXPECT_THROW(weighted_pseudo_inverse(J, Eigen::MatrixXd::Identity(2, 2)), SizeError);
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(3, 3);
  A(0, 1) = 0.5;
  EXPECT_THROW(weighted_pseudo_inverse(J, A), DomainError);
}

TEST(TaskWeightedPseudoInverse, MinimizesTheWeightedResidualLikeTheNormalEquations) {
  std::mt19937_64 rng(16);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::MatrixXd J = random_matrix(7, 3, rng);  // over-determined, full column rank
    const Eigen::MatrixXd W = random_spd(7, rng);
    const Eigen::VectorXd w = random_matrix(7, 1, rng);
    const Eigen::MatrixXd X = task_weighted_pseudo_inverse(J, W);
    const Eigen::MatrixXd ref = (J.transpose() * W * J).inverse() * J.transpose() * W;
    EXPECT_LT(rel_err(X, ref), 1e-10);
    // optimality: the weighted residual is orthogonal to range(J): Jᵀ W (w − J u) = 0
    const Eigen::VectorXd u = X * w;
    EXPECT_LT((J.transpose() * W * (w - J * u)).norm(), 1e-12 * std::max(1.0, w.norm()));
  }
}

TEST(NullSpaceProjector, IsASymmetricIdempotentProjectorOntoKerJ) {
  std::mt19937_64 rng(17);
  for (int r = 1; r <= 4; ++r) {
    const Eigen::MatrixXd J = random_rank(4, 7, r, rng);
    PinvInfo info;
    const Eigen::MatrixXd N = null_space_projector(J, kPinvRankTolerance, &info);
    EXPECT_LT((J * N).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT(rel_err(N * N, N), 1e-12);
    EXPECT_LT(rel_err(N.transpose(), N), 1e-12);
    EXPECT_NEAR(N.trace(), 7 - r, 1e-10);  // dim ker J
    EXPECT_EQ(info.rank, r);
  }
}

}  // namespace
}  // namespace rodyn
