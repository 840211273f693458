#pragma once
/// Fixed-step simulation of  M(q) u̇ + b(q,u) + g(q) = τ + τ_p(q,u) + Σ_c J_cᵀ I_F_c
/// with a feedback controller, joint damping/friction/limits and a contact environment.

#include <functional>
#include <memory>
#include <limits>
#include <string>
#include <vector>

#include "rodyn/control/controller.hpp"
#include "rodyn/model/data.hpp"
#include "rodyn/model/model.hpp"
#include "rodyn/contact/environment.hpp"
#include "rodyn/sim/integrator.hpp"
#include "rodyn/sim/logger.hpp"
#include "rodyn/sim/plant.hpp"
#include "rodyn/sim/run.hpp"
#include "rodyn/sim/time_stepping.hpp"

namespace rodyn {

/// Settings of a simulation. NaN in an "auto" field selects the documented default.
/// The run settings (dt, duration, log_every, settle_time) are RunOptions' (sim/run.hpp).
/// A push during a run: the impulse I_P (N·s, world axes) at the origin of `frame` at time t
/// (Simulator::apply_impulse at the first step with t_k ≥ t − dt/2).
struct PushEvent {
  double t = 0.0;
  std::string frame;
  Vector3 impulse = Vector3::Zero();
};

struct SimulationOptions : RunOptions {
  IntegratorType integrator = IntegratorType::SemiImplicitEuler;
  std::vector<PushEvent> pushes;  ///< pushes, applied in time order
  /// How the environment's contacts act: Penalty (spring–dampers in the right-hand side that
  /// `integrator` steps) or Rigid (unilateral, exact Coulomb, restitution: the whole step is
  /// RigidContactStepper's, with the joint passive forces held over the step; `integrator`
  /// is then not used).
  ContactModel contact_model = ContactModel::Penalty;
  TimeSteppingOptions rigid;  ///< the stepper's settings (Rigid)
  /// Viscous joint damping τ_d = −d ∘ u with d = model.damping (URDF <dynamics damping>).
  bool joint_damping = true;
  /// Coulomb joint friction, regularized: τ_f = −f ∘ tanh(u / u_ε), f = model.friction.
  bool joint_friction = false;
  double friction_velocity = 1e-2;  ///< u_ε of the joint friction, rad/s or m/s (> 0)
  /// Actuator saturation |τ_j| ≤ model.effort_limit_j (τ is clipped; flags are logged).
  bool effort_limits = true;
  /// Position limits as unilateral spring–dampers on every 1-dof joint with finite limits
  /// (lower < upper; a degenerate pair lower ≥ upper, as URDF exporters write for "none", is
  /// no limit):
  ///   pen = q − q_max (or q_min − q) > 0:  τ_l = ∓max(0, k_l pen ± d_l q̇)  (never pulls).
  /// Default (NaN) k_l, d_l: natural frequency ω_l = 0.3/dt, critical damping, against the
  /// joint's effective inertia m_j = 1/(M⁻¹(q₀))_jj:  k_l = m_j ω_l²,  d_l = 2 m_j ω_l
  /// (explicit schemes stay stable: h ω_l = 0.3 at q₀; the effective inertia changes with q).
  /// Give values to override (N·m/rad, N·m·s/rad).
  bool position_limits = false;
  double limit_stiffness = std::numeric_limits<double>::quiet_NaN();
  double limit_damping = std::numeric_limits<double>::quiet_NaN();
  /// Divergence check: the energy E = T + U_g + U_springs may not exceed E₀ + W_act (work
  /// of τ) by more than energy_gain_limit (J). Default (NaN): 10 (1 J + T₀ + m g L), with m the
  /// moving mass, g = ‖I_g‖ and L = 1 m + Σ‖joint offsets‖. Passive elements only remove energy.
  bool energy_check = true;
  double energy_gain_limit = std::numeric_limits<double>::quiet_NaN();
};

/// Outcome of a robot run: the run's (status, time, statistics: sim/run.hpp) and the
/// robot's actuation and energy audit.
struct SimulationResult : RunResult {
  double max_abs_tau = 0.0;       ///< max_j,t |τ_j| applied
  double energy_initial = 0.0;    ///< E₀ = T + U_g + U_springs at the start, J
  double energy_final = 0.0;      ///< E at t_end, J
  double energy_max_gain = 0.0;   ///< max_t (E − E₀ − W_act), J (≤ 0 for a dissipative run)
  double energy_max_drift = 0.0;  ///< max_t |E − E₀ − W_act|, J
  double work_actuation = 0.0;    ///< W_act = ∫ uᵀ τ dt (trapezoidal), J
  bool passive = true;            ///< τ ≡ 0 and no damping/friction active (energy conserved)
  // rigid contacts (ContactModel::Rigid; zero otherwise)
  long contact_unconverged_steps = 0;       ///< steps with a contact solve above its tolerance
  double contact_max_residual = 0.0;        ///< worst natural-map residual of the solves, m/s
  double contact_max_cone_violation = 0.0;  ///< worst max(0, ‖p_t‖ − μ p_n), N·s
  double contact_max_penetration = 0.0;     ///< worst max(0, −gap) at a step's end, m
  long contact_impacts = 0;                 ///< impact events
};

/// The simulator. Construction shares the model, resolves the contact
/// points and sensor frame against it, and allocates every workspace; step() then allocates
/// nothing (beyond what the controller's compute() does). Each step:
///   1. τ_cmd = controller(t, q, u, I_F_contact)   (held constant over the step: zero-order hold)
///   2. τ = clip(τ_cmd, ±effort_limit); free-flyer rows set to 0 (the base is unactuated)
///   3. (q, u) ← Φ_h(q, u) with u̇ = ABA(q, u, τ + τ_p(q,u)), τ_p = damping + friction +
///      limit springs + Σ J_Pᵀ I_F_c (contacts re-evaluated at every integrator stage)
///   4. checks: q, u finite; energy gain below the limit; otherwise the status says why.
/// The forces and energies are the plant's (plant.hpp: joint passive forces, penalty contacts
/// of contact/); the Simulator keeps time, state, control and statistics.
/// Ref: [RD: dynamics, control]; integrators in integrator.hpp; contacts in contact/.
class Simulator final : public SteppedSystem {
 public:
  /// Simulates `model` (shared, read-only, with the controllers built on the same SharedModel:
  /// one Model, one gravity — model.gravity; set it to 0 for a run without gravity).
  /// @throws DomainError (dt ≤ 0, duration < 0, negative stiffness ...), NameError (unknown
  ///         contact frame/body or sensor frame), SizeError, StateError (null model)
  Simulator(SharedModel model, Controller& controller, const Environment& environment = {},
            SimulationOptions options = {});
  /// Same, on a private copy of the model.
  Simulator(const Model& model, Controller& controller, const Environment& environment = {},
            SimulationOptions options = {})
      : Simulator(share(model), controller, environment, std::move(options)) {}

  /// Sets the state (q normalized when within kQuaternionNormTolerance), time and clears
  /// the statistics. The constructor starts from neutral(model), u = 0, t = 0.
  /// @throws SizeError, DomainError (non-finite, quaternion off unit norm)
  void reset(const Eigen::Ref<const Eigen::VectorXd>& q0,
             const Eigen::Ref<const Eigen::VectorXd>& u0, double t0 = 0.0);

  /// A push now: the impulse I_P (N·s, world axes) at the origin of `frame` on the robot,
  ///   u ← u + M⁻¹ J_Pᵀ I_P   (J_P the frame origin's world-axes translation Jacobian)
  /// as on the free robot; the contacts answer in the next step. The kinetic energy it adds
  /// counts as work (work(), the energy audit). Allocates.
  /// @throws NameError (unknown frame), DomainError (non-finite impulse)
  void apply_impulse(const std::string& frame, const Vector3& I_P);

  /// One step of dt (SteppedSystem::step: prepare() then advance()). No heap allocation
  /// (after construction, for an allocation-free controller). Returns Running, or the stop
  /// status (see result()).
  using SteppedSystem::step;

  /// Runs from the current state until the duration is reached or a step fails, through the
  /// run loop (run_logged, sim/run.hpp): row k holds t_k, q_k, u_k, the τ applied from t_k
  /// (the controller is evaluated at the final state too, for its row), the contact forces at
  /// state k and the diagnostics; after a failed step the offending state is logged last
  /// (with the previous τ), so the cause is visible.
  /// Allocation: the set-up before log.begin() (columns, diagnostic names) and the summary
  /// after log.end() allocate; the loop between them allocates nothing when the controller's
  /// compute() and diagnostic_values() and the logger's row() do not
  /// (tests/sim/simulator_alloc_test.cpp). Tracking and flag statistics follow the
  /// controller's declared diagnostics (Controller::diagnostic_specs).
  SimulationResult run(Logger& log, const std::function<void(double, double)>& progress = {});
  SimulationResult run();  ///< without a log

  // ---- state and last step ----------------------------------------------------------------
  double t() const override { return t_; }
  long steps() const override { return steps_; }
  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& u() const { return u_; }
  const Eigen::VectorXd& tau() const { return plant_.tau(); }      ///< applied τ (nv)
  const Eigen::VectorXd& tau_command() const { return tau_cmd_; }  ///< controller's τ (nv)
  const Eigen::VectorXd& tau_passive() const { return plant_.tau_passive(); }  ///< τ_p at (q, u)
  bool saturated(int k) const { return saturated_[k] != 0; }  ///< actuator k clipped
  bool saturated() const override { return any_saturated_; }  ///< any actuator clipped
  const std::vector<ContactForce>& contacts() const { return plant_.contacts(); }  ///< at (q, u)
  /// The rigid contact stepper (ContactModel::Rigid), else null.
  const RigidContactStepper* rigid_contacts() const { return stepper_.get(); }
  /// [Σ I_F; Σ (I_r_IP − I_r_IS) × I_F] at (q, u), world axes (see Environment::sensor_frame).
  const Vector6& contact_wrench() const { return I_F_contact_; }
  /// E = T + U_g + U_springs (contact, anchor and limit springs) at (q, u), J.
  double energy() { return plant_.energy(q_, u_); }
  double work() const { return W_act_; }  ///< W_act so far, J
  const SimulationResult& result() const { return result_; }
  const Model& model() const { return plant_.model(); }
  const SimulationOptions& options() const { return options_; }
  const RobotPlant& plant() const { return plant_; }
  /// k_l per dof (0: none)
  const Eigen::VectorXd& limit_stiffness() const { return plant_.passive().limit_stiffness; }
  /// d_l per dof
  const Eigen::VectorXd& limit_damping() const { return plant_.passive().limit_damping; }
  /// Column names of run()'s log: t, q:NAME (nq), u:NAME (nv), tau:NAME (nv), sat:NAME (dofs
  /// with a finite effort limit, when effort_limits), per contact pair F:PAIR.x|y|z and
  /// pen:PAIR, energy, work, then ctrl:NAME for each controller diagnostic.
  std::vector<std::string> log_columns();

  // ---- SteppedSystem (the run loop's view) --------------------------------------------------
  const RunOptions& run_options() const override { return options_; }
  /// τ_cmd = controller(t, q, u, I_F_contact), τ = clip(τ_cmd), once per state.
  RunStatus prepare() override;
  /// (q, u) ← Φ_h(q, u) with the prepared τ; then the finite-state and energy checks.
  RunStatus advance() override;
  std::vector<std::string> columns() override { return log_columns(); }
  void fill_row(double* row) override;
  std::vector<DiagnosticSpec> diagnostic_specs() override;
  void diagnostic_values(Eigen::VectorXd& values) override {
    controller_.diagnostic_values(values);
  }
  RunResult& run_result() override { return result_; }

 private:
  RunStatus compute_controls();
  /// Stops the run: status, and the message "t = T s (step N): CAUSE".
  RunStatus fail(RunStatus status, const std::string& cause);
  std::string coordinate_label(bool velocity, int index) const;
  Vector6 rigid_contact_wrench();

  SimulationOptions options_;
  RobotPlant plant_;
  std::unique_ptr<RigidContactStepper> stepper_;  // ContactModel::Rigid
  Eigen::VectorXd tau_rigid_;                     // τ + τ_p held over a rigid step
  Data data_;                                     // the simulator's own (limit-spring set-up)
  Controller& controller_;

  double t_ = 0.0;
  long steps_ = 0;
  bool prepared_ = false;      // τ is the controller's at the current state
  std::size_t next_push_ = 0;  // options_.pushes (sorted) still to apply
  Eigen::VectorXd q_, u_, tau_cmd_, tau_;
  std::vector<char> saturated_;
  bool any_saturated_ = false;
  Vector6 I_F_contact_ = Vector6::Zero();
  RobotState x_;
  IntegratorWorkspace ws_;
  Eigen::VectorXd u_prev_;
  double E0_ = 0.0, W_act_ = 0.0, energy_limit_ = 0.0;
  SimulationResult result_;
  Eigen::VectorXd diag_values_;  // the controller's diagnostics, for the log rows
};

}  // namespace rodyn
