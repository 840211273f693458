// Task equations J u = w*, w* = w_ff + k_p Δχ (table in include/rodyn/ik/task.hpp).
//   frame tasks: J from frame_jacobian(World) = [J_P; J_R] at F's origin, world axes;
//                Δχ_P = I_r* − I_r_IF,  Δχ_R = log(C* C_IFᵀ) (world rotation vector)
//   posture:     Δχ = difference(q, q*) (velocity coordinates, free-flyer included)
//   limits:      ∂H/∂qᵢ = (qᵢ − q̄ᵢ) / (n (q_max,i − q_min,i)²)
// Ref: [RD: 2.7 IK, rotation-vector error; 2.8 trajectory control], [Liégeois 1977].
// The notes write the rotation error as C_GS(Δφ) = C_GI(φ*) C_SI(φᵗ); with C_IF the
// world-from-frame rotation the correct world-frame error is C(Δφ) = C* C_IFᵀ (boxminus),
// checked by TaskEquation.OrientationErrorIsWorldRotationVector in tests/ik/task_test.cpp.

#include "rodyn/ik/task.hpp"

#include <cmath>
#include <string>

#include "kinematics/internal/require_stage.hpp"
#include "rodyn/core/check.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/kinematics/jacobian.hpp"
#include "rodyn/math/so3.hpp"
#include "rodyn/model/configuration.hpp"

namespace rodyn {
namespace {

bool is_frame_task(TaskType t) {
  return t == TaskType::FramePosition || t == TaskType::FrameOrientation ||
         t == TaskType::FramePose;
}

void check_frame(const Model& model, int frame) {
  if (frame < 0 || frame >= static_cast<int>(model.frames.size()))
    throw SizeError("task.frame: expected an index in [0, " + std::to_string(model.frames.size()) +
                    "), got " + std::to_string(frame));
}

}  // namespace

Task Task::frame_position(int frame, const Vector3& I_r_star, double gain) {
  Task t;
  t.type = TaskType::FramePosition;
  t.frame = frame;
  t.I_r_star = I_r_star;
  t.gain = gain;
  return t;
}

Task Task::frame_orientation(int frame, const Matrix3& C_star, double gain) {
  Task t;
  t.type = TaskType::FrameOrientation;
  t.frame = frame;
  t.C_star = C_star;
  t.gain = gain;
  return t;
}

Task Task::frame_pose(int frame, const Vector3& I_r_star, const Matrix3& C_star, double gain) {
  Task t;
  t.type = TaskType::FramePose;
  t.frame = frame;
  t.I_r_star = I_r_star;
  t.C_star = C_star;
  t.gain = gain;
  return t;
}

Task Task::center_of_mass(const Vector3& I_r_C_star, double gain) {
  if (!I_r_C_star.allFinite()) throw DomainError("center_of_mass task: non-finite target");
  Task t;
  t.type = TaskType::CenterOfMass;
  t.I_r_star = I_r_C_star;
  t.gain = gain;
  return t;
}

Task Task::joint_posture(const Eigen::VectorXd& q_star, double gain) {
  Task t;
  t.type = TaskType::JointPosture;
  t.q_star = q_star;
  t.gain = gain;
  return t;
}

Task Task::joint_limit_avoidance(double gain) {
  Task t;
  t.type = TaskType::JointLimitAvoidance;
  t.gain = gain;
  return t;
}

Eigen::VectorXd joint_limit_gradient(const Model& model,
                                     const Eigen::Ref<const Eigen::VectorXd>& q) {
  check_configuration(model, q, "q");
  Eigen::VectorXd grad = Eigen::VectorXd::Zero(model.nv);
  int n = 0;
  for (int i = 1; i < model.nbodies; ++i) {
    if (model.nq_joint[i] != 1) continue;
    const int iq = model.idx_q[i];
    const double lo = model.lower_position_limit[iq], hi = model.upper_position_limit[iq];
    if (std::isfinite(lo) && std::isfinite(hi) && hi > lo) ++n;
  }
  if (n == 0) return grad;
  for (int i = 1; i < model.nbodies; ++i) {
    if (model.nq_joint[i] != 1) continue;
    const int iq = model.idx_q[i];
    const double lo = model.lower_position_limit[iq], hi = model.upper_position_limit[iq];
    if (!(std::isfinite(lo) && std::isfinite(hi) && hi > lo)) continue;
    const double range = hi - lo;
    grad[model.idx_v[i]] = (q[iq] - 0.5 * (lo + hi)) / (n * range * range);
  }
  return grad;
}

namespace {

// CoM of the moving bodies and its Jacobian J_C = Σ m_i J_P(c_i) / Σ m_i, from the body
// placements and Jacobian columns already in data (same formulas as dynamics/centroidal).
void com_and_jacobian(const Model& model, const Data& data, Vector3& com, Eigen::MatrixXd* J_C) {
  const double mass = model.total_mass();
  if (!(mass > 0.0)) throw DomainError("center_of_mass task: the model has no moving mass");
  com.setZero();
  Matrix6X J(6, model.nv);
  if (J_C) J_C->setZero(3, model.nv);
  for (int i = 1; i < model.nbodies; ++i) {
    const double m = model.inertia[i].mass();
    if (m <= 0.0) continue;
    const Vector3 c = model.inertia[i].com();
    com += m * data.T_IB[i].act(c);
    if (J_C) {
      point_jacobian(model, data, i, c, ReferenceFrame::World, J);
      *J_C += m * J.topRows<3>();
    }
  }
  com /= mass;
  if (J_C) *J_C /= mass;
}

}  // namespace

Eigen::VectorXd task_error(const Model& model, const Data& data, const Task& task,
                           const Eigen::Ref<const Eigen::VectorXd>& q) {
  check_configuration(model, q, "q");
  if (is_frame_task(task.type)) {
    check_frame(model, task.frame);
    const Transform T = frame_placement(model, data, task.frame);
    if (task.type == TaskType::FramePosition) return task.I_r_star - T.r;
    if (task.type == TaskType::FrameOrientation) return boxminus(task.C_star, T.C);
    Eigen::VectorXd e(6);
    e << task.I_r_star - T.r, boxminus(task.C_star, T.C);
    return e;
  }
  if (task.type == TaskType::CenterOfMass) {
    internal::require_stage(model, data, kStagePositions, "task_error");
    Vector3 com;
    com_and_jacobian(model, data, com, nullptr);
    return task.I_r_star - com;
  }
  if (task.type == TaskType::JointPosture) {
    check_configuration(model, task.q_star, "task.q_star");
    return difference(model, q, task.q_star);
  }
  // JointLimitAvoidance: the descent direction −∇H
  return -joint_limit_gradient(model, q);
}

TaskEquation task_equation(const Model& model, const Data& data, const Task& task,
                           const Eigen::Ref<const Eigen::VectorXd>& q) {
  if (!std::isfinite(task.gain)) throw DomainError("task.gain: non-finite");
  TaskEquation eq;
  eq.weight = task.weight;
  if (is_frame_task(task.type)) {
    check_frame(model, task.frame);
    internal::require_stage(model, data, kStageJacobians, "task_equation");
    Matrix6X J(6, model.nv);
    frame_jacobian(model, data, task.frame, ReferenceFrame::World, J);
    const Eigen::VectorXd e = task_error(model, data, task, q);
    switch (task.type) {
      case TaskType::FramePosition:
        eq.J = J.topRows<3>();
        eq.w_star = task.I_w_ff.head<3>() + task.gain * e;
        break;
      case TaskType::FrameOrientation:
        eq.J = J.bottomRows<3>();
        eq.w_star = task.I_w_ff.tail<3>() + task.gain * e;
        break;
      default:
        eq.J = J;
        eq.w_star = task.I_w_ff + task.gain * e;
        break;
    }
    return eq;
  }
  if (task.type == TaskType::CenterOfMass) {
    check_configuration(model, q, "q");
    internal::require_stage(model, data, kStageJacobians, "task_equation");
    Vector3 com;
    com_and_jacobian(model, data, com, &eq.J);
    eq.w_star = task.I_w_ff.head<3>() + task.gain * (task.I_r_star - com);
    return eq;
  }
  eq.J = Eigen::MatrixXd::Identity(model.nv, model.nv);
  eq.w_star = task.gain * task_error(model, data, task, q);
  return eq;
}

}  // namespace rodyn
