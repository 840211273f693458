#pragma once
/// Inverse dynamics as a quadratic program (weighted) and as a strict hierarchy of tasks
/// (lexicographic), fixed-base models, with torque limits.

#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "rodyn/control/controller.hpp"
#include "rodyn/control/operational_space.hpp"
#include "rodyn/control/reference.hpp"
#include "rodyn/control/task_space_dynamics.hpp"
#include "rodyn/model/data.hpp"
#include "rodyn/model/model.hpp"
#include "rodyn/model/shared_model.hpp"
#include "rodyn/qp/dense_qp.hpp"
#include "rodyn/qp/hierarchical_qp.hpp"

namespace rodyn {

/// Settings of the QP inverse dynamics controllers.
struct QpInverseDynamicsSettings {
  Vector6 task_weight = Vector6::Ones();  ///< W (diagonal) of the frame task
  double posture_weight = 1e-2;           ///< w₀ of the posture task (weighted QP; > 0)
  /// ε_τ ‖τ‖² keeps the weighted QP strictly convex in τ (τ is fixed by the dynamics
  /// equality, so ε_τ only biases u̇ by O(ε_τ ‖M‖²)); > 0.
  double torque_regularization = 1e-8;
  /// |τ_i| ≤ tau_max_i; empty = model.effort_limit (∞ where the URDF gives none).
  Eigen::VectorXd tau_max;
  QpSettings qp;    ///< dense QP settings (weighted controller)
  HqpSettings hqp;  ///< hierarchical QP settings (hierarchical controller)
};

/// Inverse dynamics as one weighted QP over x = [u̇; τ] (2 nv):
///   min  ½‖J u̇ + J̇u − ẇ*‖²_W + ½ w₀ ‖u̇ − ü₀‖² + ½ ε_τ ‖τ‖²
///   s.t. M u̇ + b + g = τ,   −τ_max ≤ τ ≤ τ_max
/// with ẇ* the task acceleration command of OperationalSpaceController (pose error, gains)
/// and ü₀ = K_p0 (q₀ − q) − K_d0 u the posture acceleration (PostureTask; disabled: ü₀ = 0).
/// Solved by the dense Goldfarb–Idnani solver (box rows for the limits). Status: if the QP
/// is not Optimal the controller falls back to the unconstrained minimizer (same cost, no
/// limits) with τ clamped to the limits, and reports it.
/// Ref: [RD: 6.3 Inverse dynamics as QP], [Goldfarb & Idnani 1983].
/// compute(): the first call sets the dense solver up; later calls refactorize the new H, A
/// (they depend on q) in place with DenseQpSolver::update(problem): no heap allocation after
/// the first call (the settings, settings().qp included, are read at every call).
/// Diagnostics: "qp_status" (QpStatus as a number, 0 = Optimal), "qp_iterations",
/// "fallback" (0/1), "active_torque_limits" (count), "position_error_norm",
/// "orientation_error_norm".
class QpInverseDynamicsController final : public Controller {
 public:
  /// @throws ModelError (floating base), NameError (frame), SizeError/DomainError (settings)
  QpInverseDynamicsController(
      SharedModel control_model, const std::string& frame, const TaskGains& gains,
      const PostureTask& posture = PostureTask(),
      const QpInverseDynamicsSettings& settings = QpInverseDynamicsSettings());
  /// Same, on a private copy of the model.
  QpInverseDynamicsController(
      const Model& control_model, const std::string& frame, const TaskGains& gains,
      const PostureTask& posture = PostureTask(),
      const QpInverseDynamicsSettings& settings = QpInverseDynamicsSettings())
      : QpInverseDynamicsController(share(control_model), frame, gains, posture, settings) {}

  const Eigen::VectorXd& compute(const RobotState& x) override;
  std::string name() const override { return "qp_inverse_dynamics"; }
  void diagnostic_specs(std::vector<DiagnosticSpec>& out) const override;
  void diagnostic_values(Eigen::Ref<Eigen::VectorXd> out) const override;

  TaskReference& reference() { return reference_; }
  QpInverseDynamicsSettings& settings() { return settings_; }
  /// The QP status of the last compute(); fallback() tells whether τ came from the fallback.
  QpStatus status() const { return status_; }
  bool fallback() const { return fallback_; }
  /// u̇ of the last solution (nv) and the commanded task acceleration ẇ*.
  const Eigen::VectorXd& acceleration() const { return du_; }
  const Vector6& task_acceleration() const { return dw_cmd_; }
  const TaskSpaceDynamics& task_dynamics() const { return tsd_; }
  const Eigen::VectorXd& posture_acceleration() const { return du0_; }

 private:
  SharedModel shared_model_;  // shared with the simulator and the other controllers
  const Model& model_;        // *shared_model_
  Data data_;
  int frame_;
  TaskGains gains_;
  PostureTask posture_;
  QpInverseDynamicsSettings settings_;
  TaskReference reference_;
  TaskSpaceDynamics tsd_;
  DenseQpSolver solver_;
  QpProblem problem_;
  Eigen::VectorXd tau_max_, h_, tmp_, rhs_;  // (nv) limits, b + g, scratch
  Eigen::MatrixXd WJ_, K_;                   // W J (6×nv), fallback matrix (nv×nv)
  Eigen::LDLT<Eigen::MatrixXd> ldlt_;        // fallback factorization
  QpStatus status_ = QpStatus::NotSetUp;
  bool fallback_ = false;
  int iterations_ = 0;
  int active_limits_ = 0;
  Vector6 error_ = Vector6::Zero();
  Vector6 dw_cmd_ = Vector6::Zero();
  Eigen::VectorXd du0_, du_, tau_;
};

/// Inverse dynamics as a strict hierarchy over x = [u̇; τ], solved lexicographically by
/// HierarchicalQp (each level optimal without degrading the levels above):
///   level 0 (hard): M u̇ − τ = −(b + g),   −τ_max ≤ τ ≤ τ_max
///   level 1: J u̇ = ẇ* − J̇u          (frame task, 6 rows)
///   level 2: u̇ = ü₀                  (posture, nv rows; only if the posture is enabled)
/// The remaining freedom takes the smallest step (HierarchicalQp). Where the limits allow,
/// level 1 holds exactly. Status: a failed hierarchy (not Optimal) falls back to gravity
/// compensation τ = clamp(g(q)) and reports it.
/// Ref: [RD: 6.3 Inverse dynamics as QP, hierarchical solve], [Kanoun et al. 2011],
/// [Escande, Mansard & Wieber 2014]. compute(): the first call sets the hierarchy up, later
/// calls update it in place (HierarchicalQp::update): no heap allocation after the first call
/// while the ranks of the levels repeat (a task Jacobian losing rank reshapes the levels
/// below it once). settings().hqp is read at the first call.
/// Diagnostics: "qp_status", "failed_level", "fallback", "task_residual" ‖J u̇ + J̇u − ẇ*‖,
/// "posture_residual" ‖u̇ − ü₀‖, "position_error_norm", "orientation_error_norm".
class HierarchicalInverseDynamicsController final : public Controller {
 public:
  /// @throws ModelError (floating base), NameError (frame), SizeError/DomainError
  HierarchicalInverseDynamicsController(
      SharedModel control_model, const std::string& frame, const TaskGains& gains,
      const PostureTask& posture = PostureTask(),
      const QpInverseDynamicsSettings& settings = QpInverseDynamicsSettings());
  /// Same, on a private copy of the model.
  HierarchicalInverseDynamicsController(
      const Model& control_model, const std::string& frame, const TaskGains& gains,
      const PostureTask& posture = PostureTask(),
      const QpInverseDynamicsSettings& settings = QpInverseDynamicsSettings())
      : HierarchicalInverseDynamicsController(share(control_model), frame, gains, posture,
                                              settings) {}

  const Eigen::VectorXd& compute(const RobotState& x) override;
  std::string name() const override { return "hierarchical_inverse_dynamics"; }
  void diagnostic_specs(std::vector<DiagnosticSpec>& out) const override;
  void diagnostic_values(Eigen::Ref<Eigen::VectorXd> out) const override;

  TaskReference& reference() { return reference_; }
  QpStatus status() const { return result_.status; }
  bool fallback() const { return fallback_; }
  const HqpResult& result() const { return result_; }
  const Eigen::VectorXd& acceleration() const { return du_; }
  const Vector6& task_acceleration() const { return dw_cmd_; }
  const TaskSpaceDynamics& task_dynamics() const { return tsd_; }
  const Eigen::VectorXd& posture_acceleration() const { return du0_; }

 private:
  SharedModel shared_model_;  // shared with the simulator and the other controllers
  const Model& model_;        // *shared_model_
  Data data_;
  int frame_;
  TaskGains gains_;
  PostureTask posture_;
  QpInverseDynamicsSettings settings_;
  TaskReference reference_;
  TaskSpaceDynamics tsd_;
  HierarchicalQp hqp_;
  bool hqp_ready_ = false;
  HqpLevel hard_;
  std::vector<HqpLevel> levels_;
  HqpResult result_;
  bool fallback_ = false;
  double task_residual_ = 0.0, posture_residual_ = 0.0;
  Vector6 error_ = Vector6::Zero();
  Vector6 dw_cmd_ = Vector6::Zero();
  Eigen::VectorXd du0_, du_, tau_;
};

}  // namespace rodyn
