#pragma once
/// Inverse dynamics by the recursive Newton–Euler algorithm (RNEA).

#include <vector>

#include "rodyn/model/data.hpp"
#include "rodyn/model/model.hpp"

namespace rodyn {

/// Inverse dynamics by the recursive Newton–Euler algorithm:
///   τ = M(q) u̇ + b(q,u) + g(q)
/// Gravity enters as the base acceleration a_0 = −I_g (model.gravity, world axes).
/// Free-flyer: τ_b = S_1ᵀ f_1 = [I_F (world axes); B_T (base axes)], the dual of
/// u_b = [I_v_B; B_ω_IB], so uᵀτ is power.
/// Ref: [RD: Newton–Euler], [RBDA ch. 5, Table 5.1]. O(n), no heap allocation.
/// @param q   generalized positions (nq); free-flyer part [I_r_IB; ξ_IB], w first
/// @param u   generalized velocities (nv); u = [I_v_B; B_ω_IB; q̇_j]
/// @param du  generalized accelerations u̇ (nv)
/// @return    data.tau (nv); also sets data.T_pB, T_IB, S, v (stage positions|velocities),
///            data.a_gf (accelerations incl. gravity) and data.f (joint wrenches, body axes)
/// @throws    SizeError if a length differs from nq or nv, DomainError (non-finite input,
///            quaternion off unit norm)
const Eigen::VectorXd& rnea(const Model& model, Data& data,
                            const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& u,
                            const Eigen::Ref<const Eigen::VectorXd>& du);

/// Inverse dynamics with external wrenches acting on the bodies:
///   τ = M(q) u̇ + b(q,u) + g(q) − Σ_i J_iᵀ F_ext,i
/// where J_i is the body-axes Jacobian of body i at its origin (frame_jacobian with
/// ReferenceFrame::Body of the body's frame).
/// Ref: [RBDA 5.3]. O(n), no heap allocation.
/// @param f_ext  nbodies wrenches; f_ext[i] = [F; T] acting on body i, in body i's axes, T about
///               body i's origin (entry 0, the world, is ignored). Build one from a world force
///               at a world point with body_wrench_from_world.
/// @return       data.tau (nv)
/// @throws       SizeError (also if f_ext.size() ≠ nbodies), DomainError
const Eigen::VectorXd& rnea(const Model& model, Data& data,
                            const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& u,
                            const Eigen::Ref<const Eigen::VectorXd>& du,
                            const std::vector<Force>& f_ext);

/// The wrench on body `body`, in its axes at its origin, of a force I_F (world axes) applied at
/// the world point I_r_IP plus a pure torque I_T (world axes):
///   B_F = C_IBᵀ I_F,   B_T = C_IBᵀ (I_T + (I_r_IP − I_r_IB) × I_F)
/// Needs forward_kinematics(q) (or any algorithm that sets the placements) first.
/// @throws StateError without placements, SizeError for a body index out of range
Force body_wrench_from_world(const Model& model, const Data& data, int body, const Vector3& I_F,
                             const Vector3& I_T, const Vector3& I_r_IP);

}  // namespace rodyn
