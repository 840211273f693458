// Operational space control and hybrid motion/force control (RD 5.3, 6.1, 6.2).
//   ẇ* = ẇ_ref + K_d (w_ref − w) + K_p [r_ref − r; C_ref ⊟ C]                         (1)
//   τ₀ = M ü₀ + b + g = rnea(q, u, ü₀),  ü₀ = K_p0 (q₀ − q) − K_d0 u                   (2)
//   OSC:     τ = Jᵀ (Λ ẇ* + μ + p) + N_Jᵀ τ₀                                           (3)
//   hybrid:  S_M = blockdiag(C Σ_p Cᵀ, C Σ_r Cᵀ),  S_F = I − S_M                        (4)
//            F_cmd = F_d + K_f (F_d − F_meas) + K_fi ∫ S_F (F_d − F_meas) dt − D_f w    (5)
//            τ = Jᵀ (Λ S_M ẇ* + S_F F_cmd + μ + p) + N_Jᵀ τ₀                           (6)
// With (2), M u̇ + b + g = τ gives u̇ = J̄ (ẇ* − J̇u) + N_J ü₀ (M⁻¹ N_Jᵀ M = N_J), so the
// posture acts only in the null space of the task.
#include "rodyn/control/operational_space.hpp"

#include <cmath>

#include "control/internal/common.hpp"
#include "rodyn/core/check.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/rnea.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/math/so3.hpp"
#include "rodyn/model/configuration.hpp"

namespace rodyn {

TaskGains TaskGains::from_frequency(double omega_n, double zeta) {
  if (!std::isfinite(omega_n) || omega_n <= 0.0)
    throw DomainError("omega_n: must be finite and > 0");
  if (!std::isfinite(zeta) || zeta < 0.0) throw DomainError("zeta: must be finite and ≥ 0");
  TaskGains g;
  g.K_p.setConstant(omega_n * omega_n);
  g.K_d.setConstant(2.0 * zeta * omega_n);
  return g;
}

Vector6 task_acceleration_command(const PoseSample& ref, const Transform& T_IF,
                                  const Vector6& I_w_F, const TaskGains& gains, Vector6& error) {
  error.head<3>() = ref.T.r - T_IF.r;
  error.tail<3>() = boxminus(ref.T.C, T_IF.C);
  // (1)
  return ref.acc + gains.K_d.cwiseProduct(ref.twist - I_w_F) + gains.K_p.cwiseProduct(error);
}

namespace internal {

void validate_task_gains(const TaskGains& g) {
  check_finite("K_p", g.K_p);
  check_finite("K_d", g.K_d);
  if ((g.K_p.array() < 0.0).any() || (g.K_d.array() < 0.0).any())
    throw DomainError("task gains: negative entry");
}

void prepare_posture(const Model& model, PostureTask& p) {
  if (p.q0.size() == 0) p.q0 = neutral(model);
  check_vector("posture q0", p.q0, model.nq);
  if (p.K_p.size() == 0) p.K_p = Eigen::VectorXd::Constant(model.nv, 25.0);
  if (p.K_d.size() == 0) p.K_d = Eigen::VectorXd::Constant(model.nv, 10.0);
  internal::check_gain("posture K_p", p.K_p, model.nv);
  internal::check_gain("posture K_d", p.K_d, model.nv);
}

Transform frame_pose_at_neutral(const Model& model, int frame) {
  Data d(model);
  forward_kinematics(model, d, neutral(model));
  return frame_placement(model, d, frame);
}

void posture_acceleration(const PostureTask& p, const RobotState& x, Eigen::VectorXd& du0) {
  if (p.enabled) du0 = p.K_p.cwiseProduct(p.q0 - x.q) - p.K_d.cwiseProduct(x.u);
  else du0.setZero();
}

}  // namespace internal

namespace {

using internal::frame_pose_at_neutral;
using internal::prepare_posture;
using internal::validate_task_gains;

// (2): τ₀ (nv) into tau0, ü₀ into du0
void posture_torque(const Model& model, Data& data, const PostureTask& p, const RobotState& x,
                    Eigen::VectorXd& du0, Eigen::VectorXd& tau0) {
  internal::posture_acceleration(p, x, du0);
  tau0 = rnea(model, data, x.q, x.u, du0);
}

}  // namespace

OperationalSpaceController::OperationalSpaceController(SharedModel control_model,
                                                       const std::string& frame,
                                                       const TaskGains& gains,
                                                       const PostureTask& posture,
                                                       const OperationalSpaceSettings& settings)
    : shared_model_(std::move(control_model)),
      model_(checked_model(shared_model_, "OperationalSpaceController")),
      data_(model_),
      frame_(model_.frame_id(frame)),
      gains_(gains),
      posture_(posture),
      settings_(settings),
      tsd_(model_) {
  internal::require_fixed_base(model_, "OperationalSpaceController");
  validate_task_gains(gains_);
  prepare_posture(model_, posture_);
  if (!(settings_.damping >= 0.0)) throw DomainError("damping: must be ≥ 0");
  reference_.set_point(frame_pose_at_neutral(model_, frame_));
  du0_.setZero(model_.nv);
  tau0_.setZero(model_.nv);
  tau_null_.setZero(model_.nv);
  tau_.setZero(model_.nv);
}

const Eigen::VectorXd& OperationalSpaceController::compute(const RobotState& x) {
  internal::check_state(model_, x);
  compute_task_space_dynamics(model_, data_, frame_, x.q, x.u, settings_.damping, tsd_);
  const PoseSample ref = reference_.sample(x.t);
  dw_cmd_ = task_acceleration_command(ref, tsd_.T_IF, tsd_.I_w_F, gains_, error_);
  // (3)
  const Vector6 F = tsd_.Lambda * dw_cmd_ + tsd_.mu + tsd_.p;
  posture_torque(model_, data_, posture_, x, du0_, tau0_);
  posture_error_ = (posture_.q0 - x.q).norm();
  apply_null_space_transpose(tsd_, tau0_, tau_null_);
  tau_ = tau_null_;
  tau_.noalias() += tsd_.J.transpose() * F;
  return tau_;
}

namespace {
const internal::DiagnosticDecl kOscDiagnostics[] = {
    {"position_error_norm", DiagnosticKind::TrackingError, "m"},
    {"orientation_error_norm", DiagnosticKind::TrackingError, "rad"},
    {"lambda_inv_sigma_min", DiagnosticKind::Value, ""},
    {"posture_error_norm", DiagnosticKind::Value, "rad"}};  // null-space posture: not tracked
const internal::DiagnosticDecl kHybridDiagnostics[] = {
    {"position_error_norm", DiagnosticKind::TrackingError, "m"},
    {"orientation_error_norm", DiagnosticKind::TrackingError, "rad"},
    {"lambda_inv_sigma_min", DiagnosticKind::Value, ""},
    {"force_error_norm", DiagnosticKind::TrackingError, "N"}};
}  // namespace

void OperationalSpaceController::diagnostic_specs(std::vector<DiagnosticSpec>& out) const {
  internal::append_specs(out, kOscDiagnostics);
}

void OperationalSpaceController::diagnostic_values(Eigen::Ref<Eigen::VectorXd> out) const {
  internal::check_diagnostic_size("OperationalSpaceController", out, kOscDiagnostics);
  out[0] = error_.head<3>().norm();
  out[1] = error_.tail<3>().norm();
  out[2] = tsd_.sigma_min;
  out[3] = posture_error_;
}

HybridForceMotionController::HybridForceMotionController(
    SharedModel control_model, const std::string& frame, const Matrix3& C_IC,
    const Vector3& sigma_p, const Vector3& sigma_r, const Vector6& C_F_d, const HybridGains& gains,
    const PostureTask& posture, const OperationalSpaceSettings& settings)
    : shared_model_(std::move(control_model)),
      model_(checked_model(shared_model_, "HybridForceMotionController")),
      data_(model_),
      frame_(model_.frame_id(frame)),
      C_IC_(C_IC),
      gains_(gains),
      posture_(posture),
      settings_(settings),
      tsd_(model_) {
  internal::require_fixed_base(model_, "HybridForceMotionController");
  validate_task_gains(gains_.motion);
  prepare_posture(model_, posture_);
  if (!(settings_.damping >= 0.0)) throw DomainError("damping: must be ≥ 0");
  check_finite("C_IC", C_IC);
  if (!(C_IC.transpose() * C_IC).isIdentity(1e-9) || C_IC.determinant() < 0.0)
    throw DomainError("C_IC: not a rotation matrix");
  check_finite("sigma_p", sigma_p);
  check_finite("sigma_r", sigma_r);
  if ((sigma_p.array() < 0.0).any() || (sigma_p.array() > 1.0).any() ||
      (sigma_r.array() < 0.0).any() || (sigma_r.array() > 1.0).any())
    throw DomainError("sigma_p, sigma_r: entries must lie in [0, 1]");
  check_finite("K_f", gains_.K_f);
  check_finite("K_fi", gains_.K_fi);
  check_finite("D_f", gains_.D_f);
  // (4)
  S_M_.setZero();
  S_M_.topLeftCorner<3, 3>() = C_IC * sigma_p.asDiagonal() * C_IC.transpose();
  S_M_.bottomRightCorner<3, 3>() = C_IC * sigma_r.asDiagonal() * C_IC.transpose();
  S_F_ = Matrix6::Identity() - S_M_;
  set_desired_wrench(C_F_d);
  reference_.set_point(frame_pose_at_neutral(model_, frame_));
  du0_.setZero(model_.nv);
  tau0_.setZero(model_.nv);
  tau_null_.setZero(model_.nv);
  tau_.setZero(model_.nv);
}

void HybridForceMotionController::set_desired_wrench(const Vector6& C_F_d) {
  check_finite("C_F_d", C_F_d);
  I_F_d_.head<3>() = C_IC_ * C_F_d.head<3>();
  I_F_d_.tail<3>() = C_IC_ * C_F_d.tail<3>();
}

void HybridForceMotionController::reset() {
  force_integral_.setZero();
  has_prev_ = false;
}

const Eigen::VectorXd& HybridForceMotionController::compute(const RobotState& x) {
  internal::check_state(model_, x);
  check_finite("x.I_F_contact", x.I_F_contact);
  compute_task_space_dynamics(model_, data_, frame_, x.q, x.u, settings_.damping, tsd_);
  const PoseSample ref = reference_.sample(x.t);
  const Vector6 dw_cmd =
      task_acceleration_command(ref, tsd_.T_IF, tsd_.I_w_F, gains_.motion, error_);
  // (5): F_meas = −I_F_contact (wrench of the frame on the environment)
  force_error_ = S_F_ * (I_F_d_ + x.I_F_contact);
  if (has_prev_ && x.t > t_prev_) {
    force_integral_ += (x.t - t_prev_) * force_error_;
    force_integral_ =
        force_integral_.cwiseMax(-gains_.integral_limit).cwiseMin(gains_.integral_limit);
  }
  t_prev_ = x.t;
  has_prev_ = true;
  const Vector6 F_cmd = I_F_d_ + gains_.K_f.cwiseProduct(I_F_d_ + x.I_F_contact) +
                        gains_.K_fi.cwiseProduct(force_integral_) -
                        gains_.D_f.cwiseProduct(tsd_.I_w_F);
  // (6)
  const Vector6 F = tsd_.Lambda * (S_M_ * dw_cmd) + S_F_ * F_cmd + tsd_.mu + tsd_.p;
  posture_torque(model_, data_, posture_, x, du0_, tau0_);
  apply_null_space_transpose(tsd_, tau0_, tau_null_);
  tau_ = tau_null_;
  tau_.noalias() += tsd_.J.transpose() * F;
  return tau_;
}

void HybridForceMotionController::diagnostic_specs(std::vector<DiagnosticSpec>& out) const {
  internal::append_specs(out, kHybridDiagnostics);
}

void HybridForceMotionController::diagnostic_values(Eigen::Ref<Eigen::VectorXd> out) const {
  internal::check_diagnostic_size("HybridForceMotionController", out, kHybridDiagnostics);
  out[0] = (S_M_.topLeftCorner<3, 3>() * error_.head<3>()).norm();
  out[1] = (S_M_.bottomRightCorner<3, 3>() * error_.tail<3>()).norm();
  out[2] = tsd_.sigma_min;
  out[3] = force_error_.norm();
}

}  // namespace rodyn
