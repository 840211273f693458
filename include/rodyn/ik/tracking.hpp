#pragma once
/// Resolved-rate trajectory tracking on the kinematic model: the joint velocity
///   u* = J⁺ (w*(t) + K Δχ),   Δχ = [I_r*(t) − I_r_IF(q);  log(C*(t) C_IF(q)ᵀ)],  K = diag(k_p I, k_o I)
/// (w* = [v*; ω*], the reference twist of a TaskTrajectory, world axes), optionally with
/// lower-priority tasks in the null space of the tracked frame (recursive null-space
/// formulation, ik/differential_ik.hpp), integrated with a fixed step q ← integrate(q, u dt).
/// With J of full row rank the position error obeys ė = −k_p e exactly (ω-to-log map aside for
/// the orientation): feedback makes the error converge exponentially, feed-forward alone only
/// keeps it from growing as fast (it drifts by the integration error and keeps any initial error).
/// Ref: [RD: 2.8 Trajectory control (resolved-rate, feed-forward + feedback)],
/// [Siciliano 2009, 3.7.1 (closed-loop inverse kinematics)], [Whitney 1969].

#include <vector>

#include "rodyn/ik/inverse_kinematics.hpp"
#include "rodyn/ik/pseudo_inverse.hpp"
#include "rodyn/ik/task.hpp"
#include "rodyn/ik/trajectory.hpp"
#include "rodyn/model/data.hpp"
#include "rodyn/model/model.hpp"

namespace rodyn {

/// How the closed loop q̇ = f(t, q) is advanced over one step dt.
///   Euler:        q_{k+1} = q_k ⊞ f(t_k, q_k) dt — what a controller sending u* every tick
///                 does; leaves an O(dt ‖ẍ*‖ / k_p) steady error with feedback.
///   RungeKutta4:  classical RK4 stages k₁…k₄ (each stage's q by integrate), then
///                 q_{k+1} = q_k ⊞ (k₁ + 2k₂ + 2k₃ + k₄) dt/6 — integrates the continuous-time
///                 law accurately (O(dt⁴)), so the logged error is the law's own.
enum class TrackingIntegrator { Euler, RungeKutta4 };

struct TrackingOptions {
  IkTargetMode mode = IkTargetMode::Pose;  ///< Pose (6 rows) or Position (3 rows); not Orientation
  double dt = 1e-3;                        ///< fixed step (s)
  double duration = -1.0;                  ///< simulated time; < 0 = the trajectory's duration
  double kp_position = 10.0;               ///< k_p (1/s); 0 = feed-forward only
  double kp_orientation = 10.0;            ///< k_o (1/s); 0 = feed-forward only
  bool feedforward = true;                 ///< include w*(t)
  TrackingIntegrator integrator = TrackingIntegrator::RungeKutta4;
  /// Inverse of the tracked task (first priority): Fixed(0) = the pseudo-inverse J⁺.
  Damping damping = Damping::fixed(0.0);
  /// Lower-priority tasks, in order, each acting in the null space of the ones above
  /// (e.g. Task::joint_posture, Task::frame_position of the elbow, joint_limit_avoidance).
  std::vector<Task> secondary;
  int log_every = 1;                ///< log every N steps (the first and last step always)
  bool log_configurations = false;  ///< also store q at each logged time
};

/// Time series of the tracking error (logged at t = 0, every log_every steps, and the end).
struct TrackingLog {
  std::vector<double> t;                  ///< (s)
  std::vector<double> position_error;     ///< ‖I_r*(t) − I_r_IF(q(t))‖ (m)
  std::vector<double> orientation_error;  ///< ‖log(C*(t) C_IF(q(t))ᵀ)‖ (rad); logged in
                                          ///< Position mode too (not controlled there)
  /// secondary_error[i][k] = ‖Δχᵢ‖ of secondary task i at t[k] (task_error; ‖∇H‖ for
  /// JointLimitAvoidance).
  std::vector<std::vector<double>> secondary_error;
  std::vector<Eigen::VectorXd> q;  ///< configurations (log_configurations)
  Eigen::VectorXd q_final;         ///< (nq) configuration at the end
  int steps = 0;                   ///< integration steps taken

  /// max ‖Δr‖ over the logged times t ≥ t_from (0 if none).
  double max_position_error(double t_from = 0.0) const;
  /// max ‖Δφ‖ over the logged times t ≥ t_from (0 if none).
  double max_orientation_error(double t_from = 0.0) const;
};

/// Resolved-rate tracking of `path` by frame `frame` from q0 (see the header comment):
/// every step evaluates FK and J at the stage configuration, the reference sample at the stage
/// time, u* = J⁺(w* + K Δχ) (with secondary tasks: prioritized_differential_ik of
/// [tracked task; secondary…]) and advances q by the chosen integrator.
/// Joint limits are not enforced (use a JointLimitAvoidance secondary task).
/// Ref: [RD: 2.8]. Allocates (dense inverses, log); uses data as its FK/Jacobian workspace.
/// @param frame frame index   @param q0 (nq) initial configuration
/// @throws SizeError (frame, q0), DomainError (dt ≤ 0, negative gains, Orientation mode,
///         log_every < 1, non-finite q0 or a non-finite joint velocity)
TrackingLog track_trajectory(const Model& model, Data& data, int frame, const TaskTrajectory& path,
                             const Eigen::VectorXd& q0, const TrackingOptions& options = {});

/// One resolved-rate evaluation u* = f(t, q) of the law above (the integrand of
/// track_trajectory); leaves FK and the Jacobians at q in data. Allocates.
/// @param error_out optional (6): [Δr; Δφ] at (t, q)
Eigen::VectorXd resolved_rate_velocity(const Model& model, Data& data, int frame,
                                       const TaskTrajectory& path, double t,
                                       const Eigen::VectorXd& q, const TrackingOptions& options,
                                       Vector6* error_out = nullptr);

}  // namespace rodyn
