#include "rodyn/qp/dense_qp.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "rodyn/core/error.hpp"
#include "support/no_alloc.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::rel_err;
using test::record;
using test::gaussian;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Random feasible strictly convex QP around a known feasible point x_f: rows of C are
// two-sided, lower-only, upper-only or equalities (l = u); g is large so that many bounds
// are active at the optimum.
QpProblem random_problem(std::mt19937_64& rng, int n, int m_e, int m_i, bool box) {
  std::uniform_real_distribution<double> U(0.05, 1.0);
  std::uniform_int_distribution<int> kind(0, 9);
  QpProblem p;
  const Eigen::MatrixXd M = gaussian(rng, n, n) / std::sqrt(static_cast<double>(n));
  p.H = M.transpose() * M + 0.1 * Eigen::MatrixXd::Identity(n, n);
  p.H = 0.5 * (p.H + p.H.transpose());
  p.g = 5.0 * gaussian(rng, n, 1);
  const Eigen::VectorXd x_f = gaussian(rng, n, 1);
  p.A = gaussian(rng, m_e, n);
  p.b = p.A * x_f;
  p.C = gaussian(rng, m_i, n);
  const Eigen::VectorXd c = p.C * x_f;
  p.l.resize(m_i);
  p.u.resize(m_i);
  for (int i = 0; i < m_i; ++i) {
    const int k = kind(rng);
    p.l(i) = k <= 5 || k == 9 ? c(i) - U(rng) : -kInf;
    p.u(i) = k <= 3 || (k >= 6 && k <= 8) ? c(i) + U(rng) : kInf;
    if (k == 9 && i % 3 == 0) p.l(i) = p.u(i) = c(i);  // equality written as inequality
  }
  if (box) {
    p.x_lower.resize(n);
    p.x_upper.resize(n);
    for (int j = 0; j < n; ++j) {
      p.x_lower(j) = j % 4 == 3 ? -kInf : x_f(j) - 2.0 * U(rng);
      p.x_upper(j) = j % 5 == 4 ? kInf : x_f(j) + 2.0 * U(rng);
    }
  }
  return p;
}

struct Kkt {
  double stationarity = 0.0;  // ‖Hx + g + Aᵀy + Cᵀz + z_box‖∞ / (1 + ‖g‖∞ + ‖Hx‖∞)
  double primal = 0.0;        // max equality error and bound violation
  double dual = 0.0;          // wrong-signed multiplier magnitude
  double complementarity = 0.0;  // max |z_i| · distance of C_i x to the bound z_i points at
};

void record_bound(double value, double lo, double hi, double zi, Kkt& k) {
  k.primal = std::max({k.primal, lo - value, value - hi});
  if (zi > 0.0) {
    if (hi == kInf) k.dual = std::max(k.dual, zi);
    else k.complementarity = std::max(k.complementarity, zi * std::abs(hi - value));
  } else if (zi < 0.0) {
    if (lo == -kInf) k.dual = std::max(k.dual, -zi);
    else k.complementarity = std::max(k.complementarity, -zi * std::abs(value - lo));
  }
}

Kkt kkt(const QpProblem& p, const QpResult& r) {
  Kkt k;
  const Eigen::VectorXd Hx = p.H * r.x;
  Eigen::VectorXd s = Hx + p.g;
  if (p.A.rows() > 0) s += p.A.transpose() * r.y;
  if (p.C.rows() > 0) s += p.C.transpose() * r.z;
  if (p.x_lower.size() > 0) s += r.z_box;
  k.stationarity = s.lpNorm<Eigen::Infinity>() /
                   (1.0 + p.g.lpNorm<Eigen::Infinity>() + Hx.lpNorm<Eigen::Infinity>());
  if (p.A.rows() > 0) k.primal = (p.A * r.x - p.b).lpNorm<Eigen::Infinity>();
  const Eigen::VectorXd Cx = p.C.rows() > 0 ? Eigen::VectorXd(p.C * r.x) : Eigen::VectorXd();
  for (Eigen::Index i = 0; i < p.C.rows(); ++i) record_bound(Cx(i), p.l(i), p.u(i), r.z(i), k);
  for (Eigen::Index j = 0; j < p.x_lower.size(); ++j)
    record_bound(r.x(j), p.x_lower(j), p.x_upper(j), r.z_box(j), k);
  return k;
}

struct Sizes {
  int n, m_e, m_i;
  bool box;
};

Sizes random_sizes(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> N(5, 40);
  const int n = N(rng);
  std::uniform_int_distribution<int> E(0, n / 3), I(n / 2, 2 * n), B(0, 2);
  return {n, E(rng), I(rng), B(rng) == 0};
}

TEST(DenseQp, RandomFeasibleProblemsSatisfyKktTo1e9) {
  std::mt19937_64 rng(2024);
  Kkt worst;
  int active_total = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Sizes s = random_sizes(rng);
    const QpProblem p = random_problem(rng, s.n, s.m_e, s.m_i, s.box);
    DenseQpSolver solver(p);
    const QpResult& r = solver.solve();
    ASSERT_EQ(r.status, QpStatus::Optimal) << "trial " << trial << ": " << r.message;
    const Kkt k = kkt(p, r);
    worst.stationarity = std::max(worst.stationarity, k.stationarity);
    worst.primal = std::max(worst.primal, k.primal);
    worst.dual = std::max(worst.dual, k.dual);
    worst.complementarity = std::max(worst.complementarity, k.complementarity);
    active_total += static_cast<int>((r.active_set.array() != 0).count());
    // reported residuals agree with the independent evaluation
    EXPECT_LE(r.primal_residual, 1e-9);
    EXPECT_LE(r.dual_residual, 1e-9 * (1.0 + p.g.lpNorm<Eigen::Infinity>()));
    // the active set and the multiplier signs agree
    for (Eigen::Index i = 0; i < r.z.size(); ++i) {
      if (r.active_set(i) == kInactive) {
        EXPECT_EQ(r.z(i), 0.0);
      } else if (r.active_set(i) == kUpperActive) {
        EXPECT_GE(r.z(i), 0.0);
      } else {
        EXPECT_LE(r.z(i), 0.0);
      }
    }
  }
  EXPECT_GT(active_total, 300);  // the problems do exercise the active set
  EXPECT_LE(worst.stationarity, 1e-9);
  EXPECT_LE(worst.primal, 1e-9);
  EXPECT_LE(worst.dual, 1e-9);
  EXPECT_LE(worst.complementarity, 1e-9);
  record("worst_stationarity", worst.stationarity);
  record("worst_primal", worst.primal);
  record("worst_dual", worst.dual);
  record("worst_complementarity", worst.complementarity);
}

TEST(DenseQp, InactiveConstraintsGiveUnconstrainedMinimumMinusHinvG) {
  std::mt19937_64 rng(7);
  double worst = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 5 + trial % 30;
    QpProblem p = random_problem(rng, n, 0, n, true);
    const Eigen::VectorXd x_star = -p.H.llt().solve(p.g);
    const Eigen::VectorXd c = p.C * x_star;
    p.l = c.array() - 1.0;
    p.u = c.array() + 1.0;
    p.x_lower = x_star.array() - 1.0;
    p.x_upper = x_star.array() + 1.0;
    const QpResult r = solve_qp(p);
    ASSERT_EQ(r.status, QpStatus::Optimal);
    EXPECT_EQ(r.iterations, 0);
    EXPECT_EQ((r.active_set.array() != 0).count(), 0);
    EXPECT_EQ(r.z.lpNorm<Eigen::Infinity>(), 0.0);
    worst = std::max(worst, rel_err(r.x, x_star));
  }
  EXPECT_LE(worst, 1e-12);
  record("worst_rel_err", worst);
}

TEST(DenseQp, EqualityOnlyProblemEqualsKktLinearSolve) {
  std::mt19937_64 rng(11);
  double worst_x = 0.0, worst_y = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 5 + trial % 36;
    const int m_e = 1 + trial % (n - 1);
    const QpProblem p = random_problem(rng, n, m_e, 0, false);
    // [H Aᵀ; A 0] [x; y] = [−g; b]
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m_e, n + m_e);
    K.topLeftCorner(n, n) = p.H;
    K.topRightCorner(n, m_e) = p.A.transpose();
    K.bottomLeftCorner(m_e, n) = p.A;
    Eigen::VectorXd rhs(n + m_e);
    rhs << -p.g, p.b;
    const Eigen::VectorXd sol = K.fullPivLu().solve(rhs);
    const QpResult r = solve_qp(p);
    ASSERT_EQ(r.status, QpStatus::Optimal);
    worst_x = std::max(worst_x, rel_err(r.x, sol.head(n)));
    worst_y = std::max(worst_y, rel_err(r.y, sol.tail(m_e)));
  }
  EXPECT_LE(worst_x, 1e-10);
  EXPECT_LE(worst_y, 1e-10);
  record("worst_rel_err_x", worst_x);
  record("worst_rel_err_y", worst_y);
}

QpProblem small_problem(int n) {
  QpProblem p;
  p.H = Eigen::MatrixXd::Identity(n, n);
  p.g = Eigen::VectorXd::Ones(n);
  return p;
}

TEST(DenseQp, ContradictoryInequalityRowsAreInfeasible) {
  QpProblem p = small_problem(3);
  p.C.resize(2, 3);
  p.C << 1, 1, 0,  //
      1, 1, 0;
  p.l = Eigen::Vector2d(2.0, -kInf);
  p.u = Eigen::Vector2d(kInf, 1.0);
  EXPECT_EQ(solve_qp(p).status, QpStatus::Infeasible);
}

TEST(DenseQp, InequalityContradictingBoxIsInfeasible) {
  QpProblem p = small_problem(3);
  p.C = Eigen::RowVector3d(1, 1, 1);
  p.l = Eigen::VectorXd::Constant(1, 4.0);
  p.u = Eigen::VectorXd::Constant(1, kInf);
  p.x_lower = Eigen::VectorXd::Constant(3, -1.0);
  p.x_upper = Eigen::VectorXd::Constant(3, 1.0);
  EXPECT_EQ(solve_qp(p).status, QpStatus::Infeasible);
  p.l(0) = 2.9;  // feasible again
  const QpResult r = solve_qp(p);
  EXPECT_EQ(r.status, QpStatus::Optimal);
  EXPECT_NEAR(r.x.sum(), 2.9, 1e-12);
}

TEST(DenseQp, EqualitiesInconsistentWithInequalitiesAreInfeasible) {
  QpProblem p = small_problem(4);
  p.A = Eigen::RowVector4d(1, 0, 0, 0);
  p.b = Eigen::VectorXd::Constant(1, 1.0);
  p.C = Eigen::RowVector4d(1, 0, 0, 0);
  p.l = Eigen::VectorXd::Constant(1, 2.0);
  p.u = Eigen::VectorXd::Constant(1, 3.0);
  EXPECT_EQ(solve_qp(p).status, QpStatus::Infeasible);
}

TEST(DenseQp, InconsistentDependentEqualitiesAreInfeasibleConsistentOnesAreSkipped) {
  QpProblem p = small_problem(3);
  p.A.resize(2, 3);
  p.A << 1, 1, 0,  //
      2, 2, 0;
  p.b = Eigen::Vector2d(1.0, 3.0);
  EXPECT_EQ(solve_qp(p).status, QpStatus::Infeasible);
  p.b(1) = 2.0;
  const QpResult r = solve_qp(p);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  EXPECT_NEAR(r.x(0) + r.x(1), 1.0, 1e-14);
  EXPECT_LE(kkt(p, r).stationarity, 1e-14);
}

TEST(DenseQp, RandomInfeasibleProblemsReportInfeasible) {
  std::mt19937_64 rng(99);
  for (int trial = 0; trial < 50; ++trial) {
    const Sizes s = random_sizes(rng);
    QpProblem p = random_problem(rng, s.n, s.m_e, s.m_i, s.box);
    // append c x ≥ t and c x ≤ t − 1 for a random c: empty intersection
    const Eigen::VectorXd c = gaussian(rng, s.n, 1);
    const int m = static_cast<int>(p.C.rows());
    p.C.conservativeResize(m + 2, s.n);
    p.C.row(m) = c.transpose();
    p.C.row(m + 1) = c.transpose();
    p.l.conservativeResize(m + 2);
    p.u.conservativeResize(m + 2);
    p.l(m) = 0.5;
    p.u(m) = kInf;
    p.l(m + 1) = -kInf;
    p.u(m + 1) = -0.5;
    EXPECT_EQ(solve_qp(p).status, QpStatus::Infeasible) << "trial " << trial;
  }
}

TEST(DenseQp, WarmStartFromOptimalActiveSetNeedsNoIteration) {
  std::mt19937_64 rng(5);
  int cold_total = 0, warm_total = 0;
  double worst = 0.0;
  for (int trial = 0; trial < 100; ++trial) {
    const Sizes s = random_sizes(rng);
    const QpProblem p = random_problem(rng, s.n, s.m_e, s.m_i, s.box);
    DenseQpSolver solver(p);
    const QpResult cold = solver.solve();
    ASSERT_EQ(cold.status, QpStatus::Optimal);
    const QpResult& warm = solver.solve(cold.active_set);
    ASSERT_EQ(warm.status, QpStatus::Optimal);
    EXPECT_LE(warm.iterations, 1);
    if (cold.iterations > 0) {
      EXPECT_LT(warm.iterations, cold.iterations);
    }
    cold_total += cold.iterations;
    warm_total += warm.iterations;
    worst = std::max(worst, rel_err(warm.x, cold.x));
    EXPECT_LE(kkt(p, warm).stationarity, 1e-9);
  }
  EXPECT_LE(worst, 1e-9);
  record("cold_iterations", cold_total);
  record("warm_iterations", warm_total);
}

TEST(DenseQp, WarmStartFromWrongActiveSetStillReachesOptimum) {
  std::mt19937_64 rng(6);
  std::uniform_int_distribution<int> side(-1, 1);
  for (int trial = 0; trial < 50; ++trial) {
    const Sizes s = random_sizes(rng);
    const QpProblem p = random_problem(rng, s.n, s.m_e, s.m_i, s.box);
    DenseQpSolver solver(p);
    const QpResult cold = solver.solve();
    ASSERT_EQ(cold.status, QpStatus::Optimal);
    Eigen::VectorXi guess(cold.active_set.size());
    for (Eigen::Index i = 0; i < guess.size(); ++i) guess(i) = side(rng);
    const QpResult& warm = solver.solve(guess);
    ASSERT_EQ(warm.status, QpStatus::Optimal) << "trial " << trial;
    EXPECT_LE(rel_err(warm.x, cold.x), 1e-9);
    const Kkt k = kkt(p, warm);
    EXPECT_LE(std::max({k.stationarity, k.primal, k.dual, k.complementarity}), 1e-9);
  }
}

TEST(DenseQp, SolveUpdateAndWarmSolveDoNotAllocate) {
  std::mt19937_64 rng(3);
  const QpProblem p = random_problem(rng, 30, 8, 50, true);
  DenseQpSolver solver(p);
  const Eigen::VectorXd g2 = p.g * 0.5, b2 = p.b * 1.1;
  const Eigen::VectorXd l2 = p.l.array() - 0.1, u2 = p.u.array() + 0.1;
  const Eigen::VectorXi warm = solver.solve().active_set;
  {
    const test::NoAllocGuard guard;
    solver.solve();
    solver.solve(warm);
    solver.update(g2, b2, l2, u2);
    solver.solve(warm);
    solver.solve();
  }
  EXPECT_EQ(solver.result().status, QpStatus::Optimal);
}

TEST(DenseQp, UpdateEqualsFreshSetup) {
  std::mt19937_64 rng(4);
  const QpProblem p = random_problem(rng, 20, 5, 30, true);
  QpProblem p2 = p;
  p2.g = 2.0 * gaussian(rng, 20, 1);
  p2.b = p.b * 0.9;
  p2.l = p.l.array() - 0.05;
  p2.u = p.u.array() + 0.05;
  DenseQpSolver solver(p);
  const Eigen::VectorXi warm = solver.solve().active_set;
  solver.update(p2.g, p2.b, p2.l, p2.u);
  const QpResult& r = solver.solve(warm);
  const QpResult fresh = solve_qp(p2);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  ASSERT_EQ(fresh.status, QpStatus::Optimal);
  EXPECT_LE(rel_err(r.x, fresh.x), 1e-10);
}

TEST(DenseQp, SecondSolveIsBitIdentical) {
  std::mt19937_64 rng(8);
  const QpProblem p = random_problem(rng, 25, 4, 40, true);
  DenseQpSolver solver(p);
  const QpResult first = solver.solve();
  const QpResult& second = solver.solve();
  EXPECT_EQ(first.x, second.x);
  EXPECT_EQ(first.z, second.z);
  EXPECT_EQ(first.iterations, second.iterations);
}

TEST(DenseQp, MaxIterationsIsAStatus) {
  std::mt19937_64 rng(9);
  const QpProblem p = random_problem(rng, 30, 0, 60, false);
  ASSERT_GT(solve_qp(p).iterations, 2);
  QpSettings s;
  s.max_iterations = 2;
  const QpResult r = solve_qp(p, s);
  EXPECT_EQ(r.status, QpStatus::MaxIterations);
  EXPECT_EQ(r.iterations, 2);
  EXPECT_FALSE(r.message.empty());
}

TEST(DenseQp, DuplicatedActiveRowsAreHandled) {
  QpProblem p = small_problem(3);
  p.C.resize(3, 3);
  p.C << 1, 0, 0,  //
      1, 0, 0,     //
      2, 0, 0;
  p.l = Eigen::Vector3d(0.5, 0.5, 1.0);
  p.u = Eigen::Vector3d::Constant(kInf);
  const QpResult r = solve_qp(p);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  EXPECT_NEAR(r.x(0), 0.5, 1e-15);
  const Kkt k = kkt(p, r);
  EXPECT_LE(std::max({k.stationarity, k.primal, k.dual, k.complementarity}), 1e-14);
}

TEST(DenseQp, ImpliedRowOffByRoundingIsRedundantOffByMoreIsInfeasible) {
  // rows 0 and 1 fix x0 + x1 = 1 from both sides; row 2, 2 (x0 + x1) ≥ 2 + δ, depends on them.
  // The cost pulls x0 + x1 below 1, so all three end up violated in the same direction; with δ
  // at rounding size (3e-10 > primal_tolerance) the last one the active rows fix is redundant,
  // with δ = 1e-3 the problem is infeasible.
  QpProblem p = small_problem(3);
  p.g = Eigen::Vector3d(1.0, 1.0, -1.0);
  p.C.resize(3, 3);
  p.C << 1, 1, 0,  //
      -1, -1, 0,   //
      2, 2, 0;
  for (const double delta : {3e-10, 1e-3}) {
    p.l = Eigen::Vector3d(1.0, -1.0, 2.0 + delta);
    p.u = Eigen::Vector3d::Constant(kInf);
    const QpResult r = solve_qp(p);
    if (delta < 1e-6) {
      ASSERT_EQ(r.status, QpStatus::Optimal) << r.message;
      EXPECT_NEAR(r.x(0) + r.x(1), 1.0, 1e-9);
      EXPECT_NE(r.active_set.cwiseAbs().sum(), 3);  // one of the three rows stays inactive
      const Kkt k = kkt(p, r);
      EXPECT_LE(std::max({k.stationarity, k.dual, k.complementarity}), 1e-12);
      EXPECT_LE(k.primal, 1e-9);  // the rounding-sized δ is the only violation
    } else {
      EXPECT_EQ(r.status, QpStatus::Infeasible);
    }
  }
}

TEST(DenseQp, BadDimensionsThrowSizeErrorNamingTheField) {
  const auto expect_size_error = [](const QpProblem& p, const std::string& text) {
    try {
      DenseQpSolver solver(p);
      ADD_FAILURE() << "no SizeError for " << text;
    } catch (const SizeError& e) {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  QpProblem p = small_problem(7);
  p.C = Eigen::MatrixXd::Zero(2, 6);
  p.l = Eigen::VectorXd::Zero(2);
  p.u = Eigen::VectorXd::Ones(2);
  expect_size_error(p, "C: expected 7 columns, got 6");
  p.C = Eigen::MatrixXd::Zero(3, 7);
  expect_size_error(p, "C: expected 2 rows, got 3");
  p.C = Eigen::MatrixXd::Zero(2, 7);
  p.u = Eigen::VectorXd::Ones(3);
  expect_size_error(p, "u: expected 2, got 3");
  p = small_problem(7);
  p.H = Eigen::MatrixXd::Identity(6, 6);
  expect_size_error(p, "H: expected 7 rows, got 6");
  p = small_problem(7);
  p.A = Eigen::MatrixXd::Zero(2, 7);
  p.b = Eigen::VectorXd::Zero(3);
  expect_size_error(p, "A: expected 3 rows, got 2");
  p.b = Eigen::VectorXd::Zero(0);
  expect_size_error(p, "A: expected 0 rows (b is empty), got 2");
  p = small_problem(7);
  p.x_lower = Eigen::VectorXd::Zero(7);
  p.x_upper = Eigen::VectorXd::Ones(6);
  expect_size_error(p, "x_upper: expected 7, got 6");
  DenseQpSolver solver(small_problem(7));
  EXPECT_THROW(solver.update(Eigen::VectorXd::Zero(6), Eigen::VectorXd(0), Eigen::VectorXd(0),
                             Eigen::VectorXd(0)),
               SizeError);
  EXPECT_THROW(solver.solve(Eigen::VectorXi::Zero(3)), SizeError);
}

TEST(DenseQp, NonFiniteDataAndBadBoundsThrowDomainError) {
  QpProblem p = small_problem(3);
  p.g(1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(DenseQpSolver{p}, DomainError);
  p = small_problem(3);
  p.H(0, 1) = 0.5;  // not symmetric
  EXPECT_THROW(DenseQpSolver{p}, DomainError);
  p = small_problem(3);
  p.C = Eigen::MatrixXd::Identity(3, 3);
  p.l = Eigen::Vector3d(0, 2, 0);
  p.u = Eigen::Vector3d(1, 1, 1);  // l(1) > u(1)
  try {
    DenseQpSolver solver(p);
    ADD_FAILURE() << "no DomainError";
  } catch (const DomainError& e) {
    EXPECT_NE(std::string(e.what()).find("l: entry 1"), std::string::npos) << e.what();
  }
  p.l(1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(DenseQpSolver{p}, DomainError);
  p.l(1) = kInf;
  EXPECT_THROW(DenseQpSolver{p}, DomainError);
  p.l(1) = -kInf;
  p.u(1) = kInf;  // free row: fine
  EXPECT_EQ(solve_qp(p).status, QpStatus::Optimal);
}

TEST(DenseQp, IndefiniteOrSingularHessianReportsNotConvex) {
  QpProblem p = small_problem(3);
  p.H(2, 2) = -1.0;
  DenseQpSolver solver;
  EXPECT_NO_THROW(solver.setup(p));
  EXPECT_EQ(solver.result().status, QpStatus::NotConvex);
  EXPECT_NE(solver.result().message.find("not positive definite"), std::string::npos);
  EXPECT_EQ(solver.solve().status, QpStatus::NotConvex);
  p.H(2, 2) = 0.0;  // positive semidefinite only
  EXPECT_EQ(solve_qp(p).status, QpStatus::NotConvex);
}

TEST(DenseQp, SolveBeforeSetupReportsNotSetUp) {
  DenseQpSolver solver;
  EXPECT_EQ(solver.solve().status, QpStatus::NotSetUp);
  EXPECT_STREQ(to_string(QpStatus::Infeasible), "Infeasible");
}


// A problem of the same dimensions as p with new H, g, A, b, C, l, u and box.
QpProblem same_shape(std::mt19937_64& rng, const QpProblem& p) {
  return random_problem(rng, static_cast<int>(p.g.size()), static_cast<int>(p.b.size()),
                        static_cast<int>(p.l.size()), p.x_lower.size() > 0);
}

TEST(DenseQp, FullUpdateEqualsFreshSetupBitForBit) {
  std::mt19937_64 rng(21);
  const QpProblem p = random_problem(rng, 20, 5, 30, true);
  DenseQpSolver solver(p);
  solver.solve();
  for (int trial = 0; trial < 10; ++trial) {
    const QpProblem p2 = same_shape(rng, p);
    solver.update(p2);
    const QpResult& r = solver.solve();
    const QpResult fresh = solve_qp(p2);
    ASSERT_EQ(r.status, fresh.status) << "trial " << trial;
    EXPECT_EQ(r.x, fresh.x) << "trial " << trial;
    EXPECT_EQ(r.y, fresh.y) << "trial " << trial;
    EXPECT_EQ(r.z, fresh.z) << "trial " << trial;
    EXPECT_EQ(r.z_box, fresh.z_box) << "trial " << trial;
    EXPECT_EQ(r.iterations, fresh.iterations) << "trial " << trial;
    EXPECT_EQ(r.active_set, fresh.active_set) << "trial " << trial;
  }
}

TEST(DenseQp, FullUpdateAndSolveDoNotAllocate) {
  std::mt19937_64 rng(22);
  for (const bool box : {false, true}) {
    const QpProblem p = random_problem(rng, 30, 8, 50, box);
    const QpProblem p2 = same_shape(rng, p);
    DenseQpSolver solver(p);
    const Eigen::VectorXi warm = solver.solve().active_set;
    {
      const test::NoAllocGuard guard;
      solver.update(p2);
      solver.solve();
      solver.update(p, solver.settings());
      solver.solve(warm);
    }
    EXPECT_EQ(solver.result().status, QpStatus::Optimal);
  }
}

TEST(DenseQp, FullUpdateRejectsOtherDimensionsAndKeepsTheProblem) {
  std::mt19937_64 rng(23);
  const QpProblem p = random_problem(rng, 10, 3, 12, true);
  DenseQpSolver solver;
  EXPECT_THROW(solver.update(p), StateError);
  solver.setup(p);
  const Eigen::VectorXd x = solver.solve().x;
  const QpProblem bigger = random_problem(rng, 11, 3, 12, true);
  try {
    solver.update(bigger);
    FAIL();
  } catch (const SizeError& e) {
    EXPECT_NE(std::string(e.what()).find("n = g.size() changed from 10 to 11"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(solver.update(random_problem(rng, 10, 4, 12, true)), SizeError);
  EXPECT_THROW(solver.update(random_problem(rng, 10, 3, 12, false)), SizeError);
  QpProblem bad = same_shape(rng, p);
  bad.H(0, 1) += 1.0;  // not symmetric
  EXPECT_THROW(solver.update(bad), DomainError);
  EXPECT_EQ(solver.solve().x, x);  // the previous problem stays set up
}

}  // namespace
}  // namespace rodyn
