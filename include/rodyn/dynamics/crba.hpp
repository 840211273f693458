#pragma once
/// Joint-space mass matrix by the composite-rigid-body algorithm (CRBA).

#include "rodyn/model/data.hpp"
#include "rodyn/model/model.hpp"

namespace rodyn {

/// Mass matrix M(q) by the composite-rigid-body algorithm:
///   M = Σ_i J_iᵀ I_i J_i,   M_jk = S_jᵀ X_j,iᵀ I^c_i S_k  (k on joint i, j an ancestor-or-self)
/// with composite inertias I^c_i = I_i + Σ_children X_λcᵀ I^c_c X_λc (body axes). Entries of
/// coordinate pairs on different branches are zero. Both triangles are filled. The free-flyer
/// block uses S = [Cᵀ 0; 0 1], consistent with u_b = [I_v_B; B_ω_IB] (kinetic energy ½ uᵀMu).
/// Ref: [RBDA 6.2, Table 6.2], [RD: mass matrix]. O(n·depth), no heap allocation.
/// @param q  generalized positions (nq)
/// @return   data.M (nv×nv, symmetric positive definite); also data.I_Ic (composite inertias,
///           world axes at the world origin), data.J (joint Jacobian columns as
///           compute_joint_jacobians) and the placements (stage positions|Jacobians)
/// @throws   SizeError, DomainError (non-finite q, quaternion off unit norm)
const Eigen::MatrixXd& crba(const Model& model, Data& data,
                            const Eigen::Ref<const Eigen::VectorXd>& q);

}  // namespace rodyn
