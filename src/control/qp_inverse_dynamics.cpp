// Inverse dynamics as QP (RD 6.3), x = [u̇; τ] (2 nv), h = b + g:
//   weighted:  min ½ xᵀ H x + gᵀ x,  H = blockdiag(JᵀWJ + w₀ I, ε_τ I),
//              g = [−JᵀW (ẇ* − J̇u) − w₀ ü₀; 0]                                     (1)
//              s.t. [M  −I] x = −h,  −τ_max ≤ τ ≤ τ_max  (box rows)                (2)
//   (½‖J u̇ + J̇u − ẇ*‖²_W + ½w₀‖u̇ − ü₀‖² + ½ε_τ‖τ‖² up to a constant.)
//   fallback:  (JᵀWJ + w₀ I + ε_τ M²) u̇ = JᵀW (ẇ* − J̇u) + w₀ ü₀ − ε_τ M h,  τ = clamp(M u̇ + h)   (3)
//   hierarchy: level 0  [M −I] x = −h, [0 I] x ∈ [−τ_max, τ_max];  level 1 [J 0] x = ẇ* − J̇u;
//              level 2  [I 0] x = ü₀                                                (4)
#include "rodyn/control/qp_inverse_dynamics.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

#include "control/internal/common.hpp"
#include "rodyn/core/check.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/crba.hpp"

namespace rodyn {

namespace {

Eigen::VectorXd torque_limits(const Model& model, const QpInverseDynamicsSettings& s) {
  if (s.tau_max.size() == 0) return model.effort_limit.cwiseAbs();
  check_size("tau_max", s.tau_max.size(), model.nv);
  for (Eigen::Index i = 0; i < s.tau_max.size(); ++i)
    if (!(s.tau_max[i] > 0.0)) throw DomainError("tau_max: entries must be > 0 (or +inf)");
  return s.tau_max;
}

// torque_limits() into preallocated storage (settings().tau_max may change between calls).
void torque_limits_into(const Model& model, const QpInverseDynamicsSettings& s,
                        Eigen::VectorXd& tau_max) {
  if (s.tau_max.size() == 0) {
    tau_max = model.effort_limit.cwiseAbs();
    return;
  }
  check_size("tau_max", s.tau_max.size(), model.nv);
  for (Eigen::Index i = 0; i < s.tau_max.size(); ++i)
    if (!(s.tau_max[i] > 0.0)) throw DomainError("tau_max: entries must be > 0 (or +inf)");
  tau_max = s.tau_max;
}

void validate_settings(const QpInverseDynamicsSettings& s) {
  check_finite("task_weight", s.task_weight);
  if ((s.task_weight.array() < 0.0).any()) throw DomainError("task_weight: negative entry");
  if (!(s.posture_weight > 0.0) || !std::isfinite(s.posture_weight))
    throw DomainError("posture_weight: must be finite and > 0");
  if (!(s.torque_regularization > 0.0) || !std::isfinite(s.torque_regularization))
    throw DomainError("torque_regularization: must be finite and > 0");
}

// What both QP controllers check and fill at construction: fixed base, gains, posture,
// settings, the effective torque limits and a set-point at the frame's neutral pose.
void prepare_qp_controller(const char* who, const Model& model, int frame, const TaskGains& gains,
                           PostureTask& posture, QpInverseDynamicsSettings& settings,
                           TaskReference& reference) {
  internal::require_fixed_base(model, who);
  internal::validate_task_gains(gains);
  internal::prepare_posture(model, posture);
  validate_settings(settings);
  settings.tau_max = torque_limits(model, settings);
  reference.set_point(internal::frame_pose_at_neutral(model, frame));
}

int count_active(const Eigen::VectorXd& tau, const Eigen::VectorXd& tau_max) {
  int n = 0;
  for (Eigen::Index i = 0; i < tau.size(); ++i)
    if (std::isfinite(tau_max[i]) &&
        std::abs(tau[i]) >= tau_max[i] - 1e-9 * std::max(1.0, tau_max[i]))
      ++n;
  return n;
}

}  // namespace

QpInverseDynamicsController::QpInverseDynamicsController(SharedModel control_model,
                                                         const std::string& frame,
                                                         const TaskGains& gains,
                                                         const PostureTask& posture,
                                                         const QpInverseDynamicsSettings& settings)
    : shared_model_(std::move(control_model)),
      model_(checked_model(shared_model_, "QpInverseDynamicsController")),
      data_(model_),
      frame_(model_.frame_id(frame)),
      gains_(gains),
      posture_(posture),
      settings_(settings),
      tsd_(model_) {
  prepare_qp_controller("QpInverseDynamicsController", model_, frame_, gains_, posture_, settings_,
                        reference_);
  const int n = model_.nv;
  problem_.H.setZero(2 * n, 2 * n);
  problem_.g.setZero(2 * n);
  problem_.A.setZero(n, 2 * n);
  problem_.A.rightCols(n) = -Eigen::MatrixXd::Identity(n, n);
  problem_.b.setZero(n);
  problem_.x_lower.setConstant(2 * n, -std::numeric_limits<double>::infinity());
  problem_.x_upper.setConstant(2 * n, std::numeric_limits<double>::infinity());
  tau_max_ = settings_.tau_max;
  h_.setZero(n);
  tmp_.setZero(n);
  rhs_.setZero(n);
  WJ_.setZero(6, n);
  K_.setIdentity(n, n);
  ldlt_.compute(K_);  // sizes every buffer of the fallback's factorization
  du0_.setZero(n);
  du_.setZero(n);
  tau_.setZero(n);
}

const Eigen::VectorXd& QpInverseDynamicsController::compute(const RobotState& x) {
  internal::check_state(model_, x);
  const int n = model_.nv;
  torque_limits_into(model_, settings_, tau_max_);
  const Eigen::VectorXd& tau_max = tau_max_;
  compute_task_space_dynamics(model_, data_, frame_, x.q, x.u, 0.0, tsd_);
  const PoseSample ref = reference_.sample(x.t);
  dw_cmd_ = task_acceleration_command(ref, tsd_.T_IF, tsd_.I_w_F, gains_, error_);
  internal::posture_acceleration(posture_, x, du0_);
  const Eigen::MatrixXd& M = crba(model_, data_, x.q);  // data_.M, untouched until the end
  Eigen::VectorXd& h = h_;
  h = tsd_.b + tsd_.g;
  WJ_.noalias() = settings_.task_weight.asDiagonal() * tsd_.J;
  const Eigen::MatrixXd& WJ = WJ_;
  const Vector6 a = dw_cmd_ - tsd_.dJu;
  const double w0 = settings_.posture_weight, eps = settings_.torque_regularization;
  // (1)
  problem_.H.topLeftCorner(n, n).noalias() = tsd_.J.transpose() * WJ;
  problem_.H.topLeftCorner(n, n).diagonal().array() += w0;
  problem_.H.bottomRightCorner(n, n) = eps * Eigen::MatrixXd::Identity(n, n);
  tmp_.noalias() = WJ.transpose() * a;
  problem_.g.head(n) = -tmp_ - w0 * du0_;
  problem_.g.tail(n).setZero();
  // (2)
  problem_.A.leftCols(n) = M;
  problem_.b = -h;
  problem_.x_lower.tail(n) = -tau_max;
  problem_.x_upper.tail(n) = tau_max;
  // the first call sets the solver up; later calls refactorize in place (same dimensions)
  if (solver_.workspace().n == 2 * n) solver_.update(problem_, settings_.qp);
  else solver_.setup(problem_, settings_.qp);
  const QpResult& r = solver_.solve();
  status_ = r.status;
  iterations_ = r.iterations;
  fallback_ = status_ != QpStatus::Optimal;
  if (!fallback_) {
    du_ = r.x.head(n);
    tau_ = r.x.tail(n).cwiseMax(-tau_max).cwiseMin(tau_max);
  } else {
    // (3), in preallocated storage
    K_.noalias() = M * M;
    K_ *= eps;
    K_ += problem_.H.topLeftCorner(n, n);
    tmp_.noalias() = M * h;
    rhs_.noalias() = WJ.transpose() * a;
    rhs_ += w0 * du0_ - eps * tmp_;
    ldlt_.compute(K_);
    du_ = ldlt_.solve(rhs_);
    tmp_.noalias() = M * du_;
    tau_ = (tmp_ + h).cwiseMax(-tau_max).cwiseMin(tau_max);
  }
  active_limits_ = count_active(tau_, tau_max);
  return tau_;
}

namespace {
const internal::DiagnosticDecl kQpDiagnostics[] = {
    {"qp_status", DiagnosticKind::Value, ""},
    {"qp_iterations", DiagnosticKind::Value, ""},
    {"fallback", DiagnosticKind::Flag, ""},
    {"active_torque_limits", DiagnosticKind::Flag, ""},  // count of limits at the bound
    {"position_error_norm", DiagnosticKind::TrackingError, "m"},
    {"orientation_error_norm", DiagnosticKind::TrackingError, "rad"}};
const internal::DiagnosticDecl kHqpDiagnostics[] = {
    {"qp_status", DiagnosticKind::Value, ""},
    {"failed_level", DiagnosticKind::Value, ""},
    {"fallback", DiagnosticKind::Flag, ""},
    {"task_residual", DiagnosticKind::Value, "m/s^2"},
    {"posture_residual", DiagnosticKind::Value, "rad/s^2"},
    {"position_error_norm", DiagnosticKind::TrackingError, "m"},
    {"orientation_error_norm", DiagnosticKind::TrackingError, "rad"}};
}  // namespace

void QpInverseDynamicsController::diagnostic_specs(std::vector<DiagnosticSpec>& out) const {
  internal::append_specs(out, kQpDiagnostics);
}

void QpInverseDynamicsController::diagnostic_values(Eigen::Ref<Eigen::VectorXd> out) const {
  internal::check_diagnostic_size("QpInverseDynamicsController", out, kQpDiagnostics);
  out[0] = static_cast<double>(static_cast<int>(status_));
  out[1] = iterations_;
  out[2] = fallback_ ? 1.0 : 0.0;
  out[3] = active_limits_;
  out[4] = error_.head<3>().norm();
  out[5] = error_.tail<3>().norm();
}

HierarchicalInverseDynamicsController::HierarchicalInverseDynamicsController(
    SharedModel control_model, const std::string& frame, const TaskGains& gains,
    const PostureTask& posture, const QpInverseDynamicsSettings& settings)
    : shared_model_(std::move(control_model)),
      model_(checked_model(shared_model_, "HierarchicalInverseDynamicsController")),
      data_(model_),
      frame_(model_.frame_id(frame)),
      gains_(gains),
      posture_(posture),
      settings_(settings),
      tsd_(model_) {
  prepare_qp_controller("HierarchicalInverseDynamicsController", model_, frame_, gains_, posture_,
                        settings_, reference_);
  const int n = model_.nv;
  hard_.A.setZero(n, 2 * n);
  hard_.A.rightCols(n) = -Eigen::MatrixXd::Identity(n, n);
  hard_.b.setZero(n);
  hard_.C.setZero(n, 2 * n);
  hard_.C.rightCols(n).setIdentity();
  hard_.l = -settings_.tau_max;
  hard_.u = settings_.tau_max;
  HqpLevel task;
  task.A.setZero(6, 2 * n);
  task.b.setZero(6);
  task.C.setZero(0, 2 * n);
  levels_.push_back(task);
  if (posture_.enabled) {
    HqpLevel post;
    post.A.setZero(n, 2 * n);
    post.A.leftCols(n).setIdentity();
    post.b.setZero(n);
    post.C.setZero(0, 2 * n);
    levels_.push_back(post);
  }
  du0_.setZero(n);
  du_.setZero(n);
  tau_.setZero(n);
}

const Eigen::VectorXd& HierarchicalInverseDynamicsController::compute(const RobotState& x) {
  internal::check_state(model_, x);
  const int n = model_.nv;
  compute_task_space_dynamics(model_, data_, frame_, x.q, x.u, 0.0, tsd_);
  const PoseSample ref = reference_.sample(x.t);
  dw_cmd_ = task_acceleration_command(ref, tsd_.T_IF, tsd_.I_w_F, gains_, error_);
  internal::posture_acceleration(posture_, x, du0_);
  // (4)
  hard_.A.leftCols(n) = crba(model_, data_, x.q);
  hard_.b = -(tsd_.b + tsd_.g);
  levels_[0].A.leftCols(n) = tsd_.J;
  levels_[0].b = dw_cmd_ - tsd_.dJu;
  if (posture_.enabled) levels_[1].b = du0_;
  // the first call sets the hierarchy up; later calls replace its data in place
  if (hqp_ready_) {
    hqp_.update(hard_, levels_);
  } else {
    hqp_.setup(2 * n, hard_, levels_, settings_.hqp);
    hqp_ready_ = true;
  }
  result_ = hqp_.solve();
  fallback_ = result_.status != QpStatus::Optimal;
  if (!fallback_) {
    du_ = result_.x.head(n);
    tau_ = result_.x.tail(n).cwiseMax(hard_.l).cwiseMin(hard_.u);
  } else {
    du_.setZero();
    tau_ = tsd_.g.cwiseMax(hard_.l).cwiseMin(hard_.u);
  }
  Vector6 task_error;
  task_error.noalias() = tsd_.J * du_;
  task_residual_ = (task_error + tsd_.dJu - dw_cmd_).norm();
  posture_residual_ = (du_ - du0_).norm();
  return tau_;
}

void HierarchicalInverseDynamicsController::diagnostic_specs(
    std::vector<DiagnosticSpec>& out) const {
  internal::append_specs(out, kHqpDiagnostics);
}

void HierarchicalInverseDynamicsController::diagnostic_values(
    Eigen::Ref<Eigen::VectorXd> out) const {
  internal::check_diagnostic_size("HierarchicalInverseDynamicsController", out, kHqpDiagnostics);
  out[0] = static_cast<double>(static_cast<int>(result_.status));
  out[1] = result_.failed_level;
  out[2] = fallback_ ? 1.0 : 0.0;
  out[3] = task_residual_;
  out[4] = posture_residual_;
  out[5] = error_.head<3>().norm();
  out[6] = error_.tail<3>().norm();
}

}  // namespace rodyn
