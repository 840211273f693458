#pragma once
/// Kinetic and potential energy of the multibody system.

#include <vector>

#include "rodyn/dynamics/springs.hpp"
#include "rodyn/model/data.hpp"
#include "rodyn/model/model.hpp"

namespace rodyn {

/// Kinetic energy from the body twists (not from M):
///   T(q,u) = Σᵢ ½ vᵢᵀ Iᵢ vᵢ  (= ½ uᵀ M(q) u)
/// Ref: [RD: 3.2 kinetic energy], [RBDA 2.13]. O(n), no heap allocation.
/// @param q  (nq) generalized positions; free-flyer [I_r_IB; ξ_IB], w first
/// @param u  (nv) generalized velocities [I_v_B; B_ω_IB; q̇_j]
/// @return   T in J; also runs forward_kinematics(q, u) (data.T_IB, data.v)
/// @throws   SizeError, DomainError (non-finite, quaternion off unit norm)
double kinetic_energy(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& u);

/// Gravitational potential energy of the moving bodies (zero for every CoM at height 0 of
/// the gravity direction; bodies welded to the world are excluded, as in Pinocchio):
///   U_g(q) = −Σᵢ mᵢ I_gᵀ I_r_ICᵢ(q)
/// Ref: [RD: 3.2 potential energy]. O(n), no heap allocation.
/// @param q  (nq) generalized positions
/// @return   U_g in J; also runs forward_kinematics(q) (data.T_IB)
/// @throws   SizeError, DomainError
double potential_energy(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q);

/// U_g from the placements already in data.T_IB (after forward_kinematics(q)), no pass.
double potential_energy(const Model& model, const Data& data);

/// Total potential energy: gravity plus the elastic energy of `springs`:
///   U(q) = U_g(q) + Σ_s U_s(q)   (U_s: see spring_potential_energy)
/// Ref: [RD: 3.2 potential energy]. O(n + #springs), no heap allocation.
/// @throws SizeError, DomainError, NameError (bad spring description)
double potential_energy(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                        const std::vector<Spring>& springs);

/// Mechanical energy T(q,u) + U_g(q) (gravity only). O(n), no heap allocation.
double mechanical_energy(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                         const Eigen::Ref<const Eigen::VectorXd>& u);

}  // namespace rodyn
