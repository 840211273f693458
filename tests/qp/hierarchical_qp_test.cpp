#include "rodyn/qp/hierarchical_qp.hpp"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "rodyn/core/error.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::rel_err;
using test::record;
using test::gaussian;
constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::MatrixXd pinv(const Eigen::MatrixXd& M) {
  return M.completeOrthogonalDecomposition().pseudoInverse();
}

HqpLevel equality_level(const Eigen::MatrixXd& A, const Eigen::VectorXd& b) {
  HqpLevel L;
  L.A = A;
  L.b = b;
  return L;
}

// A hard inequality that is never active forces the QP path (no fast path).
HqpLevel inactive_hard_box(int n) {
  HqpLevel hard;
  hard.C = Eigen::MatrixXd::Identity(n, n);
  hard.l = Eigen::VectorXd::Constant(n, -1e3);
  hard.u = Eigen::VectorXd::Constant(n, 1e3);
  return hard;
}

HqpResult solve(int n, const HqpLevel& hard, const std::vector<HqpLevel>& levels) {
  HierarchicalQp hqp;
  hqp.setup(n, hard, levels);
  return hqp.solve();
}

TEST(HierarchicalQp, EqualityOnlyTwoLevelsMatchClosedFormNullSpaceSolution) {
  // x = A₁⁺b₁ + (A₂N₁)⁺(b₂ − A₂A₁⁺b₁),  N₁ = I − A₁⁺A₁
  std::mt19937_64 rng(1);
  double worst_fast = 0.0, worst_qp = 0.0;
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 6 + trial % 20;
    const int m1 = 1 + trial % (n / 2), m2 = 1 + (3 * trial) % n;
    const Eigen::MatrixXd A1 = gaussian(rng, m1, n), A2 = gaussian(rng, m2, n);
    const Eigen::VectorXd b1 = gaussian(rng, m1, 1), b2 = gaussian(rng, m2, 1);
    const Eigen::MatrixXd A1p = pinv(A1);
    const Eigen::MatrixXd N1 = Eigen::MatrixXd::Identity(n, n) - A1p * A1;
    const Eigen::VectorXd x1 = A1p * b1;
    const Eigen::VectorXd x_ref = x1 + pinv(A2 * N1) * (b2 - A2 * x1);
    const std::vector<HqpLevel> levels{equality_level(A1, b1), equality_level(A2, b2)};
    const HqpResult fast = solve(n, HqpLevel(), levels);
    ASSERT_EQ(fast.status, QpStatus::Optimal);
    EXPECT_EQ(fast.qp_solves, 0);
    worst_fast = std::max(worst_fast, rel_err(fast.x, x_ref));
    const HqpResult qp = solve(n, inactive_hard_box(n), levels);
    ASSERT_EQ(qp.status, QpStatus::Optimal) << qp.message;
    // the box does not bind: the pseudo-inverse step meets it and no QP is solved
    EXPECT_EQ(qp.qp_solves, 0);
    worst_qp = std::max(worst_qp, rel_err(qp.x, x_ref));
  }
  EXPECT_LE(worst_fast, 1e-10);
  EXPECT_LE(worst_qp, 1e-9);
  record("worst_rel_err_fast_path", worst_fast);
  record("worst_rel_err_qp_path", worst_qp);
}

TEST(HierarchicalQp, FeasibleFirstLevelIsMetExactly) {
  std::mt19937_64 rng(2);
  double worst = 0.0;
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 8 + trial % 15;
    const int m1 = 2 + trial % 4;
    // level 2 asks for a random x: conflicts with level 1
    const std::vector<HqpLevel> levels{
        equality_level(gaussian(rng, m1, n), gaussian(rng, m1, 1)),
        equality_level(Eigen::MatrixXd::Identity(n, n), 3.0 * gaussian(rng, n, 1))};
    const HqpResult r = solve(n, inactive_hard_box(n), levels);
    ASSERT_EQ(r.status, QpStatus::Optimal) << r.message;
    worst = std::max(worst, r.equality_residual(0));
  }
  EXPECT_LE(worst, 1e-10);
  record("worst_level1_residual", worst);
}

TEST(HierarchicalQp, ConflictingLowerLevelDoesNotDisturbHigherLevel) {
  std::mt19937_64 rng(3);
  double worst = 0.0;
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 6 + trial % 10;
    // level 1: rank-deficient and inconsistent (least-squares residual > 0), with a hard
    // inequality that is active
    Eigen::MatrixXd A1 = gaussian(rng, 4, n);
    A1.row(3) = A1.row(0);
    Eigen::VectorXd b1 = gaussian(rng, 4, 1);
    b1(3) = b1(0) + 1.0;
    HqpLevel hard;
    hard.C = gaussian(rng, 2, n);
    hard.l = Eigen::VectorXd::Constant(2, 0.3);
    hard.u = Eigen::VectorXd::Constant(2, kInf);
    const HqpResult alone = solve(n, hard, {equality_level(A1, b1)});
    ASSERT_EQ(alone.status, QpStatus::Optimal);
    // level 2 pulls every variable elsewhere
    const HqpResult both =
        solve(n, hard,
              {equality_level(A1, b1),
               equality_level(Eigen::MatrixXd::Identity(n, n), 5.0 * gaussian(rng, n, 1))});
    ASSERT_EQ(both.status, QpStatus::Optimal) << both.message;
    EXPECT_GT(both.equality_residual(1), 1e-3);  // level 2 is not met
    EXPECT_NEAR(both.equality_residual(0), alone.equality_residual(0), 1e-9);
    worst = std::max(worst, rel_err(A1 * both.x, A1 * alone.x));
    EXPECT_GE((hard.C * both.x).minCoeff(), 0.3 - 1e-9);
  }
  EXPECT_LE(worst, 1e-9);
  record("worst_rel_change_A1x", worst);
}

TEST(HierarchicalQp, CompatibleLowerLevelIsMet) {
  std::mt19937_64 rng(4);
  double worst = 0.0;
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 10 + trial % 10;
    const Eigen::VectorXd x_t = gaussian(rng, n, 1);
    const Eigen::MatrixXd A1 = gaussian(rng, 3, n), A2 = gaussian(rng, 4, n);
    HqpLevel l2 = equality_level(A2, A2 * x_t);
    l2.C = gaussian(rng, 2, n);  // inequality task satisfied at x_t
    l2.l = l2.C * x_t - Eigen::VectorXd::Constant(2, 0.1);
    l2.u = Eigen::VectorXd::Constant(2, kInf);
    const HqpResult r =
        solve(n, HqpLevel(),
              {equality_level(A1, A1 * x_t), l2,
               equality_level(Eigen::MatrixXd::Identity(n, n), Eigen::VectorXd::Zero(n))});
    ASSERT_EQ(r.status, QpStatus::Optimal) << r.message;
    worst = std::max({worst, r.equality_residual(0), r.equality_residual(1), r.slack_norm(1)});
  }
  EXPECT_LE(worst, 1e-10);
  record("worst_residual", worst);
}

TEST(HierarchicalQp, HighLevelInequalityIsRespectedByLowerLevels) {
  // level 1: x₀ ≤ 0.5 and x₀ + x₁ ≥ −1; level 2: x = (2, −3, 1, 4)
  const int n = 4;
  HqpLevel l1;
  l1.C.resize(2, n);
  l1.C << 1, 0, 0, 0,  //
      1, 1, 0, 0;
  l1.l = Eigen::Vector2d(-kInf, -1.0);
  l1.u = Eigen::Vector2d(0.5, kInf);
  const Eigen::Vector4d target(2, -3, 1, 4);
  const HqpLevel l2 = equality_level(Eigen::MatrixXd::Identity(n, n), target);
  const HqpResult r = solve(n, HqpLevel(), {l1, l2});
  ASSERT_EQ(r.status, QpStatus::Optimal) << r.message;
  EXPECT_NEAR(r.x(0), 0.5, 1e-10);
  EXPECT_NEAR(r.x(0) + r.x(1), -1.0, 1e-10);
  // the rest of level 2 is met: x₂, x₃ free; x₀, x₁ as close as the inequalities allow
  EXPECT_NEAR(r.x(2), 1.0, 1e-10);
  EXPECT_NEAR(r.x(3), 4.0, 1e-10);
  EXPECT_NEAR(r.x(1), -1.5, 1e-10);
  EXPECT_LE(r.slack_norm(0), 1e-10);
}

TEST(HierarchicalQp, InfeasibleInequalityTaskIsRelaxedBySlackAndKept) {
  // level 1: x₀ ≥ 1 and x₀ ≤ 0 cannot both hold: min ½(w₁² + w₂²) gives x₀ = 0.5;
  // level 2 (x₀ = 3) must not move it
  const int n = 3;
  HqpLevel l1;
  l1.C.resize(2, n);
  l1.C << 1, 0, 0,  //
      1, 0, 0;
  l1.l = Eigen::Vector2d(1.0, -kInf);
  l1.u = Eigen::Vector2d(kInf, 0.0);
  const HqpLevel l2 =
      equality_level(Eigen::RowVector3d(1, 0, 0), Eigen::VectorXd::Constant(1, 3.0));
  const HqpResult r = solve(n, HqpLevel(), {l1, l2});
  ASSERT_EQ(r.status, QpStatus::Optimal) << r.message;
  EXPECT_NEAR(r.x(0), 0.5, 1e-10);
  EXPECT_NEAR(r.w[0](0), -0.5, 1e-10);
  EXPECT_NEAR(r.w[0](1), 0.5, 1e-10);
  EXPECT_NEAR(r.equality_residual(1), 2.5, 1e-10);
}

TEST(HierarchicalQp, InfeasibleHardConstraintsReportLevelZero) {
  const int n = 2;
  HqpLevel hard;
  hard.A = Eigen::RowVector2d(1, 1);
  hard.b = Eigen::VectorXd::Constant(1, 3.0);
  hard.C = Eigen::MatrixXd::Identity(2, 2);
  hard.l = Eigen::Vector2d::Constant(-1.0);
  hard.u = Eigen::Vector2d::Constant(1.0);
  const HqpResult r =
      solve(n, hard, {equality_level(Eigen::MatrixXd::Identity(2, 2), Eigen::VectorXd::Zero(2))});
  EXPECT_EQ(r.status, QpStatus::Infeasible);
  EXPECT_EQ(r.failed_level, 0);
}

TEST(HierarchicalQp, HardConstraintsHoldExactlyBelowAllLevels) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 12;
    HqpLevel hard;
    hard.A = gaussian(rng, 3, n);
    hard.b = gaussian(rng, 3, 1);
    hard.C = Eigen::MatrixXd::Identity(n, n);
    hard.l = Eigen::VectorXd::Constant(n, -0.5);
    hard.u = Eigen::VectorXd::Constant(n, 0.5);
    const std::vector<HqpLevel> levels{
        equality_level(gaussian(rng, 4, n), 3.0 * gaussian(rng, 4, 1)),
        equality_level(Eigen::MatrixXd::Identity(n, n), gaussian(rng, n, 1))};
    const HqpResult r = solve(n, hard, levels);
    if (r.status == QpStatus::Infeasible) {
      EXPECT_EQ(r.failed_level, 0);
      continue;
    }
    ASSERT_EQ(r.status, QpStatus::Optimal) << r.message;
    EXPECT_LE((hard.A * r.x - hard.b).lpNorm<Eigen::Infinity>(), 1e-10);
    EXPECT_LE(r.x.lpNorm<Eigen::Infinity>(), 0.5 + 1e-10);
  }
}

TEST(HierarchicalQp, BadDimensionsThrowSizeErrorNamingLevelAndField) {
  const int n = 7;
  HqpLevel l;
  l.C = Eigen::MatrixXd::Zero(2, 6);
  l.l = Eigen::VectorXd::Zero(2);
  l.u = Eigen::VectorXd::Ones(2);
  HierarchicalQp hqp;
  try {
    hqp.setup(n, HqpLevel(),
              {equality_level(Eigen::MatrixXd::Identity(n, n), Eigen::VectorXd::Zero(n)), l});
    ADD_FAILURE() << "no SizeError";
  } catch (const SizeError& e) {
    EXPECT_NE(std::string(e.what()).find("level 2 C: expected 7 columns, got 6"), std::string::npos)
        << e.what();
  }
  l.C = Eigen::MatrixXd::Zero(2, n);
  l.l(0) = 2.0;  // l > u
  EXPECT_THROW(hqp.setup(n, HqpLevel(), {l}), DomainError);
  EXPECT_THROW(hqp.setup(n, equality_level(Eigen::MatrixXd::Zero(1, n), Eigen::VectorXd(2)), {}),
               SizeError);
}

}  // namespace
}  // namespace rodyn
