#pragma once
/// Centre of mass, its Jacobian, and the centroidal momentum (matrix A_G, Ȧ_G u).
/// All results are in world axes; momenta are stacked [linear; angular] (DESIGN.md). Only
/// the moving bodies count (links welded to the world are excluded, as in Pinocchio).

#include "rodyn/model/data.hpp"
#include "rodyn/model/model.hpp"

namespace rodyn {

/// Centre of mass of the moving bodies:
///   I_r_IC = (Σᵢ mᵢ I_r_ICᵢ) / Σᵢ mᵢ
/// Ref: [RD: 5.3 centroidal dynamics]. O(n), no heap allocation.
/// @param q  (nq) generalized positions; runs forward_kinematics(q)
/// @return   data.com (3)
/// @throws   SizeError, DomainError (bad q, or zero total mass)
const Vector3& center_of_mass(const Model& model, Data& data,
                              const Eigen::Ref<const Eigen::VectorXd>& q);

/// Centre of mass and its velocity:  I_v_C = (Σᵢ mᵢ I_v_Cᵢ) / Σᵢ mᵢ
/// @param u  (nv) generalized velocities; runs forward_kinematics(q, u)
/// @return   data.com; also sets data.vcom (3)
const Vector3& center_of_mass(const Model& model, Data& data,
                              const Eigen::Ref<const Eigen::VectorXd>& q,
                              const Eigen::Ref<const Eigen::VectorXd>& u);

/// Jacobian of the centre of mass, I_v_C = J_com u:
///   J_com = (Σᵢ mᵢ J_P,Cᵢ) / m,   column k = m_sub(k) (v_O,k + ω_k × I_r_IC,sub(k)) / m
/// computed from the composite inertias of the subtrees (data.Ic, body axes, the same values
/// crba computes). Ref: [RD: 5.3], [Orin 2013]. O(n), no heap allocation.
/// @param q  (nq); runs forward_kinematics(q)
/// @return   data.J_com (3×nv); also sets data.com and data.Ic
const Eigen::Matrix<double, 3, Eigen::Dynamic>& com_jacobian(
    const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q);

/// Centroidal momentum matrix, h_G = A_G u, rows [linear momentum; angular momentum about
/// the CoM], world axes:
///   column k = [f_k; n_O,k − I_r_IC × f_k],   [f_k; n_O,k] = Ad*(T_I b(k)) (I^c_b(k) S_k)
/// with I^c the composite inertia of the subtree of the coordinate's body (data.Ic).
/// Matches Pinocchio's ccrba Ag (converted to rodyn's u). Ref: [Orin 2013], [RD: 5.3].
/// O(n), no heap allocation.
/// @param q  (nq); runs forward_kinematics(q)
/// @return   data.A_G (6×nv); also sets data.com, data.J_com (= A_G top rows / m), data.Ic
const Matrix6X& centroidal_momentum_matrix(const Model& model, Data& data,
                                           const Eigen::Ref<const Eigen::VectorXd>& q);

/// Centroidal momentum summed body by body (not from A_G):
///   h_G = [Σᵢ mᵢ I_v_Cᵢ;  Σᵢ (I_Θᵢ I_ωᵢ + mᵢ (I_r_ICᵢ − I_r_IC) × I_v_Cᵢ)] = A_G u
/// Ref: [RD: 5.3]. O(n), no heap allocation.
/// @param u  (nv); runs forward_kinematics(q, u)
/// @return   data.h_G (6); also sets data.com and data.vcom
const Vector6& centroidal_momentum(const Model& model, Data& data,
                                   const Eigen::Ref<const Eigen::VectorXd>& q,
                                   const Eigen::Ref<const Eigen::VectorXd>& u);

/// Drift term of the centroidal momentum rate, ḣ_G = A_G u̇ + Ȧ_G u:
///   Ȧ_G u = ḣ_G(u̇ = 0) = [L̇; k̇_O − I_r_IC × L̇],
///   [L̇; k̇_O] = Σᵢ Ad*(T_Ii) (Iᵢ aᵢ⁰ + vᵢ ×f Iᵢ vᵢ),  aᵢ⁰ = body acceleration at u̇ = 0
/// (k̇_G = k̇_O − v_C × L − r_C × L̇ and v_C × L = 0). Gravity is not included.
/// Ref: [Orin 2013], [RD: 5.3]. O(n), no heap allocation.
/// @return data.dA_G_u (6); also sets data.h_G, data.com, data.vcom; overwrites data.a with
///         the accelerations at u̇ = 0 (data.stage keeps positions and velocities only)
const Vector6& centroidal_momentum_matrix_rate_times_u(const Model& model, Data& data,
                                                       const Eigen::Ref<const Eigen::VectorXd>& q,
                                                       const Eigen::Ref<const Eigen::VectorXd>& u);

/// Linear and angular momentum about a point P fixed in the world, world axes:
///   h_P = [L; k_P],  k_P = k_G + (I_r_IC − I_r_IP) × L
/// Ref: [RD: 5.3]. O(n), no heap allocation.
/// @param I_r_IP  the point P (world); runs centroidal_momentum(q, u)
Vector6 momentum_about_point(const Model& model, Data& data,
                             const Eigen::Ref<const Eigen::VectorXd>& q,
                             const Eigen::Ref<const Eigen::VectorXd>& u, const Vector3& I_r_IP);

}  // namespace rodyn
