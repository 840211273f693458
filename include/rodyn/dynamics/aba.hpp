#pragma once
/// Forward dynamics by the articulated-body algorithm (ABA).

#include <vector>

#include "rodyn/model/data.hpp"
#include "rodyn/model/model.hpp"

namespace rodyn {

/// Forward dynamics by Featherstone's articulated-body algorithm:
///   u̇ = M(q)⁻¹ (τ − b(q,u) − g(q))
/// 1-dof joints use a scalar D_i = S_iᵀ IA_i S_i, the free-flyer a 6×6 D (Cholesky).
/// Free-flyer: τ_b = [I_F (world axes); B_T (base axes)], u̇_b = [d/dt I_v_B; d/dt B_ω_IB].
/// Ref: [RBDA 7.3, Table 7.1], [RD: forward dynamics]. O(n), no heap allocation.
/// @param q    generalized positions (nq);  @param u  generalized velocities (nv)
/// @param tau  generalized forces (nv)
/// @return     data.du (nv); also data.a_gf, the placements and velocities (stage
///             positions|velocities) and the scratch data.aba (IA, pA, c, U, D_inv, D6_inv, u)
/// @throws     SizeError, DomainError (non-finite input, quaternion off unit norm, and
///             "singular articulated inertia at joint X" when D_i is not positive — e.g. a
///             massless leaf body on a movable joint, which URDF allows but which has no
///             defined acceleration; give such links a small inertia or make the joint fixed)
const Eigen::VectorXd& aba(const Model& model, Data& data,
                           const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& u,
                           const Eigen::Ref<const Eigen::VectorXd>& tau);

/// Forward dynamics with external wrenches:
///   u̇ = M⁻¹ (τ + Σ_i J_iᵀ F_ext,i − b − g)
/// @param f_ext  nbodies wrenches, f_ext[i] on body i in its axes at its origin (as in rnea)
/// @return       data.du (nv)
/// @throws       SizeError (also f_ext.size() ≠ nbodies), DomainError
const Eigen::VectorXd& aba(const Model& model, Data& data,
                           const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& u,
                           const Eigen::Ref<const Eigen::VectorXd>& tau,
                           const std::vector<Force>& f_ext);

}  // namespace rodyn
