// Resolved-rate tracking (include/rodyn/ik/tracking.hpp):
//   f(t, q) = J(q)⁺ (w*(t) + K Δχ(t, q))   [tracked frame, first priority]
//             + N̄ (lower tasks)            [prioritized_differential_ik]
//   Euler: q ← q ⊞ f(t, q) dt;  RK4: k₁ = f(t, q), k₂ = f(t + dt/2, q ⊞ k₁dt/2),
//          k₃ = f(t + dt/2, q ⊞ k₂dt/2), k₄ = f(t + dt, q ⊞ k₃dt), q ← q ⊞ (k₁+2k₂+2k₃+k₄)dt/6
// (on a free-flyer the stage combination in the tangent space at q is the usual Lie-group RK4
// approximation; exact RK4 for vector-space joints).
// Ref: [RD: 2.8 Trajectory control], [Siciliano 2009, 3.7.1].

#include "rodyn/ik/tracking.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "rodyn/core/check.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/kinematics/jacobian.hpp"
#include "rodyn/math/so3.hpp"
#include "rodyn/model/configuration.hpp"

namespace rodyn {
namespace {

void check_options(const Model& model, int frame, const TrackingOptions& o) {
  if (frame < 0 || frame >= static_cast<int>(model.frames.size()))
    throw SizeError("track_trajectory frame: expected an index in [0, " +
                    std::to_string(model.frames.size()) + "), got " + std::to_string(frame));
  if (!std::isfinite(o.dt) || !(o.dt > 0.0))
    throw DomainError("TrackingOptions.dt: expected a finite value > 0");
  if (!std::isfinite(o.duration)) throw DomainError("TrackingOptions.duration: non-finite");
  if (!std::isfinite(o.kp_position) || o.kp_position < 0.0 || !std::isfinite(o.kp_orientation) ||
      o.kp_orientation < 0.0)
    throw DomainError("TrackingOptions: gains must be finite and >= 0");
  if (o.mode == IkTargetMode::Orientation)
    throw DomainError("TrackingOptions.mode: Orientation-only tracking is not supported");
  if (o.log_every < 1) throw DomainError("TrackingOptions.log_every: expected >= 1");
}

Vector6 pose_error(const Transform& T_star, const Transform& T) {
  Vector6 e;
  e << T_star.r - T.r, boxminus(T_star.C, T.C);
  return e;
}

Eigen::VectorXd rate(const Model& model, Data& data, int frame, const TaskTrajectory& path,
                     double t, const Eigen::VectorXd& q, const TrackingOptions& o,
                     Vector6* error_out) {
  compute_joint_jacobians(model, data, q);
  Matrix6X J(6, model.nv);
  frame_jacobian(model, data, frame, ReferenceFrame::World, J);
  const PoseSample ref = path.sample(t);
  const Vector6 e = pose_error(ref.T, frame_placement(model, data, frame));
  if (error_out) *error_out = e;
  Vector6 w = Vector6::Zero();
  if (o.feedforward) w = ref.twist;
  w.head<3>() += o.kp_position * e.head<3>();
  w.tail<3>() += o.kp_orientation * e.tail<3>();

  std::vector<TaskEquation> tasks;
  tasks.reserve(1 + o.secondary.size());
  TaskEquation first;
  if (o.mode == IkTargetMode::Position) {
    first.J = J.topRows<3>();
    first.w_star = w.head<3>();
  } else {
    first.J = J;
    first.w_star = w;
  }
  tasks.push_back(std::move(first));
  for (const Task& task : o.secondary) tasks.push_back(task_equation(model, data, task, q));
  PrioritizedOptions po;
  po.first_damping = o.damping;
  Eigen::VectorXd u = prioritized_differential_ik(tasks, model.nv, po);
  if (!u.allFinite())
    throw DomainError("track_trajectory: non-finite joint velocity at t = " + std::to_string(t));
  return u;
}

double max_after(const std::vector<double>& t, const std::vector<double>& x, double t_from) {
  double m = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t_from) m = std::max(m, x[k]);
  return m;
}

}  // namespace

double TrackingLog::max_position_error(double t_from) const {
  return max_after(t, position_error, t_from);
}

double TrackingLog::max_orientation_error(double t_from) const {
  return max_after(t, orientation_error, t_from);
}

Eigen::VectorXd resolved_rate_velocity(const Model& model, Data& data, int frame,
                                       const TaskTrajectory& path, double t,
                                       const Eigen::VectorXd& q, const TrackingOptions& options,
                                       Vector6* error_out) {
  check_options(model, frame, options);
  check_configuration(model, q, "q");
  return rate(model, data, frame, path, t, q, options, error_out);
}

TrackingLog track_trajectory(const Model& model, Data& data, int frame, const TaskTrajectory& path,
                             const Eigen::VectorXd& q0, const TrackingOptions& o) {
  check_options(model, frame, o);
  check_configuration(model, q0, "q0");
  const double T_end = o.duration < 0.0 ? path.duration() : o.duration;
  const int steps = static_cast<int>(std::ceil(T_end / o.dt - 1e-9));

  TrackingLog log;
  log.secondary_error.resize(o.secondary.size());
  Eigen::VectorXd q = q0;
  auto record = [&](double t, const Vector6& e) {
    log.t.push_back(t);
    log.position_error.push_back(e.head<3>().norm());
    log.orientation_error.push_back(e.tail<3>().norm());
    for (std::size_t i = 0; i < o.secondary.size(); ++i)
      log.secondary_error[i].push_back(task_error(model, data, o.secondary[i], q).norm());
    if (o.log_configurations) log.q.push_back(q);
  };

  Vector6 e;
  for (int k = 0; k < steps; ++k) {
    const double t = k * o.dt;
    const Eigen::VectorXd k1 = rate(model, data, frame, path, t, q, o, &e);
    if (k % o.log_every == 0) record(t, e);  // data holds FK at (t, q)
    if (o.integrator == TrackingIntegrator::Euler) {
      q = integrate(model, q, k1 * o.dt);
    } else {
      const double h = o.dt;
      const Eigen::VectorXd k2 = rate(model, data, frame, path, t + 0.5 * h,
                                      integrate(model, q, 0.5 * h * k1), o, nullptr);
      const Eigen::VectorXd k3 = rate(model, data, frame, path, t + 0.5 * h,
                                      integrate(model, q, 0.5 * h * k2), o, nullptr);
      const Eigen::VectorXd k4 =
          rate(model, data, frame, path, t + h, integrate(model, q, h * k3), o, nullptr);
      q = integrate(model, q, (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4));
    }
  }
  log.steps = steps;
  // Final sample (evaluates FK and the error at the end time).
  rate(model, data, frame, path, steps * o.dt, q, o, &e);
  record(steps * o.dt, e);
  log.q_final = q;
  return log;
}

}  // namespace rodyn
