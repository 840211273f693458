// HierarchicalQp against the implementation before its workspace rewrite (kept below as
// baseline_solve, verbatim but for its signature; a second algorithm since level 0 is solved
// in its null space and unconstrained optima skip the proximal iterations): the same optima
// to 1e-9, with fewer QP solves; update() equals a fresh setup() bit for bit, and update() +
// solve() do not allocate.

#include "rodyn/qp/hierarchical_qp.hpp"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "rodyn/core/error.hpp"
#include "rodyn/qp/dense_qp.hpp"
#include "support/test_models.hpp"
#include "support/no_alloc.hpp"
#include "support/record.hpp"

namespace rodyn {
namespace {

using test::gaussian;

constexpr double kInf = std::numeric_limits<double>::infinity();

// ---- baseline: the solver before the workspace rewrite (commit 3812cca) ----------------------

struct LevelSvd {
  Eigen::VectorXd sigma;  // (d)
  Eigen::MatrixXd V;      // (d×d)
  Eigen::VectorXd Utr;    // (d) Uᵀ r, zero-padded
  int rank = 0;
};

LevelSvd level_svd(const Eigen::MatrixXd& M, const Eigen::VectorXd& r, double rank_tol) {
  const Eigen::Index d = M.cols();
  LevelSvd s;
  s.sigma.setZero(d);
  s.Utr.setZero(d);
  if (M.rows() == 0 || d == 0) {
    s.V.setIdentity(d, d);
    return s;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeThinU | Eigen::ComputeFullV);
  const Eigen::Index k = svd.singularValues().size();
  s.sigma.head(k) = svd.singularValues();
  s.V = svd.matrixV();
  s.Utr.head(k) = svd.matrixU().transpose() * r;
  const double threshold = rank_tol * std::max(1.0, s.sigma(0));
  for (Eigen::Index i = 0; i < k; ++i)
    if (s.sigma(i) > threshold) ++s.rank;
  return s;
}


HqpResult baseline_solve(int n_, const HqpLevel& hard_, const std::vector<HqpLevel>& levels_,
                         const HqpSettings& settings_) {
  HqpResult result_;
  HqpResult& res = result_;
  if (n_ == 0) {
    res.message = "solve() called before setup()";
    return res;
  }
  const int n = n_;
  const int p = static_cast<int>(levels_.size());
  res.equality_residual.setZero(p);
  res.slack_norm.setZero(p);
  res.rank.setZero(p);
  res.w.assign(p, Eigen::VectorXd());
  const auto fail = [&](int level, QpStatus status, const std::string& why) -> HqpResult {
    res.status = status;
    res.failed_level = level;
    res.message = "level " + std::to_string(level) + ": " + why;
    return res;
  };

  // level 0: x̄₀ = argmin ½‖x‖² over the hard constraints
  Eigen::VectorXd x_bar = Eigen::VectorXd::Zero(n);
  if (hard_.A.rows() + hard_.C.rows() > 0) {
    QpProblem qp;
    qp.H = Eigen::MatrixXd::Identity(n, n);
    qp.g = Eigen::VectorXd::Zero(n);
    qp.A = hard_.A;
    qp.b = hard_.b;
    qp.C = hard_.C;
    qp.l = hard_.l;
    qp.u = hard_.u;
    DenseQpSolver solver(qp, settings_.qp);
    const QpResult& r = solver.solve();
    ++res.qp_solves;
    if (r.status != QpStatus::Optimal)
      return fail(0, r.status, std::string("hard constraints: ") + r.message);
    x_bar = r.x;
  }
  // Z₀ from the column-pivoted QR of A₀ᵀ (the implementation's choice since the SVD of A₀ was
  // dropped: no QP needs its coordinates)
  Eigen::MatrixXd Z = Eigen::MatrixXd::Identity(n, n);
  if (hard_.A.rows() > 0) {
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(hard_.A.transpose());
    const auto R = qr.matrixQR().diagonal();
    const double threshold = settings_.rank_tolerance * std::max(1.0, std::abs(R(0)));
    int rank = 0;
    for (Eigen::Index i = 0; i < R.size(); ++i)
      if (std::abs(R(i)) > threshold) ++rank;
    const Eigen::MatrixXd Q = qr.householderQ();
    Z = Q.rightCols(n - rank);
  }

  // inequality rows kept from the levels above, in x: lo ≤ G x ≤ hi, (4)
  Eigen::MatrixXd G = hard_.C;
  Eigen::VectorXd G_lo = hard_.l, G_hi = hard_.u;

  for (int k = 0; k < p; ++k) {
    const HqpLevel& L = levels_[k];
    const int d = static_cast<int>(Z.cols());
    const int m_c = static_cast<int>(L.C.rows());
    Eigen::VectorXd w = Eigen::VectorXd::Zero(m_c);
    const Eigen::MatrixXd M = L.A * Z;
    const Eigen::VectorXd r = L.b - L.A * x_bar;
    // v = V γ: in these coordinates ½‖M v − r‖² = ½ Σ (σ_i γ_i − (Uᵀr)_i)², diagonal
    const LevelSvd svd = level_svd(M, r, settings_.rank_tolerance);
    res.rank(k) = svd.rank;
    Eigen::VectorXd gamma = Eigen::VectorXd::Zero(d);

    if (d > 0 && m_c == 0 && G.rows() == 0) {
      // fast path: v = M⁺ r (truncated pseudo-inverse), γ_i = (Uᵀr)_i / σ_i
      for (int i = 0; i < svd.rank; ++i) gamma(i) = svd.Utr(i) / svd.sigma(i);
    } else if (d + m_c > 0) {
      const Eigen::MatrixXd ZV = Z * svd.V;
      // rows of (4) that still depend on v; the others are fixed (within tolerance) by x̄
      const Eigen::MatrixXd GZ = G * ZV;
      std::vector<int> kept;
      for (int i = 0; i < GZ.rows(); ++i)
        if (GZ.row(i).norm() > 1e-12 * std::max(1.0, G.row(i).norm())) kept.push_back(i);
      const int m_g = static_cast<int>(kept.size());
      const int nv = d + m_c;
      const double sigma_max = d > 0 ? svd.sigma(0) : 0.0;
      const double eps = settings_.regularization * std::max(1.0, sigma_max * sigma_max);
      QpProblem qp;
      qp.H = Eigen::MatrixXd::Identity(nv, nv);
      qp.H.diagonal().head(d) = svd.sigma.array().square() + eps;
      qp.g = Eigen::VectorXd::Zero(nv);
      const Eigen::VectorXd g_task = -(svd.sigma.array() * svd.Utr.array()).matrix();
      qp.g.head(d) = g_task;
      qp.C = Eigen::MatrixXd::Zero(m_g + m_c, nv);
      qp.l.resize(m_g + m_c);
      qp.u.resize(m_g + m_c);
      for (int j = 0; j < m_g; ++j) {
        const int i = kept[j];
        qp.C.row(j).head(d) = GZ.row(i);
        const double Gx = G.row(i).dot(x_bar);
        qp.l(j) = std::min(G_lo(i) - Gx, 0.0);
        qp.u(j) = std::max(G_hi(i) - Gx, 0.0);
      }
      if (m_c > 0) {
        const Eigen::VectorXd Cx = L.C * x_bar;
        qp.C.block(m_g, 0, m_c, d) = L.C * ZV;
        qp.C.block(m_g, d, m_c, m_c) = -Eigen::MatrixXd::Identity(m_c, m_c);
        qp.l.tail(m_c) = L.l - Cx;
        qp.u.tail(m_c) = L.u - Cx;
      }
      DenseQpSolver solver(qp, settings_.qp);
      const QpResult* qr = &solver.solve();
      ++res.qp_solves;
      if (qr->status != QpStatus::Optimal) return fail(k + 1, qr->status, qr->message);
      // proximal iterations: g ← g_task − ε γ_prev, until the change stops shrinking
      Eigen::VectorXd g = qp.g;
      const Eigen::VectorXd b_empty(0);
      double last_change = kInf;
      for (int it = 0; it < settings_.max_proximal_iterations && d > 0; ++it) {
        const Eigen::VectorXd gamma_prev = qr->x.head(d);
        g.head(d) = g_task - eps * gamma_prev;
        solver.update(g, b_empty, qp.l, qp.u);
        const Eigen::VectorXi warm = qr->active_set;
        qr = &solver.solve(warm);
        ++res.qp_solves;
        if (qr->status != QpStatus::Optimal) return fail(k + 1, qr->status, qr->message);
        const double change = (qr->x.head(d) - gamma_prev).lpNorm<Eigen::Infinity>();
        if (change <= settings_.proximal_tolerance *
                          std::max(1.0, qr->x.head(d).lpNorm<Eigen::Infinity>()) ||
            change > 0.5 * last_change)
          break;
        last_change = change;
      }
      gamma = qr->x.head(d);
      w = qr->x.tail(m_c);
    }
    // (5) advance, fix the slacks, shrink the null space
    if (d > 0) x_bar += Z * (svd.V * gamma);
    if (m_c > 0) {
      const Eigen::Index m_old = G.rows();
      G.conservativeResize(m_old + m_c, n);
      G.bottomRows(m_c) = L.C;
      G_lo.conservativeResize(m_old + m_c);
      G_hi.conservativeResize(m_old + m_c);
      G_lo.tail(m_c) = L.l + w;
      G_hi.tail(m_c) = L.u + w;
    }
    if (d > 0) Z = Z * svd.V.rightCols(d - svd.rank);
  }

  res.status = QpStatus::Optimal;
  res.x = x_bar;
  for (int k = 0; k < p; ++k) {
    const HqpLevel& L = levels_[k];
    if (L.A.rows() > 0) res.equality_residual(k) = (L.A * x_bar - L.b).norm();
    const Eigen::VectorXd Cx = L.C * x_bar;
    res.w[k] = Cx - Cx.cwiseMax(L.l).cwiseMin(L.u);
    res.slack_norm(k) = res.w[k].norm();
  }
  return res;
}


// An empty part as 0×n, as the baseline's setup() stored it.
HqpLevel normalized(int n, HqpLevel L) {
  if (L.b.size() == 0) L.A.resize(0, n);
  if (L.l.size() == 0) L.C.resize(0, n);
  return L;
}

// The shape of QP inverse dynamics on a 7-dof arm, x = [u̇; τ] (14): level 0 dynamics and
// torque limits (binding for part of the draws), level 1 a 6-row task plus an inequality task
// on u̇, level 2 posture; random data around a feasible point.
struct Hierarchy {
  int n = 14;
  HqpLevel hard;
  std::vector<HqpLevel> levels;
};

Hierarchy random_hierarchy(std::mt19937_64& rng, double tau_limit) {
  Hierarchy h;
  const int nv = 7, n = 2 * nv;
  const Eigen::MatrixXd B = gaussian(rng, nv, nv);
  const Eigen::MatrixXd M = B.transpose() * B / nv + 0.5 * Eigen::MatrixXd::Identity(nv, nv);
  h.hard.A.resize(nv, n);
  h.hard.A << M, -Eigen::MatrixXd::Identity(nv, nv);
  h.hard.b = 5.0 * gaussian(rng, nv, 1);
  h.hard.C = Eigen::MatrixXd::Zero(nv, n);
  h.hard.C.rightCols(nv).setIdentity();
  h.hard.l = Eigen::VectorXd::Constant(nv, -tau_limit);
  h.hard.u = Eigen::VectorXd::Constant(nv, tau_limit);
  HqpLevel task;
  task.A = Eigen::MatrixXd::Zero(6, n);
  task.A.leftCols(nv) = gaussian(rng, 6, nv);
  task.b = 10.0 * gaussian(rng, 6, 1);
  task.C = Eigen::MatrixXd::Zero(2, n);
  task.C.leftCols(nv) = gaussian(rng, 2, nv);
  task.l = Eigen::Vector2d(-2.0, -kInf);
  task.u = Eigen::Vector2d(2.0, 1.0);
  HqpLevel posture;
  posture.A = Eigen::MatrixXd::Zero(nv, n);
  posture.A.leftCols(nv).setIdentity();
  posture.b = gaussian(rng, nv, 1);
  h.levels = {task, posture};
  return h;
}

void expect_identical(const HqpResult& a, const HqpResult& b, int trial) {
  ASSERT_EQ(a.status, b.status) << "trial " << trial << ": " << a.message << " | " << b.message;
  EXPECT_EQ(a.x, b.x) << "trial " << trial;
  EXPECT_EQ(a.rank, b.rank) << "trial " << trial;
  EXPECT_EQ(a.equality_residual, b.equality_residual) << "trial " << trial;
  EXPECT_EQ(a.slack_norm, b.slack_norm) << "trial " << trial;
  EXPECT_EQ(a.qp_solves, b.qp_solves) << "trial " << trial;
  ASSERT_EQ(a.w.size(), b.w.size());
  for (std::size_t k = 0; k < a.w.size(); ++k) EXPECT_EQ(a.w[k], b.w[k]) << "trial " << trial;
}

// The same lexicographic optimum as the baseline: x, the per-level residuals and slacks to
// 1e-9 (relative to max(1, ‖·‖)), the same ranks, and never more QP solves.
void expect_same_optimum(const HqpResult& a, const HqpResult& b, int trial, double& worst) {
  ASSERT_EQ(a.status, b.status) << "trial " << trial << ": " << a.message << " | " << b.message;
  if (a.status != QpStatus::Optimal) return;
  const auto rel = [](const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
    return (x - y).lpNorm<Eigen::Infinity>() / std::max(1.0, y.lpNorm<Eigen::Infinity>());
  };
  worst = std::max({worst, rel(a.x, b.x), rel(a.equality_residual, b.equality_residual),
                    rel(a.slack_norm, b.slack_norm)});
  EXPECT_LT(rel(a.x, b.x), 1e-9) << "trial " << trial;
  EXPECT_LT(rel(a.equality_residual, b.equality_residual), 1e-9) << "trial " << trial;
  EXPECT_LT(rel(a.slack_norm, b.slack_norm), 1e-9) << "trial " << trial;
  EXPECT_EQ(a.rank, b.rank) << "trial " << trial;
  EXPECT_LE(a.qp_solves, b.qp_solves) << "trial " << trial;
}

TEST(HierarchicalQpWorkspace, ResultsEqualThePreviousImplementation) {
  std::mt19937_64 rng(51);
  int with_active_limits = 0, solves = 0, baseline_solves = 0;
  double worst = 0.0;
  for (int trial = 0; trial < 40; ++trial) {
    const Hierarchy h = random_hierarchy(rng, trial % 2 == 0 ? 3.0 : 100.0);
    HierarchicalQp hqp;
    hqp.setup(h.n, h.hard, h.levels);
    const HqpResult& r = hqp.solve();
    std::vector<HqpLevel> lv;
    for (const HqpLevel& L : h.levels) lv.push_back(normalized(h.n, L));
    const HqpResult ref = baseline_solve(h.n, normalized(h.n, h.hard), lv, HqpSettings());
    expect_same_optimum(r, ref, trial, worst);
    solves += r.qp_solves;
    baseline_solves += ref.qp_solves;
    if (r.status == QpStatus::Optimal && (r.x.tail(7).cwiseAbs().array() >= 3.0 - 1e-9).any())
      ++with_active_limits;
  }
  EXPECT_GT(with_active_limits, 5);  // the inequality paths are exercised
  test::record("hqp_vs_baseline_rel_err", worst);
  test::record("hqp_qp_solves", solves);
  test::record("hqp_baseline_qp_solves", baseline_solves);
}

// Without the warm start, update() + solve() is a fresh setup() + solve() bit for bit; with it
// (the default), the same optimum to 1e-9 from the previous step's active sets. The draws are
// a control loop's: each hierarchy a small change of the one before.
TEST(HierarchicalQpWorkspace, UpdateEqualsFreshSetupBitForBit) {
  std::mt19937_64 rng(52);
  HqpSettings cold;
  cold.warm_start = false;
  HierarchicalQp hqp, warm;
  double worst = 0.0;
  int cold_iterations = 0, warm_iterations = 0;
  Hierarchy h0 = random_hierarchy(rng, 3.0);
  for (int trial = 0; trial < 20; ++trial) {
    Hierarchy h = h0;
    const Hierarchy step = random_hierarchy(rng, 3.0);
    h.hard.b += 0.01 * trial * step.hard.b;
    h.levels[0].b += 0.01 * trial * step.levels[0].b;
    if (trial == 0) {
      hqp.setup(h.n, h.hard, h.levels, cold);
      warm.setup(h.n, h.hard, h.levels);
    } else {
      hqp.update(h.hard, h.levels);
      warm.update(h.hard, h.levels);
    }
    const HqpResult& r = hqp.solve();
    HierarchicalQp fresh;
    fresh.setup(h.n, h.hard, h.levels, cold);
    expect_identical(r, fresh.solve(), trial);
    const HqpResult& rw = warm.solve();
    expect_same_optimum(rw, r, trial, worst);
    cold_iterations += r.iterations;
    warm_iterations += rw.iterations;
  }
  test::record("hqp_warm_vs_cold_rel_err", worst);
  test::record("hqp_cold_iterations", cold_iterations);
  test::record("hqp_warm_iterations", warm_iterations);
  EXPECT_LT(warm_iterations, cold_iterations);
}

TEST(HierarchicalQpWorkspace, UpdateAndSolveDoNotAllocateAfterTheFirstSolve) {
  std::mt19937_64 rng(53);
  const Hierarchy h0 = random_hierarchy(rng, 3.0);
  const Hierarchy h1 = random_hierarchy(rng, 4.0);
  HierarchicalQp hqp;
  hqp.setup(h0.n, h0.hard, h0.levels);
  ASSERT_EQ(hqp.solve().status, QpStatus::Optimal);
  {
    const test::NoAllocGuard guard;
    hqp.update(h1.hard, h1.levels);
    hqp.solve();
    hqp.update(h0.hard, h0.levels);
    hqp.solve();
  }
  EXPECT_EQ(hqp.result().status, QpStatus::Optimal) << hqp.result().message;
  EXPECT_GT(hqp.result().qp_solves, 1);
}

TEST(HierarchicalQpWorkspace, UpdateRejectsAnotherShapeAndKeepsThePreviousData) {
  std::mt19937_64 rng(54);
  const Hierarchy h = random_hierarchy(rng, 3.0);
  HierarchicalQp hqp;
  EXPECT_THROW(hqp.update(h.hard, h.levels), StateError);
  hqp.setup(h.n, h.hard, h.levels);
  const Eigen::VectorXd x0 = hqp.solve().x;
  std::vector<HqpLevel> fewer = {h.levels[0]};
  EXPECT_THROW(hqp.update(h.hard, fewer), SizeError);
  std::vector<HqpLevel> bad = h.levels;
  bad[1].b = Eigen::VectorXd::Zero(3);
  bad[1].A = Eigen::MatrixXd::Zero(3, h.n);
  try {
    hqp.update(h.hard, bad);
    FAIL();
  } catch (const SizeError& e) {
    EXPECT_NE(std::string(e.what()).find("level 2 b"), std::string::npos) << e.what();
  }
  bad = h.levels;
  bad[0].b(0) = std::nan("");
  EXPECT_THROW(hqp.update(h.hard, bad), DomainError);
  // the same problem again (warm started from its own optimum's active sets)
  EXPECT_LT((hqp.solve().x - x0).lpNorm<Eigen::Infinity>(), 1e-12 * x0.lpNorm<Eigen::Infinity>());
}

}  // namespace
}  // namespace rodyn
