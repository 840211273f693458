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

// Normalizes an empty part to 0×n and validates the rest.
void check_level(int k, int n, HqpLevel& L) {
  if (L.b.size() == 0) {
    if (L.A.rows() != 0)
      throw SizeError(level_name(k, "A") + ": expected 0 rows (b is empty), got " +
                      std::to_string(L.A.rows()));
    L.A.resize(0, n);
  } else {
    const std::string a = level_name(k, "A");
    if (L.A.rows() != L.b.size())
      throw SizeError(a + ": expected " + std::to_string(L.b.size()) + " rows, got " +
                      std::to_string(L.A.rows()));
    if (L.A.cols() != n)
      throw SizeError(a + ": expected " + std::to_string(n) + " columns, got " +
                      std::to_string(L.A.cols()));
    check_finite(a.c_str(), L.A);
    check_finite(level_name(k, "b").c_str(), L.b);
  }
  check_size(level_name(k, "u").c_str(), L.u.size(), L.l.size());
  if (L.l.size() == 0) {
    if (L.C.rows() != 0)
      throw SizeError(level_name(k, "C") + ": expected 0 rows (l is empty), got " +
                      std::to_string(L.C.rows()));
    L.C.resize(0, n);
    return;
  }
  const std::string c = level_name(k, "C");
  if (L.C.rows() != L.l.size())
    throw SizeError(c + ": expected " + std::to_string(L.l.size()) + " rows, got " +
                    std::to_string(L.C.rows()));
  if (L.C.cols() != n)
    throw SizeError(c + ": expected " + std::to_string(n) + " columns, got " +
                    std::to_string(L.C.cols()));
  check_finite(c.c_str(), L.C);
  for (Eigen::Index i = 0; i < L.l.size(); ++i) {
    if (std::isnan(L.l(i)) || std::isnan(L.u(i)) || L.l(i) == kInf || L.u(i) == -kInf ||
        L.l(i) > L.u(i))
      throw DomainError(level_name(k, "l") + ": entry " + std::to_string(i) + " (" +
                        std::to_string(L.l(i)) + ") and u (" + std::to_string(L.u(i)) +
                        ") do not form a bound interval");
  }
}

// SVD of a level's projected task M = A_k Z (m×d): M = U Σ Vᵀ with the full V (d×d),
// σ zero-padded to d entries, Uᵀr for the target r, and the numerical rank.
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

}  // namespace

void HierarchicalQp::setup(int n, const HqpLevel& hard, const std::vector<HqpLevel>& levels,
                           const HqpSettings& settings) {
  if (n < 1) throw SizeError("n: expected at least 1 variable, got " + std::to_string(n));
  if (!(settings.regularization > 0.0))
    throw DomainError("HqpSettings::regularization: must be > 0, got " +
                      std::to_string(settings.regularization));
  n_ = 0;
  hard_ = hard;
  levels_ = levels;
  check_level(0, n, hard_);
  for (std::size_t k = 0; k < levels_.size(); ++k) check_level(static_cast<int>(k + 1), n, levels_[k]);
  settings_ = settings;
  n_ = n;
  result_ = HqpResult();
}

const HqpResult& HierarchicalQp::solve() {
  HqpResult& res = result_;
  res = HqpResult();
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
  const auto fail = [&](int level, QpStatus status, const std::string& why) -> const HqpResult& {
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
  Eigen::MatrixXd Z;
  {
    const LevelSvd s0 = level_svd(hard_.A, Eigen::VectorXd::Zero(hard_.A.rows()),
                                  settings_.rank_tolerance);
    Z = s0.V.rightCols(n - s0.rank);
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
        qp.l(j) = G_lo(i) - Gx;
        qp.u(j) = G_hi(i) - Gx;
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

}  // namespace rodyn
