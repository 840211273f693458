#pragma once
/// Abstract QP solver: the seam behind which rodyn's own DenseQpSolver sits today and a
/// packaged solver (OSQP, ProxSuite, qpOASES, …) could sit later (DESIGN.md "Dependencies").

#include <Eigen/Core>

#include "rodyn/qp/qp_problem.hpp"

namespace rodyn {

/// setup / update / solve / result split (STYLE.md §2, as OSQP and ProxSuite): setup()
/// validates and allocates, update() and solve() do neither.
class QpSolver {
 public:
  virtual ~QpSolver() = default;

  /// Validates `problem` and sizes the workspace and the result.
  /// @throws SizeError (naming the field: "C: expected 7 columns, got 6"), DomainError
  ///         (non-finite data, NaN bounds, l_i > u_i, l_i = +∞ or u_i = −∞).
  /// A Hessian that is not positive definite is not an exception: result().status becomes
  /// QpStatus::NotConvex with a message, and solve() returns it unchanged.
  virtual void setup(const QpProblem& problem, const QpSettings& settings = QpSettings()) = 0;

  /// Replaces the vectors of a set-up problem (same H, A, C): g (n), b (m_e), l, u (m_i).
  /// No heap allocation. @throws SizeError, DomainError as setup(); StateError before setup().
  virtual void update(const Eigen::Ref<const Eigen::VectorXd>& g,
                      const Eigen::Ref<const Eigen::VectorXd>& b,
                      const Eigen::Ref<const Eigen::VectorXd>& l,
                      const Eigen::Ref<const Eigen::VectorXd>& u) = 0;

  /// Replaces the whole problem by one of the same dimensions (n, m_e, m_i, box) — for
  /// matrices that change every control cycle, such as M(q) in inverse dynamics — and
  /// refactorizes it in the storage of setup(). No heap allocation.
  /// @throws StateError before setup(), SizeError when a dimension differs, DomainError as
  ///         setup(); after a throw the previous problem stays set up.
  virtual void update(const QpProblem& problem) = 0;

  /// Solves from scratch (cold start). No heap allocation.
  virtual const QpResult& solve() = 0;

  /// Solves starting from a guessed active set (QpResult::active_set layout). No heap
  /// allocation. @throws SizeError if warm_start has the wrong length.
  virtual const QpResult& solve(const Eigen::Ref<const Eigen::VectorXi>& warm_start) = 0;

  /// The result of the last solve (status NotSetUp before any).
  virtual const QpResult& result() const = 0;
};

}  // namespace rodyn
