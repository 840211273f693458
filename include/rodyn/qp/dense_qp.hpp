#pragma once
/// Dense strictly convex QP solver: the Goldfarb–Idnani dual active-set method.

#include <Eigen/Core>

#include "rodyn/qp/qp_problem.hpp"
#include "rodyn/qp/qp_solver.hpp"

namespace rodyn {

/// Everything DenseQpSolver::solve() touches, sized once by setup() (plain fields; read them
/// for diagnostics, do not resize them). In the Goldfarb–Idnani factorization the active
/// normals N (n×q) satisfy  L⁻¹ N = Q [R; 0],  J = L⁻ᵀ Q,  with H = L Lᵀ.
struct QpWorkspace {
  int n = 0;                     ///< variables
  int m_e = 0;                   ///< equality rows
  int m_i = 0;                   ///< rows of C
  int n_box = 0;                 ///< box rows (0 or n)
  Eigen::MatrixXd H, A_T, C_T;   ///< problem copies: H (n×n), Aᵀ (n×m_e), Cᵀ (n×m_i)
  Eigen::VectorXd g, b, lo, hi;  ///< g, b, and bounds of [C; I] (m_i + n_box)
  Eigen::MatrixXd L;             ///< (n×n) Cholesky factor of H (lower)
  Eigen::MatrixXd J0;            ///< (n×n) L⁻ᵀ
  Eigen::MatrixXd J_eq, R_eq;    ///< (n×n) J and R with the equalities active (from setup)
  int q_eq = 0;                  ///< independent equalities (active in every solve)
  Eigen::MatrixXd J;             ///< (n×n) current J = L⁻ᵀ Q
  Eigen::MatrixXd R;             ///< (n×n) upper-triangular R (top-left q×q used)
  Eigen::VectorXd x, d, step, r, mult, tmp;  ///< (n) iterate and step vectors
  Eigen::VectorXi active;       ///< (n) constraint id per active position (see dense_qp.cpp)
  int q = 0;                    ///< number of active constraints
  Eigen::VectorXi state;        ///< (m_i + n_box) ActiveBound of each inequality row
  Eigen::VectorXi warm;         ///< (m_i + n_box) working copy of a warm-start set
  Eigen::VectorXi eq_position;  ///< (m_e) active position of each equality, −1 if dependent
};

/// Dense QP solver for strictly convex problems (H ≻ 0), Goldfarb–Idnani dual active set:
/// starts at the minimum subject to the equalities (their factorization depends on H and A
/// only and is computed by setup(); rows dependent on earlier ones are skipped and must hold
/// at that point, else Infeasible), then
/// repeatedly adds the most violated inequality, dropping active inequalities whose
/// multiplier would change sign, until every bound holds (Optimal) or a violated constraint
/// cannot be satisfied (Infeasible). Every iterate is dual feasible; the primal error falls.
/// Ref: [Goldfarb & Idnani 1983], [Powell 1985 (QL)], docs/qp.md.
/// Cost: setup and the full update O(n³ + n(m_e + m_i)); each active-set change O(n²) plus
/// O(n m_i) for the violation scan. solve() and both update()s do no heap allocation.
class DenseQpSolver final : public QpSolver {
 public:
  DenseQpSolver() = default;
  /// setup(problem, settings).
  explicit DenseQpSolver(const QpProblem& problem, const QpSettings& settings = QpSettings());

  void setup(const QpProblem& problem, const QpSettings& settings = QpSettings()) override;
  void update(const Eigen::Ref<const Eigen::VectorXd>& g,
              const Eigen::Ref<const Eigen::VectorXd>& b,
              const Eigen::Ref<const Eigen::VectorXd>& l,
              const Eigen::Ref<const Eigen::VectorXd>& u) override;
  /// Replaces the whole problem (H, g, A, b, C, l, u and the box) by one of the same
  /// dimensions (n, m_e, m_i, box present or not) and refactorizes it into the storage
  /// sized by setup(): H = L Lᵀ, J₀ = L⁻ᵀ, and the equalities' part of L⁻¹Aᵀ = Q R.
  /// The result equals setup(problem, settings()) bit for bit. No heap allocation (except
  /// for the message of a NotConvex Hessian). Keeps the settings of setup().
  /// @throws StateError before setup(); SizeError when a dimension differs (naming it),
  ///         DomainError as setup() — a throw leaves the previous problem set up.
  void update(const QpProblem& problem) override;
  /// update(problem) with new settings (max_iterations ≤ 0 selects the default again).
  void update(const QpProblem& problem, const QpSettings& settings);
  const QpResult& solve() override;
  /// Warm start: the equalities and the rows marked kLowerActive/kUpperActive in warm_start
  /// are made active first (an equality-constrained solve); rows whose multiplier then has the
  /// wrong sign are dropped from the guess and the guess is refactored, rows linearly dependent
  /// on earlier ones are skipped; the main loop then runs as for a cold start. With the optimal
  /// active set of a nondegenerate problem it ends after 0 main-loop iterations.
  const QpResult& solve(const Eigen::Ref<const Eigen::VectorXi>& warm_start) override;
  const QpResult& result() const override { return result_; }

  const QpSettings& settings() const { return settings_; }
  const QpWorkspace& workspace() const { return ws_; }

 private:
  void validate(const QpProblem& problem);  // throws; touches nothing
  void load(const QpProblem& problem);      // copies and factorizes (sizes from problem)
  const QpResult& run(bool warm);
  void reset_factorization();
  bool add_constraint();  // appends the constraint whose d = Jᵀn is in ws_.d
  void drop_constraint(int position);
  void constraint_normal_product(int id);  // ws_.d = Jᵀ n_id
  double constraint_slack(int id) const;   // n_idᵀ x − b_id (≥ 0 when satisfied)
  void compute_step();                     // ws_.step = J₂ d₂, ws_.r = R⁻¹ d₁
  void finish(QpStatus status, const char* message);

  QpSettings settings_;
  QpWorkspace ws_;
  QpResult result_;
  bool convex_ = false;
};

/// One-shot convenience: DenseQpSolver(problem, settings).solve() (allocates).
/// @throws as QpSolver::setup()
QpResult solve_qp(const QpProblem& problem, const QpSettings& settings = QpSettings());

}  // namespace rodyn
