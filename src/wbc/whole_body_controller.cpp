// The whole-body controller (include/rodyn/wbc/whole_body_controller.hpp).
//   minimum jerk  σ(s) = 10 s³ − 15 s⁴ + 6 s⁵,  s = (t − t₀)/(t₁ − t₀)                     (1)
//   swing foot    p(t) = p₀ + σ(s) d + h β(s) e_z,  β(s) = 64 s³ (1 − s)³ (β(½) = 1)         (2)
//   CoM           c(t) = c₀ + o_{k−1} + σ(s) (o_k − o_{k−1}) between keyframes k − 1, k     (3)
//                 + D(t) (the gait's displacement) + σ((t − t_f)/T_s) (c_feet − c(t_f))_xy      (4)
//   gait swing    (2) from the lift-off position p₀ with d = p_td − p₀, the Raibert foothold
//                 p_td refreshed until s = ¾ (then held, so the foot lands where it aims)     (5)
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

constexpr double kSettle = 1.0;    // T_s: the return over the feet after the gait (s)
constexpr double kRefresh = 0.75;  // the footholds are refreshed until this share of a swing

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
  gait_ = PeriodicGait(settings_.gait, static_cast<int>(settings_.feet.size()));
  gait_lift_off_.assign(settings_.feet.size(), -1.0);
  landed_ = gait_lift_off_;
  lift_off_.assign(settings_.feet.size(), Vector3::Zero());
  target_ = nominal_ = lift_off_;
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
void WholeBodyController::keyframe_reference(double t, Vector3& p, Vector3& v, Vector3& a) const {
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

// (3), (4)
void WholeBodyController::com_reference(double t, Vector3& p, Vector3& v, Vector3& a) const {
  keyframe_reference(t, p, v, a);
  Vector3 D, vg, ag;
  gait_.command(t, D, vg, ag);
  p += D;
  v += vg;
  a += ag;
  if (settling_ && t > gait_.finish()) {
    double x, dx, ddx;
    min_jerk((t - gait_.finish()) / kSettle, x, dx, ddx);
    Vector3 d = settle_to_ - settle_from_;
    d.z() = 0.0;
    p += x * d;
    v += dx / kSettle * d;
    a += ddx / (kSettle * kSettle) * d;
  }
}

// (5): the swing task of foot k in the gait swing that began at lift_off (after the kinematics
// of this step and com_now_, vcom_now_).
void WholeBodyController::gait_swing_task(std::size_t k, double t, double lift_off) {
  const double T = gait_.swing_duration(), sn = (t - lift_off) / T;
  const Vector3 p = frame_placement(model_, data_, foot_frames_[k]).r;
  if (gait_lift_off_[k] != lift_off) {  // a new swing: it lifts off from where the foot stands
    gait_lift_off_[k] = lift_off;
    lift_off_[k] = p;
  }
  if (sn < kRefresh) {
    const double g = model_.gravity.norm();
    target_[k] = gait_.foothold(t, lift_off + T, com_now_, vcom_now_, nominal_[k], foot0_[k].z(),
                                g > 0.0 ? g : 9.81);
  }
  double m, dm, ddm, b, db, ddb;
  min_jerk(sn, m, dm, ddm);
  bump(sn, b, db, ddb);
  const Vector3 d = target_[k] - lift_off_[k];
  const double h = gait_.settings().height;
  Transform T_des;
  T_des.r = lift_off_[k] + m * d + h * b * Vector3::UnitZ();
  Vector6 v_ref = Vector6::Zero(), a_ref = Vector6::Zero();
  v_ref.head<3>() = (dm * d + h * db * Vector3::UnitZ()) / T;
  a_ref.head<3>() = (ddm * d + h * ddb * Vector3::UnitZ()) / (T * T);
  frame_task(model_, data_, foot_frames_[k], T_des, v_ref, a_ref, swing_gains_, swing_tasks_[k]);
  swing_tasks_[k].weight.setConstant(gait_.settings().swing_weight);
  swing_error_ = std::max(swing_error_, (p - T_des.r).norm());
  levels_[0].push_back(&swing_tasks_[k]);
}

const Eigen::VectorXd& WholeBodyController::compute(const RobotState& x) {
  const Eigen::VectorXd& q = x.q;
  const Eigen::VectorXd& u = x.u;
  check_configuration(model_, q, "whole-body controller: q");
  if (!started_) {
    forward_kinematics(model_, data_, q);
    com0_ = center_of_mass(model_, data_, q);
    C_base0_ = data_.T_IB[1].C;
    for (std::size_t k = 0; k < foot_frames_.size(); ++k) {
      foot0_[k] = frame_placement(model_, data_, foot_frames_[k]).r;
      nominal_[k] = foot0_[k] - com0_;
      nominal_[k].z() = 0.0;
    }
    q0_ = settings_.posture.size() ? settings_.posture : q;
    started_ = true;
  }
  // the stance set now: every foot but those in a swing phase or a gait swing
  const std::size_t nf = settings_.feet.size();
  unsigned mask = (1u << nf) - 1;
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
  double lift_off[16];
  if (gait_.on()) {  // the CoM and its velocity for the footholds; the feet for touchdown
    com_now_ = center_of_mass(model_, data_, q, u);
    vcom_now_ = data_.vcom;
  }
  for (std::size_t k = 0; k < nf; ++k) {
    double& lo = lift_off[k];
    if (!gait_.swinging(static_cast<int>(k), x.t, lo) || landed_[k] == lo) {
      lo = -1.0;
      continue;
    }
    const double z = frame_placement(model_, data_, foot_frames_[k]).r.z();
    if (x.t - lo > 0.5 * gait_.swing_duration() &&
        z <= foot0_[k].z() + gait_.settings().touchdown_height) {
      landed_[k] = lo;  // touched down early: it stands
      lo = -1.0;
      continue;
    }
    mask &= ~(1u << k);
  }
  Stance& st = stance(mask);
  compute_contact_kinematics(model_, data_, st.contacts, st.cdata, q, u);
  if (gait_.on() && !settling_ && x.t > gait_.finish()) {  // (4): return over the feet
    Vector3 p, v, a;
    keyframe_reference(x.t, p, v, a);
    Vector3 D, vg, ag;
    gait_.command(x.t, D, vg, ag);
    settle_from_ = com0_ + p + D;
    settle_to_ = Vector3::Zero();
    for (std::size_t k = 0; k < nf; ++k)
      settle_to_ += frame_placement(model_, data_, foot_frames_[k]).r - nominal_[k];
    settle_to_ /= static_cast<double>(nf);
    settling_ = true;
  }
  levels_.resize(2);  // the inner lists keep their capacity (reserved): no allocation
  levels_[0].clear();
  levels_[1].clear();
  // level 1: base orientation, swing feet (frame tasks need the kinematics just computed),
  // the CoM (runs the centroidal functions)
  orientation_task(model_, data_, model_.frame_id(model_.body_name[1]), C_base0_, Vector3::Zero(),
                   Vector3::Zero(), base_gains_, base_);
  levels_[0].push_back(&base_);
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
    Vector6 v_sw = Vector6::Zero(), a_sw = Vector6::Zero();
    v_sw.head<3>() = (dm * s.step + s.height * db * Vector3::UnitZ()) / T;
    a_sw.head<3>() = (ddm * s.step + s.height * ddb * Vector3::UnitZ()) / (T * T);
    frame_task(model_, data_, foot_frames_[k], T_des, v_sw, a_sw, swing_gains_, swing_tasks_[k]);
    swing_tasks_[k].weight.setOnes();
    swing_error_ = std::max(swing_error_,
                            (frame_placement(model_, data_, foot_frames_[k]).r - T_des.r).norm());
    levels_[0].push_back(&swing_tasks_[k]);
  }
  for (std::size_t k = 0; k < nf; ++k)
    if (lift_off[k] >= 0.0) gait_swing_task(k, x.t, lift_off[k]);
  Vector3 c_ref, v_ref, a_ref;
  com_reference(x.t, c_ref, v_ref, a_ref);
  com_task(model_, data_, q, u, com0_ + c_ref, v_ref, a_ref, com_gains_, com_);
  com_error_ = (data_.com - (com0_ + c_ref)).norm();
  const Vector3 v_C = com_.J * u;
  velocity_error_ = (v_C - v_ref).head<2>().norm();
  levels_[0].push_back(&com_);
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
  out.push_back({"velocity_error", DiagnosticKind::TrackingError, "m/s"});
}

void WholeBodyController::diagnostic_values(Eigen::Ref<Eigen::VectorXd> out) const {
  if (out.size() != 9)
    throw SizeError("whole-body controller: 9 diagnostics, got room for " +
                    std::to_string(out.size()));
  out << status_, time_, failed_, com_error_, swing_error_, cone_, stance_count_, residual_,
      velocity_error_;
}

}  // namespace rodyn
