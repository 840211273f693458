#pragma once
/// Inverse differential kinematics: single task with null-space motion, several tasks
/// stacked (optionally weighted) and several tasks in strict priority (recursive null-space
/// formulation, any number of tasks).
///
/// A task i is a linear equation Jᵢ u = wᵢ* on the generalized velocity u (nv): Jᵢ is mᵢ×nv,
/// wᵢ* (mᵢ) the desired task velocity (e.g. a twist [v; ω] in world axes, or a feedback
/// k_p Δχ — see ik/task.hpp). Floating base: u = [I_v_B; B_ω_IB; q̇_j]; map u to q with
/// integrate(model, q, u, dt).
/// Dense linear algebra on dynamically sized matrices: these functions allocate.
/// Ref: [RD: 2.5 Inverse differential kinematics, 2.6 Multi-task IDK],
/// [Siciliano & Slotine 1991, "A general framework for managing multiple tasks"],
/// [Baerlocher & Boulic 1998].

#include <vector>

#include "rodyn/ik/pseudo_inverse.hpp"

namespace rodyn {

/// One task equation J u = w* with optional per-row weights (stacked solver: weights of the
/// residual; prioritized solver: weights of the residual within the task's own level).
struct TaskEquation {
  Eigen::MatrixXd J;       ///< (m×nv) task Jacobian
  Eigen::VectorXd w_star;  ///< (m) desired task velocity
  Eigen::VectorXd weight;  ///< (m) positive row weights, or empty for all ones
};

/// Minimum-norm solution of one task plus a null-space velocity u₀:
///   u = J⁺ w* + (I − J⁺ J) u₀
/// so that J u = J J⁺ w* for every u₀ (= w* when w* ∈ range J).
/// Ref: [RD: 2.5 redundancy]. Allocates.
/// @param J m×nv  @param w_star (m)  @param u_0 (nv), or empty for zero
/// @throws SizeError on mismatched sizes, DomainError on non-finite input
Eigen::VectorXd redundancy_resolution(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                      const Eigen::Ref<const Eigen::VectorXd>& w_star,
                                      const Eigen::Ref<const Eigen::VectorXd>& u_0,
                                      double rank_tol = kPinvRankTolerance,
                                      PinvInfo* info = nullptr);

/// Tasks with equal priority, stacked and solved in the (weighted) least-squares sense:
///   u = J̄⁺ᵂ w̄,  J̄ = [J₁; …; J_nt],  w̄ = [w₁*; …; w_nt*],  W = diag(weights)
///   (J̄⁺ᵂ = (J̄ᵀWJ̄)⁻¹J̄ᵀW for full column rank; min-norm u among minimizers of ‖W^{½}(w̄ − J̄u)‖)
/// Ref: [RD: 2.6 Multi-task IDK]. Allocates.
/// @param nv  number of columns of every Jᵢ (used when `tasks` is empty)
/// @param info optional: rank and σ's of W^{½} J̄
/// @throws SizeError if a task's sizes disagree, DomainError for non-finite values or a weight ≤ 0
Eigen::VectorXd stacked_differential_ik(const std::vector<TaskEquation>& tasks, int nv,
                                        double rank_tol = kPinvRankTolerance,
                                        PinvInfo* info = nullptr);

/// Options of prioritized_differential_ik.
struct PrioritizedOptions {
  double rank_tol = kPinvRankTolerance;  ///< relative rank tolerance of every inverse
  /// Damping of the tasks below the first one (their projected Jacobians Jᵢ N̄ᵢ become
  /// singular at algorithmic singularities). Fixed(0) gives the exact recursion.
  Damping lower_damping = Damping::adaptive(1e-2, 1e-2);
  /// Damping of the first task (none by default: it is met exactly whenever feasible).
  Damping first_damping = Damping::fixed(0.0);
};

/// Strictly prioritized tasks (task 1 highest), recursive null-space formulation:
///   u = Σᵢ N̄ᵢ uᵢ,   uᵢ = (Jᵢ N̄ᵢ)⁺ (wᵢ* − Jᵢ Σ_{k<i} N̄ₖ uₖ),
///   N̄₁ = I,  N̄ᵢ = I − J̄ᵢ⁺ J̄ᵢ with J̄ᵢ = [J₁; …; J_{i−1}] (null space of the higher tasks)
/// For two tasks: u = J₁⁺w₁ + N₁(J₂N₁)⁺(w₂ − J₂J₁⁺w₁).
/// A task never disturbs a higher one (Jₖ N̄ᵢ = 0 for k < i); it is met exactly when compatible
/// and in the least-squares sense in the remaining null space otherwise.
/// Ref: [RD: 2.6 Task prioritization], [Siciliano & Slotine 1991]. Allocates.
/// @param info optional, resized to nt: rank/σ's/λ of each projected Jacobian Jᵢ N̄ᵢ
/// @throws SizeError if a task's sizes disagree, DomainError for non-finite values or a weight ≤ 0
Eigen::VectorXd prioritized_differential_ik(const std::vector<TaskEquation>& tasks, int nv,
                                            const PrioritizedOptions& options = {},
                                            std::vector<PinvInfo>* info = nullptr);

}  // namespace rodyn
