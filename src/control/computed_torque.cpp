// Computed torque (RD 5.2):
//   u̇_cmd = u̇* + K_d ė + K_p e,   e = q* − q, ė = u* − u                 (1)
//   τ = M̂ u̇_cmd + b̂ + ĝ = rneâ(q, u, u̇_cmd)                             (2)
// Exact model: M u̇ + b + g = τ  ⇒  u̇ = u̇_cmd  ⇒  ë + K_d ė + K_p e = 0.
#include "rodyn/control/computed_torque.hpp"

#include <cmath>

#include "control/internal/common.hpp"
#include "rodyn/core/check.hpp"
#include "rodyn/dynamics/rnea.hpp"
#include "rodyn/model/configuration.hpp"

namespace rodyn {

ComputedTorqueGains ComputedTorqueGains::from_frequency(int nv, double omega_n, double zeta) {
  if (!std::isfinite(omega_n) || omega_n <= 0.0)
    throw DomainError("omega_n: must be finite and > 0");
  if (!std::isfinite(zeta) || zeta < 0.0) throw DomainError("zeta: must be finite and ≥ 0");
  ComputedTorqueGains g;
  g.K_p = Eigen::VectorXd::Constant(nv, omega_n * omega_n);
  g.K_d = Eigen::VectorXd::Constant(nv, 2.0 * zeta * omega_n);
  return g;
}

ComputedTorqueController::ComputedTorqueController(SharedModel control_model,
                                                   const ComputedTorqueGains& gains)
    : shared_model_(std::move(control_model)),
      model_(checked_model(shared_model_, "ComputedTorqueController")),
      data_(model_),
      gains_(gains) {
  internal::require_fixed_base(model_, "ComputedTorqueController");
  internal::check_gain("K_p", gains_.K_p, model_.nv);
  internal::check_gain("K_d", gains_.K_d, model_.nv);
  reference_.set_point(neutral(model_));
  ref_ = JointSample(model_.nv);
  e_.setZero(model_.nv);
  de_.setZero(model_.nv);
  du_cmd_.setZero(model_.nv);
  tau_.setZero(model_.nv);
}

const Eigen::VectorXd& ComputedTorqueController::compute(const RobotState& x) {
  internal::check_state(model_, x);
  reference_.sample(x.t, ref_);
  e_ = ref_.q - x.q;
  de_ = ref_.u - x.u;
  // (1)
  du_cmd_ = ref_.du + gains_.K_d.cwiseProduct(de_) + gains_.K_p.cwiseProduct(e_);
  // (2)
  tau_ = rnea(model_, data_, x.q, x.u, du_cmd_);
  return tau_;
}

namespace {
const internal::DiagnosticDecl kComputedTorqueDiagnostics[] = {
    {"joint_error_norm", DiagnosticKind::TrackingError, "rad"},
    {"joint_error_rate_norm", DiagnosticKind::Value, "rad/s"}};
}  // namespace

void ComputedTorqueController::diagnostic_specs(std::vector<DiagnosticSpec>& out) const {
  internal::append_specs(out, kComputedTorqueDiagnostics);
}

void ComputedTorqueController::diagnostic_values(Eigen::Ref<Eigen::VectorXd> out) const {
  internal::check_diagnostic_size("ComputedTorqueController", out, kComputedTorqueDiagnostics);
  out[0] = e_.norm();
  out[1] = de_.norm();
}

}  // namespace rodyn
