// The simulator: time, state, control and statistics around a RobotPlant (plant.hpp).
// Step k: τ_cmd = controller(t, q, u, I_F_contact); τ = clip(τ_cmd, ±τ_max), free-flyer rows
// 0; (q, u) ← Φ_h(q, u) on the plant; then the checks (finite state, energy E − E₀ − W_act).
//   W_act += ½ h (u_k + u_k+1)ᵀ τ                  (trapezoidal actuation work)          (1)
#include "rodyn/sim/simulator.hpp"

#include "sim/internal/simulation_setup.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "rodyn/core/check.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/core/format.hpp"
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/dynamics/energy.hpp"
#include "rodyn/dynamics/minverse.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/kinematics/jacobian.hpp"
#include "rodyn/model/configuration.hpp"

namespace rodyn {

namespace {

// The plant's share of the environment: everything for penalty contacts; for rigid ones only
// the sensor frame (the stepper owns the planes and the robot's points and shapes).
Environment plant_environment(const Environment& environment, ContactModel model) {
  if (model == ContactModel::Penalty) return environment;
  Environment e;
  e.sensor_frame = environment.sensor_frame;
  return e;
}

}  // namespace

Simulator::Simulator(SharedModel model, Controller& controller, const Environment& environment,
                     SimulationOptions options)
    : options_(internal::validated(options, checked_model(model, "Simulator"))),
      plant_(std::move(model), plant_environment(environment, options_.contact_model),
             internal::passive_of(options_)),
      data_(plant_.model()),
      controller_(controller),
      ws_(plant_.model()) {
  if (options_.contact_model == ContactModel::Rigid)
    stepper_ = std::make_unique<RigidContactStepper>(plant_.model(), environment, options_.rigid);
  const int nv = plant_.model().nv;
  tau_rigid_ = Eigen::VectorXd::Zero(nv);
  tau_cmd_ = Eigen::VectorXd::Zero(nv);
  tau_ = Eigen::VectorXd::Zero(nv);
  u_prev_ = Eigen::VectorXd::Zero(nv);
  saturated_.assign(nv, 0);
  x_.q = Eigen::VectorXd::Zero(plant_.model().nq);
  x_.u = Eigen::VectorXd::Zero(nv);
  reset(neutral(plant_.model()), Eigen::VectorXd::Zero(nv), 0.0);
}

void Simulator::apply_impulse(const std::string& frame, const Vector3& I_P) {
  const Model& m = plant_.model();
  const int f = m.frame_id(frame);
  if (!I_P.allFinite()) throw DomainError("apply_impulse: the impulse is not finite");
  Data d(m);
  const Matrix6X J = compute_frame_jacobian(m, d, q_, f, ReferenceFrame::World);
  const Eigen::MatrixXd& M = crba(m, d, q_);
  const double T0 = 0.5 * u_.dot(M * u_);
  u_ += M.llt().solve(J.topRows<3>().transpose() * I_P);
  W_act_ += 0.5 * u_.dot(M * u_) - T0;
  prepared_ = false;  // the controls and contacts at the new state
  plant_.observe(q_, u_);
}

void Simulator::reset(const Eigen::Ref<const Eigen::VectorXd>& q0,
                      const Eigen::Ref<const Eigen::VectorXd>& u0, double t0) {
  const Model& m = plant_.model();
  check_configuration(m, q0, "q0");
  check_vector("u0", u0, m.nv);
  if (!std::isfinite(t0)) throw DomainError("t0: non-finite value");
  q_ = normalize(m, q0);
  u_ = u0;
  t_ = t0;
  steps_ = 0;
  prepared_ = false;
  W_act_ = 0.0;
  std::stable_sort(options_.pushes.begin(), options_.pushes.end(),
                   [](const PushEvent& a, const PushEvent& b) { return a.t < b.t; });
  next_push_ = 0;
  while (next_push_ < options_.pushes.size() &&
         options_.pushes[next_push_].t < t0 - 0.5 * options_.dt)
    ++next_push_;  // before the start
  tau_.setZero();
  tau_cmd_.setZero();
  plant_.set_tau(tau_);
  plant_.reset_contacts();
  std::fill(saturated_.begin(), saturated_.end(), 0);

  // joint-limit springs: stated values or ω_l = 0.3/dt critically damped on m_j = 1/(M⁻¹)_jj
  Eigen::VectorXd k_lim = Eigen::VectorXd::Zero(m.nv), d_lim = Eigen::VectorXd::Zero(m.nv);
  if (options_.position_limits) internal::limit_springs(m, data_, q_, options_, k_lim, d_lim);
  plant_.set_limit_springs(k_lim, d_lim);

  plant_.observe(q_, u_);
  if (stepper_) {
    stepper_->reset();
    stepper_->observe(q_);
  }
  E0_ = energy();
  // energy gain limit: 10 (1 J + T₀ + m g L)
  if (std::isnan(options_.energy_gain_limit)) {
    double L = 1.0;
    for (int i = 1; i < m.nbodies; ++i) L += m.T_parent_joint[i].r.norm();
    const double T0 = kinetic_energy(m, data_, q_, u_);
    energy_limit_ = 10.0 * (1.0 + T0 + m.total_mass() * m.gravity.norm() * L);
  } else {
    energy_limit_ = options_.energy_gain_limit;
  }
  result_ = SimulationResult();
  result_.t_end = t_;
  result_.energy_initial = E0_;
  result_.energy_final = E0_;
  result_.passive = true;
}

std::string Simulator::coordinate_label(bool velocity, int index) const {
  const Model& m = plant_.model();
  const std::vector<std::string> names = velocity ? m.velocity_names() : m.configuration_names();
  return (velocity ? "u[" : "q[") + std::to_string(index) + "] (" + names[index] + ")";
}

RunStatus Simulator::prepare() {
  if (result_.status != RunStatus::Running) return result_.status;
  while (next_push_ < options_.pushes.size() &&
         t_ >= options_.pushes[next_push_].t - 0.5 * options_.dt) {
    const PushEvent& p = options_.pushes[next_push_++];
    apply_impulse(p.frame, p.impulse);
  }
  if (prepared_) return RunStatus::Running;
  // measured contact wrench about the sensor frame origin (world axes)
  I_F_contact_ = stepper_ ? rigid_contact_wrench() : plant_.contact_wrench();
  x_.t = t_;
  x_.q = q_;
  x_.u = u_;
  x_.I_F_contact = I_F_contact_;
  const RunStatus s = compute_controls();
  prepared_ = s == RunStatus::Running;
  return s;
}

std::vector<DiagnosticSpec> Simulator::diagnostic_specs() {
  std::vector<DiagnosticSpec> specs;
  controller_.diagnostic_specs(specs);
  return specs;
}

RunStatus Simulator::fail(RunStatus status, const std::string& cause) {
  return result_.stop(status, t_, steps_, cause);
}

RunStatus Simulator::compute_controls() {
  const Model& m = plant_.model();
  const int nv = m.nv;
  // 1. controller at (t, q, u)
  const Eigen::VectorXd& tc = controller_.compute(x_);
  if (tc.size() != nv)
    return fail(RunStatus::ControllerError,
                "controller '" + controller_.name() + "' returned tau of size " +
                    std::to_string(tc.size()) + ", expected nv = " + std::to_string(nv));
  for (int k = 0; k < nv; ++k)
    if (!std::isfinite(tc[k]))
      return fail(RunStatus::ControllerError, "controller '" + controller_.name() +
                                                  "' returned non-finite tau[" + std::to_string(k) +
                                                  "] (" + m.velocity_names()[k] + ")");
  tau_cmd_ = tc;
  // 2. saturation and unactuated base
  tau_ = tau_cmd_;
  any_saturated_ = false;
  for (int k = 0; k < nv; ++k) {
    saturated_[k] = 0;
    if (!options_.effort_limits) continue;
    const double lim = m.effort_limit[k];
    if (tau_[k] > lim || tau_[k] < -lim) {
      tau_[k] = std::max(-lim, std::min(lim, tau_[k]));
      saturated_[k] = 1;
      any_saturated_ = true;
    }
  }
  if (m.floating_base) tau_.segment<6>(m.idx_v[1]).setZero();
  for (int k = 0; k < nv; ++k)
    result_.max_abs_tau = std::max(result_.max_abs_tau, std::abs(tau_[k]));
  if (tau_.squaredNorm() > 0.0) result_.passive = false;
  plant_.set_tau(tau_);
  return RunStatus::Running;
}

RunStatus Simulator::advance() {
  if (result_.status != RunStatus::Running) return result_.status;
  if (!prepared_)
    return fail(RunStatus::Failed, "advance() without prepare(): no command at this state");
  prepared_ = false;
  const Model& m = plant_.model();
  const double h = options_.dt;
  const char* diverged_hint =
      " — the dynamics diverged (reduce dt, use rk4/implicit_euler, or "
      "lower the contact/limit stiffness or controller gains)";
  // 3. integrate (exceptions of the dynamics are reported, not thrown)
  u_prev_ = u_;
  bool ok = true;
  try {
    if (stepper_) {
      tau_rigid_ = tau_ + plant_.tau_passive();
      if (!stepper_->step(q_, u_, tau_rigid_, h))
        return fail(RunStatus::Diverged,
                    "rigid contact step failed: M(q) is not positive definite or the step "
                    "needed more than " +
                        std::to_string(options_.rigid.max_events) +
                        " impact and sub-step events (rigid.max_events)");
      const TimeStepReport& r = stepper_->report();
      if (!r.converged) ++result_.contact_unconverged_steps;
      result_.contact_max_residual = std::max(result_.contact_max_residual, r.accuracy.residual);
      result_.contact_max_cone_violation =
          std::max(result_.contact_max_cone_violation, r.accuracy.cone_violation);
      result_.contact_max_penetration = std::max(result_.contact_max_penetration, r.penetration);
      result_.contact_impacts += r.impacts;
    } else {
      ok = integrator_step(options_.integrator, m, plant_, ws_, h, q_, u_);
    }
  } catch (const Error& e) {
    return fail(RunStatus::Failed, e.what());
  }
  t_ += h;
  ++steps_;
  W_act_ += 0.5 * h * (u_prev_ + u_).dot(tau_);  // (1)
  if (!ok && options_.integrator == IntegratorType::Variational)
    return fail(RunStatus::Diverged,
                std::string("variational step failed: ") +
                    (ws_.converged ? std::string("M(q) is not positive definite")
                                   : "the momentum equation M u⁺ = M u + h f(q, u⁺) did not "
                                     "converge in " +
                                         std::to_string(ws_.iterations) +
                                         " iterations (or M − hD is not positive definite)") +
                    " — reduce dt, or use implicit_euler for stiff damping/friction");
  if (!ok)
    return fail(RunStatus::Diverged,
                "implicit_euler system matrix M − hD − h²K is not positive definite");
  // 4. checks: finite state, then energy
  for (int k = 0; k < m.nq; ++k)
    if (!std::isfinite(q_[k]))
      return fail(RunStatus::Diverged, coordinate_label(false, k) + " is not finite after the " +
                                           to_string(options_.integrator) + " step" +
                                           diverged_hint);
  for (int k = 0; k < m.nv; ++k)
    if (!std::isfinite(u_[k]))
      return fail(RunStatus::Diverged, coordinate_label(true, k) + " is not finite after the " +
                                           to_string(options_.integrator) + " step" +
                                           diverged_hint);
  try {
    plant_.observe(q_, u_);
    // energy statistics always; the stop only with energy_check
    const double E = energy();
    const double gain = E - E0_ - W_act_;
    result_.energy_final = E;
    result_.energy_max_gain = std::max(result_.energy_max_gain, gain);
    result_.energy_max_drift = std::max(result_.energy_max_drift, std::abs(gain));
    if (options_.energy_check && !(gain <= energy_limit_))
      return fail(RunStatus::Diverged,
                  "energy E = T + U grew by " + format_number(gain) +
                      " J beyond the actuation work (limit " + format_number(energy_limit_) +
                      " J, options.energy_gain_limit) — numerical instability of the " +
                      to_string(options_.integrator) +
                      " step: reduce dt, use rk4/implicit_euler, or lower the stiffness/gains");
  } catch (const Error& e) {
    return fail(RunStatus::Failed, e.what());
  }
  result_.t_end = t_;
  result_.steps = steps_;
  result_.work_actuation = W_act_;
  return RunStatus::Running;
}

Vector6 Simulator::rigid_contact_wrench() {
  // [Σ I_F; Σ (I_r_IP − I_r_IS) × I_F] about the sensor frame origin S (world origin if none)
  Vector3 S = Vector3::Zero();
  if (plant_.sensor_frame() >= 0) {
    forward_kinematics(plant_.model(), data_, q_);
    S = frame_placement(plant_.model(), data_, plant_.sensor_frame()).r;
  }
  Vector6 w = Vector6::Zero();
  for (const RigidContactPair& c : stepper_->pairs()) {
    w.head<3>() += c.I_F;
    w.tail<3>() += (c.I_r_IP - S).cross(c.I_F);
  }
  return w;
}

SimulationResult Simulator::run() {
  struct Null : Logger {
    void begin(const std::vector<std::string>&) override {}
    void row(const double*) override {}
  } null_log;
  return run(null_log);
}

SimulationResult Simulator::run(Logger& log, const std::function<void(double, double)>& progress) {
  const Model& m = plant_.model();
  const bool dissipative = (options_.joint_damping && m.damping.cwiseAbs().sum() > 0.0) ||
                           (options_.joint_friction && m.friction.cwiseAbs().sum() > 0.0) ||
                           !plant_.contacts().empty() || stepper_ != nullptr;
  run_logged(*this, log, progress);
  result_.work_actuation = W_act_;
  if (stepper_) {
    // the rigid contacts' audit, with the other figures of the run (summary, table)
    result_.figures.push_back({"contact_max_residual", result_.contact_max_residual, "m/s"});
    result_.figures.push_back({"contact_max_cone_violation", result_.contact_max_cone_violation,
                               "N s"});
    result_.figures.push_back({"contact_max_penetration", result_.contact_max_penetration, "m"});
    result_.figures.push_back({"contact_unconverged_steps",
                               static_cast<double>(result_.contact_unconverged_steps), ""});
    result_.figures.push_back({"contact_impacts", static_cast<double>(result_.contact_impacts),
                               ""});
  }
  if (dissipative) result_.passive = false;
  return result_;
}

}  // namespace rodyn
