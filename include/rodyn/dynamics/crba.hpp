#pragma once
/// Joint-space mass matrix by the composite-rigid-body algorithm (CRBA).

#include "rodyn/model/data.hpp"
#include "rodyn/model/model.hpp"

namespace rodyn {

/// Mass matrix M(q) by the composite-rigid-body algorithm, in world axes at the world origin:
///   M_jk = M_kj = J_jᵀ I^c_i J_k   (k on joint i, j an ancestor-or-self coordinate of k)
/// with J_k = Ad(T_Ii) S_k the joint Jacobian column and I^c_i = Σ_{b ∈ subtree(i)} I_b the
/// composite inertia (world axes); equal to the body-frame S_jᵀ X_jᵀ I^c S_k of [RBDA Table 6.2].
/// Entries of coordinate pairs on different branches are zero. Both triangles are filled,
/// exactly symmetric. The free-flyer block uses S = [Cᵀ 0; 0 1], consistent with
/// u_b = [I_v_B; B_ω_IB] (kinetic energy ½ uᵀMu). Fixed-size per-joint kernels (1-dof joints:
/// 6-vectors, free-flyer: 6×6), any joint axis.
/// Ref: [RBDA 6.2, Table 6.2], [RD: mass matrix]. O(n·depth), no heap allocation.
/// @param q  generalized positions (nq)
/// @return   data.M (nv×nv, symmetric positive definite); also data.I_Ic (composite inertias,
///           world axes at the world origin), data.J (joint Jacobian columns as
///           compute_joint_jacobians), data.F_crb and the placements (stage positions|Jacobians)
/// @throws   SizeError, DomainError (non-finite q, quaternion off unit norm)
const Eigen::MatrixXd& crba(const Model& model, Data& data,
                            const Eigen::Ref<const Eigen::VectorXd>& q);

}  // namespace rodyn
