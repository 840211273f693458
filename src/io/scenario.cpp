#include "rodyn/io/scenario.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "rodyn/core/error.hpp"
#include "rodyn/math/euler.hpp"
#include "rodyn/model/builder.hpp"
#include "rodyn/model/configuration.hpp"
#include "rodyn/io/controller_registry.hpp"
#include "io/internal/scenario_fields.hpp"

namespace rodyn {

using internal::parse_duration_and_dt;
using internal::parse_log_every;
using internal::parse_outputs;
using internal::positive_or;
using internal::resolve_path;

namespace {

std::string dirname_of(const std::string& path) {
  const std::size_t s = path.find_last_of('/');
  return s == std::string::npos ? std::string(".") : path.substr(0, s == 0 ? 1 : s);
}

std::string stem_of(const std::string& path) {
  std::size_t s = path.find_last_of('/');
  std::string f = s == std::string::npos ? path : path.substr(s + 1);
  const std::size_t d = f.find_last_of('.');
  return d == std::string::npos || d == 0 ? f : f.substr(0, d);
}


// Initial q or u: a list of nq/nv numbers, or a map {coordinate name: value} over the defaults.
Eigen::VectorXd state_vector(const ConfigNode& n, const Eigen::VectorXd& fallback,
                             const std::vector<std::string>& names, const char* what) {
  if (n.is_null()) return fallback;
  if (n.is_map()) {
    Eigen::VectorXd x = fallback;
    for (const std::string& key : n.keys()) {
      int idx = -1;
      for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == key) idx = static_cast<int>(i);
      if (idx < 0) {
        std::string list;
        for (const std::string& s : names) list += (list.empty() ? "" : ", ") + s;
        n.at(key).fail("unknown coordinate '" + key + "' (known: " + list + ")");
      }
      x[idx] = n.at(key).as_double();
    }
    return x;
  }
  return n.as_vector(static_cast<Eigen::Index>(names.size()), what);
}

// exactly one of frame/body, known to the model
// The fields every robot site has (ContactPoint, ContactSphere, ContactBox): name, exactly one
// of frame or body (checked against the model), offset.
template <typename Site>
void parse_site(const Model& model, const ConfigNode& p, Site& c) {
  c.name = p.get("name", "");
  c.frame = p.get("frame", "");
  c.body = p.get("body", "");
  if (c.frame.empty() == c.body.empty()) p.fail("give exactly one of 'frame' or 'body'");
  try {
    if (!c.frame.empty()) (void)model.frame_id(c.frame);
    else (void)model.body_id(c.body);
  } catch (const NameError& e) {
    (c.frame.empty() ? p.at("body") : p.at("frame")).fail(e.what());
  }
  if (p.has("offset")) c.offset = p.at("offset").as_vector3();
}

// environment.solver: {method, cone, tolerance, max_iterations, contact_tolerance}
void parse_rigid_options(const ConfigNode& n, TimeSteppingOptions& o) {
  if (n.is_null()) return;
  n.check_keys({"method", "cone", "tolerance", "max_iterations", "contact_tolerance"});
  if (n.has("method")) {
    const std::string m = n.at("method").as_string();
    if (m == "admm") o.solver.method = ContactSolverMethod::Admm;
    else if (m == "projected_gauss_seidel" || m == "pgs")
      o.solver.method = ContactSolverMethod::ProjectedGaussSeidel;
    else n.at("method").fail("unknown method '" + m + "' (known: admm, projected_gauss_seidel)");
  }
  if (n.has("cone")) {
    const std::string c = n.at("cone").as_string();
    if (c == "coulomb") o.solver.cone = FrictionCone::Coulomb;
    else if (c == "pyramid") o.solver.cone = FrictionCone::Pyramid;
    else n.at("cone").fail("unknown cone '" + c + "' (known: coulomb, pyramid)");
  }
  o.solver.tolerance = positive_or(n["tolerance"], o.solver.tolerance, false);
  if (n.has("max_iterations")) {
    const double k = positive_or(n.at("max_iterations"), 1.0, false);
    if (k != std::floor(k)) n.at("max_iterations").fail("expected a whole number");
    o.solver.max_iterations = static_cast<int>(k);
  }
  o.contact_tolerance = positive_or(n["contact_tolerance"], o.contact_tolerance, false);
}

// A list of site names (`touches` of a plane or an obstacle); empty when absent.
std::vector<std::string> site_names(const ConfigNode& list) {
  if (!list.is_null() && !list.is_sequence()) list.fail("expected a list of site names");
  std::vector<std::string> names;
  for (std::size_t k = 0; k < list.size(); ++k) names.push_back(list.at(k).as_string());
  return names;
}

// A world box: centre `position`, orientation `rpy` (roll, pitch, yaw in rad, as URDF: C =
// C_z(y) C_y(p) C_x(r)), full `size`, μ and e (else the environment's, else the defaults).
ContactObstacle parse_obstacle(const ConfigNode& n, const ConfigNode& env, std::size_t i) {
  n.check_keys({"name", "position", "rpy", "size", "mu", "restitution", "touches"});
  ContactObstacle o;
  o.name = n.get("name", "obstacle" + std::to_string(i));
  o.I_r_IO = n.at("position").as_vector3();
  if (n.has("rpy")) {
    const Vector3 rpy = n.at("rpy").as_vector3();
    o.C_IO = rotation_from_euler(EulerSequence::ZYX, Vector3(rpy.z(), rpy.y(), rpy.x()));
  }
  const Vector3 size = n.at("size").as_vector3();
  if (!(size.minCoeff() > 0.0)) n.at("size").fail("the obstacle size must be > 0 on every axis");
  o.half_extents = 0.5 * size;
  auto value = [&](const char* key, double fallback) {
    if (n.has(key)) return positive_or(n.at(key), fallback, true);
    if (env.has(key)) return positive_or(env.at(key), fallback, true);
    return fallback;
  };
  o.mu = value("mu", o.mu);
  o.restitution = value("restitution", o.restitution);
  if (o.restitution > 1.0)
    (n.has("restitution") ? n.at("restitution") : env.at("restitution"))
        .fail("restitution must be in [0, 1]");
  o.touches = site_names(n["touches"]);
  return o;
}

ContactPlane parse_plane(const ConfigNode& n, const ConfigNode& env, std::size_t i) {
  n.check_keys({"name", "point", "normal", "stiffness", "damping", "mu", "friction",
                "slip_velocity", "tangential_stiffness", "tangential_damping", "restitution",
                "body", "touches"});
  ContactPlane p;
  p.name = n.get("name", "plane" + std::to_string(i));
  if (n.has("point")) p.I_r_IO = n.at("point").as_vector3();
  if (n.has("normal")) {
    p.I_n = n.at("normal").as_vector3();
    if (!(p.I_n.norm() > 1e-12)) n.at("normal").fail("the normal must be non-zero");
    p.I_n.normalize();
  }
  // plane values, else environment-wide defaults, else ContactPlane's
  auto value = [&](const char* key, double fallback, bool allow_zero) {
    if (n.has(key)) return positive_or(n.at(key), fallback, allow_zero);
    if (env.has(key)) return positive_or(env.at(key), fallback, allow_zero);
    return fallback;
  };
  p.stiffness = value("stiffness", p.stiffness, true);
  p.damping = value("damping", p.damping, true);
  p.mu = value("mu", p.mu, true);
  p.slip_velocity = value("slip_velocity", p.slip_velocity, false);
  p.tangential_stiffness = value("tangential_stiffness", p.tangential_stiffness, false);
  p.tangential_damping = value("tangential_damping", p.tangential_damping, true);
  p.restitution = value("restitution", p.restitution, true);
  p.body = n.get("body", "");
  p.touches = site_names(n["touches"]);
  if (p.restitution > 1.0)
    (n.has("restitution") ? n.at("restitution") : env.at("restitution"))
        .fail("restitution must be in [0, 1]");
  const ConfigNode f = n.has("friction") ? n.at("friction") : env["friction"];
  if (!f.is_null()) {
    try {
      p.friction = parse_friction_model(f.as_string());
    } catch (const NameError& e) {
      f.fail(e.what());
    }
  }
  return p;
}

}  // namespace

Scenario load_scenario(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ParseError(path + ": cannot open the scenario file");
  in.close();
  return parse_scenario(load_yaml(path), path, dirname_of(path));
}

Scenario parse_scenario(const std::string& text, const std::string& source,
                        const std::string& base_dir) {
  return parse_scenario(parse_yaml(text, source), source, base_dir);
}

Scenario parse_scenario(const ConfigNode& root, const std::string& source,
                        const std::string& base_dir) {
  Scenario sc;
  Model model;  // shared (sc.model) once the file has set gravity and armature
  sc.source = source;
  sc.root = root;
  const ConfigNode& r = sc.root;
  if (!r.is_map()) r.fail("a scenario is a map with at least 'model' and 'duration'");
  r.check_keys({"name", "model", "base", "initial", "controller", "reference", "environment",
                "duration", "dt", "integrator", "options", "outputs", "description", "pushes"});
  sc.name = r.get("name", stem_of(source));

  // model and base
  const ConfigNode& m = r.at("model");
  sc.model_path = resolve_path(base_dir, m.as_string());
  const std::string base = r.get("base", "fixed");
  if (base == "fixed") sc.base = RootJoint::Fixed;
  else if (base == "floating") sc.base = RootJoint::FreeFlyer;
  else r.at("base").fail("expected 'fixed' or 'floating', got '" + base + "'");
  try {
    model = load_urdf(sc.model_path, sc.base);
  } catch (const Error& e) {
    m.fail("cannot load '" + m.as_string() + "' (resolved to '" + sc.model_path +
           "'): " + e.what());
  }

  // simulation settings
  SimulationOptions& o = sc.options;
  parse_duration_and_dt(r, o);
  if (r.has("integrator")) {
    try {
      o.integrator = parse_integrator(r.at("integrator").as_string());
    } catch (const NameError& e) {
      r.at("integrator").fail(e.what());
    }
    if (o.integrator == IntegratorType::Variational && model.floating_base)
      r.at("integrator")
          .fail(
              "'variational' is implemented for fixed-base models only (base: "
              "floating) — use rk4, semi_implicit_euler or implicit_euler");
  }
  const ConfigNode opt = r["options"];
  opt.check_keys({"gravity", "joint_damping", "joint_friction", "friction_velocity",
                  "effort_limits", "position_limits", "limit_stiffness", "limit_damping",
                  "energy_check", "energy_gain_limit", "log_every", "armature"});
  if (opt.has("gravity")) {
    const ConfigNode& g = opt.at("gravity");
    if (g.is_sequence()) model.gravity = g.as_vector3();
    else if (!g.as_bool()) model.gravity.setZero();  // the model's gravity is the run's
  }
  o.joint_damping = opt.get("joint_damping", o.joint_damping);
  o.joint_friction = opt.get("joint_friction", o.joint_friction);
  o.friction_velocity = positive_or(opt["friction_velocity"], o.friction_velocity);
  o.effort_limits = opt.get("effort_limits", o.effort_limits);
  o.position_limits = opt.get("position_limits", o.position_limits);
  o.limit_stiffness = positive_or(opt["limit_stiffness"], o.limit_stiffness, true);
  o.limit_damping = positive_or(opt["limit_damping"], o.limit_damping, true);
  o.energy_check = opt.get("energy_check", o.energy_check);
  o.energy_gain_limit = positive_or(opt["energy_gain_limit"], o.energy_gain_limit);
  parse_log_every(opt, o);
  if (opt.has("armature")) {
    // a number: every joint but a free-flyer; a map: joint name -> armature (kg m^2 or kg)
    const ConfigNode& a = opt.at("armature");
    try {
      if (a.is_map()) {
        for (const std::string& joint : a.keys())
          set_armature(model, joint, a.at(joint).as_double());
      } else {
        const double value = a.as_double();
        for (int i = 1; i < model.nbodies; ++i)
          if (model.joint_type[i] != JointType::FreeFlyer)
            set_armature(model, model.joint_name[i], value);
      }
    } catch (const Error& e) {
      a.fail(e.what());
    }
  }

  // initial state
  const ConfigNode init = r["initial"];
  init.check_keys({"q", "u"});
  sc.q0 = state_vector(init["q"], neutral(model), model.configuration_names(), "nq");
  sc.u0 = state_vector(init["u"], Eigen::VectorXd::Zero(model.nv), model.velocity_names(), "nv");
  try {
    check_configuration(model, sc.q0, "q");
  } catch (const Error& e) {
    init["q"].fail(e.what());
  }

  // controller and reference
  sc.controller = r["controller"];
  sc.reference = r["reference"];
  if (!sc.controller.is_null()) {
    if (!sc.controller.is_map()) sc.controller.fail("expected a map {type: NAME, ...}");
    sc.controller_type = sc.controller.at("type").as_string();
    if (!has_controller_type(sc.controller_type)) {
      std::string list;
      for (const auto& t : controller_types()) list += (list.empty() ? "" : ", ") + t.first;
      sc.controller.at("type").fail("unknown controller type '" + sc.controller_type +
                                    "' (known: " + list + ")");
    }
    // the start of the settled tracking statistics, taken by the run loop
    if (sc.controller.has("settle_time"))
      o.settle_time = positive_or(sc.controller.at("settle_time"), 0.0, true);
  }

  // pushes: [{t, frame, impulse}]
  const ConfigNode pushes = r["pushes"];
  if (!pushes.is_null() && !pushes.is_sequence()) pushes.fail("expected a list of pushes");
  for (std::size_t i = 0; i < pushes.size(); ++i) {
    const ConfigNode& p = pushes.at(i);
    p.check_keys({"t", "frame", "impulse"});
    PushEvent e;
    e.t = p.at("t").as_double();
    e.frame = p.at("frame").as_string();
    try {
      (void)model.frame_id(e.frame);
    } catch (const NameError& err) {
      p.at("frame").fail(err.what());
    }
    e.impulse = p.at("impulse").as_vector3();
    o.pushes.push_back(e);
  }

  // environment
  const ConfigNode env = r["environment"];
  env.check_keys({"planes", "contacts", "spheres", "boxes", "obstacles", "sensor_frame",
                  "stiffness", "damping", "mu", "friction", "slip_velocity", "tangential_stiffness",
                  "tangential_damping", "restitution", "model", "solver"});
  if (env.has("model")) {
    try {
      o.contact_model = parse_contact_model(env.at("model").as_string());
    } catch (const NameError& e) {
      env.at("model").fail(e.what());
    }
  }
  parse_rigid_options(env["solver"], o.rigid);
  if (o.contact_model == ContactModel::Penalty &&
      (env.has("spheres") || env.has("boxes") || env.has("obstacles")))
    env.fail("spheres, boxes and obstacles need the rigid contact model (model: rigid)");
  const ConfigNode planes = env["planes"];
  if (!planes.is_null() && !planes.is_sequence()) planes.fail("expected a list of planes");
  for (std::size_t i = 0; i < planes.size(); ++i) {
    sc.environment.planes.push_back(parse_plane(planes.at(i), env, i));
    const ContactPlane& p = sc.environment.planes.back();
    if (!p.body.empty()) {
      if (o.contact_model != ContactModel::Rigid)
        planes.at(i).at("body").fail(
            "planes on bodies need the rigid contact model (model: rigid)");
      try {
        (void)model.body_id(p.body);
      } catch (const NameError& e) {
        planes.at(i).at("body").fail(e.what());
      }
    }
  }
  const ConfigNode points = env["contacts"];
  if (!points.is_null() && !points.is_sequence()) points.fail("expected a list of contact points");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const ConfigNode& p = points.at(i);
    p.check_keys({"name", "frame", "body", "offset"});
    ContactPoint c;
    parse_site(model, p, c);
    sc.environment.points.push_back(c);
  }
  const ConfigNode spheres = env["spheres"];
  if (!spheres.is_null() && !spheres.is_sequence()) spheres.fail("expected a list of spheres");
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const ConfigNode& p = spheres.at(i);
    p.check_keys({"name", "frame", "body", "offset", "radius"});
    ContactSphere c;
    parse_site(model, p, c);
    c.radius = positive_or(p.at("radius"), 0.0, false);
    sc.environment.spheres.push_back(c);
  }
  const ConfigNode boxes = env["boxes"];
  if (!boxes.is_null() && !boxes.is_sequence()) boxes.fail("expected a list of boxes");
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const ConfigNode& p = boxes.at(i);
    p.check_keys({"name", "frame", "body", "offset", "size"});
    ContactBox c;
    parse_site(model, p, c);
    const Vector3 size = p.at("size").as_vector3();
    if (!(size.minCoeff() > 0.0)) p.at("size").fail("the box size must be > 0 on every axis");
    c.half_extents = 0.5 * size;
    sc.environment.boxes.push_back(c);
  }
  const ConfigNode obstacles = env["obstacles"];
  if (!obstacles.is_null() && !obstacles.is_sequence())
    obstacles.fail("expected a list of obstacles");
  for (std::size_t i = 0; i < obstacles.size(); ++i)
    sc.environment.obstacles.push_back(parse_obstacle(obstacles.at(i), env, i));
  if (env.has("sensor_frame")) {
    sc.environment.sensor_frame = env.at("sensor_frame").as_string();
    try {
      (void)model.frame_id(sc.environment.sensor_frame);
    } catch (const NameError& e) {
      env.at("sensor_frame").fail(e.what());
    }
  }

  sc.outputs = parse_outputs(r["outputs"]);
  sc.model = std::make_shared<const Model>(std::move(model));
  return sc;
}

std::unique_ptr<Controller> make_scenario_controller(const Scenario& sc) {
  try {
    return make_controller(sc.controller_type, sc.model, sc.controller, sc.reference);
  } catch (const ParseError&) {
    throw;  // already names the field
  } catch (const Error& e) {
    std::string where = sc.controller.is_null() ? sc.source + ": controller"
                                                : sc.controller.where();
    throw ParseError(where + " (type '" + sc.controller_type + "'): " + e.what());
  }
}

}  // namespace rodyn
