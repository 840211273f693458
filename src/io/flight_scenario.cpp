#include "rodyn/io/flight_scenario.hpp"
#include "rodyn/io/fixed_wing_file.hpp"

#include <cmath>
#include <filesystem>

#include "rodyn/core/error.hpp"
#include "rodyn/math/euler.hpp"
#include "io/internal/scenario_fields.hpp"

namespace rodyn {

using internal::parse_duration_and_dt;
using internal::parse_log_every;
using internal::parse_outputs;
using internal::positive;
using internal::resolve_path;

namespace {

namespace fs = std::filesystem;


Vector3 vec3(const ConfigNode& n, const Vector3& fallback) {
  return n.is_null() ? fallback : n.as_vector3();
}

void parse_multirotor_vehicle(const ConfigNode& v, const std::string& base_dir,
                              FlightScenario& sc) {
  v.check_keys({"type", "preset", "urdf", "motor_time_constant", "linear_drag", "omega_min",
                "omega_max"});
  const ConfigNode& p = v.at("preset");
  try {
    sc.multirotor = multirotor_preset(p.as_string());
  } catch (const NameError& e) {
    p.fail(e.what());
  }
  sc.vehicle_name = p.as_string();
  if (v.has("urdf")) {
    const ConfigNode& u = v.at("urdf");
    const std::string path = resolve_path(base_dir, u.as_string());
    try {
      sc.multirotor = multirotor_from_urdf(path, sc.multirotor);
    } catch (const Error& e) {
      u.fail("cannot load '" + u.as_string() + "' (resolved to '" + path + "'): " + e.what());
    }
    sc.vehicle_name += " + " + u.as_string();
  }
  Multirotor& m = sc.multirotor;
  if (v.has("motor_time_constant"))
    m.motor_time_constant = positive(v.at("motor_time_constant"), true);
  if (v.has("linear_drag")) m.linear_drag = v.at("linear_drag").as_vector3().asDiagonal();
  if (v.has("omega_min")) m.omega_min = positive(v.at("omega_min"), true);
  if (v.has("omega_max")) m.omega_max = positive(v.at("omega_max"), false);
  try {
    check_multirotor(m);
  } catch (const DomainError& e) {
    v.fail(e.what());
  }
}

FlightReference parse_reference(const ConfigNode& r) {
  if (r.is_null())
    r.fail("missing (required): the flight reference (type hover, waypoints or figure8)");
  const std::string type = r.at("type").as_string();
  try {
    if (type == "hover") {
      r.check_keys({"type", "position", "yaw"});
      return FlightReference::hover(r.at("position").as_vector3(), r.get("yaw", 0.0));
    }
    if (type == "waypoints") {
      r.check_keys({"type", "start", "yaw", "points"});
      const ConfigNode& pts = r.at("points");
      if (!pts.is_sequence() || pts.size() == 0) pts.fail("expected a list of {t, position, yaw}");
      std::vector<Waypoint> wps;
      for (std::size_t i = 0; i < pts.size(); ++i) {
        const ConfigNode& w = pts.at(i);
        w.check_keys({"t", "position", "yaw"});
        wps.push_back({w.at("t").as_double(), w.at("position").as_vector3(), w.get("yaw", 0.0)});
      }
      return FlightReference::waypoints(r.at("start").as_vector3(), r.get("yaw", 0.0), wps);
    }
    if (type == "figure8") {
      r.check_keys({"type", "center", "amplitude", "period", "yaw"});
      return FlightReference::figure_eight(r.at("center").as_vector3(),
                                           positive(r.at("amplitude"), true),
                                           positive(r.at("period"), false), r.get("yaw", 0.0));
    }
  } catch (const DomainError& e) {
    r.fail(e.what());
  }
  r.at("type").fail("unknown reference type '" + type + "' (known: hover, waypoints, figure8)");
}

void parse_multirotor_controller(const ConfigNode& c, FlightScenario& sc) {
  if (c.is_null()) {
    sc.controller_type = "position";
    return;
  }
  c.check_keys({"type", "k_p", "k_d", "k_R", "k_w", "max_tilt", "settle_time"});
  sc.controller_type = c.get("type", "position");
  if (sc.controller_type != "position")
    c.at("type").fail("unknown multirotor controller '" + sc.controller_type +
                      "' (known: position — the cascaded position/attitude controller)");
  PositionControlGains& g = sc.gains;
  g.k_p = vec3(c["k_p"], g.k_p);
  g.k_d = vec3(c["k_d"], g.k_d);
  g.k_R = vec3(c["k_R"], g.k_R);
  g.k_w = vec3(c["k_w"], g.k_w);
  if (c.has("max_tilt")) g.max_tilt = positive(c.at("max_tilt"), false);
  for (const char* k : {"k_p", "k_d", "k_R", "k_w"})
    if (c.has(k) && !(c.at(k).as_vector3().minCoeff() >= 0.0))
      c.at(k).fail("gains must be non-negative");
  if (c.has("settle_time")) sc.options.settle_time = positive(c.at("settle_time"), true);
}

void parse_faults(const ConfigNode& f, FlightScenario& sc) {
  if (f.is_null()) return;
  if (!f.is_sequence()) f.fail("expected a list of {t, rotor, efficiency, known, detect_delay}");
  for (std::size_t i = 0; i < f.size(); ++i) {
    const ConfigNode& e = f.at(i);
    e.check_keys({"t", "rotor", "efficiency", "known", "detect_delay"});
    RotorFault rf;
    rf.t = positive(e.at("t"), true);
    rf.rotor = e.at("rotor").as_int();
    if (rf.rotor < 0 || rf.rotor >= sc.multirotor.n)
      e.at("rotor").fail("rotor index " + std::to_string(rf.rotor) + " outside [0, " +
                         std::to_string(sc.multirotor.n) + ")");
    rf.efficiency = e.get("efficiency", 0.0);
    if (!(rf.efficiency >= 0.0 && rf.efficiency <= 1.0))
      e.at("efficiency").fail("expected a value in [0, 1]");
    rf.known = e.get("known", true);
    if (e.has("detect_delay")) rf.detect_delay = positive(e.at("detect_delay"), true);
    sc.faults.push_back(rf);
  }
}

void parse_multirotor_initial(const ConfigNode& i, FlightScenario& sc) {
  if (i.is_null()) return;
  i.check_keys({"position", "rpy", "velocity", "rates"});
  sc.has_initial = true;
  const FlatOutput r0 = sc.reference.at(0.0);
  MultirotorState& x = sc.initial;
  x = MultirotorState(sc.multirotor, hover_rotor_speed(sc.multirotor));
  x.r = vec3(i["position"], r0.r);
  const Vector3 rpy = vec3(i["rpy"], Vector3(0.0, 0.0, r0.yaw));
  x.xi = Quaternion::from_rotation_matrix(rotation_from_euler(EulerSequence::ZYX,
                                                              Vector3(rpy[2], rpy[1], rpy[0])));
  x.v = x.xi.conjugate().rotate(vec3(i["velocity"], r0.v));
  x.w = vec3(i["rates"], Vector3::Zero());
}

constexpr double kDeg = 3.14159265358979323846 / 180.0;

void parse_fixed_wing(const ConfigNode& r, const std::string& base_dir, FlightScenario& sc) {
  const ConfigNode& v = r.at("vehicle");
  v.check_keys({"type", "preset", "file"});
  if (v.has("file")) {
    const ConfigNode& f = v.at("file");
    const std::string path = resolve_path(base_dir, f.as_string());
    sc.fixed_wing = load_fixed_wing(path);  // ParseError naming the aircraft file's field
    sc.vehicle_name = f.as_string();
  } else {
    const ConfigNode& p = v.at("preset");
    try {
      sc.fixed_wing = fixed_wing_preset(p.as_string());
    } catch (const NameError& e) {
      p.fail(e.what());
    }
    sc.vehicle_name = p.as_string();
  }
  // trim
  const ConfigNode t = r["trim"];
  t.check_keys({"airspeed", "gamma_deg", "radius"});
  if (t.has("airspeed")) sc.trim_airspeed = positive(t.at("airspeed"), false);
  sc.trim_gamma = t.get("gamma_deg", 0.0) * kDeg;
  if (t.has("radius")) {
    sc.trim_radius = t.at("radius").as_double();
    if (sc.trim_radius == 0.0) t.at("radius").fail("turn radius must be non-zero (inf: straight)");
  }
  try {
    sc.trim = fixed_wing_trim(sc.fixed_wing, sc.trim_airspeed, sc.trim_gamma, sc.trim_radius);
  } catch (const DomainError& e) {
    (t.is_null() ? r.at("vehicle") : t).fail(std::string("no trim: ") + e.what());
  }
  if (!sc.trim.converged)
    (t.is_null() ? r.at("vehicle") : t).fail("the trim did not converge: " + sc.trim.message);
  // initial
  const ConfigNode i = r["initial"];
  i.check_keys({"altitude", "heading_deg"});
  sc.initial_altitude = i.get("altitude", -sc.fixed_wing.initial_p_d);
  sc.initial_heading = i.get("heading_deg", 0.0) * kDeg;
  // controller
  const ConfigNode c = r["controller"];
  c.check_keys({"type", "settle_time", "gains"});
  sc.controller_type = c.get("type", "autopilot");
  if (sc.controller_type == "autopilot") sc.fixed_wing_mode = FixedWingControlMode::Autopilot;
  else if (sc.controller_type == "open_loop") sc.fixed_wing_mode = FixedWingControlMode::OpenLoop;
  else
    c.at("type").fail("unknown fixed-wing controller '" + sc.controller_type +
                      "' (known: autopilot, open_loop — the trim controls held)");
  if (c.has("settle_time")) sc.options.settle_time = positive(c.at("settle_time"), true);
  const ConfigNode g = c["gains"];
  g.check_keys({"omega_phi", "zeta_phi", "W_chi", "zeta_chi", "omega_beta", "zeta_beta",
                "omega_theta", "zeta_theta", "W_h", "zeta_h", "omega_V", "zeta_V", "phi_max_deg",
                "dtheta_max_deg", "T_hdot", "h_zone"});
  AutopilotGains& a = sc.autopilot_gains;
  const std::pair<const char*, double*> fields[] = {
      {"omega_phi", &a.omega_phi},     {"zeta_phi", &a.zeta_phi},     {"W_chi", &a.W_chi},
      {"zeta_chi", &a.zeta_chi},       {"omega_beta", &a.omega_beta}, {"zeta_beta", &a.zeta_beta},
      {"omega_theta", &a.omega_theta}, {"zeta_theta", &a.zeta_theta}, {"W_h", &a.W_h},
      {"zeta_h", &a.zeta_h},           {"omega_V", &a.omega_V},       {"zeta_V", &a.zeta_V},
      {"T_hdot", &a.T_hdot},           {"h_zone", &a.h_zone}};
  for (const auto& f : fields)
    if (g.has(f.first)) *f.second = positive(g.at(f.first), std::string(f.first) == "T_hdot");
  if (g.has("phi_max_deg")) a.phi_max = positive(g.at("phi_max_deg"), false) * kDeg;
  if (g.has("dtheta_max_deg")) a.dtheta_max = positive(g.at("dtheta_max_deg"), false) * kDeg;
  // commands
  const ConfigNode cmds = r["commands"];
  if (!cmds.is_null()) {
    if (!cmds.is_sequence()) cmds.fail("expected a list of {t, airspeed, altitude, course_deg}");
    double t_prev = 0.0;
    for (std::size_t k = 0; k < cmds.size(); ++k) {
      const ConfigNode& e = cmds.at(k);
      e.check_keys({"t", "airspeed", "altitude", "course_deg"});
      AutopilotStep s;
      s.t = positive(e.at("t"), true);
      if (s.t < t_prev) e.at("t").fail("command times must not decrease");
      t_prev = s.t;
      if (e.has("airspeed")) s.V_a = positive(e.at("airspeed"), false);
      if (e.has("altitude")) s.h = e.at("altitude").as_double();
      if (e.has("course_deg")) s.chi = e.at("course_deg").as_double() * kDeg;
      sc.commands.push_back(s);
    }
  }
  // environment
  const ConfigNode w = r["wind"];
  w.check_keys({"steady", "gust"});
  sc.fixed_wing_options.wind.N_w_s = vec3(w["steady"], Vector3::Zero());
  sc.fixed_wing_options.wind.B_w_g = vec3(w["gust"], Vector3::Zero());
  if (r.has("min_altitude")) sc.fixed_wing_options.min_altitude = r.at("min_altitude").as_double();
}

}  // namespace

bool is_flight_scenario(const ConfigNode& root) { return root.is_map() && root.has("vehicle"); }

FlightScenario load_flight_scenario(const std::string& path) {
  const ConfigNode root = load_yaml(path);
  return parse_flight_scenario(root, path, fs::path(path).parent_path().string());
}

FlightScenario parse_flight_scenario(const ConfigNode& r, const std::string& source,
                                     const std::string& base_dir) {
  FlightScenario sc;
  sc.source = source;
  sc.root = r;
  if (!is_flight_scenario(r)) r.fail("a flight scenario is a map with 'vehicle' and 'duration'");
  r.check_keys({"name", "description", "vehicle", "initial", "controller", "reference", "faults",
                "trim", "commands", "wind", "min_altitude", "duration", "dt", "log_every",
                "outputs"});
  sc.name = r.get("name", fs::path(source).stem().string());
  const ConfigNode& v = r.at("vehicle");
  const std::string type = v.at("type").as_string();
  if (type == "multirotor") {
    sc.kind = VehicleKind::Multirotor;
    parse_multirotor_vehicle(v, base_dir, sc);
    sc.reference = parse_reference(r["reference"]);
    parse_multirotor_controller(r["controller"], sc);
    parse_faults(r["faults"], sc);
    parse_multirotor_initial(r["initial"], sc);
  } else if (type == "fixed_wing") {
    sc.kind = VehicleKind::FixedWing;
    for (const char* k : {"reference", "faults"})
      if (r.has(k)) r.at(k).fail("not used by a fixed-wing scenario (use trim, commands)");
    parse_fixed_wing(r, base_dir, sc);
    sc.options.dt = sc.fixed_wing_options.dt;  // the fixed-wing default step
  } else {
    v.at("type").fail("unknown vehicle type '" + type + "' (known: multirotor, fixed_wing)");
  }
  if (sc.kind == VehicleKind::Multirotor)
    for (const char* k : {"trim", "commands", "wind", "min_altitude"})
      if (r.has(k)) r.at(k).fail("not used by a multirotor scenario");
  parse_duration_and_dt(r, sc.options);
  parse_log_every(r, sc.options);
  sc.outputs = parse_outputs(r["outputs"]);
  return sc;
}

FlightResult run_flight_scenario(const FlightScenario& sc, Logger& log,
                                 const std::function<void(double, double)>& progress) {
  if (sc.kind == VehicleKind::FixedWing) {
    FixedWingFlightOptions o = sc.fixed_wing_options;
    static_cast<RunOptions&>(o) = sc.options;  // dt, duration, log_every, settle_time
    FixedWingFlight flight(sc.fixed_wing, sc.trim, sc.initial_altitude, sc.initial_heading,
                           sc.fixed_wing_mode, sc.commands, sc.autopilot_gains, o);
    return flight.run(log, progress);
  }
  MultirotorFlight flight(sc.multirotor, sc.reference, sc.gains, sc.faults, sc.options);
  if (sc.has_initial) flight.reset(sc.initial);
  return flight.run(log, progress);
}

}  // namespace rodyn
