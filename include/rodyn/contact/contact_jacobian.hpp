#pragma once
/// Contact kinematics: the stacked contact Jacobian J_c, its bias J̇_c u, the rank analysis of
/// J_c = [J_c,b  J_c,j] and the motions that keep the contacts still.
///   I_v_C = J_c u = 0,   I_a_C = J_c u̇ + J̇_c u = 0
/// Ref: [RD: contact kinematics]; [RBDA 8.1].

#include "rodyn/contact/contact_data.hpp"
#include "rodyn/model/data.hpp"

namespace rodyn {

/// cdata.J_c (m×nv), contact k in rows [row(k), row(k) + dim(k)):
///   point    I_J_C   (3×nv, world axes, at the frame origin C)
///   surface  F_J_F   (6×nv, [linear; angular] of F's twist in F's own axes)
/// Needs compute_joint_jacobians(q) (or update_joint_jacobians) first. No heap allocation.
const Eigen::MatrixXd& contact_jacobian(const Model& model, const Data& data,
                                        const ContactSet& contacts, ContactData& cdata);

/// cdata.dJ_c_u (m) = J̇_c u, the contact acceleration at u̇ = 0 in J_c's axes: the classical
/// acceleration of C for a point contact, the spatial acceleration F_ẇ_F of a surface contact.
/// Needs forward_kinematics(q, u) first. No heap allocation.
const Eigen::VectorXd& contact_jacobian_rate_times_u(const Model& model, const Data& data,
                                                     const ContactSet& contacts,
                                                     ContactData& cdata);

/// Both at (q, u): forward_kinematics(q, u), the joint Jacobians, J_c and J̇_c u.
/// @throws SizeError, DomainError (bad q or u), SizeError (cdata made for other sizes)
void compute_contact_kinematics(const Model& model, Data& data, const ContactSet& contacts,
                                ContactData& cdata, const Eigen::Ref<const Eigen::VectorXd>& q,
                                const Eigen::Ref<const Eigen::VectorXd>& u);

/// Holds the contacts where they are now: cdata.T_ref[k] = T_IF of contact k's frame, the
/// placement the Baumgarte position term pulls back to. Needs forward_kinematics(q) first.
void set_contact_references(const Model& model, const Data& data, const ContactSet& contacts,
                            ContactData& cdata);

/// What the contacts fix, from the ranks of J_c = [J_c,b  J_c,j] (J_c,b: the 6 base columns of
/// a floating base, none for a fixed base). A quadruped's feet: one → base 3, two → 5,
/// three or more → 6.
struct ContactRank {
  int constraints = 0;  ///< rank(J_c): independent contact constraints
  int base = 0;         ///< rank(J_c,b): base degrees of freedom the contacts fix
  int joints = 0;       ///< rank(J_c) − rank(J_c,b): constraints left on the joints
  int redundant = 0;    ///< m − rank(J_c): redundant rows (J_c M⁻¹ J_cᵀ is then singular)
  int free = 0;         ///< nv − rank(J_c): dimension of the motions u = N u₀ with J_c u = 0
};

/// Ranks by singular values, counting σ_i > tolerance · σ_max.
ContactRank contact_rank(const Model& model, const Eigen::Ref<const Eigen::MatrixXd>& J_c,
                         double tolerance = 1e-9);

/// N = I − J_c⁺ J_c (nv×nv), the orthogonal projector onto ker J_c: every u = N u₀ keeps the
/// contacts still (J_c N = 0) [RD: u = J_c⁺ 0 + N u₀]. J_c⁺ by SVD with the same tolerance.
Eigen::MatrixXd contact_null_space(const Eigen::Ref<const Eigen::MatrixXd>& J_c,
                                   double tolerance = 1e-9);

}  // namespace rodyn
