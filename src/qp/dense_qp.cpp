#include "rodyn/qp/dense_qp.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "rodyn/core/check.hpp"
#include "rodyn/core/error.hpp"

// Goldfarb–Idnani dual active-set method [Goldfarb & Idnani 1983].
//
// Every constraint is written one-sided, nᵀx ≥ β (an equality nᵀx = β is kept active):
//   equality e            n = a_e,   β = b_e                   id = e
//   lower side of row i   n = c_i,   β = l_i                   id = m_e + 2 i
//   upper side of row i   n = −c_i,  β = −u_i                  id = m_e + 2 i + 1
// where the rows i run over [C; I] (box rows last). With the active normals N (n×q) and
// multipliers μ (q) the iterate is the minimum of ½xᵀHx + gᵀx on the active set:
//   H x + g = N μ,   μ_k ≥ 0 for active inequalities.                          (1)
// Factorization, H = L Lᵀ:  L⁻¹ N = Q [R; 0],  J = L⁻ᵀ Q = [J₁ J₂] (J₁: q columns).  (2)
// For a violated constraint p (slack s = n_pᵀx − β_p < 0):
//   d = Jᵀ n_p,   z = J₂ d₂ (primal step),   r = R⁻¹ d₁ (dual step)          (3)
//   t₁ = min { μ_k / r_k : k active inequality, r_k > 0 }   (partial step, drops k)
//   t₂ = −s / (zᵀ n_p),  zᵀ n_p = ‖d₂‖²                       (full step, adds p)
//   x ← x + t z,   μ ← μ − t r,   μ_p ← μ_p + t,   t = min(t₁, t₂)           (4)
// z = 0 and no t₁: p cannot be satisfied without violating (1) → infeasible [GI83, §3].
// Adding p: Givens rotations zero d(n−1) … d(q+1) (applied to J's columns), then R's new
// column is d(0..q). Dropping position k: delete R's column k and restore triangularity with
// Givens rotations on rows k… (applied to J's columns k… as well).
// Stationarity of the result in rodyn's sign convention (qp_problem.hpp):
//   H x + g + Aᵀy + Cᵀz = 0  ⇒  y_e = −μ_e,  z_i = −μ (lower active),  z_i = +μ (upper).

namespace rodyn {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void check_matrix(const char* what, const Eigen::MatrixXd& M, Eigen::Index rows,
                  Eigen::Index cols) {
  if (M.rows() != rows)
    throw SizeError(std::string(what) + ": expected " + std::to_string(rows) + " rows, got " +
                    std::to_string(M.rows()));
  if (M.cols() != cols)
    throw SizeError(std::string(what) + ": expected " + std::to_string(cols) + " columns, got " +
                    std::to_string(M.cols()));
  check_finite(what, M);
}

// Bounds may be infinite (l = −∞, u = +∞), never NaN, never l > u, l = +∞ or u = −∞.
void check_bounds(const char* lname, const char* uname, const Eigen::Ref<const Eigen::VectorXd>& l,
                  const Eigen::Ref<const Eigen::VectorXd>& u) {
  for (Eigen::Index i = 0; i < l.size(); ++i) {
    const double li = l(i), ui = u(i);
    if (std::isnan(li) || li == kInf)
      throw DomainError(std::string(lname) + ": entry " + std::to_string(i) + " is " +
                        std::to_string(li) + " (must be finite or -inf)");
    if (std::isnan(ui) || ui == -kInf)
      throw DomainError(std::string(uname) + ": entry " + std::to_string(i) + " is " +
                        std::to_string(ui) + " (must be finite or +inf)");
    if (li > ui)
      throw DomainError(std::string(lname) + ": entry " + std::to_string(i) + " (" +
                        std::to_string(li) + ") exceeds " + uname + " (" + std::to_string(ui) +
                        ")");
  }
}

double scale(double v) { return std::max(1.0, std::abs(v)); }

/// Internal ActiveBound value during a solve: an inactive row whose value the active rows fix
/// and that they satisfy to within QpSettings::redundant_tolerance (reported as kInactive).
constexpr int kRedundant = 2;

}  // namespace

const char* to_string(QpStatus status) {
  switch (status) {
    case QpStatus::Optimal: return "Optimal";
    case QpStatus::Infeasible: return "Infeasible";
    case QpStatus::MaxIterations: return "MaxIterations";
    case QpStatus::NotConvex: return "NotConvex";
    case QpStatus::NotSetUp: return "NotSetUp";
  }
  return "Unknown";
}

DenseQpSolver::DenseQpSolver(const QpProblem& problem, const QpSettings& settings) {
  setup(problem, settings);
}

void DenseQpSolver::validate(const QpProblem& p) {
  const Eigen::Index n = p.g.size();
  if (n < 1) throw SizeError("g: expected at least 1 entry, got 0");
  check_finite("g", p.g);
  check_matrix("H", p.H, n, n);
  const Eigen::Index m_e = p.b.size();
  if (m_e == 0) {
    if (p.A.rows() != 0)
      throw SizeError("A: expected 0 rows (b is empty), got " + std::to_string(p.A.rows()));
  } else {
    check_matrix("A", p.A, m_e, n);
    check_finite("b", p.b);
  }
  const Eigen::Index m_i = p.l.size();
  check_size("u", p.u.size(), m_i);
  if (m_i == 0) {
    if (p.C.rows() != 0)
      throw SizeError("C: expected 0 rows (l is empty), got " + std::to_string(p.C.rows()));
  } else {
    check_matrix("C", p.C, m_i, n);
    check_bounds("l", "u", p.l, p.u);
  }
  const Eigen::Index n_box = p.x_lower.size();
  if (n_box != 0 || p.x_upper.size() != 0) {
    check_size("x_lower", n_box, n);
    check_size("x_upper", p.x_upper.size(), n);
    check_bounds("x_lower", "x_upper", p.x_lower, p.x_upper);
  }
  // symmetry, within rounding of a product such as JᵀJ
  const double H_scale = std::max(1.0, p.H.cwiseAbs().maxCoeff());
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = j + 1; i < n; ++i)
      if (std::abs(p.H(i, j) - p.H(j, i)) > 1e-10 * H_scale)
        throw DomainError("H: not symmetric, H(" + std::to_string(i) + "," + std::to_string(j) +
                          ") = " + std::to_string(p.H(i, j)) + " but H(" + std::to_string(j) + "," +
                          std::to_string(i) + ") = " + std::to_string(p.H(j, i)));
}

void DenseQpSolver::setup(const QpProblem& p, const QpSettings& settings) {
  // a failed validation leaves the solver not set up; buffers are kept for reuse
  convex_ = false;
  ws_.n = 0;
  result_.status = QpStatus::NotSetUp;
  result_.message.clear();
  validate(p);
  settings_ = settings;
  load(p);
}

void DenseQpSolver::update(const QpProblem& p) { update(p, settings_); }

void DenseQpSolver::update(const QpProblem& p, const QpSettings& settings) {
  if (ws_.n == 0) throw StateError("DenseQpSolver::update: setup() has not been called");
  const auto same = [](const char* what, Eigen::Index got, int expected) {
    if (got != expected)
      throw SizeError(std::string("DenseQpSolver::update: ") + what + " changed from " +
                      std::to_string(expected) + " to " + std::to_string(got) +
                      " (same dimensions required; call setup() for a new shape)");
  };
  same("n = g.size()", p.g.size(), ws_.n);
  same("m_e = b.size()", p.b.size(), ws_.m_e);
  same("m_i = l.size()", p.l.size(), ws_.m_i);
  same("n_box = x_lower.size()", p.x_lower.size(), ws_.n_box);
  validate(p);  // throws before anything changes: the previous problem stays set up
  const QpSettings s = settings;  // settings may alias settings_
  settings_ = s;
  convex_ = false;
  load(p);
}

void DenseQpSolver::load(const QpProblem& p) {
  // every buffer keeps its size when the dimensions repeat (Eigen resizes are then no-ops),
  // so that update() allocates nothing
  const Eigen::Index n = p.g.size(), m_e = p.b.size(), m_i = p.l.size(), n_box = p.x_lower.size();
  QpWorkspace& w = ws_;
  w.n = static_cast<int>(n);
  w.m_e = static_cast<int>(m_e);
  w.m_i = static_cast<int>(m_i);
  w.n_box = static_cast<int>(n_box);
  const Eigen::Index m_tot = m_i + n_box;
  w.H = 0.5 * (p.H + p.H.transpose());
  w.g = p.g;
  w.A_T.resize(n, m_e);
  if (m_e > 0) w.A_T = p.A.transpose();
  w.b = p.b;
  w.C_T.resize(n, m_i);
  if (m_i > 0) w.C_T = p.C.transpose();
  w.lo.resize(m_tot);
  w.hi.resize(m_tot);
  w.lo.head(m_i) = p.l;
  w.hi.head(m_i) = p.u;
  if (n_box > 0) {
    w.lo.tail(n_box) = p.x_lower;
    w.hi.tail(n_box) = p.x_upper;
  }
  w.L.setZero(n, n);
  w.J0.setZero(n, n);
  w.J.setZero(n, n);
  w.R.setZero(n, n);
  w.x.setZero(n);
  w.d.setZero(n);
  w.step.setZero(n);
  w.r.setZero(n);
  w.mult.setZero(n);
  w.tmp.setZero(n);
  w.active.setConstant(n, -1);
  w.state.setZero(m_tot);
  w.warm.setZero(m_tot);
  w.eq_position.setConstant(m_e, -1);
  if (settings_.max_iterations <= 0)
    settings_.max_iterations = static_cast<int>(10 * (n + m_e + m_tot) + 10);

  result_.x.setZero(n);
  result_.y.setZero(m_e);
  result_.z.setZero(m_i);
  result_.z_box.setZero(n_box);
  result_.active_set.setZero(m_tot);
  result_.message.reserve(160);

  // H = L Lᵀ; positive definite within rounding, or NotConvex
  w.L = w.H;
  const Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(w.L);  // in place, lower triangle
  const double max_diag = w.H.diagonal().cwiseAbs().maxCoeff();
  bool spd = llt.info() == Eigen::Success;
  if (spd) {
    w.L.triangularView<Eigen::StrictlyUpper>().setZero();
    const double min_pivot = w.L.diagonal().minCoeff();
    spd = min_pivot * min_pivot > static_cast<double>(n) * 1e-16 * std::max(max_diag, 1e-300);
  }
  if (!spd) {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(w.H, Eigen::EigenvaluesOnly);
    std::ostringstream os;
    os << "H is not positive definite: smallest eigenvalue " << eig.eigenvalues()(0) << ", largest "
       << eig.eigenvalues()(n - 1)
       << " (DenseQpSolver needs a strictly convex QP; add regularization)";
    result_.status = QpStatus::NotConvex;
    result_.message = os.str();
    return;
  }
  // J₀ = L⁻ᵀ, so that H⁻¹ = J₀ J₀ᵀ
  w.J0.setIdentity();
  w.L.transpose().triangularView<Eigen::Upper>().solveInPlace(w.J0);
  // the equalities' part of the factorization (2): independent of g and b
  w.J = w.J0;
  w.q = 0;
  for (int e = 0; e < w.m_e; ++e) {
    constraint_normal_product(e);
    const double d2 = w.q < w.n ? w.d.tail(w.n - w.q).norm() : 0.0;
    if (d2 <= settings_.dependency_tolerance * w.d.norm()) continue;  // checked in solve()
    w.active(w.q) = e;
    w.eq_position(e) = w.q;
    add_constraint();
  }
  w.q_eq = w.q;
  w.J_eq = w.J;
  w.R_eq = w.R;
  convex_ = true;
}

void DenseQpSolver::update(const Eigen::Ref<const Eigen::VectorXd>& g,
                           const Eigen::Ref<const Eigen::VectorXd>& b,
                           const Eigen::Ref<const Eigen::VectorXd>& l,
                           const Eigen::Ref<const Eigen::VectorXd>& u) {
  if (ws_.n == 0) throw StateError("DenseQpSolver::update: setup() has not been called");
  check_vector("g", g, ws_.n);
  check_vector("b", b, ws_.m_e);
  check_size("l", l.size(), ws_.m_i);
  check_size("u", u.size(), ws_.m_i);
  check_bounds("l", "u", l, u);
  ws_.g = g;
  ws_.b = b;
  ws_.lo.head(ws_.m_i) = l;
  ws_.hi.head(ws_.m_i) = u;
}

const QpResult& DenseQpSolver::solve() { return run(false); }

const QpResult& DenseQpSolver::solve(const Eigen::Ref<const Eigen::VectorXi>& warm_start) {
  if (ws_.n == 0) return run(false);
  check_size("warm_start", warm_start.size(), ws_.m_i + ws_.n_box);
  ws_.warm = warm_start;
  return run(true);
}

void DenseQpSolver::reset_factorization() {
  // minimum subject to the equalities, from the factorization of setup() (L⁻¹Aᵀ = Q₁R):
  //   x = J₁ α − J₂ J₂ᵀ g,  Rᵀ α = b_active,  μ = R⁻¹ (α + J₁ᵀ g)      (JᵀHJ = I, AJ₁ = Rᵀ)
  QpWorkspace& w = ws_;
  const int n = w.n, q = w.q_eq;
  w.J = w.J_eq;
  w.R = w.R_eq;
  w.q = q;
  for (int k = q; k < n; ++k) w.active(k) = -1;
  w.state.setZero();
  w.tmp.noalias() = w.J.transpose() * w.g;
  for (int i = 0; i < q; ++i) {  // forward substitution Rᵀ α = b
    double s = w.b(w.active(i));
    for (int j = 0; j < i; ++j) s -= w.R(j, i) * w.r(j);
    w.r(i) = s / w.R(i, i);
  }
  if (q < n) {
    w.x.noalias() = w.J.rightCols(n - q) * w.tmp.tail(n - q);
    w.x = -w.x;
  } else {
    w.x.setZero();
  }
  if (q > 0) w.x.noalias() += w.J.leftCols(q) * w.r.head(q);
  for (int i = 0; i < q; ++i) w.r(i) += w.tmp(i);
  for (int i = q - 1; i >= 0; --i) {  // back substitution μ = R⁻¹ (α + J₁ᵀg)
    double s = w.r(i);
    for (int j = i + 1; j < q; ++j) s -= w.R(i, j) * w.mult(j);
    w.mult(i) = s / w.R(i, i);
  }
}

void DenseQpSolver::constraint_normal_product(int id) {
  QpWorkspace& w = ws_;
  if (id < w.m_e) {
    w.d.noalias() = w.J.transpose() * w.A_T.col(id);
    return;
  }
  const int row = (id - w.m_e) / 2;
  const bool upper = ((id - w.m_e) % 2) == 1;
  if (row < w.m_i) w.d.noalias() = w.J.transpose() * w.C_T.col(row);
  else w.d = w.J.row(row - w.m_i).transpose();
  if (upper) w.d = -w.d;
}

double DenseQpSolver::constraint_slack(int id) const {
  const QpWorkspace& w = ws_;
  if (id < w.m_e) return w.A_T.col(id).dot(w.x) - w.b(id);
  const int row = (id - w.m_e) / 2;
  const bool upper = ((id - w.m_e) % 2) == 1;
  const double value = row < w.m_i ? w.C_T.col(row).dot(w.x) : w.x(row - w.m_i);
  return upper ? w.hi(row) - value : value - w.lo(row);
}

void DenseQpSolver::compute_step() {
  QpWorkspace& w = ws_;
  const int n = w.n, q = w.q;
  // (3) z = J₂ d₂
  if (q < n) w.step.noalias() = w.J.rightCols(n - q) * w.d.tail(n - q);
  else w.step.setZero();
  // (3) r = R⁻¹ d₁ by back substitution
  for (int i = q - 1; i >= 0; --i) {
    double s = w.d(i);
    for (int j = i + 1; j < q; ++j) s -= w.R(i, j) * w.r(j);
    w.r(i) = s / w.R(i, i);
  }
}

bool DenseQpSolver::add_constraint() {
  QpWorkspace& w = ws_;
  const int n = w.n, q = w.q;
  // zero d(n−1) … d(q+1) into d(q) with Givens rotations G, J ← J G, d ← Gᵀ d
  for (int j = n - 1; j > q; --j) {
    const double a = w.d(j - 1), bb = w.d(j);
    if (bb == 0.0) continue;
    const double h = std::hypot(a, bb);
    const double c = a / h, s = bb / h;
    w.d(j - 1) = h;
    w.d(j) = 0.0;
    for (int k = 0; k < n; ++k) {
      const double t1 = w.J(k, j - 1), t2 = w.J(k, j);
      w.J(k, j - 1) = c * t1 + s * t2;
      w.J(k, j) = -s * t1 + c * t2;
    }
  }
  // R's new column
  for (int i = 0; i <= q; ++i) w.R(i, q) = w.d(i);
  w.q = q + 1;
  return w.d(q) != 0.0;
}

void DenseQpSolver::drop_constraint(int position) {
  QpWorkspace& w = ws_;
  const int n = w.n, q = w.q;
  const int id = w.active(position);
  if (id >= w.m_e) w.state((id - w.m_e) / 2) = kInactive;
  // a constraint marked redundant was fixed by the active set, which now shrinks: check it again
  for (int i = 0; i < w.state.size(); ++i)
    if (w.state(i) == kRedundant) w.state(i) = kInactive;
  // delete column `position` of R (R becomes upper Hessenberg from there on)
  for (int j = position; j < q - 1; ++j) {
    for (int i = 0; i <= j + 1; ++i) w.R(i, j) = w.R(i, j + 1);
    w.active(j) = w.active(j + 1);
    w.mult(j) = w.mult(j + 1);
  }
  // restore triangularity: rotate rows (j, j+1) of R and columns (j, j+1) of J
  for (int j = position; j < q - 1; ++j) {
    const double a = w.R(j, j), bb = w.R(j + 1, j);
    if (bb == 0.0) continue;
    const double h = std::hypot(a, bb);
    const double c = a / h, s = bb / h;
    w.R(j, j) = h;
    w.R(j + 1, j) = 0.0;
    for (int k = j + 1; k < q - 1; ++k) {
      const double t1 = w.R(j, k), t2 = w.R(j + 1, k);
      w.R(j, k) = c * t1 + s * t2;
      w.R(j + 1, k) = -s * t1 + c * t2;
    }
    for (int k = 0; k < n; ++k) {
      const double t1 = w.J(k, j), t2 = w.J(k, j + 1);
      w.J(k, j) = c * t1 + s * t2;
      w.J(k, j + 1) = -s * t1 + c * t2;
    }
  }
  for (int i = 0; i < q; ++i) w.R(i, q - 1) = 0.0;
  w.active(q - 1) = -1;
  w.mult(q - 1) = 0.0;
  w.q = q - 1;
}

const QpResult& DenseQpSolver::run(bool warm) {
  QpWorkspace& w = ws_;
  result_.iterations = 0;
  if (w.n == 0) {
    result_.status = QpStatus::NotSetUp;
    result_.message.assign("solve() called before setup()");
    return result_;
  }
  if (!convex_) return result_;  // NotConvex, message from setup()
  const int n = w.n, m_e = w.m_e;
  const int m_tot = w.m_i + w.n_box;
  const double tol_p = settings_.primal_tolerance;
  const double tol_dep = settings_.dependency_tolerance;

  // Forces constraint `id` active with a full step whatever the sign of its slack (equalities,
  // warm start). Returns false when its normal depends on the active ones.
  const auto force_active = [&](int id) {
    constraint_normal_product(id);
    compute_step();
    const int q = w.q;
    const double d2 = q < n ? w.d.tail(n - q).norm() : 0.0;
    if (d2 <= tol_dep * w.d.norm()) return false;
    const double t = -constraint_slack(id) / (d2 * d2);
    w.x += t * w.step;
    for (int k = 0; k < q; ++k) w.mult(k) -= t * w.r(k);
    w.mult(q) = t;
    w.active(q) = id;
    add_constraint();
    return true;
  };

  int n_eq_active = 0;
  for (int attempt = 0; attempt <= m_tot; ++attempt) {
    reset_factorization();
    // equalities are active; a dependent (skipped) row must hold as well
    for (int e = 0; e < m_e; ++e)
      if (w.eq_position(e) < 0 && std::abs(constraint_slack(e)) > tol_p * scale(w.b(e))) {
        finish(QpStatus::Infeasible, "equality rows A x = b are inconsistent");
        return result_;
      }
    n_eq_active = w.q;
    if (!warm) break;
    // warm start: the guessed rows as equalities
    for (int i = 0; i < m_tot; ++i) {
      const int side = w.warm(i);
      if (side == kInactive) continue;
      const bool upper = side > 0;
      if ((upper && w.hi(i) == kInf) || (!upper && w.lo(i) == -kInf) || w.q == n) {
        w.warm(i) = kInactive;
        continue;
      }
      if (force_active(m_e + 2 * i + (upper ? 1 : 0)))
        w.state(i) = upper ? kUpperActive : kLowerActive;
      else w.warm(i) = kInactive;
    }
    // dual feasibility of the guess: drop the most negative multiplier and refactor
    int worst = -1;
    double worst_mult = -settings_.dual_tolerance;
    for (int k = n_eq_active; k < w.q; ++k)
      if (w.mult(k) < worst_mult) {
        worst_mult = w.mult(k);
        worst = k;
      }
    if (worst < 0) break;
    w.warm((w.active(worst) - m_e) / 2) = kInactive;
  }

  // main loop: add the most violated inequality until none is violated
  int& iterations = result_.iterations;
  for (;;) {
    int p = -1;
    double worst = 0.0;
    for (int i = 0; i < m_tot; ++i) {
      if (w.state(i) != kInactive) continue;
      const double value = i < w.m_i ? w.C_T.col(i).dot(w.x) : w.x(i - w.m_i);
      const double v_lo = w.lo(i) - value, v_hi = value - w.hi(i);
      if (v_lo > tol_p * scale(w.lo(i)) && v_lo > worst) {
        worst = v_lo;
        p = m_e + 2 * i;
      }
      if (v_hi > tol_p * scale(w.hi(i)) && v_hi > worst) {
        worst = v_hi;
        p = m_e + 2 * i + 1;
      }
    }
    if (p < 0) {
      finish(QpStatus::Optimal, "");
      return result_;
    }
    double s = constraint_slack(p);
    double mult_p = 0.0;
    for (;;) {
      if (iterations >= settings_.max_iterations) {
        finish(QpStatus::MaxIterations, "maximum number of active-set changes reached");
        return result_;
      }
      constraint_normal_product(p);
      compute_step();
      const int q = w.q;
      // partial step t₁ (an active inequality's multiplier reaches zero)
      double t1 = kInf;
      int drop = -1;
      for (int k = n_eq_active; k < q; ++k)
        if (w.r(k) > 0.0 && w.mult(k) / w.r(k) < t1) {
          t1 = w.mult(k) / w.r(k);
          drop = k;
        }
      // full step t₂ (p becomes active)
      const double d2 = q < n ? w.d.tail(n - q).norm() : 0.0;
      const bool dependent = d2 <= tol_dep * w.d.norm();
      const double t2 = dependent ? kInf : -s / (d2 * d2);
      if (drop < 0 && dependent) {
        // p's value is fixed by the active constraints. A violation within the redundancy
        // tolerance is their rounding, not infeasibility: p counts as satisfied for the rest of
        // this solve (unless a drop frees its value again). Only before any dual step for p,
        // so that the multipliers are untouched.
        const int row = (p - m_e) / 2;
        const double bound = ((p - m_e) % 2) == 1 ? w.hi(row) : w.lo(row);
        if (mult_p == 0.0 && -s <= settings_.redundant_tolerance * scale(bound)) {
          w.state(row) = kRedundant;
          break;
        }
        finish(QpStatus::Infeasible, "constraints are infeasible (dual step unbounded)");
        return result_;
      }
      ++iterations;
      if (dependent) {
        // dual step only: μ ← μ − t₁ r, drop the blocking constraint, retry p
        for (int k = 0; k < q; ++k) w.mult(k) -= t1 * w.r(k);
        mult_p += t1;
        drop_constraint(drop);
        continue;
      }
      const double t = std::min(t1, t2);
      w.x += t * w.step;
      for (int k = 0; k < q; ++k) w.mult(k) -= t * w.r(k);
      mult_p += t;
      if (t2 <= t1) {
        w.mult(q) = mult_p;
        w.active(q) = p;
        add_constraint();
        w.state((p - m_e) / 2) = ((p - m_e) % 2) == 1 ? kUpperActive : kLowerActive;
        break;
      }
      drop_constraint(drop);
      s = constraint_slack(p);
    }
  }
}

void DenseQpSolver::finish(QpStatus status, const char* message) {
  QpWorkspace& w = ws_;
  QpResult& res = result_;
  const int m_e = w.m_e, m_i = w.m_i;
  res.status = status;
  res.message.assign(message);
  res.x = w.x;
  res.y.setZero();
  res.z.setZero();
  res.z_box.setZero();
  // multipliers from (1): y_e = −μ, z = −μ (lower), +μ (upper)
  for (int k = 0; k < w.q; ++k) {
    const int id = w.active(k);
    if (id < m_e) {
      res.y(id) = -w.mult(k);
      continue;
    }
    const int row = (id - m_e) / 2;
    const double zk = ((id - m_e) % 2) == 1 ? w.mult(k) : -w.mult(k);
    if (row < m_i) res.z(row) = zk;
    else res.z_box(row - m_i) = zk;
  }
  res.active_set = w.state;
  for (int i = 0; i < res.active_set.size(); ++i)
    if (res.active_set(i) == kRedundant) res.active_set(i) = kInactive;
  // objective and residuals
  w.tmp.noalias() = w.H * w.x;
  res.objective = 0.5 * w.x.dot(w.tmp) + w.g.dot(w.x);
  double primal = 0.0;
  for (int e = 0; e < m_e; ++e) primal = std::max(primal, std::abs(w.A_T.col(e).dot(w.x) - w.b(e)));
  for (int i = 0; i < m_i + w.n_box; ++i) {
    const double value = i < m_i ? w.C_T.col(i).dot(w.x) : w.x(i - m_i);
    primal = std::max({primal, w.lo(i) - value, value - w.hi(i)});
  }
  res.primal_residual = primal;
  w.tmp += w.g;
  w.tmp.noalias() += w.A_T * res.y;
  w.tmp.noalias() += w.C_T * res.z;
  if (w.n_box > 0) w.tmp += res.z_box;
  res.dual_residual = w.tmp.lpNorm<Eigen::Infinity>();
}

QpResult solve_qp(const QpProblem& problem, const QpSettings& settings) {
  DenseQpSolver solver(problem, settings);
  return solver.solve();
}

}  // namespace rodyn
