#pragma once
/// The dense convex QP handed to every rodyn QP solver: problem data, settings, status and
/// result (docs/qp.md).
///
///   minimize   ½ xᵀ H x + gᵀ x
///   subject to A x = b                 (m_e equality rows)
///              l ≤ C x ≤ u             (m_i two-sided inequality rows, ±∞ = no bound)
///              x_lower ≤ x ≤ x_upper   (optional box, ±∞ = no bound)
///
/// Multiplier signs (one convention for all solvers): the Lagrangian is
///   ℒ = ½ xᵀHx + gᵀx + yᵀ(A x − b) + zᵀ(C x − clamp) + z_boxᵀ(x − clamp)
/// so that stationarity reads  H x + g + Aᵀ y + Cᵀ z + z_box = 0,  and
///   z_i > 0  ⇔ the upper bound u_i is active,  z_i < 0  ⇔ the lower bound l_i is active,
///   z_i = 0 for an inactive row (complementarity); likewise for z_box.

#include <Eigen/Core>
#include <string>

namespace rodyn {

/// Data of  min ½ xᵀHx + gᵀx  s.t.  A x = b,  l ≤ C x ≤ u,  x_lower ≤ x ≤ x_upper.
/// n = g.size() variables. A and C may be empty (0 rows; a default-constructed 0×0 matrix
/// counts as "no rows"); x_lower/x_upper are either both empty (no box) or both of length n.
/// l may hold −∞ and u +∞ (that side unbounded); l_i = u_i is allowed (an equality written as
/// an inequality row).
struct QpProblem {
  Eigen::MatrixXd H;        ///< (n×n) symmetric positive definite Hessian
  Eigen::VectorXd g;        ///< (n) linear cost
  Eigen::MatrixXd A;        ///< (m_e×n) equality rows
  Eigen::VectorXd b;        ///< (m_e) equality right-hand side
  Eigen::MatrixXd C;        ///< (m_i×n) inequality rows
  Eigen::VectorXd l;        ///< (m_i) lower bounds of C x, −∞ allowed
  Eigen::VectorXd u;        ///< (m_i) upper bounds of C x, +∞ allowed
  Eigen::VectorXd x_lower;  ///< (n or empty) lower bounds of x, −∞ allowed
  Eigen::VectorXd x_upper;  ///< (n or empty) upper bounds of x, +∞ allowed
};

/// Solver settings. Every tolerance is explicit; defaults are for well-scaled problems
/// (entries of H, A, C of order 1).
struct QpSettings {
  /// Most active-set changes (one added or dropped constraint each) before giving up with
  /// QpStatus::MaxIterations; ≤ 0 means 10·(n + m_e + m_i + box rows) + 10.
  int max_iterations = 0;
  /// A bound is violated when l_i − C_i x > primal_tolerance · max(1, |l_i|) (same for u_i,
  /// box and equalities); the reported solution satisfies every bound to this tolerance, except
  /// as redundant_tolerance says.
  double primal_tolerance = 1e-10;
  /// A violated bound whose normal depends on the active constraints (so they fix its value)
  /// and that no active inequality can be released for is rounding, not infeasibility, when
  /// its violation is at most redundant_tolerance · max(1, |l_i|): it is then left inactive
  /// (degenerate duplicated or implied rows). Larger violations give QpStatus::Infeasible.
  double redundant_tolerance = 1e-7;
  /// A constraint normal n is linearly dependent on the active ones when the part of L⁻¹n
  /// orthogonal to them is below dependency_tolerance · ‖L⁻¹n‖ (H = L Lᵀ).
  double dependency_tolerance = 1e-11;
  /// Warm start: a given active constraint whose multiplier comes out below −dual_tolerance
  /// (wrong sign) is dropped from the warm set.
  double dual_tolerance = 1e-12;
};

/// Outcome of a solve. Expected numerical outcomes are statuses, never exceptions.
enum class QpStatus {
  Optimal,        ///< KKT conditions hold to the tolerances
  Infeasible,     ///< no x satisfies the constraints (certified by the dual active-set step)
  MaxIterations,  ///< QpSettings::max_iterations reached; x is the last dual-feasible iterate
  NotConvex,      ///< H is not (numerically) positive definite; message says why
  NotSetUp        ///< solve() called before a successful setup()
};

/// "Optimal", "Infeasible", ...
const char* to_string(QpStatus status);

/// Values of QpResult::active_set entries (and of a warm-start active set).
enum ActiveBound : int {
  kLowerActive = -1,  ///< l_i ≤ C_i x holds with equality (z_i ≤ 0)
  kInactive = 0,      ///< neither bound active (z_i = 0)
  kUpperActive = 1    ///< C_i x ≤ u_i holds with equality (z_i ≥ 0)
};

/// Result of a solve; sized by setup(), filled by solve() without allocation.
struct QpResult {
  QpStatus status = QpStatus::NotSetUp;
  Eigen::VectorXd x;      ///< (n) primal solution
  Eigen::VectorXd y;      ///< (m_e) equality multipliers (stationarity sign above)
  Eigen::VectorXd z;      ///< (m_i) inequality multipliers: > 0 upper active, < 0 lower active
  Eigen::VectorXd z_box;  ///< (n or empty) box multipliers, same sign rule
  /// (m_i + n_box) ActiveBound per inequality row, rows of C first, then box rows x_0..x_{n−1};
  /// pass it back to solve(warm_start) for a warm start.
  Eigen::VectorXi active_set;
  int iterations = 0;            ///< active-set changes of the main loop (adds + drops)
  double primal_residual = 0.0;  ///< max(‖A x − b‖∞, largest bound violation of C x and x)
  double dual_residual = 0.0;    ///< ‖H x + g + Aᵀ y + Cᵀ z + z_box‖∞
  double objective = 0.0;        ///< ½ xᵀHx + gᵀx
  /// Empty when Optimal; otherwise a fixed sentence naming the reason (capacity reserved by
  /// setup(), so solve() assigns it without allocating).
  std::string message;
};

}  // namespace rodyn
