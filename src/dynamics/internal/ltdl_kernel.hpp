#pragma once
// The branch-sparse LᵀDL factorization of the joint-space inertia, in place (Featherstone's
// LTDL, [RBDA 6.5, Table 6.3], [Featherstone 2005]), shared by compute_minverse and
// TreeFactorization.
//
// Velocity coordinates k with parent coordinate λ(k) < k; anc(k) = the coordinates on the path
// from λ(k) to the root. M_jk ≠ 0 only for j ∈ anc(k) ∪ {k} (or k ∈ anc(j)), and L (unit lower
// triangular) keeps that pattern: no fill-in. The matrix is held in its upper triangle
// (column-major, P(i, k) = p[i + k·nv] for i ≤ k), L_ki at P(i, k), so that the updates run
// down contiguous columns:
//   for k = nv−1 … 0, for i ∈ anc(k):  a = M_ki / M_kk,
//     M_ij −= a M_kj  for j ∈ anc(i) ∪ {i},   M_ki = a;   D_k = M_kk (before the division)
// Cost Σ_k depth_k².

#include "dynamics/internal/recursive_kernels.hpp"

namespace rodyn {
namespace internal {

/// y[0 … n) += α x[0 … n) for non-overlapping x, y (contiguous column segments).
inline void axpy(int n, double alpha, const double* __restrict x, double* __restrict y) {
  for (int r = 0; r < n; ++r) y[r] += alpha * x[r];
}

/// Coordinates 0 … n0−1 that form one chain from the root (λ(j) = j − 1: the free-flyer's six
/// and a first limb): for j < n0, anc(j) ∪ {j} = [0, j], a contiguous column segment.
inline int leading_chain(const std::vector<int>& lambda) {
  int n0 = 0;
  while (n0 < static_cast<int>(lambda.size()) && lambda[n0] == n0 - 1) ++n0;
  return n0;
}

/// LᵀDL in place over the upper triangle of p (nv×nv). D_inv holds M_kk on entry (the scale of
/// the pivot test) and 1/D_k on exit. Returns −1, or the first k (from the leaves) whose pivot
/// D_k ≤ kSingularArticulatedTolerance · M_kk (then p and D_inv are partly factored).
inline int ltdl_in_place(const std::vector<int>& lambda, int n0, double* p, double* D_inv) {
  const int nv = static_cast<int>(lambda.size());
  for (int k = nv - 1; k >= 0; --k) {
    double* const P_k = p + static_cast<std::ptrdiff_t>(k) * nv;
    const double D = P_k[k];
    if (!(D > kSingularArticulatedTolerance * D_inv[k])) return k;
    const double d_inv = 1.0 / D;
    D_inv[k] = d_inv;
    for (int i = lambda[k]; i >= 0; i = lambda[i]) {
      double* const P_i = p + static_cast<std::ptrdiff_t>(i) * nv;
      const double a = P_k[i] * d_inv;
      int j = i;
      for (; j >= n0; j = lambda[j]) P_i[j] -= a * P_k[j];
      axpy(j + 1, -a, P_k, P_i);  // the contiguous rest [0, j]
      P_k[i] = a;
    }
  }
  return -1;
}

}  // namespace internal
}  // namespace rodyn
