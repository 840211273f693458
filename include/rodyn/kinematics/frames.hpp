#pragma once
/// Placements, velocities and accelerations of frames and of points on bodies.

#include "rodyn/math/reference_frame.hpp"
#include "rodyn/model/data.hpp"
#include "rodyn/model/model.hpp"

namespace rodyn {


/// World placement of every frame: T_IF = T_IB · T_BF. Needs forward_kinematics(q) first.
/// @return data.T_IF  @throws StateError if the placements were not computed
const std::vector<Transform>& update_frame_placements(const Model& model, Data& data);

/// T_IF of one frame (needs forward_kinematics(q) first).
Transform frame_placement(const Model& model, const Data& data, int frame);

/// Twist [v_F; ω_F] of frame F at its origin, in `rf` axes (needs forward_kinematics(q,u)):
///   v_F = v_B + ω_B × B_r_BF  (rigid body, lecture 2.4)
Vector6 frame_velocity(const Model& model, const Data& data, int frame, ReferenceFrame rf);

/// Classical acceleration [a_F; ω̇] of F's origin, in `rf` axes (needs forward_kinematics(q,u,u̇)):
///   a_F = a_B + ω̇ × r + ω × (ω × r)  with r = B_r_BF
Vector6 frame_acceleration(const Model& model, const Data& data, int frame, ReferenceFrame rf);

/// World position, velocity and acceleration of a point P fixed in body `body`, given by
/// B_r_BP (the lecture's rigid-body formulas: I_v_P = I_v_B + I_ω × I_r_BP,
/// I_a_P = I_a_B + I_ω̇ × I_r_BP + I_ω × (I_ω × I_r_BP)).
Vector3 point_position(const Model& model, const Data& data, int body, const Vector3& B_r_BP);
Vector3 point_velocity(const Model& model, const Data& data, int body, const Vector3& B_r_BP);
Vector3 point_acceleration(const Model& model, const Data& data, int body, const Vector3& B_r_BP);

/// Twist of frame B relative to frame A, in A's axes: A_w_AB = [A_v_AB; A_ω_AB]
///   (A_v_AB = d/dt A_r_AB seen from A; A_ω_AB = C_IAᵀ(I_ω_IB − I_ω_IA)). Needs (q,u).
Vector6 relative_twist(const Model& model, const Data& data, int frame_A, int frame_B);

}  // namespace rodyn
