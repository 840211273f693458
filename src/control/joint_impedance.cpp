// Joint impedance laws (RD 5.1):
//   PD/PID:  τ = K_p e + K_d ė + K_i ∫e dt                 e = q* − q, ė = u* − u     (1)
//   PD + g:  τ = K_p e + K_d ė + g(q)                                                (2)
//   V = ½ ėᵀ M ė + ½ eᵀ K_p e   (= ½ uᵀ M u + ½ eᵀ K_p e for a set-point)            (3)
#include "rodyn/control/joint_impedance.hpp"

#include <algorithm>

#include "control/internal/common.hpp"
#include "rodyn/core/check.hpp"
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/dynamics/nonlinear_effects.hpp"
#include "rodyn/model/configuration.hpp"

namespace rodyn {

JointImpedanceGains JointImpedanceGains::uniform(int nv, double K_p, double K_d, double K_i) {
  JointImpedanceGains g;
  g.K_p = Eigen::VectorXd::Constant(nv, K_p);
  g.K_d = Eigen::VectorXd::Constant(nv, K_d);
  g.K_i = Eigen::VectorXd::Constant(nv, K_i);
  return g;
}

namespace {
// A free-flyer root whose other joints have one coordinate each: q = [q_b (7); q_j],
// u = [u_b (6); q̇_j] with q_j, q̇_j of one size.
bool joints_after_free_flyer(const Model& model) {
  if (!model.floating_base || model.nq - 7 != model.nv - 6) return false;
  for (std::size_t i = 2; i < model.joint_type.size(); ++i)
    if (model.joint_type[i] == JointType::FreeFlyer) return false;
  return true;
}

void validate(const Model& model, JointImpedanceGains& g, const char* who,
              bool floating_allowed = false) {
  if (!(floating_allowed && joints_after_free_flyer(model)))
    internal::require_fixed_base(model, who);
  internal::check_gain("K_p", g.K_p, model.nv);
  internal::check_gain("K_d", g.K_d, model.nv);
  if (g.K_i.size() == 0) g.K_i = Eigen::VectorXd::Zero(model.nv);
  internal::check_gain("K_i", g.K_i, model.nv);
  if (!(g.integral_limit >= 0.0)) throw DomainError("integral_limit: must be ≥ 0");
}
}  // namespace

JointImpedanceController::JointImpedanceController(SharedModel model,
                                                   const JointImpedanceGains& gains)
    : shared_model_(std::move(model)),
      model_(checked_model(shared_model_, "JointImpedanceController")),
      gains_(gains) {
  validate(model_, gains_, "JointImpedanceController", true);
  integral_ = (gains_.K_i.array() > 0.0).any();
  reference_.set_point(neutral(model_));
  ref_ = JointSample(model_.nq);  // configuration-shaped (nq = nv on a fixed base)
  base_ = model_.floating_base ? 6 : 0;
  e_.setZero(model_.nv);
  de_.setZero(model_.nv);
  int_e_.setZero(model_.nv);
  tau_.setZero(model_.nv);
}

void JointImpedanceController::reset() {
  int_e_.setZero();
  has_prev_ = false;
}

const Eigen::VectorXd& JointImpedanceController::compute(const RobotState& x) {
  internal::check_state(model_, x);
  reference_.sample(x.t, ref_);
  if (base_ == 0) {
    e_ = ref_.q - x.q;
    de_ = ref_.u - x.u;
  } else {
    // the joints only: q_j = q.tail(n_j), q̇_j = u.tail(n_j); no error on the base
    const Eigen::Index nj = model_.nv - base_;
    e_.head(base_).setZero();
    de_.head(base_).setZero();
    e_.tail(nj) = ref_.q.tail(nj) - x.q.tail(nj);
    de_.tail(nj) = ref_.u.tail(nj) - x.u.tail(nj);
  }
  // (1) integral by the rectangle rule over the step since the previous call, clamped
  if (integral_) {
    if (has_prev_ && x.t > t_prev_) {
      int_e_ += (x.t - t_prev_) * e_;
      int_e_ = int_e_.cwiseMax(-gains_.integral_limit).cwiseMin(gains_.integral_limit);
    }
    t_prev_ = x.t;
    has_prev_ = true;
  }
  tau_ = gains_.K_p.cwiseProduct(e_) + gains_.K_d.cwiseProduct(de_) +
         gains_.K_i.cwiseProduct(int_e_);
  return tau_;
}

namespace {
const internal::DiagnosticDecl kJointImpedanceDiagnostics[] = {
    {"joint_error_norm", DiagnosticKind::TrackingError, "rad"},
    {"integral_norm", DiagnosticKind::Value, "rad s"}};
const internal::DiagnosticDecl kPdGravityDiagnostics[] = {
    {"lyapunov_V", DiagnosticKind::Value, "J"},
    {"joint_error_norm", DiagnosticKind::TrackingError, "rad"}};
}  // namespace

void JointImpedanceController::diagnostic_specs(std::vector<DiagnosticSpec>& out) const {
  internal::append_specs(out, kJointImpedanceDiagnostics);
}

void JointImpedanceController::diagnostic_values(Eigen::Ref<Eigen::VectorXd> out) const {
  internal::check_diagnostic_size("JointImpedanceController", out, kJointImpedanceDiagnostics);
  out[0] = e_.norm();
  out[1] = int_e_.norm();
}

PdGravityController::PdGravityController(SharedModel gravity_model,
                                         const JointImpedanceGains& gains)
    : shared_model_(std::move(gravity_model)),
      model_(checked_model(shared_model_, "PdGravityController")),
      data_(model_),
      gains_(gains) {
  validate(model_, gains_, "PdGravityController");
  reference_.set_point(neutral(model_));
  ref_ = JointSample(model_.nv);
  e_.setZero(model_.nv);
  de_.setZero(model_.nv);
  tau_.setZero(model_.nv);
  Mde_.setZero(model_.nv);
}

const Eigen::VectorXd& PdGravityController::compute(const RobotState& x) {
  internal::check_state(model_, x);
  reference_.sample(x.t, ref_);
  e_ = ref_.q - x.q;
  de_ = ref_.u - x.u;
  // (3) Lyapunov function on the controller's model
  const Eigen::MatrixXd& M = crba(model_, data_, x.q);
  Mde_.noalias() = M * de_;
  V_ = 0.5 * de_.dot(Mde_) + 0.5 * e_.dot(gains_.K_p.cwiseProduct(e_));
  // (2)
  const Eigen::VectorXd& g = generalized_gravity(model_, data_, x.q);
  tau_ = gains_.K_p.cwiseProduct(e_) + gains_.K_d.cwiseProduct(de_) + g;
  return tau_;
}

void PdGravityController::diagnostic_specs(std::vector<DiagnosticSpec>& out) const {
  internal::append_specs(out, kPdGravityDiagnostics);
}

void PdGravityController::diagnostic_values(Eigen::Ref<Eigen::VectorXd> out) const {
  internal::check_diagnostic_size("PdGravityController", out, kPdGravityDiagnostics);
  out[0] = V_;
  out[1] = e_.norm();
}

}  // namespace rodyn
