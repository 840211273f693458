#pragma once
/// Joint-space mass matrix by the composite-rigid-body algorithm (CRBA).

#include "rodyn/model/data.hpp"
#include "rodyn/model/model.hpp"

namespace rodyn {

/// Mass matrix M(q) by the composite-rigid-body algorithm in body axes:
///   M_jk = M_kj = S_jᵀ X_jiᵀ I^c_i S_k   (k on joint i, j an ancestor-or-self coordinate of k)
/// with S_k the motion subspace (body axes), X_ji the force transform from body i up to body j
/// and I^c_i = Σ_{b ∈ subtree(i)} X_ibᵀ I_b X_ib the composite inertia of the subtree of i
/// [RBDA Table 6.2]. Entries of coordinate pairs on different branches are zero. Both
/// triangles are filled, exactly symmetric. The free-flyer block uses S = [C_Jᵀ 0; 0 1],
/// consistent with u_b = [I_v_B; B_ω_IB] (kinetic energy ½ uᵀMu). Fixed-size per-joint
/// kernels (6-vector force columns), any joint axis, any body order with λ(i) < i.
/// Ref: [RBDA 6.2, Table 6.2], [RD: mass matrix]. O(Σ_k depth_k), no heap allocation.
/// @param q  generalized positions (nq)
/// @return   data.M (nv×nv, symmetric positive definite); also data.Ic (composite inertias,
///           body axes) and the scratch data.crba (its own joint placements). No world
///           placements or Jacobians are formed: data.stage and the kinematics results are
///           left as they were
/// @throws   SizeError, DomainError (non-finite q, quaternion off unit norm)
const Eigen::MatrixXd& crba(const Model& model, Data& data,
                            const Eigen::Ref<const Eigen::VectorXd>& q);

}  // namespace rodyn
