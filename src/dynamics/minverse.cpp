// M⁻¹ from the branch-sparse factorization M = Lᵀ D L (Featherstone's LTDL).
//
// Velocity coordinates k with parent coordinate λ(k) = dof_parent[k] < k; anc(k) = the
// coordinates on the path from λ(k) to the root. M_jk ≠ 0 only for j ∈ anc(k) ∪ {k} (or
// k ∈ anc(j)), and L (unit lower triangular) keeps that pattern, L_km ≠ 0 only for m ∈ anc(k):
// no fill-in. Written for the lower triangle; the code keeps L in the upper one (L_ki at
// P(i, k), by symmetry) so that the updates of (2) run down columns.
//   M_jk = crba(q) for j ∈ anc(k) ∪ {k}, written into the upper triangle of Minv        (1)
// LTDL, leaves to root, in place (L_ki over M_ki, D_k over M_kk; internal/ltdl_kernel.hpp):
//   for k = nv−1 … 0, for i ∈ anc(k):  a = M_ki / M_kk,
//     M_ij −= a M_kj  for j ∈ anc(i) ∪ {i},   M_ki = a                                  (2)
// D_k is the Schur complement of the subtree of k, i.e. the articulated-body D_k = S_kᵀ IA S_k
// of ABA; D_k ≤ 0 means a singular articulated inertia. Then P = M⁻¹ = L⁻¹ D⁻¹ L⁻ᵀ from
// L P = D⁻¹ L⁻ᵀ (upper triangular with diagonal D⁻¹), root to leaves, one column at a time:
//   P_ba = −Σ_{m∈anc(a)} L_am P_bm   (b < a)                                             (3)
//   P_aa = 1/D_a − Σ_{m∈anc(a)} L_am P_ma                                                (4)
//   P_ab = P_ba   (b < a; overwrites row a of L, which (3)-(4) no longer need)            (5)
// (3) reads only the leading a×a block of P, complete from the earlier columns. Cost of (2):
// Σ_k depth_k²; of (3)-(5): Σ_a a·depth_a multiply-adds as contiguous column updates.
//                                              Ref: [RBDA 6.5, Table 6.3], [Featherstone 2005]
#include "rodyn/dynamics/minverse.hpp"

#include <string>

#include "dynamics/internal/crba_kernel.hpp"
#include "dynamics/internal/ltdl_kernel.hpp"
#include "dynamics/internal/recursive_kernels.hpp"
#include "rodyn/model/configuration.hpp"

namespace rodyn {
namespace {

/// Throws SingularInertiaError unless the pivot D_k is positive and not negligible against
/// M_kk (as aba's check against IA).
void check_pivot(const Model& model, int k, double D, double M_kk) {
  if (!(D > internal::kSingularArticulatedTolerance * M_kk)) {
    const int i = model.dof_body[k];
    throw SingularInertiaError(internal::singular_message(model, i, "compute_minverse",
                                                          "pivot D = " + format_number(D) +
                                                              " of M = L^T D L"),
                               model.joint_name[i]);
  }
}

/// y[0 … n) = α x[0 … n) for non-overlapping x, y.
inline void scale(int n, double alpha, const double* __restrict x, double* __restrict y) {
  for (int r = 0; r < n; ++r) y[r] = alpha * x[r];
}

}  // namespace

const Eigen::MatrixXd& compute_minverse(const Model& model, Data& data,
                                        const Eigen::Ref<const Eigen::VectorXd>& q) {
  internal::check_dynamics_data(model, data, "compute_minverse");
  check_configuration(model, q, "q");
  const int nv = model.nv;
  const int* lambda = model.dof_parent.data();
  Eigen::MatrixXd& P = data.Minv;
  double* const p = P.data();  // column-major: P(r, c) = p[r + c·nv]

  // (1): the upper triangle's ancestor entries are all that (2) reads
  internal::crba_passes(model, data, q.data(), P, internal::CrbaOutput::UpperStructural);

  const int n0 = internal::leading_chain(model.dof_parent);
  // M_kk before (2) changes it: the scale of the pivot check
  Eigen::VectorXd& D_inv_all = data.minverse.D_inv;
  D_inv_all = P.diagonal();
  // (2); a failed pivot k leaves D_inv[k] = M_kk
  const int bad = internal::ltdl_in_place(model.dof_parent, n0, p, D_inv_all.data());
  if (bad >= 0) check_pivot(model, bad, P(bad, bad), D_inv_all[bad]);

  // (3)-(5): P = M⁻¹, column a from the columns of anc(a)
  for (int a = 0; a < nv; ++a) {
    double* const P_a = p + static_cast<Eigen::Index>(a) * nv;  // column a
    const int m0 = lambda[a];
    if (m0 < 0) {
      // no ancestor: L row a is empty, P_ab = P_ba = 0 for b < a (another branch of the world)
      for (int b = 0; b < a; ++b) P_a[b] = P(a, b) = 0.0;
      P_a[a] = 1.0 / P_a[a];
      continue;
    }
    // L row a from column a (where (2) left it) into row a, freeing column a for (3)
    for (int m = m0; m >= 0; m = lambda[m]) P(a, m) = P_a[m];
    // (3): rows 0 … a−1
    scale(a, -P(a, m0), p + static_cast<Eigen::Index>(m0) * nv, P_a);
    for (int m = lambda[m0]; m >= 0; m = lambda[m])
      internal::axpy(a, -P(a, m), p + static_cast<Eigen::Index>(m) * nv, P_a);
    // (4)
    double P_aa = 1.0 / P_a[a];
    for (int m = m0; m >= 0; m = lambda[m]) P_aa -= P(a, m) * P_a[m];
    P_a[a] = P_aa;
    // (5)
    for (int b = 0; b < a; ++b) P(a, b) = P_a[b];
  }
  return P;
}

}  // namespace rodyn
