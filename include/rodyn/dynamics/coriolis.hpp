#pragma once
/// Coriolis matrix C(q,u), consistent with the Christoffel symbols of M.

#include "rodyn/model/data.hpp"
#include "rodyn/model/model.hpp"

namespace rodyn {

/// Coriolis matrix with b(q,u) = C(q,u) u and Ṁ − 2C skew-symmetric (the Christoffel-
/// consistent factorization), from the body-level expression in world axes at the world origin:
///   C = Σ_i J_iᵀ (I_i J̇_i + B_i J_i),   B_i = ½ [(v_i ×f) I_i − I_i (v_i ×ₘ) + (I_i v_i) ×̄]
/// where J_i is body i's 6×nv Jacobian, v_i = J_i u its spatial velocity, I_i its spatial inertia
/// (all world axes, world origin) and (f ×̄) m := m ×f f. Summed over subtrees like CRBA:
///   C_jk = J_jᵀ (Ic_s J̇_k + Bc_s J_k),  s = the deeper of the bodies of j and k (0 off-branch)
/// Ref: [Echeandia & Wensing 2021] (Numerical methods to compute the Coriolis matrix and
/// Christoffel symbols for rigid-body systems, JCND), [Garofalo et al. 2013]. O(n·depth),
/// no heap allocation.
/// @param q  generalized positions (nq);  @param u  generalized velocities (nv)
/// @return   data.C (nv×nv); also data.J, data.dJ, data.v, placements and the scratch
///           data.coriolis (I_Ic, I_Bc)
/// @throws   SizeError, DomainError (non-finite input, quaternion off unit norm)
const Eigen::MatrixXd& coriolis_matrix(const Model& model, Data& data,
                                       const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& u);

}  // namespace rodyn
