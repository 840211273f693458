#pragma once
/// Hierarchical (lexicographic) least squares with inequalities, solved level by level with
/// the dense QP solver in the null space of the higher levels (docs/qp.md).

#include <Eigen/Core>
#include <Eigen/QR>
#include <string>
#include <vector>

#include "rodyn/qp/dense_qp.hpp"
#include "rodyn/qp/qp_problem.hpp"

namespace rodyn {

/// One priority level: an equality task A x ≈ b (least squares) and an inequality task
/// l ≤ C x ≤ u (relaxed by a slack w, least squares in w). Either part may have 0 rows (an
/// empty matrix); l may hold −∞, u +∞. For the hard level 0 both parts are exact constraints.
struct HqpLevel {
  Eigen::MatrixXd A;  ///< (m_A×n) equality task rows
  Eigen::VectorXd b;  ///< (m_A) equality task target
  Eigen::MatrixXd C;  ///< (m_C×n) inequality task rows
  Eigen::VectorXd l;  ///< (m_C) lower bounds, −∞ allowed
  Eigen::VectorXd u;  ///< (m_C) upper bounds, +∞ allowed
};

/// Settings of HierarchicalQp. The regularization is explicit (STYLE.md §5).
struct HqpSettings {
  /// ε of the proximal regularization ½ ε ‖v − v_prev‖² added to each level's QP in its step
  /// v (scaled by max(1, max diag AᵀA)); it makes every level's QP strictly convex and is
  /// removed by the proximal iterations, so equality tasks are met exactly where feasible.
  double regularization = 1e-8;
  /// Proximal iterations per level (re-solves with g shifted by −ε v_prev, warm started).
  int max_proximal_iterations = 20;
  /// Stop the proximal iterations once ‖v − v_prev‖∞ ≤ proximal_tolerance · max(1, ‖v‖∞).
  double proximal_tolerance = 1e-13;
  /// A singular value σ of a level's projected task A_k Z counts as zero when
  /// σ ≤ rank_tolerance · max(1, σ_max); those directions stay free for lower levels.
  double rank_tolerance = 1e-9;
  /// Warm start across solve() calls: each level's first QP starts from the active set that
  /// level ended with in the previous solve() (when its shape repeats), as a control loop
  /// whose constraints change little from step to step wants.
  bool warm_start = true;
  /// Settings of the dense QP solved at each level.
  QpSettings qp;
};

/// Result of HierarchicalQp::solve().
struct HqpResult {
  QpStatus status = QpStatus::NotSetUp;  ///< Optimal, or the failing level's QP status
  int failed_level = -1;  ///< level whose QP failed (0 = hard constraints), −1 if none
  Eigen::VectorXd x;      ///< (n) lexicographic optimum
  std::vector<Eigen::VectorXd>
      w;  ///< per level 1..p (index k−1): slack w_k = C_k x − clamp(C_k x, l_k, u_k)
  Eigen::VectorXd equality_residual;  ///< (p) ‖A_k x − b_k‖₂ per level
  Eigen::VectorXd slack_norm;         ///< (p) ‖w_k‖₂ per level
  Eigen::VectorXi rank;               ///< (p) rank of A_k Z_k (task directions fixed at level k)
  /// Dense QP solves that decided the result, proximal re-solves included (not the one solve
  /// per level and shape that only sets a solver up where the pseudo-inverse step stands)
  int qp_solves = 0;
  int iterations = 0;   ///< active-set changes (adds + drops) over those solves
  std::string message;  ///< empty when Optimal
};

/// Storage of one level of HierarchicalQp::solve() (level 0 = the hard constraints): the
/// complete orthogonal decomposition of the projected task, the level's dense QP and its
/// solver, and the null-space basis left below it. Sized by the first solve(); reused, without
/// allocation, while the level's dimensions (dim Z, rows) repeat. Read for diagnostics only.
struct HqpLevelWorkspace {
  Eigen::MatrixXd M;      ///< (m_A×d) projected task A_k Z
  Eigen::VectorXd r, Ax;  ///< (m_A) target b_k − A_k x̄ and A_k x̄
  /// M V = Q₁ [T 0; 0 0] (complete orthogonal decomposition): M P = Q₁ R by the
  /// column-pivoted QR `qr` (shared with level 0, where it factors A₀ᵀ), R₁ᵀ = Q₂ [L; 0] by
  /// `qr2`, V = P Q₂, T = Lᵀ; c = (Q₁ᵀ r)₁..ᵣ.
  Eigen::HouseholderQR<Eigen::MatrixXd> qr2;
  Eigen::MatrixXd Rt, Q2;  ///< (d×r) R₁ᵀ, (d×d) Q₂
  Eigen::VectorXd qr2_workspace;
  Eigen::MatrixXd T;        ///< (r×r) lower triangular
  Eigen::VectorXd c, Qtr;   ///< (r) c, (m_A) Q₁ᵀ r
  Eigen::MatrixXd V;        ///< (d×d) orthonormal, range of Mᵀ first (identity when m_A = 0)
  int rank = 0;             ///< numerical rank of M (|R_ii| > tol · max(1, |R_00|))
  Eigen::MatrixXd ZV;       ///< (n×d) Z V
  Eigen::MatrixXd GZ, CZV;  ///< (m_G×d) G Z V of the kept rows above, (m_C×d) C_k Z V
  Eigen::VectorXd Gx, Cx;   ///< G x̄ (m_G), C_k x̄ (m_C)
  QpProblem qp;             ///< the level's QP in (γ, w) (level 0: in v, x = x_p + Z₀ v)
  QpSettings qp_settings;   ///< HqpSettings::qp with the default iteration limit resolved
  DenseQpSolver solver;     ///< set up on the first solve, then update()d
  bool solver_ready = false;
  Eigen::VectorXd g, g_task, gamma, gamma_prev, Vgamma;  ///< (d + m_C or d) iterates
  Eigen::VectorXd w;         ///< (m_C) slack of the level's inequality task
  Eigen::VectorXi warm;      ///< warm-start active set of the proximal re-solves
  Eigen::VectorXi previous;  ///< the active set this level ended with in the last solve()
  Eigen::MatrixXd Z;         ///< (n×(d − rank)) null-space basis left for the levels below
  /// Level 0 only: A₀ᵀ P = Q R (column-pivoted Householder QR) and the workspace of its
  /// reflectors; Z₀ = the last n − rank columns of Q (cheaper than an SVD of A₀, which no QP
  /// needs), applied from the reflectors without forming Q.
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr;
  Eigen::VectorXd qr_workspace;
  /// Level 0 only: the QP in all n variables with the equalities, solved when the null-space
  /// QP in v (x = x_p + Z₀ v) is infeasible or a row fixed by A₀ fails at x_p (it confirms
  /// infeasibility with its own tolerances or finds the point).
  QpProblem full_qp;
  DenseQpSolver full_solver;
};

/// Lexicographic solve of p levels below hard constraints (level 0):
///   level 0:  A₀ x = b₀,  l₀ ≤ C₀ x ≤ u₀                       (hard; Infeasible otherwise)
///   level k:  min ½‖A_k x − b_k‖² + ½‖w_k‖²  s.t.  l_k ≤ C_k x − w_k ≤ u_k,
///             A_j x = A_j x_j*  and  l_j ≤ C_j x − w_j* ≤ u_j  for every j < k (optima kept)
/// Level k is solved for a step v in the null space Z of every higher equality task,
/// x = x̄ + Z v, so A_j x = A_j x_j* holds exactly; the ε-proximal iterations make each QP
/// strictly convex without biasing its optimum. The remaining freedom is resolved by the
/// smallest step: x̄₀ = argmin ‖x‖ over the hard constraints (solved in the null space of A₀:
/// x = x_p + Z₀ v, min ‖v‖), then min ‖v‖ at each level. Each level first tries the
/// pseudo-inverse step v = (A_k Z)⁺ (b_k − A_k x̄): where it meets every inequality it is the
/// level's exact optimum and no QP is solved (always so without inequalities at or above the
/// level: the null-space projection [Siciliano & Slotine 1991]). The QPs that are solved start
/// from the active set their level ended with in the previous solve() (HqpSettings::warm_start).
/// Ref: [Kanoun et al. 2011], [Escande, Mansard & Wieber 2014], [RD: hierarchical QP].
/// Cost: per level one complete orthogonal decomposition of A_k Z (two QRs) and, where the
/// pseudo-inverse step breaks an inequality, a dense QP in (dim Z + m_C) variables. setup()
/// allocates; solve() and update() allocate only on the first solve and when a level's
/// dimensions change (dim Z follows the ranks of the levels above): a control loop whose
/// hierarchy keeps its shape and ranks runs without heap allocation.
class HierarchicalQp {
 public:
  /// Validates and stores the hierarchy for n variables.
  /// @throws SizeError (naming level and field: "level 2 C: expected 7 columns, got 6"),
  ///         DomainError (non-finite data, NaN bounds, l > u)
  void setup(int n, const HqpLevel& hard, const std::vector<HqpLevel>& levels,
             const HqpSettings& settings = HqpSettings());

  /// Replaces the data of a set-up hierarchy by data of the same shape (the same number of
  /// levels and the same rows in each part); validated as setup(). No heap allocation.
  /// @throws StateError before setup(); SizeError when a shape differs (naming level and
  ///         field), DomainError as setup() — the previous data is then kept.
  void update(const HqpLevel& hard, const std::vector<HqpLevel>& levels);

  /// Solves the hierarchy. No heap allocation after the first solve while the shape and the
  /// ranks of the levels repeat (see HqpLevelWorkspace); failures build their message.
  const HqpResult& solve();

  const HqpResult& result() const { return result_; }
  /// The stored hierarchy (as set up or last updated; empty parts as 0×n).
  const HqpLevel& hard() const { return hard_; }
  const std::vector<HqpLevel>& levels() const { return levels_; }
  /// Per-level storage, index 0 = hard constraints, k = level k.
  const std::vector<HqpLevelWorkspace>& workspace() const { return work_; }

 private:
  const QpResult& solve_warm(HqpLevelWorkspace& W);

  int n_ = 0;
  HqpLevel hard_;
  std::vector<HqpLevel> levels_;
  HqpSettings settings_;
  HqpResult result_;
  std::vector<HqpLevelWorkspace> work_;  // p + 1 levels
  Eigen::MatrixXd G_;                    // inequality rows kept from the levels above (all)
  Eigen::VectorXd G_lo_, G_hi_;          // their bounds (slack-shifted), filled level by level
  Eigen::VectorXd x_bar_, tmp_n_, Vg_;   // (n) solution so far, scratch
};

}  // namespace rodyn
