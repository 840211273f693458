#pragma once
/// The velocity- and gravity-dependent terms of the equations of motion
///   M(q) u̇ + b(q,u) + g(q) = τ.

#include "rodyn/model/data.hpp"
#include "rodyn/model/model.hpp"

namespace rodyn {

/// Nonlinear effects, Coriolis/centrifugal plus gravity, by one RNEA pass with u̇ = 0:
///   nle(q,u) = b(q,u) + g(q) = rnea(q, u, 0)
/// Ref: [RD: equations of motion], [RBDA 5.3]. O(n), no heap allocation.
/// @param q  generalized positions (nq);  @param u  generalized velocities (nv)
/// @return   data.nle (nv); also sets data.T_pB, T_IB, S, v (stage positions|velocities)
/// @throws   SizeError, DomainError (non-finite input, quaternion off unit norm)
const Eigen::VectorXd& nonlinear_effects(const Model& model, Data& data,
                                         const Eigen::Ref<const Eigen::VectorXd>& q,
                                         const Eigen::Ref<const Eigen::VectorXd>& u);

/// Generalized gravity, the generalized force that holds the robot still:
///   g(q) = rnea(q, 0, 0) = −Σ_i J_C,iᵀ m_i I_g  (J_C,i: Jacobian of the CoM of body i)
/// Ref: [RD: equations of motion]. O(n), no heap allocation.
/// @param q  generalized positions (nq)
/// @return   data.g (nv); also sets the placements (stage positions|velocities, v = 0)
/// @throws   SizeError, DomainError
const Eigen::VectorXd& generalized_gravity(const Model& model, Data& data,
                                           const Eigen::Ref<const Eigen::VectorXd>& q);

/// Coriolis and centrifugal forces alone (no gravity):
///   b(q,u) = C(q,u) u = nle(q,u) − g(q)   (RNEA with a_0 = 0 and u̇ = 0)
/// Ref: [RD: equations of motion]. O(n), no heap allocation.
/// @return   data.b (nv); also sets the placements and data.v
/// @throws   SizeError, DomainError
const Eigen::VectorXd& coriolis_centrifugal(const Model& model, Data& data,
                                            const Eigen::Ref<const Eigen::VectorXd>& q,
                                            const Eigen::Ref<const Eigen::VectorXd>& u);

}  // namespace rodyn
