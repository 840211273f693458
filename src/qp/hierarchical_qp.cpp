#include "rodyn/qp/hierarchical_qp.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "rodyn/core/check.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/qp/dense_qp.hpp"

// Lexicographic least squares, level by level [Kanoun et al. 2011; Escande et al. 2014].
// Z₀ (the null space of the hard equalities) comes from a column-pivoted QR of A₀ᵀ.
//
//   x = x̄ + Z v        x̄: solution so far, Z (n×d): orthonormal null-space basis of all
//                       higher equality tasks (and of A₀), so A_j x = A_j x̄ for j < k   (1)
//   level k, M = A_k Z, r = b_k − A_k x̄:
//     min_{v,w}  ½‖M v − r‖² + ½‖w‖² + ½ ε‖v − v_prev‖²                             (2)
//     s.t.       l_k − C_k x̄ ≤ C_k Z v − w ≤ u_k − C_k x̄                             (3)
//                l_j + w_j* − C_j x̄ ≤ C_j Z v ≤ u_j + w_j* − C_j x̄,  j < k (w₀* = 0) (4)
//   proximal iterations on (2) (v_prev ← v) converge to a minimizer of the unregularized
//   level with the smallest step from v = 0 [Rockafellar 1976]; ε only conditions the QP.
//   The QP is posed in the SVD coordinates of M = U Σ Vᵀ, v = V γ: its Hessian is then
//   diag(σ² + ε, I) and its gradient −Σ Uᵀr is exactly zero along null(M), so the small ε
//   adds no rounding noise there (a dense MᵀM + εI would, of size cond · machine ε).
//   then  x̄ ← x̄ + Z v,  w_k* ← w,  Z ← Z · V_null   (σ ≤ rank tolerance)               (5)
// Without any inequality at or above level k, (2)-(4) reduce to v = M⁺ r (fast path).

namespace rodyn {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string level_name(int k, const char* field) {
  return "level " + std::to_string(k) + " " + field;
}

// Validates one level (throws naming level and field); touches nothing.
void check_level(int k, int n, const HqpLevel& L) {
  if (L.b.size() == 0) {
    if (L.A.rows() != 0)
      throw SizeError(level_name(k, "A") + ": expected 0 rows (b is empty), got " +
                      std::to_string(L.A.rows()));
  } else {
    if (L.A.rows() != L.b.size())
      throw SizeError(level_name(k, "A") + ": expected " + std::to_string(L.b.size()) +
                      " rows, got " + std::to_string(L.A.rows()));
    if (L.A.cols() != n)
      throw SizeError(level_name(k, "A") + ": expected " + std::to_string(n) + " columns, got " +
                      std::to_string(L.A.cols()));
    // the names are built only for a failing check (no allocation on the good path)
    if (!L.A.allFinite()) check_finite(level_name(k, "A").c_str(), L.A);
    if (!L.b.allFinite()) check_finite(level_name(k, "b").c_str(), L.b);
  }
  if (L.u.size() != L.l.size()) check_size(level_name(k, "u").c_str(), L.u.size(), L.l.size());
  if (L.l.size() == 0) {
    if (L.C.rows() != 0)
      throw SizeError(level_name(k, "C") + ": expected 0 rows (l is empty), got " +
                      std::to_string(L.C.rows()));
    return;
  }
  if (L.C.rows() != L.l.size())
    throw SizeError(level_name(k, "C") + ": expected " + std::to_string(L.l.size()) +
                    " rows, got " + std::to_string(L.C.rows()));
  if (L.C.cols() != n)
    throw SizeError(level_name(k, "C") + ": expected " + std::to_string(n) + " columns, got " +
                    std::to_string(L.C.cols()));
  if (!L.C.allFinite()) check_finite(level_name(k, "C").c_str(), L.C);
  for (Eigen::Index i = 0; i < L.l.size(); ++i) {
    if (std::isnan(L.l(i)) || std::isnan(L.u(i)) || L.l(i) == kInf || L.u(i) == -kInf ||
        L.l(i) > L.u(i))
      throw DomainError(level_name(k, "l") + ": entry " + std::to_string(i) + " (" +
                        std::to_string(L.l(i)) + ") and u (" + std::to_string(L.u(i)) +
                        ") do not form a bound interval");
  }
}

// Copies a validated level into stored data, an empty part as 0×n (no allocation when the
// shapes repeat).
void store_level(int n, const HqpLevel& from, HqpLevel& to) {
  if (from.b.size() == 0) to.A.resize(0, n);
  else to.A = from.A;
  to.b = from.b;
  if (from.l.size() == 0) to.C.resize(0, n);
  else to.C = from.C;
  to.l = from.l;
  to.u = from.u;
}

// SVD of a level's projected task M = A_k Z (m×d) into W: M = U Σ Vᵀ with the full V (d×d),
// σ zero-padded to d entries, Uᵀr for the target r, and the numerical rank.
void level_svd(HqpLevelWorkspace& W, const Eigen::MatrixXd& M, const Eigen::VectorXd& r,
               double rank_tol) {
  const Eigen::Index d = M.cols();
  W.sigma.setZero(d);
  W.Utr.setZero(d);
  W.rank = 0;
  if (M.rows() == 0 || d == 0) {
    W.V.setIdentity(d, d);
    return;
  }
  W.svd.compute(M, Eigen::ComputeThinU | Eigen::ComputeFullV);
  const Eigen::Index k = W.svd.singularValues().size();
  W.sigma.head(k) = W.svd.singularValues();
  W.V = W.svd.matrixV();
  W.Utr.head(k).noalias() = W.svd.matrixU().transpose() * r;
  const double threshold = rank_tol * std::max(1.0, W.sigma(0));
  for (Eigen::Index i = 0; i < k; ++i)
    if (W.sigma(i) > threshold) ++W.rank;
}

// Sets up the level's solver on first use or a new shape, else updates it in place.
void load_qp(HqpLevelWorkspace& W) {
  const QpWorkspace& ws = W.solver.workspace();
  if (W.solver_ready && ws.n == W.qp.g.size() && ws.m_i == W.qp.l.size() && ws.m_e == 0 &&
      ws.n_box == 0) {
    W.solver.update(W.qp, W.qp_settings);
  } else {
    W.solver.setup(W.qp, W.qp_settings);
    W.solver_ready = true;
  }
}

}  // namespace

void HierarchicalQp::setup(int n, const HqpLevel& hard, const std::vector<HqpLevel>& levels,
                           const HqpSettings& settings) {
  if (n < 1) throw SizeError("n: expected at least 1 variable, got " + std::to_string(n));
  if (!(settings.regularization > 0.0))
    throw DomainError("HqpSettings::regularization: must be > 0, got " +
                      std::to_string(settings.regularization));
  n_ = 0;
  check_level(0, n, hard);
  for (std::size_t k = 0; k < levels.size(); ++k)
    check_level(static_cast<int>(k + 1), n, levels[k]);
  store_level(n, hard, hard_);
  levels_.resize(levels.size());
  for (std::size_t k = 0; k < levels.size(); ++k) store_level(n, levels[k], levels_[k]);
  settings_ = settings;
  n_ = n;
  result_ = HqpResult();
  work_.clear();
  work_.resize(levels.size() + 1);
}

void HierarchicalQp::update(const HqpLevel& hard, const std::vector<HqpLevel>& levels) {
  if (n_ == 0) throw StateError("HierarchicalQp::update: setup() has not been called");
  if (levels.size() != levels_.size())
    throw SizeError("levels: expected " + std::to_string(levels_.size()) + " levels, got " +
                    std::to_string(levels.size()) + " (call setup() for a new hierarchy)");
  const auto same_shape = [](int k, const HqpLevel& from, const HqpLevel& to) {
    if (from.b.size() != to.b.size())
      throw SizeError(level_name(k, "b") + ": expected " + std::to_string(to.b.size()) +
                      " rows as at setup(), got " + std::to_string(from.b.size()));
    if (from.l.size() != to.l.size())
      throw SizeError(level_name(k, "l") + ": expected " + std::to_string(to.l.size()) +
                      " rows as at setup(), got " + std::to_string(from.l.size()));
  };
  same_shape(0, hard, hard_);
  for (std::size_t k = 0; k < levels.size(); ++k)
    same_shape(static_cast<int>(k + 1), levels[k], levels_[k]);
  check_level(0, n_, hard);
  for (std::size_t k = 0; k < levels.size(); ++k)
    check_level(static_cast<int>(k + 1), n_, levels[k]);
  store_level(n_, hard, hard_);
  for (std::size_t k = 0; k < levels.size(); ++k) store_level(n_, levels[k], levels_[k]);
}

const HqpResult& HierarchicalQp::solve() {
  HqpResult& res = result_;
  res.status = QpStatus::NotSetUp;
  res.failed_level = -1;
  res.qp_solves = 0;
  res.message.clear();
  if (n_ == 0) {
    res.message = "solve() called before setup()";
    return res;
  }
  const int n = n_;
  const int p = static_cast<int>(levels_.size());
  res.equality_residual.setZero(p);
  res.slack_norm.setZero(p);
  res.rank.setZero(p);
  res.w.resize(p);
  for (int k = 0; k < p; ++k) res.w[k].setZero(levels_[k].C.rows());
  res.x.setZero(n);
  const auto fail = [&](int level, QpStatus status, const std::string& why) -> const HqpResult& {
    res.status = status;
    res.failed_level = level;
    res.message = "level " + std::to_string(level) + ": " + why;
    return res;
  };
  const QpSettings& qps = settings_.qp;
  // the dense solver's default iteration limit for a problem of n variables and m rows
  const auto iteration_limit = [&](Eigen::Index nv, Eigen::Index m) {
    return qps.max_iterations > 0 ? qps.max_iterations : static_cast<int>(10 * (nv + m) + 10);
  };

  // level 0: x̄₀ = argmin ½‖x‖² over the hard constraints
  HqpLevelWorkspace& W0 = work_[0];
  Eigen::VectorXd& x_bar = x_bar_;
  x_bar.setZero(n);
  if (hard_.A.rows() + hard_.C.rows() > 0) {
    QpProblem& qp = W0.qp;
    qp.H.setIdentity(n, n);
    qp.g.setZero(n);
    qp.A = hard_.A;
    qp.b = hard_.b;
    qp.C = hard_.C;
    qp.l = hard_.l;
    qp.u = hard_.u;
    W0.qp_settings = qps;
    load_qp(W0);
    const QpResult& r = W0.solver.solve();
    ++res.qp_solves;
    if (r.status != QpStatus::Optimal)
      return fail(0, r.status, std::string("hard constraints: ") + r.message);
    x_bar = r.x;
  }
  // Z₀: an orthonormal basis of null(A₀) from the QR of A₀ᵀ (A₀ᵀ P = Q R: the columns of Q
  // past the rank span null(A₀)); the rank from |R_ii| > tol · max(1, |R_00|). No QP works in
  // A₀'s SVD coordinates, so the QR (several times cheaper) serves.
  W0.rank = 0;
  if (hard_.A.rows() == 0) {
    W0.Z.setIdentity(n, n);
  } else {
    W0.qr.compute(hard_.A.transpose());
    const auto R = W0.qr.matrixQR().diagonal();
    const double threshold = settings_.rank_tolerance * std::max(1.0, std::abs(R(0)));
    for (Eigen::Index i = 0; i < R.size(); ++i)
      if (std::abs(R(i)) > threshold) ++W0.rank;
    W0.Q.resize(n, n);
    W0.qr_workspace.resize(n);
    W0.qr.householderQ().evalTo(W0.Q, W0.qr_workspace);
    W0.Z = W0.Q.rightCols(n - W0.rank);
  }

  // inequality rows kept from the levels above, in x: lo ≤ G x ≤ hi, (4)
  Eigen::Index m_all = hard_.C.rows();
  for (const HqpLevel& L : levels_) m_all += L.C.rows();
  G_.resize(m_all, n);
  G_lo_.resize(m_all);
  G_hi_.resize(m_all);
  Eigen::Index m_G = hard_.C.rows();
  G_.topRows(m_G) = hard_.C;
  G_lo_.head(m_G) = hard_.l;
  G_hi_.head(m_G) = hard_.u;

  for (int k = 0; k < p; ++k) {
    const HqpLevel& L = levels_[k];
    HqpLevelWorkspace& W = work_[k + 1];
    const Eigen::MatrixXd& Z = work_[k].Z;
    const int d = static_cast<int>(Z.cols());
    const int m_c = static_cast<int>(L.C.rows());
    W.w.setZero(m_c);
    W.M.resize(L.A.rows(), d);
    W.M.noalias() = L.A * Z;
    W.Ax.resize(L.A.rows());
    W.Ax.noalias() = L.A * x_bar;
    W.r = L.b - W.Ax;
    // v = V γ: in these coordinates ½‖M v − r‖² = ½ Σ (σ_i γ_i − (Uᵀr)_i)², diagonal
    level_svd(W, W.M, W.r, settings_.rank_tolerance);
    res.rank(k) = W.rank;
    Eigen::VectorXd& gamma = W.gamma;
    gamma.setZero(d);

    if (d > 0 && m_c == 0 && m_G == 0) {
      // fast path: v = M⁺ r (truncated pseudo-inverse), γ_i = (Uᵀr)_i / σ_i
      for (int i = 0; i < W.rank; ++i) gamma(i) = W.Utr(i) / W.sigma(i);
    } else if (d + m_c > 0) {
      W.ZV.resize(n, d);
      W.ZV.noalias() = Z * W.V;
      // rows of (4) that still depend on v; the others are fixed (within tolerance) by x̄ and
      // enter the QP as free rows (zero normal, infinite bounds), which keeps its shape
      W.GZ.resize(m_G, d);
      W.GZ.noalias() = G_.topRows(m_G) * W.ZV;
      const int nv = d + m_c;
      const double sigma_max = d > 0 ? W.sigma(0) : 0.0;
      const double eps = settings_.regularization * std::max(1.0, sigma_max * sigma_max);
      QpProblem& qp = W.qp;
      qp.H.setIdentity(nv, nv);
      qp.H.diagonal().head(d) = W.sigma.array().square() + eps;
      qp.g.setZero(nv);
      W.g_task = -(W.sigma.array() * W.Utr.array()).matrix();
      qp.g.head(d) = W.g_task;
      qp.C.setZero(m_G + m_c, nv);
      qp.l.resize(m_G + m_c);
      qp.u.resize(m_G + m_c);
      Eigen::Index m_kept = 0;
      for (Eigen::Index i = 0; i < m_G; ++i) {
        if (!(W.GZ.row(i).norm() > 1e-12 * std::max(1.0, G_.row(i).norm()))) {
          qp.l(i) = -kInf;
          qp.u(i) = kInf;
          continue;
        }
        ++m_kept;
        qp.C.row(i).head(d) = W.GZ.row(i);
        // v = 0 stays feasible: x̄ meets these rows up to the solver's tolerance, and a
        // rounding-level violation must not ask the step for more (a nearly fixed row would
        // then make the level falsely infeasible)
        const double Gx = G_.row(i).dot(x_bar);
        qp.l(i) = std::min(G_lo_(i) - Gx, 0.0);
        qp.u(i) = std::max(G_hi_(i) - Gx, 0.0);
      }
      if (m_c > 0) {
        W.Cx.resize(m_c);
        W.Cx.noalias() = L.C * x_bar;
        W.CZV.resize(m_c, d);
        W.CZV.noalias() = L.C * W.ZV;
        qp.C.block(m_G, 0, m_c, d) = W.CZV;
        qp.C.block(m_G, d, m_c, m_c) = -Eigen::MatrixXd::Identity(m_c, m_c);
        qp.l.tail(m_c) = L.l - W.Cx;
        qp.u.tail(m_c) = L.u - W.Cx;
      }
      W.qp_settings = qps;
      W.qp_settings.max_iterations = iteration_limit(nv, m_kept + m_c);
      load_qp(W);
      const QpResult* qr = &W.solver.solve();
      ++res.qp_solves;
      if (qr->status != QpStatus::Optimal) return fail(k + 1, qr->status, qr->message);
      // proximal iterations: g ← g_task − ε γ_prev, until the change stops shrinking
      W.g = qp.g;
      const Eigen::VectorXd b_empty;
      double last_change = kInf;
      for (int it = 0; it < settings_.max_proximal_iterations && d > 0; ++it) {
        W.gamma_prev = qr->x.head(d);
        W.g.head(d) = W.g_task - eps * W.gamma_prev;
        W.solver.update(W.g, b_empty, qp.l, qp.u);
        W.warm = qr->active_set;
        qr = &W.solver.solve(W.warm);
        ++res.qp_solves;
        if (qr->status != QpStatus::Optimal) return fail(k + 1, qr->status, qr->message);
        const double change = (qr->x.head(d) - W.gamma_prev).lpNorm<Eigen::Infinity>();
        if (change <= settings_.proximal_tolerance *
                          std::max(1.0, qr->x.head(d).lpNorm<Eigen::Infinity>()) ||
            change > 0.5 * last_change)
          break;
        last_change = change;
      }
      gamma = qr->x.head(d);
      W.w = qr->x.tail(m_c);
    }
    // (5) advance, fix the slacks, shrink the null space
    if (d > 0) {
      W.Vgamma.resize(d);
      W.Vgamma.noalias() = W.V * gamma;
      tmp_n_.resize(n);
      tmp_n_.noalias() = Z * W.Vgamma;
      x_bar += tmp_n_;
    }
    if (m_c > 0) {
      G_.middleRows(m_G, m_c) = L.C;
      G_lo_.segment(m_G, m_c) = L.l + W.w;
      G_hi_.segment(m_G, m_c) = L.u + W.w;
      m_G += m_c;
    }
    W.Z.resize(n, d - W.rank);
    if (d > 0) W.Z.noalias() = Z * W.V.rightCols(d - W.rank);
  }

  res.status = QpStatus::Optimal;
  res.x = x_bar;
  for (int k = 0; k < p; ++k) {
    const HqpLevel& L = levels_[k];
    HqpLevelWorkspace& W = work_[k + 1];
    if (L.A.rows() > 0) {
      W.Ax.noalias() = L.A * x_bar;
      res.equality_residual(k) = (W.Ax - L.b).norm();
    }
    W.Cx.resize(L.C.rows());
    W.Cx.noalias() = L.C * x_bar;
    res.w[k] = W.Cx - W.Cx.cwiseMax(L.l).cwiseMin(L.u);
    res.slack_norm(k) = res.w[k].norm();
  }
  return res;
}

}  // namespace rodyn
