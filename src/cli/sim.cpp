// `rodyn sim SCENARIO.yaml [--out DIR]`: runs a scenario, streams the CSV log, writes
// summary.json and SVG plots (gnuplot), prints a summary table.

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/sim/logger.hpp"
#include "rodyn/sim/scenario.hpp"
#include "rodyn/sim/simulator.hpp"

namespace rodyn {
namespace cli {

namespace {

namespace fs = std::filesystem;

// A progress bar on stdout, redrawn at most every 100 ms (only when stdout is a terminal).
class ProgressBar {
 public:
  explicit ProgressBar(bool enabled) : enabled_(enabled) {}
  void update(double t, double duration) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (t < duration && std::chrono::duration<double>(now - last_).count() < 0.1) return;
    last_ = now;
    const double f = duration > 0.0 ? std::min(1.0, t / duration) : 1.0;
    const int width = 40, filled = static_cast<int>(f * width);
    std::printf("\r[%s%s] %3d%%  t = %.3f s", std::string(filled, '#').c_str(),
                std::string(width - filled, ' ').c_str(), static_cast<int>(100.0 * f), t);
    std::fflush(stdout);
    drawn_ = true;
  }
  void finish() {
    if (drawn_) std::printf("\n");
  }

 private:
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point last_{};
};

std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// Reads the header of the CSV log.
std::vector<std::string> csv_header(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> cols;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) cols.push_back(c);
  return cols;
}

struct PlotGroup {
  std::string file, ylabel;
  std::vector<int> columns;  // 0-based
};

// Plots of q, u, τ, contact forces, tracking errors and energy (one SVG each) through one
// gnuplot script (kept next to the plots so that they can be re-made or restyled).
// Returns the SVG files made; `note` says why none were made.
std::vector<std::string> make_plots(const std::string& log_path, const fs::path& dir,
                                    std::string& note) {
  std::vector<std::string> made;
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) {
    note = "gnuplot not found: plots skipped (install gnuplot-nox)";
    return made;
  }
  const std::vector<std::string> cols = csv_header(log_path);
  std::vector<PlotGroup> groups{{"q.svg", "q [rad or m]", {}},
                                {"u.svg", "u [rad/s or m/s]", {}},
                                {"tau.svg", "tau [N m or N]", {}},
                                {"contact_force.svg", "contact force [N]", {}},
                                {"error.svg", "controller error", {}},
                                {"energy.svg", "energy, work [J]", {}}};
  for (std::size_t i = 1; i < cols.size(); ++i) {
    const std::string& c = cols[i];
    auto starts = [&](const char* p) { return c.rfind(p, 0) == 0; };
    if (starts("q:")) groups[0].columns.push_back(static_cast<int>(i));
    else if (starts("u:")) groups[1].columns.push_back(static_cast<int>(i));
    else if (starts("tau:")) groups[2].columns.push_back(static_cast<int>(i));
    else if (starts("F:")) groups[3].columns.push_back(static_cast<int>(i));
    else if (starts("ctrl:error")) groups[4].columns.push_back(static_cast<int>(i));
    else if (c == "energy" || c == "work") groups[5].columns.push_back(static_cast<int>(i));
  }
  fs::create_directories(dir);
  const fs::path script = dir / "plots.gp";
  std::ofstream gp(script);
  gp << "# made by `rodyn sim`; re-run with: gnuplot " << script.string() << "\n"
     << "set datafile separator ','\nset termoption noenhanced\nset grid\n"
     << "set key outside right\nset xlabel 't [s]'\n";
  for (const PlotGroup& g : groups) {
    if (g.columns.empty()) continue;
    const fs::path out = dir / g.file;
    gp << "set terminal svg size 960,540 dynamic background rgb 'white'\n"
       << "set output " << quote(out.string()) << "\nset ylabel " << quote(g.ylabel) << "\nplot ";
    for (std::size_t k = 0; k < g.columns.size(); ++k) {
      if (k > 0) gp << ", \\\n     ";
      gp << quote(log_path) << " using 1:" << g.columns[k] + 1 << " skip 1 with lines title "
         << quote(cols[g.columns[k]]);
    }
    gp << "\nunset output\n";
    made.push_back(out.string());
  }
  gp.close();
  const std::string cmd = "gnuplot " + quote(script.string()) + " > " +
                          quote((dir / "gnuplot.log").string()) + " 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    note = "gnuplot failed (see " + (dir / "gnuplot.log").string() + ")";
    made.clear();
  }
  return made;
}

}  // namespace

int sim_command(const SimOptions& opt) {
  Scenario sc = load_scenario(opt.scenario);
  if (opt.duration > 0.0) {
    if (!(opt.duration >= sc.options.dt))
      throw ParseError(sc.source + ": --duration " + std::to_string(opt.duration) +
                       " is shorter than dt");
    sc.options.duration = opt.duration;
  }
  std::unique_ptr<Controller> controller = make_scenario_controller(sc);
  Simulator sim(sc.model, *controller, sc.environment, sc.options);
  try {
    sim.reset(sc.q0, sc.u0);
  } catch (const Error& e) {
    throw ParseError(sc.source + ": initial: " + e.what());
  }

  const fs::path out_dir = opt.out.empty() ? fs::path(sc.name + "_out") : fs::path(opt.out);
  fs::create_directories(out_dir);
  const std::string log_path = fs::absolute(out_dir / sc.outputs.log_file).string();

  ProgressBar bar(!opt.quiet && isatty(fileno(stdout)) != 0);
  SimulationResult r;
  {
    std::unique_ptr<Logger> log;
    if (sc.outputs.log) log = std::make_unique<CsvLogger>(log_path);
    else log = std::make_unique<MemoryLogger>();  // discarded
    r = sim.run(*log, [&](double t, double T) { bar.update(t, T); });
  }
  bar.finish();

  const bool ok = r.status == SimulationStatus::Completed;
  std::string hint;
  if (!ok)
    hint = "scenario settings: dt = " + [&] { std::ostringstream d; d << sc.options.dt; return d.str(); }() +
           ", integrator = " + to_string(sc.options.integrator) +
           " (change 'dt' or 'integrator', or the stiffness/gains named above)";

  // plots
  std::vector<std::string> plots;
  std::string plot_note;
  if (opt.no_plots || !sc.outputs.plots) plot_note = "plots disabled";
  else if (!sc.outputs.log) plot_note = "no log (outputs.log: false): no plots";
  else plots = make_plots(log_path, fs::absolute(out_dir / "plots"), plot_note);

  // summary
  const double E0 = r.energy_initial;
  const double rel_drift = r.energy_max_drift / std::max(1e-12, std::abs(E0));
  nlohmann::json j;
  j["scenario"] = fs::absolute(sc.source).string();
  j["name"] = sc.name;
  j["model"] = sc.model_path;
  j["controller"] = controller->name();
  j["status"] = to_string(r.status);
  j["message"] = r.message;
  if (!hint.empty()) j["hint"] = hint;
  j["duration_s"] = sc.options.duration;
  j["t_end_s"] = r.t_end;
  j["steps"] = r.steps;
  j["dt_s"] = sc.options.dt;
  j["integrator"] = to_string(sc.options.integrator);
  j["wall_time_s"] = r.wall_time_s;
  j["real_time_factor"] = r.real_time_factor();
  j["max_abs_tau"] = r.max_abs_tau;
  j["saturation_time_s"] = r.saturation_time;
  j["energy"] = {{"initial_J", r.energy_initial},
                 {"final_J", r.energy_final},
                 {"actuation_work_J", r.work_actuation},
                 {"max_gain_J", r.energy_max_gain},
                 {"max_drift_J", r.energy_max_drift},
                 {"passive", r.passive}};
  if (r.passive) j["energy"]["relative_drift"] = rel_drift;
  nlohmann::json tr = nlohmann::json::array();
  for (const TrackingStatistic& t : r.tracking)
    tr.push_back({{"name", t.name}, {"rms", t.rms}, {"max_abs", t.max_abs}});
  j["tracking"] = tr;
  // tracking after the transient (diagnostics "settled_rms_X"/"settled_max_X" of the
  // scenario controllers, accumulated over t >= controller.settle_time)
  std::vector<Diagnostic> diag;
  controller->diagnostics(diag);
  nlohmann::json settled = nlohmann::json::array();
  for (const Diagnostic& d : diag) {
    if (d.first.rfind("settled_rms_", 0) != 0) continue;
    const std::string x = d.first.substr(12);
    double mx = 0.0;
    for (const Diagnostic& e : diag)
      if (e.first == "settled_max_" + x) mx = e.second;
    settled.push_back({{"name", "error_" + x}, {"rms", d.second}, {"max_abs", mx}});
  }
  for (const Diagnostic& d : diag)
    if (d.first == "limit_active_time") j["controller_limit_time_s"] = d.second;
  if (!settled.empty()) {
    j["tracking_settled"] = settled;
    j["settle_time_s"] = sc.controller.get("settle_time", 0.0);
  }
  j["outputs"] = {{"directory", fs::absolute(out_dir).string()},
                  {"log", sc.outputs.log ? log_path : ""},
                  {"plots", plots}};
  if (!plot_note.empty()) j["outputs"]["plots_note"] = plot_note;
  if (sc.outputs.summary) write_file_atomic((out_dir / "summary.json").string(), j.dump(2) + "\n");

  if (!opt.quiet) {
    auto row = [](const std::string& k, const std::string& v) {
      std::printf("  %-22s %s\n", k.c_str(), v.c_str());
    };
    char buf[128];
    std::printf("rodyn sim: %s (%s, controller %s)\n", sc.name.c_str(), sc.model_path.c_str(),
                controller->name().c_str());
    row("status", to_string(r.status));
    std::snprintf(buf, sizeof buf, "%.6g s of %.6g s", r.t_end, sc.options.duration);
    row("simulated", buf);
    std::snprintf(buf, sizeof buf, "%ld (dt = %g s, %s)", r.steps, sc.options.dt,
                  to_string(sc.options.integrator));
    row("steps", buf);
    std::snprintf(buf, sizeof buf, "%.3g s (real-time factor %.3g)", r.wall_time_s, r.real_time_factor());
    row("wall time", buf);
    std::snprintf(buf, sizeof buf, "%.6g", r.max_abs_tau);
    row("max |tau|", buf);
    std::snprintf(buf, sizeof buf, "%.6g s", r.saturation_time);
    row("saturation time", buf);
    if (r.passive) {
      std::snprintf(buf, sizeof buf, "%.3g J (relative %.3g)", r.energy_max_drift, rel_drift);
      row("energy drift (passive)", buf);
    } else {
      std::snprintf(buf, sizeof buf, "%.3g J (E - E0 - W_act, max)", r.energy_max_gain);
      row("energy gain", buf);
    }
    for (const TrackingStatistic& t : r.tracking) {
      std::snprintf(buf, sizeof buf, "RMS %.4g, max %.4g", t.rms, t.max_abs);
      row("tracking " + t.name, buf);
    }
    for (const auto& t : settled) {
      std::snprintf(buf, sizeof buf, "RMS %.4g, max %.4g (t >= %g s)", t["rms"].get<double>(),
                    t["max_abs"].get<double>(), sc.controller.get("settle_time", 0.0));
      row("settled " + t["name"].get<std::string>(), buf);
    }
    row("log", sc.outputs.log ? log_path : "(none)");
    row("plots", plots.empty() ? plot_note : std::to_string(plots.size()) + " SVG in " +
                                                 fs::absolute(out_dir / "plots").string());
    if (!ok) {
      row("stopped", r.message);
      row("hint", hint);
    }
  }
  if (!ok) {
    std::cerr << "rodyn: simulation stopped: " << r.message << "\n  " << hint
              << "\n  the log up to that point is in " << log_path << "\n";
    return 1;
  }
  return 0;
}

}  // namespace cli
}  // namespace rodyn
