// `rodyn sim SCENARIO.yaml [--out DIR]`: runs a robot or a flight scenario, streams the CSV
// log, writes summary.json and SVG plots (gnuplot), prints the summary table. One flow for
// every system: parse once → run (sim/run.hpp) → RunSummary (io/summary.hpp) → outputs.

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/sim_output.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/core/format.hpp"
#include "rodyn/io/flight_scenario.hpp"
#include "rodyn/io/scenario.hpp"
#include "rodyn/io/summary.hpp"
#include "rodyn/sim/logger.hpp"
#include "rodyn/sim/simulator.hpp"

namespace rodyn {
namespace cli {

namespace {

namespace fs = std::filesystem;

// a column goes to the first spec it matches: the base height before the other q
const std::vector<PlotSpec> kRobotPlots{
    {"base_height.svg", "base height [m]", {"q:root_joint.z"}},
    {"q.svg", "q [rad or m]", {"q:"}},
    {"u.svg", "u [rad/s or m/s]", {"u:"}},
    {"tau.svg", "tau [N m or N]", {"tau:"}},
    {"contact_force.svg", "contact force [N]", {"F:"}},
    {"cone_usage.svg", "friction cone usage |F_t|/(mu F_n)", {"cone:"}},
    {"contact_accuracy.svg",
     "contact solve: Signorini, De Saxce, residual",
     {"contact:signorini", "contact:complementarity", "contact:residual"}},
    {"energy.svg", "energy, work [J]", {"energy", "work"}}};

const std::vector<PlotSpec> kMultirotorPlots{
    {"position.svg", "position [m]", {"r:", "ref:x", "ref:y", "ref:z"}},
    {"attitude.svg", "roll, pitch, yaw [rad]", {"rpy:", "ref:yaw"}},
    {"rates.svg", "body rates [rad/s]", {"w:"}},
    {"rotors.svg", "rotor speed [rad/s]", {"rotor:"}},
    {"wrench.svg", "thrust [N], moments [N m]", {"wrench:"}},
    {"error.svg", "tracking error [m, rad]", {"error:"}},
    {"allocation.svg", "allocation: saturated, scales", {"alloc:"}}};

const std::vector<PlotSpec> kFixedWingPlots{
    {"position.svg", "position, world (z up) [m]", {"r:"}},
    {"altitude.svg", "altitude [m]", {"h", "cmd:h"}},
    {"airspeed.svg", "airspeed [m/s]", {"V_a", "cmd:V_a"}},
    {"attitude.svg", "roll, pitch, yaw, course [rad]", {"rpy:", "chi", "cmd:chi"}},
    {"air_angles.svg", "alpha, beta [rad]", {"alpha", "beta"}},
    {"rates.svg", "body rates p, q, r [rad/s]", {"w:"}},
    {"controls.svg", "controls [rad, throttle 0..1]", {"ctrl:"}},
    {"error.svg", "tracking error [m, m/s, rad]", {"error:"}},
    {"trim_deviation.svg", "max |xdot - xdot*|", {"xdot_dev"}}};

// The --duration override, checked against dt.
void override_duration(const SimOptions& opt, const std::string& source, RunOptions& o) {
  if (opt.duration <= 0.0) return;
  if (!(opt.duration >= o.dt))
    throw ParseError(source + ": --duration " + format_number(opt.duration) +
                     " is shorter than dt");
  o.duration = opt.duration;
}

// The run's log: a CSV file, or discarded (outputs.log: false).
std::unique_ptr<Logger> open_log(const ScenarioOutputs& outputs, const std::string& path) {
  if (outputs.log) return std::make_unique<CsvLogger>(path);
  return std::make_unique<MemoryLogger>();
}

struct RunFiles {
  fs::path dir;
  std::string log;
};

RunFiles run_files(const SimOptions& opt, const std::string& name, const ScenarioOutputs& outputs) {
  RunFiles f;
  f.dir = fs::absolute(opt.out.empty() ? fs::path(name + "_out") : fs::path(opt.out));
  fs::create_directories(f.dir);
  f.log = (f.dir / outputs.log_file).string();
  return f;
}

// Plots, summary.json, the table and the exit code: the same for every system.
int finish(const SimOptions& opt, const ScenarioOutputs& outputs, const RunFiles& files,
           std::vector<PlotSpec> specs, RunSummary s) {
  s.outputs.directory = files.dir.string();
  s.outputs.log = outputs.log ? files.log : "";
  if (opt.no_plots || !outputs.plots) s.outputs.plots_note = "plots disabled";
  else if (!outputs.log) s.outputs.plots_note = "no log (outputs.log: false): no plots";
  else s.outputs.plots = make_plots(files.log, files.dir / "plots", specs, s.outputs.plots_note);
  if (outputs.summary) write_file_atomic((files.dir / "summary.json").string(), summary_json(s));
  if (!opt.quiet) print_summary(s);
  const bool ok = s.completed();
  if (!ok) {
    std::fprintf(stderr,
                 "rodyn: simulation stopped: %s\n  %s\n  the log up to that point is in %s\n",
                 s.run.message.c_str(), s.hint.c_str(), files.log.c_str());
  }
  if (opt.summary != nullptr) *opt.summary = std::move(s);  // in memory for the caller (demo)
  return ok ? 0 : 1;
}

int robot_command(const SimOptions& opt, Scenario sc) {
  override_duration(opt, sc.source, sc.options);
  std::unique_ptr<Controller> controller = make_scenario_controller(sc);
  Simulator sim(sc.model, *controller, sc.environment, sc.options);
  try {
    sim.reset(sc.q0, sc.u0);
  } catch (const Error& e) {
    throw ParseError(sc.source + ": initial: " + e.what());
  }
  const RunFiles files = run_files(opt, sc.name, sc.outputs);
  ProgressBar bar(!opt.quiet && isatty(fileno(stdout)) != 0);
  SimulationResult r;
  {
    std::unique_ptr<Logger> log = open_log(sc.outputs, files.log);
    r = sim.run(*log, [&](double t, double T) { bar.update(t, T); });
  }
  bar.finish();
  std::vector<PlotSpec> specs = kRobotPlots;
  PlotSpec errors{"error.svg", "tracking errors (controller diagnostics)", {}};
  for (const TrackingStatistic& t : r.tracking) errors.prefixes.push_back("ctrl:" + t.name);
  if (!errors.prefixes.empty()) specs.insert(specs.end() - 1, errors);
  std::vector<DiagnosticSpec> diagnostics;  // a QP controller's solve time gets its own plot
  controller->diagnostic_specs(diagnostics);
  for (const DiagnosticSpec& d : diagnostics)
    if (d.name == "qp_time")
      specs.insert(specs.end() - 1, {"qp_time.svg", "QP solve time [s]", {"ctrl:qp_time"}});
  return finish(opt, sc.outputs, files, specs, robot_summary(sc, controller->name(), r));
}

int flight_command(const SimOptions& opt, FlightScenario sc) {
  override_duration(opt, sc.source, sc.options);
  const RunFiles files = run_files(opt, sc.name, sc.outputs);
  ProgressBar bar(!opt.quiet && isatty(fileno(stdout)) != 0);
  FlightResult r;
  {
    std::unique_ptr<Logger> log = open_log(sc.outputs, files.log);
    r = run_flight_scenario(sc, *log, [&](double t, double T) { bar.update(t, T); });
  }
  bar.finish();
  return finish(opt, sc.outputs, files,
                sc.kind == VehicleKind::Multirotor ? kMultirotorPlots : kFixedWingPlots,
                flight_summary(sc, r));
}

}  // namespace

int sim_command(const SimOptions& opt) {
  // the file is read and parsed once, then built as a robot or a flight scenario
  ConfigNode root;
  try {
    root = load_yaml(opt.scenario);
  } catch (const ParseError&) {
    (void)load_scenario(opt.scenario);  // reports it in the scenario loader's own terms
    throw;
  }
  const std::string base_dir = fs::path(opt.scenario).parent_path().string();
  if (is_flight_scenario(root))
    return flight_command(opt, parse_flight_scenario(root, opt.scenario, base_dir));
  return robot_command(opt, parse_scenario(root, opt.scenario, base_dir));
}

}  // namespace cli
}  // namespace rodyn
