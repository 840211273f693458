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
/// @return   data.Minv (nv×nv, symmetric, both triangles, exactly symmetric); also data.D_inv
///           (1/D_k), data.Ic and data.T_crba as crba; data.stage and the kinematics results
///           are left as they were
/// @throws   SizeError, DomainError (non-finite q, quaternion off unit norm, singular
///           articulated inertia: pivot D_k ≤ 1e-14 M_kk, as in aba)
const Eigen::MatrixXd& compute_minverse(const Model& model, Data& data,
                                        const Eigen::Ref<const Eigen::VectorXd>& q);

}  // namespace rodyn
