#include "rodyn/control/reference.hpp"

#include <string>

#include "rodyn/core/check.hpp"
#include "rodyn/core/error.hpp"

namespace rodyn {

JointReference::JointReference(const Eigen::VectorXd& q) { set_point(q); }

void JointReference::set_point(const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                               const Eigen::VectorXd& du) {
  const Eigen::Index n = q.size();
  check_finite("q*", q);
  if (dimension() > 0) check_size("q*", n, dimension());
  JointSample s(static_cast<int>(n));
  s.q = q;
  if (u.size() != 0) {
    check_vector("u*", u, n);
    s.u = u;
  }
  if (du.size() != 0) {
    check_vector("du*", du, n);
    s.du = du;
  }
  set_point_ = s;
  trajectory_.reset();
}

void JointReference::set_trajectory(std::shared_ptr<const JointTrajectory> trajectory) {
  if (trajectory == nullptr) throw StateError("JointReference: null trajectory");
  if (dimension() > 0) check_size("trajectory dimension", trajectory->dimension(), dimension());
  if (dimension() == 0) set_point_ = JointSample(trajectory->dimension());
  trajectory_ = std::move(trajectory);
}

void JointReference::sample(double t, JointSample& out) const {
  if (trajectory_ != nullptr) {
    trajectory_->sample(t, out);
    return;
  }
  out.q = set_point_.q;
  out.u = set_point_.u;
  out.du = set_point_.du;
}

void TaskReference::set_point(const Transform& T_IF, const Vector6& twist, const Vector6& acc) {
  check_finite("T_IF*.C", T_IF.C);
  check_finite("T_IF*.r", T_IF.r);
  check_finite("twist*", twist);
  check_finite("acc*", acc);
  set_point_.T = T_IF;
  set_point_.twist = twist;
  set_point_.acc = acc;
  trajectory_.reset();
}

void TaskReference::set_trajectory(std::shared_ptr<const TaskTrajectory> trajectory) {
  if (trajectory == nullptr) throw StateError("TaskReference: null trajectory");
  trajectory_ = std::move(trajectory);
}

PoseSample TaskReference::sample(double t) const {
  return trajectory_ != nullptr ? trajectory_->sample(t) : set_point_;
}

}  // namespace rodyn
