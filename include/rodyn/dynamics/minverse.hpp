#pragma once
/// Inverse of the joint-space mass matrix computed directly by an articulated-body recursion.

#include "rodyn/model/data.hpp"
#include "rodyn/model/model.hpp"

namespace rodyn {

/// M(q)⁻¹ without forming or factorizing M: column k is the ABA response u̇ to τ = e_k at
/// u = 0 without gravity, all columns at once (upper triangle by the recursion, the lower by
/// symmetry):
///   M⁻¹ = aba(q, 0, ·)|_{g=0} applied to the identity
/// Ref: [Carpentier 2018] (Analytical derivatives of rigid body dynamics algorithms, RSS),
/// [RBDA 7.3]. O(n²), no heap allocation.
/// @param q  generalized positions (nq)
/// @return   data.Minv (nv×nv, symmetric, both triangles); also data.IA, U, D_inv, D6_inv,
///           F_minv and the placements (stage positions)
/// @throws   SizeError, DomainError (non-finite q, quaternion off unit norm, singular
///           articulated inertia as in aba)
const Eigen::MatrixXd& compute_minverse(const Model& model, Data& data,
                                        const Eigen::Ref<const Eigen::VectorXd>& q);

}  // namespace rodyn
