#include "rodyn/aerial/multirotor/control.hpp"

#include <algorithm>
#include <cmath>

#include "rodyn/core/error.hpp"
#include "rodyn/ik/trajectory.hpp"
#include "rodyn/math/angle.hpp"
#include "rodyn/math/euler.hpp"
#include "rodyn/math/rotation_rates.hpp"

namespace rodyn {
namespace {


Vector3 vee(const Matrix3& S) { return Vector3(S(2, 1), S(0, 2), S(1, 0)); }

}  // namespace

Vector3 attitude_error_so3(const Matrix3& R, const Matrix3& R_d) {
  return 0.5 * vee(R_d.transpose() * R - R.transpose() * R_d);
}

Vector3 attitude_control_so3(const Multirotor& v, const MultirotorState& x, const Matrix3& R_d,
                             const Vector3& k_R, const Vector3& k_w, const Vector3& w_d) {
  const Matrix3 R = x.xi.rotation_matrix();
  const Vector3 e_R = attitude_error_so3(R, R_d);
  const Vector3 e_w = x.w - R.transpose() * R_d * w_d;
  return v.inertia * (-k_R.cwiseProduct(e_R) - k_w.cwiseProduct(e_w)) + x.w.cross(v.inertia * x.w);
}

Matrix3 tait_bryan_J_r(const Vector3& rpy) {
  const Matrix3 E =
      E_R_euler(EulerSequence::ZYX, Vector3(rpy[2], rpy[1], rpy[0]), ReferenceFrame::Body);
  Matrix3 J;
  J << E.col(2), E.col(1), E.col(0);
  return J;
}

Vector3 attitude_control_tait_bryan(const Multirotor& v, const MultirotorState& x,
                                    const Vector3& rpy_d, const Vector3& k_p, const Vector3& k_d,
                                    TaitBryanStatus* status, double gimbal_tol) {
  const Vector3 ypr = euler_from_quat(EulerSequence::ZYX, x.xi);
  const Vector3 rpy(ypr[2], ypr[1], ypr[0]);
  if (status)
    *status = std::abs(std::cos(rpy[1])) <= gimbal_tol ? TaitBryanStatus::GimbalLock
                                                       : TaitBryanStatus::Ok;
  Vector3 e;
  for (int i = 0; i < 3; ++i) e[i] = wrap_angle(rpy_d[i] - rpy[i]);
  const Vector3 w_cmd = tait_bryan_J_r(rpy) * k_p.cwiseProduct(e);
  return v.inertia * k_d.cwiseProduct(w_cmd - x.w) + x.w.cross(v.inertia * x.w);
}

double altitude_control(const Multirotor& v, const MultirotorState& x, double z_d, double dz_d,
                        double ddz_d, double k_p, double k_d) {
  const Matrix3 R = x.xi.rotation_matrix();
  const double dz = world_velocity(x).z();
  const double R33 = std::max(0.2, R(2, 2));
  return v.mass * (v.gravity.norm() + ddz_d + k_p * (z_d - x.r.z()) + k_d * (dz_d - dz)) / R33;
}

FlatOutput quintic_flat_output(const Vector3& r0, double yaw0, const Vector3& r1, double yaw1,
                               double T, double t) {
  if (!(T > 0.0)) throw DomainError("quintic_flat_output: T must be positive");
  const double tau = std::min(1.0, std::max(0.0, t / T));
  const double s = tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau);
  const bool inside = t > 0.0 && t < T;
  const double ds = inside ? 30.0 * tau * tau * (1.0 - tau) * (1.0 - tau) / T : 0.0;
  const double dds = inside ? 60.0 * tau * (1.0 - tau) * (1.0 - 2.0 * tau) / (T * T) : 0.0;
  const double ddds = inside ? 60.0 * (1.0 - 6.0 * tau + 6.0 * tau * tau) / (T * T * T) : 0.0;
  FlatOutput f;
  f.r = r0 + (r1 - r0) * s;
  f.v = (r1 - r0) * ds;
  f.a = (r1 - r0) * dds;
  f.j = (r1 - r0) * ddds;
  f.yaw = yaw0 + (yaw1 - yaw0) * s;
  f.yaw_rate = (yaw1 - yaw0) * ds;
  return f;
}

FlatOutput flat_output_from_sample(const JointSample& s) {
  if (s.q.size() != 4 || s.u.size() != 4 || s.du.size() != 4)
    throw SizeError("flat_output_from_sample: sample must have size 4 (x, y, z, yaw)");
  FlatOutput f;
  f.r = s.q.head<3>();
  f.v = s.u.head<3>();
  f.a = s.du.head<3>();
  if (s.ddu.size() == 4) f.j = s.ddu.head<3>();
  f.yaw = s.q[3];
  f.yaw_rate = s.u[3];
  return f;
}

MultirotorCommand position_control(const Multirotor& v, const MultirotorState& x,
                                   const FlatOutput& ref, const PositionControlGains& g) {
  const Vector3 a_cmd = ref.a + g.k_p.cwiseProduct(ref.r - x.r) +
                        g.k_d.cwiseProduct(ref.v - world_velocity(x));
  Vector3 F = v.mass * (a_cmd - v.gravity);
  // Tilt limit: keep the vertical part, shrink the horizontal part.
  if (F.z() < 0.1 * v.mass * v.gravity.norm()) F.z() = 0.1 * v.mass * v.gravity.norm();
  const double h = F.head<2>().norm(), hmax = F.z() * std::tan(g.max_tilt);
  if (h > hmax) F.head<2>() *= hmax / h;
  const Matrix3 R = x.xi.rotation_matrix();
  MultirotorCommand cmd;
  const Vector3 b3 = F.normalized();
  const Vector3 b1c(std::cos(ref.yaw), std::sin(ref.yaw), 0.0);
  Vector3 b2 = b3.cross(b1c);
  b2.normalize();
  const Vector3 b1 = b2.cross(b3);
  cmd.R_d << b1, b2, b3;
  cmd.wrench[0] = F.dot(R.col(2));
  const Vector3 h_w = v.mass / F.norm() * (ref.j - b3.dot(ref.j) * b3);
  const Vector3 w_d(-h_w.dot(b2), h_w.dot(b1), ref.yaw_rate * b3.z());
  cmd.wrench.tail<3>() = attitude_control_so3(v, x, cmd.R_d, g.k_R, g.k_w, w_d);
  cmd.allocation = allocate(v, cmd.wrench);
  return cmd;
}

}  // namespace rodyn
