#pragma once
/// The branch-sparse factorization of the joint-space inertia matrix:
///   M = Lᵀ D L,   L unit lower triangular, L_ki ≠ 0 only for i an ancestor coordinate of k
/// (no fill-in: Σ_k depth_k² operations where a dense Cholesky takes nv³/6), and the solves
/// with it. Written as M⁻¹ = Bᵀ B with B = D^{-½} L⁻ᵀ, so that the Delassus operator of a
/// constraint Jacobian J is G = J M⁻¹ Jᵀ = Z Zᵀ with Z = J Bᵀ, and M⁻¹ Jᵀ λ = Bᵀ (Zᵀ λ).
/// Z = J L⁻¹ D^{-½} runs over J's columns (contiguous: one axpy of J's rows per ancestor),
/// skipping the coordinates a row does not reach. Ref: [Featherstone 2005], [RBDA 6.5].

#include <vector>

#include "rodyn/model/model.hpp"

namespace rodyn {

/// Factors of one M(q) of one model (one per thread; allocates only when constructed).
class TreeFactorization {
 public:
  TreeFactorization() = default;
  explicit TreeFactorization(const Model& model);

  /// Factors M (nv×nv symmetric, e.g. data.M from crba; its upper triangle is read). Returns
  /// false (and leaves the factors unusable) when a pivot D_k is not positive against M_kk:
  /// singular_coordinate() names it. No heap allocation.
  bool compute(const Eigen::MatrixXd& M);

  /// x ← M⁻¹ x = L⁻¹ D⁻¹ L⁻ᵀ x.
  void solve_in_place(Eigen::Ref<Eigen::VectorXd> x) const;
  /// X ← X Bᵀ = X L⁻¹ D^{-½} (X: rows × nv, e.g. a constraint Jacobian).
  void right_apply_Bt(Eigen::Ref<Eigen::MatrixXd> X) const;
  /// Z = J Bᵀ (m×nv) and the Delassus operator G = J M⁻¹ Jᵀ = Z Zᵀ (m×m) of a constraint
  /// Jacobian J (m×nv), each column's products on the rows it reaches only.
  void delassus(const Eigen::Ref<const Eigen::MatrixXd>& J, Eigen::Ref<Eigen::MatrixXd> Z,
                Eigen::Ref<Eigen::MatrixXd> G) const;
  /// x ← Bᵀ x = L⁻¹ D^{-½} x.
  void apply_Bt(Eigen::Ref<Eigen::VectorXd> x) const;

  int nv() const { return static_cast<int>(parent_.size()); }
  /// The coordinate whose pivot failed in the last compute(), −1 after a success.
  int singular_coordinate() const { return singular_; }

 private:
  std::vector<int> parent_;  // λ(k): the parent velocity coordinate, −1 at a root
  int chain_ = 0;            // coordinates 0 … chain_−1 form one chain from the root
  Eigen::MatrixXd U_;        // L_ki at U_(i, k), i ∈ anc(k) (the upper triangle)
  Eigen::VectorXd d_inv_, d_inv_sqrt_;
  int singular_ = -1;
};

}  // namespace rodyn
