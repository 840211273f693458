#pragma once
/// Inverse of the joint-space mass matrix from its branch-sparse L D Lᵀ factorization.

#include "rodyn/model/data.hpp"
#include "rodyn/model/model.hpp"

namespace rodyn {

/// M(q)⁻¹ from the branch-induced sparse factorization M = Lᵀ D L (L unit lower triangular
/// with L_km ≠ 0 only for ancestor coordinates m of k, so no fill-in), then P = M⁻¹ column by
/// column from L P = D⁻¹ L⁻ᵀ:
///   P_ba = −Σ_{m∈anc(a)} L_am P_bm  (b < a),   P_aa = 1/D_a − Σ_{m∈anc(a)} L_am P_ma
/// D_k are the articulated-body pivots S_kᵀ IA_k S_k of ABA. M comes from the CRBA kernel
/// (written into data.Minv, data.M is not touched).
/// Ref: [RBDA 6.5, Table 6.3] (LTDL), [RBDA 7.3]. O(Σ_k depth_k² + Σ_a a·depth_a) ≤ O(n²·depth),
/// no heap allocation.
/// @param q  generalized positions (nq)
/// @return   data.Minv (nv×nv, symmetric, both triangles, exactly symmetric); also
///           data.minverse.D_inv (1/D_k), data.Ic and data.crba as crba; data.stage and the
///           kinematics results are left as they were
/// @throws   SizeError, DomainError (non-finite q, quaternion off unit norm, singular
///           articulated inertia: pivot D_k ≤ 1e-14 M_kk, as in aba)
const Eigen::MatrixXd& compute_minverse(const Model& model, Data& data,
                                        const Eigen::Ref<const Eigen::VectorXd>& q);

/// M(q)⁻¹ computed directly by the articulated-body recursion, without forming or factorizing
/// M: column k is the ABA response u̇ to τ = e_k at u = 0 without gravity, all columns at once
/// (upper triangle by the recursion, the lower one by symmetry):
///   M⁻¹ = aba(q, 0, ·)|_{g=0} applied to the identity
/// An independent second algorithm for compute_minverse, which is 3.5–5× faster
/// (docs/benchmarks.md). Ref: [Carpentier 2018] (Analytical derivatives of rigid body
/// dynamics algorithms, RSS), [RBDA 7.3]. O(n²), no heap allocation.
/// @param q  generalized positions (nq)
/// @return   data.Minv (nv×nv, both triangles, exactly symmetric); also data.aba.IA, U, D_inv,
///           D6_inv, data.minverse.F and the placements (stage positions)
/// @throws   SizeError, DomainError (non-finite q, quaternion off unit norm, singular
///           articulated inertia as in aba)
const Eigen::MatrixXd& compute_minverse_articulated(const Model& model, Data& data,
                                                    const Eigen::Ref<const Eigen::VectorXd>& q);

}  // namespace rodyn
