#pragma once
/// Geometric Jacobians of frames and points, and their time derivatives.

#include "rodyn/kinematics/frames.hpp"

namespace rodyn {

/// Column k of every body's Jacobian in one pass (Pinocchio's computeJointJacobians):
///   J_k = Ad(T_I b(k)) S_k   — the twist of coordinate k at the world origin, world axes
/// Ref: [RD: 2.3 Jacobians]. O(n), no heap allocation.
/// @return data.J (6×nv); also runs forward_kinematics(q)
const Matrix6X& compute_joint_jacobians(const Model& model, Data& data,
                                        const Eigen::Ref<const Eigen::VectorXd>& q);

/// data.J from the placements of an earlier forward_kinematics (any of its overloads), so that
/// a caller who already ran FK(q, u) keeps its velocities: J_k = Ad(T_I b(k)) S_k.
/// @throws StateError if the placements were not computed
const Matrix6X& update_joint_jacobians(const Model& model, Data& data);

/// data.J and its time derivative data.dJ (6×nv):  J̇_k = v_b(k) ×ₘ J_k (world axes at the
/// world origin; the free-flyer's translation columns are constant). Also runs FK(q,u).
const Matrix6X& compute_joint_jacobian_rates(const Model& model, Data& data,
                                             const Eigen::Ref<const Eigen::VectorXd>& q,
                                             const Eigen::Ref<const Eigen::VectorXd>& u);

/// Geometric Jacobian J = [J_P; J_R] (6×nv) of frame F at its origin, in `rf` axes:
///   [v_F; ω_F] = J u,   J_P = J_P,O − S(I_r_IF) J_R  (world axes)
/// Columns of coordinates that do not move F are zero.
/// Needs compute_joint_jacobians(q) first (StateError otherwise). No heap allocation.
void frame_jacobian(const Model& model, const Data& data, int frame, ReferenceFrame rf,
                    Eigen::Ref<Matrix6X> J);

/// Jacobian of a point P fixed in body `body` (B_r_BP), translation rows only in `rf` axes
/// (3×nv), and the full 6×nv version at P with the body's angular rows.
void point_jacobian(const Model& model, const Data& data, int body, const Vector3& B_r_BP,
                    ReferenceFrame rf, Eigen::Ref<Matrix6X> J);

/// J̇ of frame F (6×nv, same point and axes as frame_jacobian). Needs
/// compute_joint_jacobian_rates(q,u) first.
void frame_jacobian_rate(const Model& model, const Data& data, int frame, ReferenceFrame rf,
                         Eigen::Ref<Matrix6X> dJ);

/// J̇ u of frame F for the same point and axes as frame_jacobian (6). In world axes this is
/// the classical acceleration of F's origin at u̇ = 0. Needs forward_kinematics(q,u).
Vector6 frame_jacobian_rate_times_u(const Model& model, const Data& data, int frame,
                                    ReferenceFrame rf);

/// Convenience: computes FK and all Jacobians at q (compute_joint_jacobians), then returns the
/// 6×nv Jacobian of frame `frame`; `compute_` because it needs no earlier stage, unlike
/// frame_jacobian(model, data, frame, rf, J) which reads one.
Matrix6X compute_frame_jacobian(const Model& model, Data& data,
                                const Eigen::Ref<const Eigen::VectorXd>& q, int frame,
                                ReferenceFrame rf = ReferenceFrame::World);

}  // namespace rodyn
