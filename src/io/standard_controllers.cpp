// The controller types a scenario can name. Controllers of the control module
// (include/rodyn/control/*.hpp) are registered here, next to the built-in ones, so that a
// static link keeps them (no self-registering static objects). Parameter format: docs/sim.md,
// "Scenarios and demo".

#include "io/internal/standard_controllers.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "rodyn/control/computed_torque.hpp"
#include "rodyn/control/joint_impedance.hpp"
#include "rodyn/control/operational_space.hpp"
#include "rodyn/control/qp_inverse_dynamics.hpp"
#include "rodyn/core/check.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/nonlinear_effects.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/math/quaternion.hpp"
#include "rodyn/model/configuration.hpp"
#include "rodyn/model/data.hpp"
#include "rodyn/io/controller_registry.hpp"
#include "rodyn/wbc/whole_body_controller.hpp"

namespace rodyn {
namespace internal {

namespace {

// τ = 0 (free motion; passive runs).
class ZeroTorque final : public Controller {
 public:
  explicit ZeroTorque(const Model& model) : tau_(Eigen::VectorXd::Zero(model.nv)) {}
  const Eigen::VectorXd& compute(const RobotState&) override { return tau_; }
  std::string name() const override { return "none"; }

 private:
  Eigen::VectorXd tau_;
};

// τ = g(q): holds a fixed-base robot still wherever it is; free-flyer rows zero.
class GravityCompensation final : public Controller {
 public:
  explicit GravityCompensation(SharedModel model)
      : shared_model_(std::move(model)),
        model_(checked_model(shared_model_, "gravity_compensation")),
        data_(model_),
        tau_(Eigen::VectorXd::Zero(model_.nv)) {}
  const Eigen::VectorXd& compute(const RobotState& x) override {
    tau_ = generalized_gravity(model_, data_, x.q);
    if (model_.floating_base) tau_.segment<6>(model_.idx_v[1]).setZero();
    return tau_;
  }
  std::string name() const override { return "gravity_compensation"; }

 private:
  SharedModel shared_model_;  // the run's model, shared
  const Model& model_;
  Data data_;
  Eigen::VectorXd tau_;
};

// ---- parameter helpers -------------------------------------------------------------------------

// n values of `key` (a scalar is broadcast), or `fallback` on every entry when absent.
Eigen::VectorXd joint_vector(const ConfigNode& c, const std::string& key, int n, double fallback) {
  if (!c.has(key)) return Eigen::VectorXd::Constant(n, fallback);
  const Eigen::VectorXd v = c.at(key).as_vector(n, "nv");
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!(v[i] >= 0.0)) c.at(key).fail("gains must be >= 0");
  return v;
}

Vector6 vector6(const ConfigNode& c, const std::string& key, const Vector6& fallback) {
  if (!c.has(key)) return fallback;
  return c.at(key).as_vector(6, "[linear; angular]");
}

double nonneg(const ConfigNode& c, const std::string& key, double fallback, bool positive = false) {
  if (!c.has(key)) return fallback;
  const double x = c.at(key).as_double();
  if (positive ? !(x > 0.0) : !(x >= 0.0))
    c.at(key).fail(std::string("expected a value ") + (positive ? "> 0" : ">= 0"));
  return x;
}

// Calls f() and reports a rodyn::Error as a ParseError at node n (the field that caused it).
template <class F>
auto at_field(const ConfigNode& n, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const ParseError&) {
    throw;
  } catch (const Error& e) {
    n.fail(e.what());
  }
}

int frame_of(const Model& model, const ConfigNode& c) {
  const ConfigNode& f = c.at("frame");
  const std::string name = f.as_string();
  if (!model.has_frame(name)) {
    std::string list;
    for (const auto& fr : model.frames) list += (list.empty() ? "" : ", ") + fr.name;
    f.fail("unknown frame '" + name + "' (frames: " + list + ")");
  }
  return model.frame_id(name);
}

// ---- joint references --------------------------------------------------------------------------

Eigen::VectorXd config_vector(const Model& model, const ConfigNode& n) {
  return n.as_vector(model.nq, "nq");
}

// reference: {q: [...]} | {trajectory: {type: quintic|cubic, start, goal, duration}}
//            | {trajectory: {type: via_points, points: [[...], ...], times: [...], continuity}}
//            | {trajectory: {type: trapezoidal, start, goal, max_velocity, max_acceleration}}
void joint_reference(const Model& model, const ConfigNode& r, JointReference& ref) {
  if (r.is_null()) return;
  r.check_keys({"q", "u", "trajectory"});
  if (r.has("q")) {
    const Eigen::VectorXd q = config_vector(model, r.at("q"));
    Eigen::VectorXd u;
    if (r.has("u")) u = r.at("u").as_vector(model.nv, "nv");
    at_field(r.at("q"), [&] {
      ref.set_point(q, u);
      return 0;
    });
  }
  if (!r.has("trajectory")) return;
  const ConfigNode& t = r.at("trajectory");
  const std::string type = t.at("type").as_string();
  std::shared_ptr<const JointTrajectory> traj;
  if (type == "quintic" || type == "cubic" || type == "trapezoidal") {
    const Eigen::VectorXd q0 = t.has("start") ? config_vector(model, t.at("start"))
                                              : neutral(model);
    const Eigen::VectorXd q1 = config_vector(model, t.at("goal"));
    if (type == "trapezoidal") {
      t.check_keys({"type", "start", "goal", "max_velocity", "max_acceleration"});
      const Eigen::VectorXd vmax = t.at("max_velocity").as_vector(model.nv, "nv");
      const Eigen::VectorXd amax = t.at("max_acceleration").as_vector(model.nv, "nv");
      traj = at_field(t, [&] {
        return std::make_shared<const JointTrajectory>(JointTrajectory::trapezoidal(q0, q1, vmax,
                                                                                    amax));
      });
    } else {
      t.check_keys({"type", "start", "goal", "duration"});
      const double T = t.at("duration").as_double();
      traj = at_field(t.at("duration"), [&] {
        return std::make_shared<const JointTrajectory>(type == "quintic"
                                                           ? JointTrajectory::quintic(q0, q1, T)
                                                           : JointTrajectory::cubic(q0, q1, T));
      });
    }
  } else if (type == "via_points") {
    t.check_keys({"type", "points", "times", "continuity"});
    const ConfigNode& p = t.at("points");
    std::vector<Eigen::VectorXd> pts;
    for (std::size_t i = 0; i < p.size(); ++i) pts.push_back(config_vector(model, p.at(i)));
    const Eigen::VectorXd tv =
        t.at("times").as_vector(static_cast<Eigen::Index>(pts.size()), "points");
    const std::vector<double> times(tv.data(), tv.data() + tv.size());
    const std::string cont = t.get("continuity", "velocity");
    ViaContinuity vc = ViaContinuity::Velocity;
    if (cont == "acceleration") vc = ViaContinuity::Acceleration;
    else if (cont == "quintic") vc = ViaContinuity::QuinticAcceleration;
    else if (cont != "velocity")
      t.at("continuity")
          .fail("unknown continuity '" + cont + "' (velocity, acceleration, quintic)");
    traj = at_field(t, [&] {
      return std::make_shared<const JointTrajectory>(JointTrajectory::via_points(pts, times, vc));
    });
  } else {
    t.at("type").fail("unknown joint trajectory '" + type +
                      "' (known: quintic, cubic, via_points, trapezoidal)");
  }
  at_field(t, [&] {
    ref.set_trajectory(traj);
    return 0;
  });
}

// ---- task references ---------------------------------------------------------------------------

Matrix3 rotation_of(const ConfigNode& n) {
  if (n.has("quaternion")) {
    const Eigen::VectorXd w = n.at("quaternion").as_vector(4, "[w, x, y, z]");
    if (!(w.norm() > 1e-9)) n.at("quaternion").fail("zero quaternion");
    return Quaternion(Vector4(w / w.norm())).rotation_matrix();
  }
  if (n.has("rotation")) {
    const Eigen::VectorXd v = n.at("rotation").as_vector(9, "row-major 3x3");
    Matrix3 C;
    C << v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8];
    if (!((C.transpose() * C - Matrix3::Identity()).norm() < 1e-6 && C.determinant() > 0.0))
      n.at("rotation").fail("not a rotation matrix");
    return C;
  }
  return Matrix3::Identity();
}

// A pose relative to `start`: {position | offset, quaternion | rotation} (default: start's).
Transform pose_of(const ConfigNode& n, const Transform& start) {
  n.check_keys({"position", "offset", "quaternion", "rotation"});
  Transform T = start;
  if (n.has("position")) T.r = n.at("position").as_vector3();
  if (n.has("offset")) T.r += n.at("offset").as_vector3();
  if (n.has("quaternion") || n.has("rotation")) T.C = rotation_of(n);
  return T;
}

const std::vector<std::string> kTaskReferenceKeys = {"start_q", "pose", "path"};
const std::vector<std::string> kHybridReferenceKeys = {
    "start_q", "pose", "path", "force", "sigma_p", "sigma_r", "contact_rotation"};

// reference: {start_q: [...], pose: {...}} | {start_q, path: {type: line, target: {...},
// duration}} | {start_q, path: {type: circle, center?, normal, e0, radius, period, turns, ramp}}
// start_q (default neutral) gives the start pose; pose/target default to it.
void task_reference(const Model& model, int frame, const ConfigNode& r, bool hybrid,
                    TaskReference& ref) {
  Data data(model);
  Eigen::VectorXd q0 = neutral(model);
  if (!r.is_null()) {
    r.check_keys(hybrid ? kHybridReferenceKeys : kTaskReferenceKeys);
    if (r.has("start_q")) q0 = config_vector(model, r.at("start_q"));
  }
  forward_kinematics(model, data, q0);
  const Transform start = frame_placement(model, data, frame);
  ref.set_point(start);
  if (r.is_null()) return;
  if (r.has("pose")) ref.set_point(pose_of(r.at("pose"), start));
  if (!r.has("path")) return;
  const ConfigNode& p = r.at("path");
  const std::string type = p.at("type").as_string();
  std::shared_ptr<const TaskTrajectory> path;
  if (type == "line") {
    p.check_keys({"type", "target", "duration"});
    const Transform target = pose_of(p.at("target"), start);
    const double T = p.at("duration").as_double();
    path = at_field(p, [&] { return std::make_shared<const LinePath>(start, target, T); });
  } else if (type == "circle") {
    p.check_keys({"type", "center", "normal", "e0", "radius", "period", "turns", "ramp"});
    const Vector3 n = p.has("normal") ? p.at("normal").as_vector3() : Vector3(0, 0, 1);
    Vector3 e0 = p.has("e0") ? p.at("e0").as_vector3() : Vector3(1, 0, 0);
    const double rho = p.at("radius").as_double();
    const double period = p.at("period").as_double();
    const double turns = p.get("turns", 1.0);
    const double ramp = p.get("ramp", 0.0);
    if (!(n.norm() > 1e-12)) p.at("normal").fail("the normal must be non-zero");
    const Vector3 nn = n.normalized();
    Vector3 e0p = e0 - nn.dot(e0) * nn;
    if (!(e0p.norm() > 1e-9)) p.fail("e0 is parallel to the normal");
    e0p.normalize();
    // default center: the circle starts (angle 0) at the start position
    const Vector3 c = p.has("center") ? p.at("center").as_vector3() : Vector3(start.r - rho * e0p);
    path = at_field(p, [&] {
      return std::make_shared<const CirclePath>(c, n, e0, rho, period, start.C, turns, ramp);
    });
  } else {
    p.at("type").fail("unknown path '" + type + "' (known: line, circle)");
  }
  at_field(p, [&] {
    ref.set_trajectory(path);
    return 0;
  });
}

// ---- gains -------------------------------------------------------------------------------------

// kp/kd (6-vectors or scalars), or omega/zeta (K_p = ω², K_d = 2ζω); default ω = 10, ζ = 1.
TaskGains task_gains(const ConfigNode& c) {
  TaskGains g = at_field(c, [&] {
    return TaskGains::from_frequency(nonneg(c, "omega", 10.0, true), nonneg(c, "zeta", 1.0));
  });
  g.K_p = vector6(c, "kp", g.K_p);
  g.K_d = vector6(c, "kd", g.K_d);
  return g;
}

// posture: false | true | {enabled, q0, kp, kd}
PostureTask posture_task(const Model& model, const ConfigNode& c) {
  PostureTask p;
  if (!c.has("posture")) return p;
  const ConfigNode& n = c.at("posture");
  if (n.is_scalar()) {
    p.enabled = n.as_bool();
    return p;
  }
  n.check_keys({"enabled", "q0", "kp", "kd"});
  p.enabled = n.get("enabled", true);
  if (n.has("q0")) p.q0 = config_vector(model, n.at("q0"));
  if (n.has("kp")) p.K_p = joint_vector(n, "kp", model.nv, 25.0);
  if (n.has("kd")) p.K_d = joint_vector(n, "kd", model.nv, 10.0);
  return p;
}

OperationalSpaceSettings osc_settings(const ConfigNode& c) {
  OperationalSpaceSettings s;
  s.damping = nonneg(c, "damping", s.damping);
  return s;
}

const std::vector<std::string> kTaskKeys = {"type", "frame",   "kp",      "kd",         "omega",
                                            "zeta", "posture", "damping", "settle_time"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

QpInverseDynamicsSettings qp_settings(const Model& model, const ConfigNode& c) {
  QpInverseDynamicsSettings s;
  s.task_weight = vector6(c, "task_weight", s.task_weight);
  s.posture_weight = nonneg(c, "posture_weight", s.posture_weight, true);
  s.torque_regularization = nonneg(c, "torque_regularization", s.torque_regularization, true);
  if (c.has("tau_max") && c.has("tau_max_scale"))
    c.at("tau_max_scale").fail("give either tau_max or tau_max_scale");
  if (c.has("tau_max")) s.tau_max = joint_vector(c, "tau_max", model.nv, 0.0);
  if (c.has("tau_max_scale"))
    s.tau_max = nonneg(c, "tau_max_scale", 1.0, true) * model.effort_limit;
  if (c.has("max_iterations")) {
    s.qp.max_iterations = c.at("max_iterations").as_int();
    s.hqp.qp.max_iterations = s.qp.max_iterations;
  }
  return s;
}

const std::vector<std::string> kQpKeys = {"task_weight", "posture_weight", "torque_regularization",
                                          "tau_max",     "tau_max_scale",  "max_iterations"};

// The two QP inverse-dynamics controllers: same keys, same construction, same reference.
template <class QpController>
void register_qp_controller(const char* name, const char* description) {
  register_controller_type(
      name,
      [](const SharedModel& shared, const ConfigNode& c, const ConfigNode& r) {
        const Model& model = *shared;
        c.check_keys(with(kTaskKeys, kQpKeys));
        const int frame = frame_of(model, c);
        const TaskGains g = task_gains(c);
        const PostureTask p = posture_task(model, c);
        const QpInverseDynamicsSettings s = qp_settings(model, c);
        auto ctrl = at_field(c, [&] {
          return std::make_unique<QpController>(shared, model.frames[frame].name, g, p, s);
        });
        task_reference(model, frame, r, false, ctrl->reference());
        return std::unique_ptr<Controller>(std::move(ctrl));
      },
      description);
}

// The whole_body_qp controller from its YAML map (see docs/wbc.md).
std::unique_ptr<WholeBodyController> whole_body_controller(const SharedModel& shared,
                                                           const ConfigNode& c) {
  const Model& model = *shared;
  c.check_keys({"type", "feet", "contact", "mu", "cone_facets", "min_normal_force", "sole",
                "tau_max", "distribution", "gains", "com", "swings", "gait", "settle_time"});
  WholeBodyControllerSettings s;
  const ConfigNode& feet = c.at("feet");
  if (!feet.is_sequence() || feet.size() == 0) feet.fail("expected a list of foot frames");
  for (std::size_t i = 0; i < feet.size(); ++i) {
    s.feet.push_back(feet.at(i).as_string());
    at_field(feet.at(i), [&] { return model.frame_id(s.feet.back()); });
  }
  const std::string contact = c.get("contact", "point");
  if (contact == "surface") s.contact_type = ContactType::Surface;
  else if (contact != "point")
    c.at("contact").fail("expected point or surface, got '" + contact + "'");
  s.qp.mu = nonneg(c, "mu", s.qp.mu, true);
  if (c.has("cone_facets")) s.qp.cone_facets = c.at("cone_facets").as_int();
  s.qp.min_normal_force = nonneg(c, "min_normal_force", s.qp.min_normal_force);
  if (c.has("sole")) {
    const ConfigNode& so = c.at("sole");
    so.check_keys({"half_length", "half_width", "torsion_mu"});
    s.qp.sole_half_length = nonneg(so, "half_length", s.qp.sole_half_length, true);
    s.qp.sole_half_width = nonneg(so, "half_width", s.qp.sole_half_width, true);
    s.qp.torsion_mu = nonneg(so, "torsion_mu", s.qp.torsion_mu);
  }
  if (c.has("tau_max")) s.qp.tau_max = c.at("tau_max").as_vector(model.nv - 6, "actuated joints");
  const std::string dist = c.get("distribution", "least_force");
  if (dist == "least_torque") s.qp.distribution = WbcDistribution::LeastTorque;
  else if (dist != "least_force")
    c.at("distribution").fail("expected least_force or least_torque, got '" + dist + "'");
  if (c.has("gains")) {
    const ConfigNode& g = c.at("gains");
    g.check_keys({"com", "base", "swing", "posture"});
    s.com_frequency = nonneg(g, "com", s.com_frequency, true);
    s.base_frequency = nonneg(g, "base", s.base_frequency, true);
    s.swing_frequency = nonneg(g, "swing", s.swing_frequency, true);
    s.posture_frequency = nonneg(g, "posture", s.posture_frequency, true);
  }
  const ConfigNode com = c["com"];
  for (std::size_t i = 0; i < com.size(); ++i) {
    const ConfigNode& k = com.at(i);
    k.check_keys({"t", "offset"});
    s.com.push_back({k.at("t").as_double(), k.at("offset").as_vector3()});
  }
  const ConfigNode swings = c["swings"];
  for (std::size_t i = 0; i < swings.size(); ++i) {
    const ConfigNode& w = swings.at(i);
    w.check_keys({"foot", "start", "end", "height", "step"});
    SwingPhase p;
    p.foot = w.at("foot").as_string();
    p.start = w.at("start").as_double();
    p.end = w.at("end").as_double();
    p.height = w.get("height", p.height);
    if (w.has("step")) p.step = w.at("step").as_vector3();
    s.swings.push_back(p);
  }
  if (c.has("gait")) {
    const ConfigNode& g = c.at("gait");
    g.check_keys({"start", "end", "period", "duty", "phase", "height", "velocity", "ramp",
                  "raibert_gain", "max_correction", "touchdown_height", "swing_weight"});
    GaitSettings& gs = s.gait;
    gs.start = nonneg(g, "start", gs.start);
    gs.end = g.at("end").as_double();
    gs.period = nonneg(g, "period", gs.period, true);
    gs.duty = g.get("duty", gs.duty);
    const Eigen::VectorXd phase =
        g.at("phase").as_vector(static_cast<Eigen::Index>(s.feet.size()), "feet");
    gs.phase.assign(phase.data(), phase.data() + phase.size());
    gs.height = nonneg(g, "height", gs.height);
    if (g.has("velocity")) gs.velocity.head<2>() = g.at("velocity").as_vector(2, "x, y");
    gs.ramp = nonneg(g, "ramp", gs.ramp);
    gs.raibert_gain = g.get("raibert_gain", gs.raibert_gain);
    gs.max_correction = nonneg(g, "max_correction", gs.max_correction);
    gs.touchdown_height = nonneg(g, "touchdown_height", gs.touchdown_height);
    gs.swing_weight = nonneg(g, "swing_weight", gs.swing_weight);
  }
  return at_field(c, [&] { return std::make_unique<WholeBodyController>(shared, s); });
}

}  // namespace

void register_standard_controllers() {
  register_controller_type(
      "none",
      [](const SharedModel& shared, const ConfigNode& c, const ConfigNode&) {
        const Model& model = *shared;
        c.check_keys({"type"});
        return std::unique_ptr<Controller>(new ZeroTorque(model));
      },
      "zero torque: tau = 0");
  register_controller_type(
      "gravity_compensation",
      [](const SharedModel& shared, const ConfigNode& c, const ConfigNode&) {
        c.check_keys({"type"});
        return std::unique_ptr<Controller>(new GravityCompensation(shared));
      },
      "tau = g(q) (model gravity)");

  // ---- joint space ---------------------------------------------------------------------------
  auto joint_gains = [](const Model& model, const ConfigNode& c, bool integral) {
    JointImpedanceGains g;
    g.K_p = joint_vector(c, "kp", model.nv, 100.0);
    g.K_d = joint_vector(c, "kd", model.nv, 20.0);
    if (integral) {
      g.K_i = joint_vector(c, "ki", model.nv, 10.0);
      g.integral_limit = nonneg(c, "integral_limit", g.integral_limit, true);
    }
    return g;
  };
  for (const bool integral : {false, true}) {
    register_controller_type(
        integral ? "pid" : "pd",
        [joint_gains, integral](const SharedModel& shared, const ConfigNode& c,
                                const ConfigNode& r) {
          const Model& model = *shared;
          c.check_keys(integral ? std::vector<std::string>{"type", "kp", "kd", "ki",
                                                           "integral_limit", "settle_time"}
                                : std::vector<std::string>{"type", "kp", "kd", "settle_time"});
          const JointImpedanceGains g = joint_gains(model, c, integral);
          auto ctrl =
              at_field(c, [&] { return std::make_unique<JointImpedanceController>(shared, g); });
          joint_reference(model, r, ctrl->reference());
          return std::unique_ptr<Controller>(std::move(ctrl));
        },
        integral
            ? "PID: tau = Kp e + Kd de + Ki int e (kp, kd, ki, integral_limit; reference q or trajectory)"
            : "PD: tau = Kp e + Kd de (kp, kd; reference q or trajectory)");
  }
  register_controller_type(
      "pd_gravity",
      [joint_gains](const SharedModel& shared, const ConfigNode& c, const ConfigNode& r) {
        const Model& model = *shared;
        c.check_keys({"type", "kp", "kd", "settle_time"});
        const JointImpedanceGains g = joint_gains(model, c, false);
        auto ctrl = at_field(c, [&] { return std::make_unique<PdGravityController>(shared, g); });
        joint_reference(model, r, ctrl->reference());
        return std::unique_ptr<Controller>(std::move(ctrl));
      },
      "PD + gravity compensation: tau = Kp e + Kd de + g(q) (kp, kd)");
  register_controller_type(
      "computed_torque",
      [](const SharedModel& shared, const ConfigNode& c, const ConfigNode& r) {
        const Model& model = *shared;
        c.check_keys({"type", "kp", "kd", "omega", "zeta", "settle_time"});
        ComputedTorqueGains g = at_field(c, [&] {
          return ComputedTorqueGains::from_frequency(model.nv, nonneg(c, "omega", 10.0, true),
                                                     nonneg(c, "zeta", 1.0));
        });
        if (c.has("kp")) g.K_p = joint_vector(c, "kp", model.nv, 0.0);
        if (c.has("kd")) g.K_d = joint_vector(c, "kd", model.nv, 0.0);
        auto ctrl =
            at_field(c, [&] { return std::make_unique<ComputedTorqueController>(shared, g); });
        joint_reference(model, r, ctrl->reference());
        return std::unique_ptr<Controller>(std::move(ctrl));
      },
      "computed torque: tau = M(ddq* + Kd de + Kp e) + b + g (omega, zeta or kp, kd)");

  // ---- task space ----------------------------------------------------------------------------
  register_controller_type(
      "osc",
      [](const SharedModel& shared, const ConfigNode& c, const ConfigNode& r) {
        const Model& model = *shared;
        c.check_keys(kTaskKeys);
        const int frame = frame_of(model, c);
        const TaskGains g = task_gains(c);
        const PostureTask p = posture_task(model, c);
        auto ctrl = at_field(c, [&] {
          return std::make_unique<OperationalSpaceController>(shared, model.frames[frame].name, g,
                                                              p, osc_settings(c));
        });
        task_reference(model, frame, r, false, ctrl->reference());
        return std::unique_ptr<Controller>(std::move(ctrl));
      },
      "operational space control of `frame` with null-space posture (omega/zeta or kp/kd, posture)");
  register_controller_type(
      "hybrid_force",
      [](const SharedModel& shared, const ConfigNode& c, const ConfigNode& r) {
        const Model& model = *shared;
        c.check_keys(with(kTaskKeys, {"kf", "kfi", "df", "integral_limit"}));
        const int frame = frame_of(model, c);
        HybridGains g;
        g.motion = task_gains(c);
        g.K_f = vector6(c, "kf", g.K_f);
        g.K_fi = vector6(c, "kfi", g.K_fi);
        g.D_f = vector6(c, "df", g.D_f);
        g.integral_limit = nonneg(c, "integral_limit", g.integral_limit, true);
        const PostureTask p = posture_task(model, c);
        // reference: force (6 values, or 3 forces) in contact axes; sigma_p, sigma_r
        // (1 = motion); contact_rotation {quaternion | rotation} (C_IC)
        Vector6 F = Vector6::Zero();
        Vector3 sp(1, 1, 0), sr(1, 1, 1);
        Matrix3 C = Matrix3::Identity();
        if (!r.is_null()) {
          r.check_keys(kHybridReferenceKeys);
          if (r.has("force")) {
            const ConfigNode& f = r.at("force");
            if (f.size() == 3) F.head<3>() = f.as_vector3();
            else F = f.as_vector(6, "[force; moment]");
          }
          if (r.has("sigma_p")) sp = r.at("sigma_p").as_vector3();
          if (r.has("sigma_r")) sr = r.at("sigma_r").as_vector3();
          if (r.has("contact_rotation")) C = rotation_of(r.at("contact_rotation"));
        }
        auto ctrl = at_field(r.is_null() ? c : r, [&] {
          return std::make_unique<HybridForceMotionController>(shared, model.frames[frame].name, C,
                                                               sp, sr, F, g, p, osc_settings(c));
        });
        task_reference(model, frame, r, true, ctrl->reference());
        return std::unique_ptr<Controller>(std::move(ctrl));
      },
      "hybrid force/motion control of `frame` (reference: force, sigma_p, sigma_r, contact_rotation, path)");
  register_qp_controller<QpInverseDynamicsController>(
      "qp_inverse_dynamics",
      "weighted QP inverse dynamics with torque limits (tau_max or tau_max_scale, task_weight, posture_weight)");
  register_qp_controller<HierarchicalInverseDynamicsController>(
      "hierarchical_inverse_dynamics",
      "strict hierarchy: dynamics + torque limits > frame task > posture (tau_max or tau_max_scale)");
  register_controller_type(
      "whole_body_qp",
      [](const SharedModel& shared, const ConfigNode& c, const ConfigNode& r) {
        (void)r;
        return std::unique_ptr<Controller>(whole_body_controller(shared, c));
      },
      "legged whole-body hierarchical QP (feet, contact point|surface, mu, cone_facets, "
      "tau_max, distribution, gains, com keyframes, swings, gait)");
}

}  // namespace internal
}  // namespace rodyn
