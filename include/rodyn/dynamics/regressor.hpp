#pragma once
/// Linear-in-parameters form of inverse dynamics, τ = Y(q, u, u̇) θ.

#include "rodyn/model/data.hpp"
#include "rodyn/model/model.hpp"

namespace rodyn {

/// Number of inertial parameters of the model's moving bodies: 10 (nbodies − 1).
inline int num_inertial_parameters(const Model& model) { return 10 * (model.nbodies - 1); }

/// Stacked inertial parameters θ = [θ₁; …; θ_{n}] of bodies 1..nbodies−1, each the 10-vector
///   θᵢ = [m, m c_x, m c_y, m c_z, Θxx, Θxy, Θyy, Θxz, Θyz, Θzz]
/// about the BODY ORIGIN in body axes (SpatialInertia::parameters()).
/// @return (10 (nbodies − 1)) vector (allocates)
Eigen::VectorXd inertial_parameters(const Model& model);

/// Joint-torque regressor Y (nv × 10 (nbodies − 1)) with Y θ = τ = rnea(q, u, u̇) (gravity
/// included, no external forces). Body i's force is linear in its parameters,
///   fᵢ = Iᵢ aᵢ + vᵢ ×f (Iᵢ vᵢ) = Φ(aᵢ, vᵢ) θᵢ   (aᵢ with the base acceleration −I_g),
/// and coordinate k of body b collects the forces of b's subtree:
///   Y(k, block i) = S_kᵀ X*_{b←i} Φ(aᵢ, vᵢ)   for every i in the subtree of b, else 0.
/// Ref: [RD: 3.5 parameter identification], [Atkeson, An, Hollerbach 1986], [RBDA 5].
/// O(n·depth), no heap allocation.
/// @param q, u, du  (nq), (nv), (nv); runs forward_kinematics(q, u, du)
/// @param Y         output (nv × 10 (nbodies − 1)), overwritten
/// @throws SizeError (bad sizes of q, u, du or Y), DomainError
void joint_torque_regressor(const Model& model, Data& data,
                            const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& u,
                            const Eigen::Ref<const Eigen::VectorXd>& du,
                            Eigen::Ref<Eigen::MatrixXd> Y);

/// Convenience returning Y (allocates the result).
Eigen::MatrixXd joint_torque_regressor(const Model& model, Data& data,
                                       const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& u,
                                       const Eigen::Ref<const Eigen::VectorXd>& du);

}  // namespace rodyn
