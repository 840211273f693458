#pragma once
/// References of the controllers: a joint-space set-point or trajectory (q*, u*, u̇*) and a
/// task-space set-point or trajectory of a frame (T_IF*, w*, ẇ*), sampled at the time of
/// the measured state.

#include <memory>

#include <Eigen/Core>

#include "rodyn/ik/trajectory.hpp"
#include "rodyn/math/transform.hpp"
#include "rodyn/math/types.hpp"

namespace rodyn {

/// Joint-space reference of a fixed-base model (nq = nv = n): either a constant set-point
/// (q*, u*, u̇*) or a JointTrajectory (shared, not copied) sampled at t.
class JointReference {
 public:
  JointReference() = default;
  /// Set-point q* = q, u* = u̇* = 0 (n = q.size()).
  explicit JointReference(const Eigen::VectorXd& q);

  /// Constant set-point; u, du empty = zero.
  /// @throws SizeError (u, du not of size q.size()), DomainError (non-finite)
  void set_point(const Eigen::VectorXd& q, const Eigen::VectorXd& u = {},
                 const Eigen::VectorXd& du = {});
  /// Trajectory reference. @throws StateError (null), SizeError (dimension ≠ dimension())
  /// when a dimension is already fixed.
  void set_trajectory(std::shared_ptr<const JointTrajectory> trajectory);

  /// n (0 before the first set).
  int dimension() const { return static_cast<int>(set_point_.q.size()); }
  bool has_trajectory() const { return trajectory_ != nullptr; }

  /// The reference at time t into `out` (pre-sized: q, u, du of size dimension()).
  /// No heap allocation.
  void sample(double t, JointSample& out) const;

 private:
  JointSample set_point_;
  std::shared_ptr<const JointTrajectory> trajectory_;
};

/// Task-space reference of one frame: either a constant pose (zero twist and acceleration)
/// or a TaskTrajectory (shared) sampled at t; world axes, twists [v; ω].
class TaskReference {
 public:
  TaskReference() = default;
  explicit TaskReference(const Transform& T_IF) { set_point(T_IF); }

  /// Constant pose set-point. @throws DomainError (non-finite)
  void set_point(const Transform& T_IF, const Vector6& twist = Vector6::Zero(),
                 const Vector6& acc = Vector6::Zero());
  /// Trajectory reference. @throws StateError (null)
  void set_trajectory(std::shared_ptr<const TaskTrajectory> trajectory);
  bool has_trajectory() const { return trajectory_ != nullptr; }

  /// Pose, twist, acceleration at t. No heap allocation.
  PoseSample sample(double t) const;

 private:
  PoseSample set_point_;
  std::shared_ptr<const TaskTrajectory> trajectory_;
};

}  // namespace rodyn
