#pragma once
/// Operational space control (task-space inverse dynamics) of one frame with a null-space
/// posture task, fixed-base models.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "rodyn/control/controller.hpp"
#include "rodyn/control/reference.hpp"
#include "rodyn/control/task_space_dynamics.hpp"
#include "rodyn/model/data.hpp"
#include "rodyn/model/model.hpp"
#include "rodyn/model/shared_model.hpp"

namespace rodyn {

/// Diagonal task-space gains of the unit-mass task error dynamics, [linear; angular].
struct TaskGains {
  Vector6 K_p = Vector6::Constant(100.0);  ///< 1/s²
  Vector6 K_d = Vector6::Constant(20.0);   ///< 1/s
  /// K_p = ω_n², K_d = 2 ζ ω_n on all six directions. @throws DomainError (ω_n ≤ 0, ζ < 0)
  static TaskGains from_frequency(double omega_n, double zeta = 1.0);
};

/// Secondary task in the null space: a joint posture q₀ as a unit-mass PD,
///   ü₀ = K_p (q₀ − q) − K_d u,   τ₀ = M ü₀ + b + g
/// so that the closed loop is u̇ = J̄ (ẇ* − J̇u) + N_J ü₀. Disabled: ü₀ = 0 (τ₀ = b + g; the
/// null-space motion is left free but not driven by gravity).
struct PostureTask {
  bool enabled = true;
  Eigen::VectorXd q0;   ///< (nq) posture; empty = the model's neutral configuration
  Eigen::VectorXd K_p;  ///< (nv) 1/s²; empty = 25
  Eigen::VectorXd K_d;  ///< (nv) 1/s;  empty = 10
};

/// Settings of the task-space controllers.
struct OperationalSpaceSettings {
  double damping = 1e-3;  ///< λ of the damped Λ inversion (see compute_task_space_dynamics)
};

/// The commanded task acceleration of the lecture, world axes:
///   ẇ* = ẇ_ref + K_d (w_ref − w) + K_p [r_ref − r; C_ref ⊟ C]
/// with C_ref ⊟ C = log(C_ref Cᵀ) the world rotation-vector error. Also returns the pose
/// error [Δr; Δφ] in `error`. No heap allocation.
Vector6 task_acceleration_command(const PoseSample& ref, const Transform& T_IF,
                                  const Vector6& I_w_F, const TaskGains& gains, Vector6& error);

/// Operational space control of frame F (task-space inverse dynamics):
///   τ = Jᵀ (Λ ẇ* + μ + p) + N_Jᵀ τ₀,   N_J = I − J̄ J,  J̄ = M⁻¹ Jᵀ Λ
///   Λ = (J M⁻¹ Jᵀ)⁻¹,  μ = Λ J M⁻¹ b − Λ J̇ u,  p = Λ J M⁻¹ g
///   ẇ* = ẇ_ref + K_d (w_ref − w) + K_p [Δr; Δφ]
/// With an exact model the task closes as  Δẅ + K_d Δẇ + K_p Δx ≈ 0 (exactly for the
/// translation; the rotation-vector error to first order), independent of τ₀.
/// Ref: [RD: 5.3 Task-space dynamic control, 6.1 Operational space control], [Khatib 1987].
/// compute(): O(n²), no heap allocation.
/// Diagnostics: "position_error_norm" (m), "orientation_error_norm" (rad), "lambda_inv_sigma_min",
/// "posture_error_norm" (rad).
class OperationalSpaceController final : public Controller {
 public:
  /// Reference = the frame's pose at the neutral configuration (set another with reference()).
  /// @throws ModelError (floating base), NameError (unknown frame), SizeError/DomainError
  OperationalSpaceController(SharedModel control_model, const std::string& frame,
                             const TaskGains& gains, const PostureTask& posture = PostureTask(),
                             const OperationalSpaceSettings& settings = OperationalSpaceSettings());
  /// Same, on a private copy of the model.
  OperationalSpaceController(const Model& control_model, const std::string& frame,
                             const TaskGains& gains, const PostureTask& posture = PostureTask(),
                             const OperationalSpaceSettings& settings = OperationalSpaceSettings())
      : OperationalSpaceController(share(control_model), frame, gains, posture, settings) {}

  const Eigen::VectorXd& compute(const RobotState& x) override;
  std::string name() const override { return "osc"; }
  void diagnostic_specs(std::vector<DiagnosticSpec>& out) const override;
  void diagnostic_values(Eigen::Ref<Eigen::VectorXd> out) const override;

  TaskReference& reference() { return reference_; }
  PostureTask& posture() { return posture_; }
  /// Λ, μ, p, J, ... of the last compute().
  const TaskSpaceDynamics& task_dynamics() const { return tsd_; }
  /// [Δr; Δφ] of the last compute().
  const Vector6& task_error() const { return error_; }
  int frame() const { return frame_; }

 private:
  SharedModel shared_model_;  // shared with the simulator and the other controllers
  const Model& model_;        // *shared_model_
  Data data_;
  int frame_;
  TaskGains gains_;
  PostureTask posture_;
  OperationalSpaceSettings settings_;
  TaskReference reference_;
  TaskSpaceDynamics tsd_;
  Vector6 error_ = Vector6::Zero();
  Vector6 dw_cmd_ = Vector6::Zero();
  double posture_error_ = 0.0;
  Eigen::VectorXd du0_, tau0_, tau_null_, tau_;
};

/// Hybrid motion/force gains.
struct HybridGains {
  TaskGains motion;                      ///< gains of ẇ* (motion directions)
  Vector6 K_f = Vector6::Constant(1.0);  ///< proportional force feedback (dimensionless)
  Vector6 K_fi = Vector6::Zero();        ///< integral force feedback, 1/s
  Vector6 D_f = Vector6::Zero();         ///< active damping in force directions, N·s/m, N·m·s
  double integral_limit = 1e3;           ///< clamp of each entry of ∫(F_d − F_meas) dt, N·s
};

/// Hybrid motion/force control with selection matrices in a contact frame C (C = C_IC, the
/// contact frame's axes in world):
///   S_M = blockdiag(C Σ_p Cᵀ, C Σ_r Cᵀ),  S_F = I − S_M      (Σ diagonal, 1 = motion, 0 = force)
///   F_cmd = F_d + K_f (F_d − F_meas) + K_fi ∫(F_d − F_meas) dt − D_f w
///   τ = Jᵀ (Λ S_M ẇ* + S_F F_cmd + μ + p) + N_Jᵀ τ₀
/// F_d is the wrench the frame exerts on the environment, given in contact axes
/// ([F; T], rotated to world by C); F_meas = −RobotState::I_F_contact (the simulator reports
/// the environment's wrench on the robot, moment about the controlled frame's origin — make
/// the controlled frame the simulator's sensor frame). ẇ*, τ₀ as OperationalSpaceController.
/// The integral accumulates S_F (F_d − F_meas) only.
/// Ref: [RD: 6.2 Selection matrix, Interaction control], [Raibert & Craig 1981], [Khatib 1987].
/// compute(): no heap allocation. Diagnostics: as OSC plus "force_error_norm" ‖S_F(F_d − F_meas)‖ (N).
class HybridForceMotionController final : public Controller {
 public:
  /// @param C_IC       rotation of the contact frame (its z is usually the surface normal)
  /// @param sigma_p    Σ_p diagonal (entries in [0, 1]; 1 = position controlled)
  /// @param sigma_r    Σ_r diagonal (1 = orientation controlled)
  /// @param C_F_d      desired wrench in contact axes
  /// @throws ModelError, NameError (frame), DomainError (Σ outside [0,1], C not a rotation,
  ///         non-finite), SizeError
  HybridForceMotionController(
      SharedModel control_model, const std::string& frame, const Matrix3& C_IC,
      const Vector3& sigma_p, const Vector3& sigma_r, const Vector6& C_F_d,
      const HybridGains& gains, const PostureTask& posture = PostureTask(),
      const OperationalSpaceSettings& settings = OperationalSpaceSettings());
  /// Same, on a private copy of the model.
  HybridForceMotionController(const Model& control_model, const std::string& frame,
                              const Matrix3& C_IC, const Vector3& sigma_p, const Vector3& sigma_r,
                              const Vector6& C_F_d, const HybridGains& gains,
                              const PostureTask& posture = PostureTask(),
                              const OperationalSpaceSettings& settings = OperationalSpaceSettings())
      : HybridForceMotionController(share(control_model), frame, C_IC, sigma_p, sigma_r, C_F_d,
                                    gains, posture, settings) {}

  const Eigen::VectorXd& compute(const RobotState& x) override;
  std::string name() const override { return "hybrid_force_motion"; }
  void diagnostic_specs(std::vector<DiagnosticSpec>& out) const override;
  void diagnostic_values(Eigen::Ref<Eigen::VectorXd> out) const override;

  TaskReference& reference() { return reference_; }
  /// Changes the desired wrench (contact axes).
  void set_desired_wrench(const Vector6& C_F_d);
  const Matrix6& S_M() const { return S_M_; }
  const Matrix6& S_F() const { return S_F_; }
  /// F_d in world axes.
  const Vector6& desired_wrench() const { return I_F_d_; }
  const TaskSpaceDynamics& task_dynamics() const { return tsd_; }
  const Vector6& task_error() const { return error_; }
  void reset();

 private:
  SharedModel shared_model_;  // shared with the simulator and the other controllers
  const Model& model_;        // *shared_model_
  Data data_;
  int frame_;
  Matrix3 C_IC_;
  Matrix6 S_M_, S_F_;
  Vector6 I_F_d_ = Vector6::Zero();
  HybridGains gains_;
  PostureTask posture_;
  OperationalSpaceSettings settings_;
  TaskReference reference_;
  TaskSpaceDynamics tsd_;
  Vector6 error_ = Vector6::Zero();
  Vector6 force_error_ = Vector6::Zero();
  Vector6 force_integral_ = Vector6::Zero();
  double t_prev_ = 0.0;
  bool has_prev_ = false;
  Eigen::VectorXd du0_, tau0_, tau_null_, tau_;
};

}  // namespace rodyn
