// The typed run summary and its summary.json (include/rodyn/io/summary.hpp).
#include "rodyn/io/summary.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "rodyn/core/format.hpp"

namespace rodyn {

double EnergyAudit::relative_drift() const {
  return max_drift / std::max(1e-12, std::abs(initial));
}

namespace {

RunSummary common(const std::string& source, const std::string& name, double duration, double dt) {
  RunSummary s;
  s.scenario = std::filesystem::absolute(source).string();
  s.name = name;
  s.duration = duration;
  s.dt = dt;
  return s;
}

}  // namespace

RunSummary robot_summary(const Scenario& sc, const std::string& controller,
                         const SimulationResult& r) {
  RunSummary s = common(sc.source, sc.name, sc.options.duration, sc.options.dt);
  s.system = "robot";
  s.model = sc.model_path;
  s.controller = controller;
  s.integrator = sc.options.contact_model == ContactModel::Rigid
                     ? std::string("rigid contact time stepping")
                     : std::string(to_string(sc.options.integrator));
  s.run = r;
  if (!s.completed())
    s.hint = "scenario settings: dt = " + format_number(sc.options.dt) +
             ", integrator = " + s.integrator +
             " (change 'dt' or 'integrator', or the stiffness/gains named above)";
  s.max_abs_tau = r.max_abs_tau;
  EnergyAudit e;
  e.initial = r.energy_initial;
  e.final = r.energy_final;
  e.actuation_work = r.work_actuation;
  e.max_gain = r.energy_max_gain;
  e.max_drift = r.energy_max_drift;
  e.passive = r.passive;
  s.energy = e;
  return s;
}

RunSummary flight_summary(const FlightScenario& sc, const FlightResult& r) {
  RunSummary s = common(sc.source, sc.name, sc.options.duration, sc.options.dt);
  const bool multirotor = sc.kind == VehicleKind::Multirotor;
  s.system = multirotor ? "multirotor" : "fixed_wing";
  s.model = sc.vehicle_name;
  s.controller = sc.controller_type;
  s.integrator = multirotor ? "rk4 (SO(3))" : "rk4 (quaternion)";
  s.run = r;
  if (!s.completed())
    s.hint = "scenario settings: dt = " + format_number(sc.options.dt) +
             " (change 'dt', the gains, or the reference named above)";
  s.max_actuator = r.max_actuator;
  s.max_actuator_unit = multirotor ? "rad/s (rotor speed)" : "(max throttle)";
  if (!multirotor) s.trim = sc.trim;
  return s;
}

std::string summary_json(const RunSummary& s) {
  using nlohmann::json;
  const RunResult& r = s.run;
  json j;
  j["summary_version"] = kSummaryVersion;
  j["scenario"] = s.scenario;
  j["name"] = s.name;
  if (s.system == "robot") j["model"] = s.model;
  else j["vehicle"] = {{"type", s.system}, {"name", s.model}};
  j["controller"] = s.controller;
  j["status"] = to_string(r.status);
  j["message"] = r.message;
  if (!s.hint.empty()) j["hint"] = s.hint;
  j["duration_s"] = s.duration;
  j["t_end_s"] = r.t_end;
  j["steps"] = r.steps;
  j["dt_s"] = s.dt;
  j["integrator"] = s.integrator;
  j["wall_time_s"] = r.wall_time_s;
  j["real_time_factor"] = r.real_time_factor();
  if (s.max_abs_tau) j["max_abs_tau"] = *s.max_abs_tau;
  j["saturation_time_s"] = r.saturation_time;
  if (s.max_actuator) {
    j["max_actuator"] = *s.max_actuator;
    j["max_actuator_unit"] = s.max_actuator_unit;
  }
  if (s.energy) {
    const EnergyAudit& e = *s.energy;
    j["energy"] = {{"initial_J", e.initial},
                   {"final_J", e.final},
                   {"actuation_work_J", e.actuation_work},
                   {"max_gain_J", e.max_gain},
                   {"max_drift_J", e.max_drift},
                   {"passive", e.passive}};
    if (e.passive) j["energy"]["relative_drift"] = e.relative_drift();
  }
  if (s.trim) {
    const FixedWingTrim& t = *s.trim;
    j["trim"] = {{"airspeed_m_s", t.V_a},
                 {"gamma_rad", t.gamma},
                 {"radius_m", std::isinf(t.R) ? json("inf") : json(t.R)},
                 {"alpha_rad", t.alpha},
                 {"beta_rad", t.beta},
                 {"phi_rad", t.phi},
                 {"theta_rad", t.theta},
                 {"delta_e_rad", t.controls.delta_e},
                 {"delta_a_rad", t.controls.delta_a},
                 {"delta_r_rad", t.controls.delta_r},
                 {"delta_t", t.controls.delta_t},
                 {"residual", t.residual},
                 {"feasible", t.feasible}};
  }
  json tracking = json::array(), settled = json::array();
  for (const TrackingStatistic& t : r.tracking) {
    tracking.push_back(
        {{"name", t.name}, {"unit", t.unit}, {"rms", t.rms}, {"max_abs", t.max_abs}});
    settled.push_back({{"name", t.name},
                       {"unit", t.unit},
                       {"rms", t.settled_rms},
                       {"max_abs", t.settled_max_abs}});
  }
  j["tracking"] = tracking;
  if (!settled.empty()) {
    j["tracking_settled"] = settled;  // over t >= settle_time_s
    j["settle_time_s"] = r.settle_time;
  }
  json flags = json::array();
  for (const FlagStatistic& f : r.flags)
    flags.push_back({{"name", f.name}, {"active_time_s", f.active_time}});
  j["flags"] = flags;
  if (!r.figures.empty()) {
    json fig = json::object();
    for (const RunFigure& f : r.figures) fig[f.name] = f.value;
    j["figures"] = fig;
  }
  j["outputs"] = {
      {"directory", s.outputs.directory}, {"log", s.outputs.log}, {"plots", s.outputs.plots}};
  if (!s.outputs.plots_note.empty()) j["outputs"]["plots_note"] = s.outputs.plots_note;
  return j.dump(2) + "\n";
}

}  // namespace rodyn
