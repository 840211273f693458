#pragma once
/// Joint types and their motion subspaces.

#include <string>

namespace rodyn {

/// Closed set of joint types (dispatched by switch, no virtual calls).
///   Revolute, Continuous: rotation θ about a unit axis a (joint frame), nq = nv = 1;
///       Continuous is a revolute joint without position limits.
///   Prismatic: translation d along a unit axis a, nq = nv = 1.
///   FreeFlyer: q = [I_r_IB; ξ_IB] (nq = 7, quaternion w first), u = [I_v_B; B_ω_IB] (nv = 6).
/// URDF fixed joints create no joint: the child link is merged into its parent body.
enum class JointType { Revolute, Continuous, Prismatic, FreeFlyer };

/// Number of configuration coordinates of a joint type.
inline int joint_nq(JointType t) { return t == JointType::FreeFlyer ? 7 : 1; }
/// Number of velocity coordinates of a joint type.
inline int joint_nv(JointType t) { return t == JointType::FreeFlyer ? 6 : 1; }

/// "revolute", "continuous", "prismatic", "free_flyer".
const char* to_string(JointType t);

}  // namespace rodyn
