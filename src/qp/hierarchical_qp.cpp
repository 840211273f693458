#include "rodyn/qp/hierarchical_qp.hpp"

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
//   The QP is posed in the coordinates of the complete orthogonal decomposition
//   M V = Q₁ [T 0; 0 0] (T r×r lower triangular), v = V γ: its Hessian is then
//   [TᵀT 0; 0 0] + ε I (and I on w) and its gradient [−Tᵀ(Q₁ᵀr)₁; 0] is exactly zero along
//   null(M), so the small ε adds no rounding noise there (a dense MᵀM + εI would, of size
//   cond · machine ε); two QRs instead of an SVD, several times cheaper.
//   then  x̄ ← x̄ + Z v,  w_k* ← w,  Z ← Z · V_null   (σ ≤ rank tolerance)               (5)
// Where v = M⁺ r (γ = Σ⁺ Uᵀr, the minimum-norm minimizer of (2) without (3)-(4)) meets the
// inequalities, it is the level's optimum (w = 0) and no QP is solved; in particular without
// any inequality at or above level k                                                      (6)
// Level 0 in the same coordinates: x = x_p + Z₀ v with x_p the minimum-norm solution of
// A₀ x = b₀ (in range(A₀ᵀ), so ‖x‖² = ‖x_p‖² + ‖v‖²): min ½‖v‖² over its inequalities   (0)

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

// X ← Q X and X ← Qᵀ X with Q = H₀ H₁ … H_{p−1} the reflectors of a QR's packed storage
// (no allocation: the workspace holds X's columns).
template <typename Mat>
void apply_reflectors(const Eigen::MatrixXd& QR, const Eigen::VectorXd& h, bool transpose, Mat& X,
                      Eigen::VectorXd& workspace) {
  const Eigen::Index n = QR.rows(), p = std::min(QR.rows(), QR.cols());
  if (workspace.size() < X.cols()) workspace.resize(X.cols());  // grows once, never shrinks
  for (Eigen::Index i = 0; i < p; ++i) {
    const Eigen::Index k = transpose ? i : p - 1 - i;
    X.bottomRows(n - k).applyHouseholderOnTheLeft(QR.col(k).tail(n - k - 1), h(k),
                                                  workspace.data());
  }
}

// The complete orthogonal decomposition of a level's projected task M = A_k Z (m×d) into W:
//   M P = Q₁ [R₁; 0] (column-pivoted QR, rank r from |R_ii|),  R₁ᵀ = Q₂ [L; 0] (QR),
//   so M V = Q₁ [T 0; 0 0] with V = P Q₂ (d×d orthonormal) and T = Lᵀ (r×r lower triangular);
// c = (Q₁ᵀ r)₁..ᵣ for the target r. The last d − r columns of V span null(M).
void level_decompose(HqpLevelWorkspace& W, const Eigen::MatrixXd& M, const Eigen::VectorXd& r,
                     double rank_tol) {
  const Eigen::Index d = M.cols();
  W.rank = 0;
  if (M.rows() == 0 || d == 0) {
    W.V.setIdentity(d, d);
    W.T.resize(0, 0);
    W.c.resize(0);
    return;
  }
  W.qr.compute(M);
  const auto R = W.qr.matrixQR().diagonal();
  const double threshold = rank_tol * std::max(1.0, std::abs(R(0)));
  for (Eigen::Index i = 0; i < R.size(); ++i)
    if (std::abs(R(i)) > threshold) ++W.rank;
  const Eigen::Index k = W.rank;
  W.Rt.resize(d, k);
  W.Rt = W.qr.matrixQR().topRows(k).transpose();
  W.Rt.triangularView<Eigen::StrictlyUpper>().setZero();  // R₁ᵀ: below the packed reflectors
  W.qr2.compute(W.Rt);
  W.Q2.resize(d, d);
  W.qr2_workspace.resize(d);
  W.qr2.householderQ().evalTo(W.Q2, W.qr2_workspace);
  W.V.resize(d, d);
  W.V.noalias() = W.qr.colsPermutation() * W.Q2;
  W.T.resize(k, k);
  W.T = W.qr2.matrixQR().topLeftCorner(k, k).transpose();
  W.T.triangularView<Eigen::StrictlyUpper>().setZero();
  W.Qtr = r;
  apply_reflectors(W.qr.matrixQR(), W.qr.hCoeffs(), true, W.Qtr, W.qr_workspace);
  W.c = W.Qtr.head(k);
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

// Whether every row of l ≤ C x ≤ u holds at x, to the QP's primal tolerance, or (given x_ref)
// is no worse than at x_ref (a row the levels above left within rounding of its bound).
bool rows_hold(const Eigen::Ref<const Eigen::MatrixXd>& C,
               const Eigen::Ref<const Eigen::VectorXd>& l,
               const Eigen::Ref<const Eigen::VectorXd>& u, const Eigen::VectorXd& x,
               const Eigen::VectorXd* x_ref, const QpSettings& s) {
  for (Eigen::Index i = 0; i < C.rows(); ++i) {
    const double c = C.row(i).dot(x), c_ref = x_ref ? C.row(i).dot(*x_ref) : c;
    const double lo = x_ref ? std::min(l(i), c_ref) : l(i);
    const double hi = x_ref ? std::max(u(i), c_ref) : u(i);
    if (c < lo - s.primal_tolerance * std::max(1.0, std::abs(lo)) ||
        c > hi + s.primal_tolerance * std::max(1.0, std::abs(hi)))
      return false;
  }
  return true;
}

}  // namespace

// The level's first QP of this solve(): from the active set it ended with last time when the
// settings ask for it and the shape repeats (a level set up anew starts cold).
const QpResult& HierarchicalQp::solve_warm(HqpLevelWorkspace& W) {
  if (settings_.warm_start && W.previous.size() == W.qp.l.size() && W.previous.size() > 0)
    return W.solver.solve(W.previous);
  return W.solver.solve();
}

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
  res.iterations = 0;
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

  // level 0: x̄₀ = argmin ½‖x‖² over the hard constraints, (0)
  HqpLevelWorkspace& W0 = work_[0];
  Eigen::VectorXd& x_bar = x_bar_;
  x_bar.setZero(n);
  // Z₀: an orthonormal basis of null(A₀) from the QR of A₀ᵀ (A₀ᵀ P = Q R: the columns of Q
  // past the rank span null(A₀)); the rank from |R_ii| > tol · max(1, |R_00|). No QP works in
  // A₀'s SVD coordinates, so the QR (several times cheaper) serves.
  W0.rank = 0;
  bool consistent = true;
  if (hard_.A.rows() == 0) {
    W0.Z.setIdentity(n, n);
  } else {
    W0.qr.compute(hard_.A.transpose());
    const auto R = W0.qr.matrixQR().diagonal();
    const double threshold = settings_.rank_tolerance * std::max(1.0, std::abs(R(0)));
    for (Eigen::Index i = 0; i < R.size(); ++i)
      if (std::abs(R(i)) > threshold) ++W0.rank;
    // Z₀ = Q [0; I] and (below) x_p = Q [y; 0], the reflectors applied to the n − r and 1
    // columns needed rather than forming Q (n×n)
    const int r = W0.rank;
    W0.Z.setZero(n, n - r);
    W0.Z.bottomRows(n - r).setIdentity();
    apply_reflectors(W0.qr.matrixQR(), W0.qr.hCoeffs(), false, W0.Z, W0.qr_workspace);
    // x_p: R₁₁ᵀ y = (Pᵀ b₀)₁..ᵣ, x_p = Q₁ y (A₀ = P Rᵀ Qᵀ)
    W0.r.resize(hard_.b.size());
    W0.r.noalias() = W0.qr.colsPermutation().transpose() * hard_.b;
    auto y = W0.r.head(r);
    W0.qr.matrixQR().topLeftCorner(r, r).triangularView<Eigen::Upper>().transpose().solveInPlace(y);
    x_bar.head(r) = y;
    apply_reflectors(W0.qr.matrixQR(), W0.qr.hCoeffs(), false, x_bar, W0.qr_workspace);
    W0.Ax.resize(hard_.A.rows());
    W0.Ax.noalias() = hard_.A * x_bar;
    for (Eigen::Index i = 0; i < hard_.b.size() && consistent; ++i)
      consistent = std::abs(W0.Ax(i) - hard_.b(i)) <=
                   qps.redundant_tolerance * std::max(1.0, std::abs(hard_.b(i)));
  }
  if (!consistent)
    return fail(0, QpStatus::Infeasible, "hard constraints: A x = b is inconsistent");
  // x_p (v = 0) is the optimum where it meets the inequalities (the QP below then only runs
  // once, to set its solver up, so that later steps that need it do not allocate); else
  const bool x_p_holds = hard_.C.rows() == 0 ||
                         rows_hold(hard_.C, hard_.l, hard_.u, x_bar, nullptr, qps);
  const bool ready0 = W0.solver_ready && W0.solver.workspace().n == W0.Z.cols() &&
                      W0.solver.workspace().m_i == hard_.C.rows();
  if (hard_.C.rows() > 0 && (!x_p_holds || !ready0)) {
    // min ½‖v‖² over l₀ − C₀ x_p ≤ C₀ Z₀ v ≤ u₀ − C₀ x_p; a row that Z₀ leaves fixed must hold
    // at x_p (within redundant_tolerance), else the full QP in x decides
    const int d = static_cast<int>(W0.Z.cols());
    const Eigen::Index m_c = hard_.C.rows();
    QpProblem& qp = W0.qp;
    qp.H.setIdentity(d, d);
    qp.g.setZero(d);
    qp.A.resize(0, d);
    qp.b.resize(0);
    qp.C.resize(m_c, d);
    qp.C.noalias() = hard_.C * W0.Z;
    W0.Cx.resize(m_c);
    W0.Cx.noalias() = hard_.C * x_bar;
    qp.l = hard_.l - W0.Cx;
    qp.u = hard_.u - W0.Cx;
    bool fixed_violated = false;
    for (Eigen::Index i = 0; i < m_c; ++i) {
      if (qp.C.row(i).norm() > 1e-12 * std::max(1.0, hard_.C.row(i).norm())) continue;
      const double tol = qps.redundant_tolerance;
      fixed_violated = fixed_violated || qp.l(i) > tol * std::max(1.0, std::abs(hard_.l(i))) ||
                       qp.u(i) < -tol * std::max(1.0, std::abs(hard_.u(i)));
      qp.C.row(i).setZero();
      qp.l(i) = -kInf;
      qp.u(i) = kInf;
    }
    bool solved = false;
    if (!fixed_violated && d > 0) {
      W0.qp_settings = qps;
      load_qp(W0);
      const QpResult& r = solve_warm(W0);
      if (!x_p_holds) {  // (a set-up pass is not counted)
        ++res.qp_solves;
        res.iterations += r.iterations;
      }
      W0.previous = r.active_set;
      if (r.status == QpStatus::Optimal && !x_p_holds) x_bar.noalias() += W0.Z * r.x;
      solved = r.status == QpStatus::Optimal;
    } else if (!fixed_violated) {
      solved = true;  // d = 0: x_p is the only point, and every row is fixed and holds
    }
    if (!solved &&
        !x_p_holds) {  // the full QP in x (with its own tolerances) confirms or finds a point
      QpProblem& full = W0.full_qp;
      full.H.setIdentity(n, n);
      full.g.setZero(n);
      full.A = hard_.A;
      full.b = hard_.b;
      full.C = hard_.C;
      full.l = hard_.l;
      full.u = hard_.u;
      W0.full_solver.setup(full, qps);
      const QpResult& r = W0.full_solver.solve();
      ++res.qp_solves;
      res.iterations += r.iterations;
      if (r.status != QpStatus::Optimal)
        return fail(0, r.status, std::string("hard constraints: ") + r.message);
      x_bar = r.x;
    }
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
    level_decompose(W, W.M, W.r, settings_.rank_tolerance);
    res.rank(k) = W.rank;
    Eigen::VectorXd& gamma = W.gamma;
    gamma.setZero(d);

    // v = M⁺ r (truncated pseudo-inverse), γ_i = (Uᵀr)_i / σ_i: the optimum when no
    // inequality binds, (6)
    gamma.head(W.rank) = W.c;
    W.T.triangularView<Eigen::Lower>().solveInPlace(gamma.head(W.rank));
    bool exact = true;
    if (m_c > 0 || m_G > 0) {
      W.Vgamma.resize(d);
      W.Vgamma.noalias() = W.V * gamma;
      tmp_n_.resize(n);
      tmp_n_.noalias() = Z * W.Vgamma;
      tmp_n_ += x_bar;
      exact = rows_hold(G_.topRows(m_G), G_lo_.head(m_G), G_hi_.head(m_G), tmp_n_, &x_bar, qps) &&
              rows_hold(L.C, L.l, L.u, tmp_n_, nullptr, qps);
    }
    // the QP where γ breaks an inequality, and once per shape to set its solver up
    const bool ready = W.solver_ready && W.solver.workspace().n == d + m_c &&
                       W.solver.workspace().m_i == m_G + m_c;
    if ((!exact || !ready) && d + m_c > 0 && m_G + m_c > 0) {
      W.ZV.resize(n, d);
      W.ZV.noalias() = Z * W.V;
      // rows of (4) that still depend on v; the others are fixed (within tolerance) by x̄ and
      // enter the QP as free rows (zero normal, infinite bounds), which keeps its shape
      W.GZ.resize(m_G, d);
      W.GZ.noalias() = G_.topRows(m_G) * W.ZV;
      const int nv = d + m_c;
      const int rk = W.rank;
      // H = [TᵀT 0; 0 0] + ε I in γ, scaled by its largest diagonal entry
      const double h_max = rk > 0 ? W.T.colwise().squaredNorm().maxCoeff() : 0.0;
      const double eps = settings_.regularization * std::max(1.0, h_max);
      QpProblem& qp = W.qp;
      qp.H.setIdentity(nv, nv);
      qp.H.topLeftCorner(d, d).setZero();
      qp.H.topLeftCorner(rk, rk).noalias() = W.T.transpose() * W.T;
      qp.H.diagonal().head(d).array() += eps;
      qp.g.setZero(nv);
      W.g_task.setZero(d);
      W.g_task.head(rk).noalias() = -W.T.transpose() * W.c;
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
      const QpResult* qr = &solve_warm(W);
      if (!exact) {  // (a set-up pass is not counted)
        ++res.qp_solves;
        res.iterations += qr->iterations;
      }
      W.previous = qr->active_set;
      W.g = qp.g;  // (sized here on the set-up pass too)
      W.gamma_prev.resize(d);
      W.warm.resize(qr->active_set.size());
      if (!exact) {  // else set up only: γ = Σ⁺ c stands
        if (qr->status != QpStatus::Optimal) return fail(k + 1, qr->status, qr->message);
        // proximal iterations: g ← g_task − ε γ_prev, until the change stops shrinking
        const Eigen::VectorXd b_empty;
        double last_change = kInf;
        for (int it = 0; it < settings_.max_proximal_iterations && d > 0; ++it) {
          W.gamma_prev = qr->x.head(d);
          W.g.head(d) = W.g_task - eps * W.gamma_prev;
          W.solver.update(W.g, b_empty, qp.l, qp.u);
          W.warm = qr->active_set;
          qr = &W.solver.solve(W.warm);
          ++res.qp_solves;
          res.iterations += qr->iterations;
          if (qr->status != QpStatus::Optimal) return fail(k + 1, qr->status, qr->message);
          const double change = (qr->x.head(d) - W.gamma_prev).lpNorm<Eigen::Infinity>();
          if (change <= settings_.proximal_tolerance *
                            std::max(1.0, qr->x.head(d).lpNorm<Eigen::Infinity>()) ||
              change > 0.5 * last_change)
            break;
          last_change = change;
        }
        W.previous = qr->active_set;
        gamma = qr->x.head(d);
        W.w = qr->x.tail(m_c);
      }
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
