#pragma once
/// Generalized inverses of a Jacobian for inverse differential kinematics: Moore–Penrose
/// (SVD, rank tolerance), damped least squares (fixed or manipulability-adaptive damping),
/// joint-space and task-space weighted pseudo-inverses, and the null-space projector.
///
/// Sizes: J is m×n (m task rows, n = nv velocity coordinates); every inverse is n×m.
/// These are dense, dynamically sized linear-algebra kernels (Eigen JacobiSVD / LDLT): they
/// allocate their result and SVD workspace; they are not hot-path Data algorithms.
/// Ref: [RD: 2.5 Inverse differential kinematics], [Siciliano 2009, 3.5], [Nakamura 1991],
/// [Maciejewski & Klein 1988] (adaptive damping), [Buss 2004, "Introduction to IK with
/// Jacobian transpose, pseudoinverse and DLS methods"].

#include <Eigen/Core>

#include "rodyn/math/types.hpp"

namespace rodyn {

/// Default relative rank tolerance: σᵢ ≤ kPinvRankTolerance · σ_max counts as zero.
constexpr double kPinvRankTolerance = 1e-10;

/// What a generalized inverse saw in J's singular values σ₁ ≥ … ≥ σ_p (p = min(m, n)).
struct PinvInfo {
  int rank = 0;                    ///< number of σᵢ > tol (numerical rank)
  double sigma_max = 0.0;          ///< σ₁ (0 for an empty or zero matrix)
  double sigma_min = 0.0;          ///< σ_p, the smallest singular value (0 when rank-deficient)
  double sigma_min_nonzero = 0.0;  ///< smallest σᵢ above the rank cutoff (0 if rank = 0)
  double lambda = 0.0;             ///< damping λ actually used (0 for the undamped inverses)
};

/// Moore–Penrose pseudo-inverse by SVD, J = U Σ Vᵀ:
///   J⁺ = V Σ⁺ Uᵀ,  Σ⁺ᵢᵢ = 1/σᵢ if σᵢ > tol·σ₁ else 0
/// It satisfies J J⁺ J = J, J⁺ J J⁺ = J⁺, (J J⁺)ᵀ = J J⁺, (J⁺ J)ᵀ = J⁺ J, and J⁺ w is the
/// minimum-norm least-squares solution of J u = w (= Jᵀ(JJᵀ)⁻¹ for full row rank).
/// Ref: [RD: 2.5], [Golub & Van Loan 2013, 5.5.2]. Allocates.
/// @param J        m×n, finite
/// @param rank_tol relative tolerance (≥ 0) on σᵢ/σ₁
/// @param info     optional: rank, σ_max, σ_min
/// @return J⁺ (n×m)
/// @throws DomainError if J is not finite or rank_tol < 0
Eigen::MatrixXd pseudo_inverse(const Eigen::Ref<const Eigen::MatrixXd>& J,
                               double rank_tol = kPinvRankTolerance, PinvInfo* info = nullptr);

/// How damped_pseudo_inverse chooses λ.
///   Fixed:    λ = lambda
///   Adaptive: λ² = λ_max² (1 − (σ_min/ε)²) when σ_min < ε, else 0   [Maciejewski & Klein 1988]
/// In damped_pseudo_inverse σ_min is the smallest singular value above the rank cutoff, so a
/// structurally rank-deficient J (e.g. a task projected into a null space) is damped only when
/// one of its remaining directions approaches a singularity.
struct Damping {
  enum class Mode { Fixed, Adaptive };
  Mode mode = Mode::Fixed;
  double lambda = 1e-2;      ///< fixed λ (Fixed); units of J's entries (m or 1)
  double lambda_max = 1e-1;  ///< λ_max (Adaptive)
  double epsilon = 1e-1;     ///< ε, size of the singular region in σ_min (Adaptive)

  static Damping fixed(double lambda_) { return {Mode::Fixed, lambda_, 0.0, 0.0}; }
  static Damping adaptive(double lambda_max_, double epsilon_) {
    return {Mode::Adaptive, 0.0, lambda_max_, epsilon_};
  }
};

/// λ for a Jacobian whose smallest singular value is σ_min (the rule of `damping`).
double damping_lambda(const Damping& damping, double sigma_min);

/// Damped least-squares (Levenberg–Marquardt) inverse; J⁺_λ w minimizes
/// ‖w − J u‖² + λ² ‖u‖²:
///   J⁺_λ = Jᵀ (J Jᵀ + λ² I)⁻¹ = V diag(σᵢ/(σᵢ² + λ²)) Uᵀ,   ‖J⁺_λ‖ ≤ 1/(2λ)
/// Computed by SVD; singular values ≤ rank_tol·σ₁ are dropped (λ = 0 gives pseudo_inverse).
/// Ref: [RD: 2.5 damped pseudo-inverse], [Wampler 1986], [Nakamura & Hanafusa 1986]. Allocates.
/// @param J m×n finite   @param info optional: rank, σ's and the λ used
/// @throws DomainError if J is not finite or a damping parameter is negative/non-finite
Eigen::MatrixXd damped_pseudo_inverse(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                      const Damping& damping, double rank_tol = kPinvRankTolerance,
                                      PinvInfo* info = nullptr);

/// Joint-space weighted pseudo-inverse; J⁺_W w is the solution of J u = w of least
/// weighted norm uᵀ W u (least squares if J u = w is inconsistent):
///   J⁺_W = W⁻¹ Jᵀ (J W⁻¹ Jᵀ)⁻¹  (full row rank);  in general J⁺_W = L⁻ᵀ (J L⁻ᵀ)⁺, W = L Lᵀ
/// Ref: [Siciliano 2009, (3.54)], [Whitney 1969]. Allocates.
/// @param W n×n symmetric positive definite (e.g. a mass matrix M)
/// @throws SizeError if W is not n×n, DomainError if W is not finite, not symmetric or not
///         positive definite
Eigen::MatrixXd weighted_pseudo_inverse(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                        const Eigen::Ref<const Eigen::MatrixXd>& W,
                                        double rank_tol = kPinvRankTolerance,
                                        PinvInfo* info = nullptr);

/// Task-space weighted pseudo-inverse; J⁺ᵂ w minimizes the weighted residual
/// ‖W^{1/2}(w − J u)‖² (min-norm u among minimizers):
///   J⁺ᵂ = (Jᵀ W J)⁻¹ Jᵀ W  (full column rank);  in general J⁺ᵂ = (W^{1/2} J)⁺ W^{1/2}
/// Ref: [RD: 2.6 Multi-task IDK, weighted tasks]. Allocates.
/// @param W m×m symmetric positive definite task weight (e.g. diag(w₁ … w_m))
/// @throws SizeError if W is not m×m, DomainError if W is not finite, symmetric, positive definite
Eigen::MatrixXd task_weighted_pseudo_inverse(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                             const Eigen::Ref<const Eigen::MatrixXd>& W,
                                             double rank_tol = kPinvRankTolerance,
                                             PinvInfo* info = nullptr);

/// Null-space projector of J: J N = 0, N² = N, Nᵀ = N:
///   N = I − J⁺ J
/// Ref: [RD: 2.5 redundancy, N = I − J⁺J]. Allocates.
/// @return N (n×n)   @throws DomainError if J is not finite
Eigen::MatrixXd null_space_projector(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                     double rank_tol = kPinvRankTolerance,
                                     PinvInfo* info = nullptr);

}  // namespace rodyn
