#pragma once
/// A whole-body controller for legged robots (quadrupeds on point feet, humanoids on soles):
/// at every control step the hierarchical QP of wbc/whole_body_qp.hpp over (u̇, λ, τ) with
///   hard      equations of motion, stance contacts held, friction cones, torque limits
///   level 1   CoM on its reference, base orientation held, swing feet on their trajectories
///   level 2   joint posture
///   level 3   the force distribution
/// The references: the CoM's offset from where it started follows keyframes (minimum-jerk
/// between them); a swing phase lifts one foot out of the stance set and carries it along a
/// minimum-jerk step with a bump of the given height, then sets it down (it stands there
/// after). A periodic gait (wbc/gait.hpp) adds its swings, with Raibert footholds measured from
/// the CoM, and its commanded velocity, whose displacement the CoM reference follows; once its
/// last swing has landed the CoM returns over the feet where they stand (min-jerk, 1 s).
/// The controller sees the state (q, u) only. compute() allocates only when it meets a
/// stance set for the first time (its QP is set up then) and when a level's shape or rank
/// changes (HierarchicalQp); a steady stance runs without heap allocation.
/// Ref: [RD: whole-body control, hierarchical QP], [Kanoun et al. 2011].

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "rodyn/control/controller.hpp"
#include "rodyn/model/shared_model.hpp"
#include "rodyn/wbc/gait.hpp"
#include "rodyn/wbc/whole_body_qp.hpp"

namespace rodyn {

/// The CoM's offset from its initial position, reached at time t (s).
struct ComKeyframe {
  double t = 0.0;
  Vector3 offset = Vector3::Zero();
};

/// One foot's swing: out of contact during [start, end], moved by `step` (world axes) with a
/// bump of `height` (m) along the world z.
struct SwingPhase {
  std::string foot;
  double start = 0.0, end = 0.0;
  double height = 0.05;
  Vector3 step = Vector3::Zero();
};

/// Settings of WholeBodyController.
struct WholeBodyControllerSettings {
  std::vector<std::string> feet;  ///< stance frames (all in contact at rest)
  ContactType contact_type = ContactType::Point;
  WholeBodyQpSettings qp;          ///< cones, limits, distribution, solver
  double com_frequency = 8.0;      ///< ω of the CoM task's PD (ζ = 1), rad/s
  double base_frequency = 10.0;    ///< ω of the base orientation task
  double swing_frequency = 30.0;   ///< ω of the swing-foot tasks
  double posture_frequency = 4.0;  ///< ω of the posture task
  Eigen::VectorXd posture;         ///< (nq) q₀; empty: the first measured q
  std::vector<ComKeyframe> com;    ///< CoM offset keyframes (after (0, 0))
  std::vector<SwingPhase> swings;  ///< swing phases
  GaitSettings gait;               ///< a periodic gait (off by default)
};

class WholeBodyController final : public Controller {
 public:
  /// @throws ModelError (no floating base), NameError (unknown foot), DomainError (bad phase)
  WholeBodyController(SharedModel model, const WholeBodyControllerSettings& settings);
  WholeBodyController(const Model& model, const WholeBodyControllerSettings& settings)
      : WholeBodyController(share(model), settings) {}
  ~WholeBodyController() override;

  const Eigen::VectorXd& compute(const RobotState& x) override;
  std::string name() const override { return "whole_body_qp"; }
  /// "qp_status" (0 = Optimal), "qp_time" (s), "qp_failed" (flag), "com_error" (m),
  /// "swing_error" (m, the worst swing foot), "cone_usage", "stance" (contacts in the QP),
  /// "task_residual" (level 1), "velocity_error" (m/s, ‖(v_C − v_ref)_xy‖)
  void diagnostic_specs(std::vector<DiagnosticSpec>& out) const override;
  void diagnostic_values(Eigen::Ref<Eigen::VectorXd> out) const override;

  /// The CoM reference at t (position, velocity, acceleration) relative to the initial CoM:
  /// the keyframes plus the gait's displacement, then the return over the feet after it.
  void com_reference(double t, Vector3& p, Vector3& v, Vector3& a) const;
  const PeriodicGait& gait() const { return gait_; }
  const WholeBodyControllerSettings& settings() const { return settings_; }
  /// The last solution: u̇ (nv) and λ (stance contacts' rows) of the QP.
  const WholeBodyQp* last_qp() const { return last_; }

 private:
  struct Stance;  // a contact set with its data and QP
  Stance& stance(unsigned mask);
  void keyframe_reference(double t, Vector3& p, Vector3& v, Vector3& a) const;
  void gait_swing_task(std::size_t k, double t, double lift_off);

  SharedModel shared_;
  const Model& model_;
  WholeBodyControllerSettings settings_;
  Data data_;
  std::vector<int> foot_frames_;
  std::map<unsigned, std::unique_ptr<Stance>> stances_;
  const WholeBodyQp* last_ = nullptr;
  bool started_ = false;
  Vector3 com0_ = Vector3::Zero();
  Matrix3 C_base0_ = Matrix3::Identity();
  std::vector<Vector3> foot0_;  // foot positions at rest (updated after each swing)
  std::vector<bool> swung_;     // phases already finished
  PeriodicGait gait_;
  std::vector<double> gait_lift_off_;       // start of each foot's current gait swing (−1: none)
  std::vector<double> landed_;              // the gait swing (its start) in which a foot landed
  std::vector<Vector3> lift_off_, target_;  // its lift-off position and its foothold
  std::vector<Vector3> nominal_;            // each foot's offset from the CoM at rest
  bool settling_ = false;                   // the gait is over: the CoM returns over the feet
  Vector3 settle_from_ = Vector3::Zero(), settle_to_ = Vector3::Zero();
  Vector3 com_now_ = Vector3::Zero(), vcom_now_ = Vector3::Zero();  // measured, for footholds
  Eigen::VectorXd q0_, tau_;
  MotionTask com_, base_, posture_;
  std::vector<MotionTask> swing_tasks_;  // one per foot
  MotionTaskGains com_gains_, base_gains_, swing_gains_, posture_gains_;
  std::vector<TaskLevel> levels_;
  // diagnostics
  double status_ = 0.0, time_ = 0.0, failed_ = 0.0, com_error_ = 0.0, swing_error_ = 0.0;
  double cone_ = 0.0, stance_count_ = 0.0, residual_ = 0.0, velocity_error_ = 0.0;
};

}  // namespace rodyn
