// The whole-body controller (include/rodyn/wbc/whole_body_controller.hpp).
//   minimum jerk  σ(s) = 10 s³ − 15 s⁴ + 6 s⁵,  s = (t − t₀)/(t₁ − t₀)                     (1)
//   swing foot    p(t) = p₀ + σ(s) d + h β(s) e_z,  β(s) = 64 s³ (1 − s)³ (β(½) = 1)         (2)
//   CoM           c(t) = c₀ + o_{k−1} + σ(s) (o_k − o_{k−1}) between keyframes k − 1, k     (3)
#include "rodyn/wbc/whole_body_controller.hpp"

#include <algorithm>
#include <cmath>

#include "rodyn/contact/contact_jacobian.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/centroidal.hpp"
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/dynamics/nonlinear_effects.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/model/configuration.hpp"

namespace rodyn {

struct WholeBodyController::Stance {
  ContactSet contacts;
  ContactData cdata;
  WholeBodyQp qp;
  Stance(const Model& model, const std::vector<std::string>& feet, ContactType type,
         const WholeBodyQpSettings& settings)
      : contacts(model, feet, type), cdata(model, contacts), qp(model, contacts, settings) {}
};

namespace {

// (1): σ, σ', σ'' at s ∈ [0, 1] (clamped outside)
void min_jerk(double s, double& x, double& dx, double& ddx) {
  if (s <= 0.0 || s >= 1.0) {
    x = s <= 0.0 ? 0.0 : 1.0;
    dx = ddx = 0.0;
    return;
  }
  x = s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
  dx = 30.0 * s * s * (1.0 - s) * (1.0 - s);
  ddx = 60.0 * s * (1.0 - s) * (1.0 - 2.0 * s);
}

// (2): β, β', β''
void bump(double s, double& x, double& dx, double& ddx) {
  if (s <= 0.0 || s >= 1.0) {
    x = dx = ddx = 0.0;
    return;
  }
  const double a = s * (1.0 - s), da = 1.0 - 2.0 * s, dda = -2.0;
  x = 64.0 * a * a * a;
  dx = 192.0 * a * a * da;
  ddx = 192.0 * (2.0 * a * da * da + a * a * dda);
}

}  // namespace

WholeBodyController::WholeBodyController(SharedModel model,
                                         const WholeBodyControllerSettings& settings)
    : shared_(std::move(model)),
      model_(checked_model(shared_, "WholeBodyController")),
      settings_(settings),
      data_(model_) {
  if (!model_.floating_base)
    throw ModelError("whole-body controller: the model has no floating base");
  if (settings_.feet.empty() || settings_.feet.size() > 16)
    throw DomainError("whole-body controller: give 1 to 16 feet");
  for (const std::string& f : settings_.feet) foot_frames_.push_back(model_.frame_id(f));
  if (settings_.posture.size() != 0) check_configuration(model_, settings_.posture, "posture");
  for (const SwingPhase& s : settings_.swings) {
    if (std::find(settings_.feet.begin(), settings_.feet.end(), s.foot) == settings_.feet.end())
      throw NameError("whole-body controller: swing of '" + s.foot + "', which is not a foot");
    if (!(s.end > s.start) || !std::isfinite(s.start) || !std::isfinite(s.end))
      throw DomainError("whole-body controller: swing of '" + s.foot +
                        "' must end after it starts");
    if (!std::isfinite(s.height) || !s.step.allFinite())
      throw DomainError("whole-body controller: swing of '" + s.foot + "': height/step not finite");
  }
  double last = 0.0;
  for (const ComKeyframe& k : settings_.com) {
    if (!(k.t > last) || !k.offset.allFinite())
      throw DomainError("whole-body controller: CoM keyframes must have increasing times > 0");
    last = k.t;
  }
  const int na = model_.nv - 6;
  com_ = MotionTask("com", 3, model_.nv);
  base_ = MotionTask("base_orientation", 3, model_.nv);
  posture_ = MotionTask("posture", na, model_.nv);
  for (const std::string& f : settings_.feet) swing_tasks_.emplace_back("swing_" + f, 3, model_.nv);
  com_gains_ = MotionTaskGains::uniform(3, settings_.com_frequency);
  base_gains_ = MotionTaskGains::uniform(3, settings_.base_frequency);
  swing_gains_ = MotionTaskGains::uniform(3, settings_.swing_frequency);
  posture_gains_ = MotionTaskGains::uniform(na, settings_.posture_frequency);
  foot0_.assign(settings_.feet.size(), Vector3::Zero());
  swung_.assign(settings_.swings.size(), false);
  tau_ = Eigen::VectorXd::Zero(model_.nv);
  stance((1u << settings_.feet.size()) - 1);  // the full stance, built up front
  levels_.resize(2);
  levels_[0].reserve(swing_tasks_.size() + 2);
  levels_[1].reserve(1);
}

WholeBodyController::~WholeBodyController() = default;

WholeBodyController::Stance& WholeBodyController::stance(unsigned mask) {
  auto it = stances_.find(mask);
  if (it != stances_.end()) return *it->second;
  std::vector<std::string> feet;
  for (std::size_t k = 0; k < settings_.feet.size(); ++k)
    if (mask & (1u << k)) feet.push_back(settings_.feet[k]);
  auto s = std::make_unique<Stance>(model_, feet, settings_.contact_type, settings_.qp);
  Stance& ref = *s;
  stances_.emplace(mask, std::move(s));
  return ref;
}

// (3)
void WholeBodyController::com_reference(double t, Vector3& p, Vector3& v, Vector3& a) const {
  p = v = a = Vector3::Zero();
  double t0 = 0.0;
  Vector3 o0 = Vector3::Zero();
  for (const ComKeyframe& k : settings_.com) {
    if (t < k.t) {
      double x, dx, ddx;
      const double T = k.t - t0;
      min_jerk((t - t0) / T, x, dx, ddx);
      p = o0 + x * (k.offset - o0);
      v = dx / T * (k.offset - o0);
      a = ddx / (T * T) * (k.offset - o0);
      return;
    }
    t0 = k.t;
    o0 = k.offset;
  }
  p = o0;
}

const Eigen::VectorXd& WholeBodyController::compute(const RobotState& x) {
  const Eigen::VectorXd& q = x.q;
  const Eigen::VectorXd& u = x.u;
  check_configuration(model_, q, "whole-body controller: q");
  if (!started_) {
    forward_kinematics(model_, data_, q);
    com0_ = center_of_mass(model_, data_, q);
    C_base0_ = data_.T_IB[1].C;
    for (std::size_t k = 0; k < foot_frames_.size(); ++k)
      foot0_[k] = frame_placement(model_, data_, foot_frames_[k]).r;
    q0_ = settings_.posture.size() ? settings_.posture : q;
    started_ = true;
  }
  // the stance set now: every foot but those in a swing phase
  unsigned mask = (1u << settings_.feet.size()) - 1;
  for (std::size_t i = 0; i < settings_.swings.size(); ++i) {
    const SwingPhase& s = settings_.swings[i];
    const std::size_t k = std::find(settings_.feet.begin(), settings_.feet.end(), s.foot) -
                          settings_.feet.begin();
    if (x.t >= s.start && x.t < s.end) mask &= ~(1u << k);
    if (x.t >= s.end && !swung_[i]) {  // landed: it stands at its new place
      foot0_[k] += s.step;
      swung_[i] = true;
    }
  }
  Stance& st = stance(mask);
  compute_contact_kinematics(model_, data_, st.contacts, st.cdata, q, u);
  levels_.resize(2);  // the inner lists keep their capacity (reserved): no allocation
  levels_[0].clear();
  levels_[1].clear();
  // level 1: base orientation, swing feet (frame tasks need the kinematics just computed)
  orientation_task(model_, data_, model_.frame_id(model_.body_name[1]), C_base0_, Vector3::Zero(),
                   Vector3::Zero(), base_gains_, base_);
  swing_error_ = 0.0;
  for (std::size_t i = 0; i < settings_.swings.size(); ++i) {
    const SwingPhase& s = settings_.swings[i];
    if (!(x.t >= s.start && x.t < s.end)) continue;
    const std::size_t k = std::find(settings_.feet.begin(), settings_.feet.end(), s.foot) -
                          settings_.feet.begin();
    const double T = s.end - s.start, sn = (x.t - s.start) / T;
    double m, dm, ddm, b, db, ddb;
    min_jerk(sn, m, dm, ddm);
    bump(sn, b, db, ddb);
    Transform T_des;
    T_des.r = foot0_[k] + m * s.step + s.height * b * Vector3::UnitZ();
    Vector6 v_ref = Vector6::Zero(), a_ref = Vector6::Zero();
    v_ref.head<3>() = (dm * s.step + s.height * db * Vector3::UnitZ()) / T;
    a_ref.head<3>() = (ddm * s.step + s.height * ddb * Vector3::UnitZ()) / (T * T);
    frame_task(model_, data_, foot_frames_[k], T_des, v_ref, a_ref, swing_gains_, swing_tasks_[k]);
    swing_error_ = std::max(swing_error_,
                            (frame_placement(model_, data_, foot_frames_[k]).r - T_des.r).norm());
    levels_[0].push_back(&swing_tasks_[k]);
  }
  // the CoM (runs the centroidal functions) and the posture
  Vector3 c_ref, v_ref, a_ref;
  com_reference(x.t, c_ref, v_ref, a_ref);
  com_task(model_, data_, q, u, com0_ + c_ref, v_ref, a_ref, com_gains_, com_);
  com_error_ = (data_.com - (com0_ + c_ref)).norm();
  levels_[0].push_back(&com_);
  levels_[0].push_back(&base_);
  posture_task(model_, q, u, q0_, posture_gains_, posture_);
  levels_[1].push_back(&posture_);
  crba(model_, data_, q);
  nonlinear_effects(model_, data_, q, u);
  const HqpResult& r = st.qp.solve(data_, st.cdata, levels_);
  last_ = &st.qp;
  status_ = static_cast<double>(r.status);
  time_ = st.qp.solve_time();
  stance_count_ = st.contacts.size();
  if (r.status == QpStatus::Optimal) {
    failed_ = 0.0;
    tau_.tail(model_.nv - 6) = st.qp.tau();
    cone_ = st.qp.cone_usage();
    residual_ = r.equality_residual.size() ? r.equality_residual[0] : 0.0;
  } else {
    failed_ = 1.0;  // keep the last torques
  }
  return tau_;
}

void WholeBodyController::diagnostic_specs(std::vector<DiagnosticSpec>& out) const {
  out.push_back({"qp_status", DiagnosticKind::Value, ""});
  out.push_back({"qp_time", DiagnosticKind::Value, "s"});
  out.push_back({"qp_failed", DiagnosticKind::Flag, ""});
  out.push_back({"com_error", DiagnosticKind::TrackingError, "m"});
  out.push_back({"swing_error", DiagnosticKind::TrackingError, "m"});
  out.push_back({"cone_usage", DiagnosticKind::Value, ""});
  out.push_back({"stance", DiagnosticKind::Value, ""});
  out.push_back({"task_residual", DiagnosticKind::Value, ""});
}

void WholeBodyController::diagnostic_values(Eigen::Ref<Eigen::VectorXd> out) const {
  if (out.size() != 8)
    throw SizeError("whole-body controller: 8 diagnostics, got room for " +
                    std::to_string(out.size()));
  out << status_, time_, failed_, com_error_, swing_error_, cone_, stance_count_, residual_;
}

}  // namespace rodyn
