#pragma once
/// Kinematic tasks for inverse differential kinematics: each turns the current model state
/// into a task equation J u = w* (ik/differential_ik.hpp) with a proportional feedback
///   w* = w_ff + k_p Δχ.
///
/// Task kinds (frame F, twists linear first, world axes at F's origin):
///   FramePosition:       J = J_P (3×nv),  Δχ = I_r* − I_r_IF
///   FrameOrientation:    J = J_R (3×nv),  Δχ = C* ⊟ C_IF = log(C* C_IFᵀ)  (world rotation vector)
///   FramePose:           J = [J_P; J_R],  Δχ = [I_r* − I_r_IF; C* ⊟ C_IF]
///   CenterOfMass:        J = J_C (3×nv),  Δχ = I_r_C* − I_r_IC  (moving bodies' CoM, world)
///   JointPosture:        J = I (nv×nv),   Δχ = q* ⊖ q = difference(q, q*)
///   JointLimitAvoidance: J = I (nv×nv),   w* = −k_p ∇H(q),
///       H(q) = 1/(2n) Σᵢ ((qᵢ − q̄ᵢ)/(q_max,i − q_min,i))²  over the n limited 1-dof joints,
///       q̄ᵢ the mid-range [Liégeois 1977]; put it last in a prioritized stack so that it acts
///       as a gradient in the null space of the tasks above it.
/// Ref: [RD: 2.5–2.8 (redundancy, multi-task, trajectory control)], [Siciliano 2009, 3.5.1].

#include "rodyn/ik/differential_ik.hpp"
#include "rodyn/math/types.hpp"
#include "rodyn/model/data.hpp"
#include "rodyn/model/model.hpp"

namespace rodyn {

enum class TaskType {
  FramePosition,
  FrameOrientation,
  FramePose,
  CenterOfMass,
  JointPosture,
  JointLimitAvoidance
};

/// A task and its set point. Build with the named constructors.
struct Task {
  TaskType type = TaskType::FramePose;
  int frame = -1;                        ///< frame index (frame tasks)
  Vector3 I_r_star = Vector3::Zero();    ///< desired position of F's origin (or of the CoM), world
  Matrix3 C_star = Matrix3::Identity();  ///< desired C_IF
  Vector6 I_w_ff = Vector6::Zero();      ///< feed-forward twist [v*; ω*] (world axes); the
                                         ///< position or orientation part for 3-row tasks
  Eigen::VectorXd q_star;                ///< (nq) desired posture (JointPosture)
  double gain = 1.0;                     ///< k_p (1/s)
  Eigen::VectorXd weight;                ///< optional row weights (see TaskEquation)

  static Task frame_position(int frame, const Vector3& I_r_star, double gain = 1.0);
  static Task frame_orientation(int frame, const Matrix3& C_star, double gain = 1.0);
  static Task frame_pose(int frame, const Vector3& I_r_star, const Matrix3& C_star,
                         double gain = 1.0);
  static Task center_of_mass(const Vector3& I_r_C_star, double gain = 1.0);
  static Task joint_posture(const Eigen::VectorXd& q_star, double gain = 1.0);
  static Task joint_limit_avoidance(double gain = 1.0);
};

/// Task equation of `task` at configuration q (see the table at the top of this header).
/// Ref: [RD: 2.7–2.8]. Allocates the returned matrices.
/// @pre  compute_joint_jacobians(model, data, q) with the same q (frame tasks); checked by
///       the stage tag (StateError), not the value of q
/// @param q (nq) configuration
/// @throws SizeError, DomainError (bad q, wrong q_star size), NameError-free: frame out of
///         range is a SizeError; StateError if the Jacobians were not computed
TaskEquation task_equation(const Model& model, const Data& data, const Task& task,
                           const Eigen::Ref<const Eigen::VectorXd>& q);

/// Task error Δχ of a frame or posture task (the feedback term without gain), as above.
/// @pre forward_kinematics(model, data, q) (frame tasks)
Eigen::VectorXd task_error(const Model& model, const Data& data, const Task& task,
                           const Eigen::Ref<const Eigen::VectorXd>& q);

/// ∇H(q) of the joint-limit-avoidance criterion, in velocity coordinates (nv); zero for
/// unlimited and multi-dof (free-flyer) coordinates.
Eigen::VectorXd joint_limit_gradient(const Model& model,
                                     const Eigen::Ref<const Eigen::VectorXd>& q);

}  // namespace rodyn
