#pragma once
// Per-joint kernel shared by kinematics and dynamics (not public API).
//
// Joint i, parent λ(i); T_λi(q) = T_parent_joint[i] · X_J(q_i), with
//   revolute   X_J = (Rot(a, θ), 0),           S = [0; a]            (body axes)
//   prismatic  X_J = (1, a d),                  S = [a; 0]
//   free-flyer X_J = (C(ξ), r),                 S = [Cᵀ 0; 0 1], so S u = [Cᵀ I_v; B_ω]
// and the joint bias c_J = Ṡ u = [−B_ω × Cᵀ I_v; 0] (free-flyer only).   Ref: [RBDA 4.4]

#include <cmath>

#include "rodyn/model/model.hpp"
#include "rodyn/spatial/motion.hpp"

namespace rodyn {
namespace internal {

/// Rotation by angle θ about the unit axis a (Rodrigues), with exact forms for ±x, ±y, ±z.
inline Matrix3 axis_rotation(const Vector3& a, double s, double c) {
  Matrix3 R;
  const double t = 1.0 - c;
  const double x = a.x(), y = a.y(), z = a.z();
  R << c + t * x * x, t * x * y - s * z, t * x * z + s * y,  //
      t * x * y + s * z, c + t * y * y, t * y * z - s * x,   //
      t * x * z - s * y, t * y * z + s * x, c + t * z * z;
  return R;
}

/// C_J(ξ) of a free-flyer from its quaternion [w, x, y, z] at q[3…6], normalized locally (the
/// caller has checked it is within tolerance of unit norm). `q` points at the joint's first
/// coordinate.
inline Matrix3 free_flyer_rotation(const double* q) {
  const double n = std::sqrt(q[3] * q[3] + q[4] * q[4] + q[5] * q[5] + q[6] * q[6]);
  const double w = q[3] / n, x = q[4] / n, y = q[5] / n, z = q[6] / n;
  Matrix3 C;
  C << 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),  //
      2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),   //
      2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y);
  return C;
}

/// T_λi(q) and, for the free-flyer, the q-dependent linear block of S (columns of `S`).
/// `q` points at the joint's first coordinate. The quaternion is normalized locally (the
/// caller has checked it is within tolerance).
inline Transform joint_placement(const Model& m, int i, const double* q) {
  const Transform& T0 = m.T_parent_joint[i];
  switch (m.joint_type[i]) {
    case JointType::Revolute:
    case JointType::Continuous: {
      const double s = std::sin(q[0]), c = std::cos(q[0]);
      return {T0.C * axis_rotation(m.joint_axis[i], s, c), T0.r};
    }
    case JointType::Prismatic: return {T0.C, T0.r + T0.C * (q[0] * m.joint_axis[i])};
    case JointType::FreeFlyer:
      return {T0.C * free_flyer_rotation(q), T0.r + T0.C * Vector3(q[0], q[1], q[2])};
  }
  return T0;
}

/// Writes the motion-subspace columns of joint i into S (6×nv, body axes).
/// `C_J` is the rotation of X_J (only used by the free-flyer).
template <typename MatS>
inline void joint_subspace(const Model& m, int i, const Matrix3& C_J, MatS& S) {
  const int iv = m.idx_v[i];
  switch (m.joint_type[i]) {
    case JointType::Revolute:
    case JointType::Continuous:
      S.col(iv).template head<3>().setZero();
      S.col(iv).template tail<3>() = m.joint_axis[i];
      break;
    case JointType::Prismatic:
      S.col(iv).template head<3>() = m.joint_axis[i];
      S.col(iv).template tail<3>().setZero();
      break;
    case JointType::FreeFlyer:
      S.template block<3, 3>(0, iv) = C_J.transpose();
      S.template block<3, 3>(3, iv).setZero();
      S.template block<3, 3>(0, iv + 3).setZero();
      S.template block<3, 3>(3, iv + 3).setIdentity();
      break;
  }
}

/// Joint velocity v_J = S_i u_i (body axes). `u` points at the joint's first coordinate.
inline Motion joint_velocity(const Model& m, int i, const Matrix6X& S, const double* u) {
  const int iv = m.idx_v[i];
  switch (m.joint_type[i]) {
    case JointType::FreeFlyer:
      return {S.block<3, 3>(0, iv) * Vector3(u[0], u[1], u[2]), Vector3(u[3], u[4], u[5])};
    default: return Motion(S.col(iv) * u[0]);
  }
}

/// Joint bias c_J = Ṡ u (free-flyer: [−B_ω × Cᵀ I_v; 0]; zero otherwise).
inline Motion joint_bias(const Model& m, int i, const Motion& v_J) {
  if (m.joint_type[i] != JointType::FreeFlyer) return Motion();
  return {-v_J.w.cross(v_J.v), Vector3::Zero()};
}

}  // namespace internal
}  // namespace rodyn
