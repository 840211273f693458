// `rodyn demo [--out DIR] [--quick] [--scenarios DIR]`: runs the default example scenarios
// (examples/sim) one after the other through `rodyn sim`, then prints one summary table.

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "rodyn/core/error.hpp"

namespace rodyn {
namespace cli {

namespace {

namespace fs = std::filesystem;

struct DemoScenario {
  const char* file;
  double quick_duration;  // s, the --quick duration (0: the scenario's own)
};

// The default set, in order (a missing file is reported, not fatal).
const DemoScenario kScenarios[] = {
    {"double_pendulum_swing.yaml", 2.0}, {"panda_pd_gravity.yaml", 1.0},
    {"panda_computed_torque.yaml", 1.0}, {"panda_osc_circle.yaml", 2.0},
    {"panda_hybrid_table.yaml", 2.0},    {"ur5_qp_torque_limits.yaml", 1.0},
    {"quadrotor_figure8.yaml", 4.0},     {"hexa_motor_failure.yaml", 4.0},
    {"aerosonde_autopilot.yaml", 20.0},  {"box_incline.yaml", 0.5},
    {"anymal_drop.yaml", 0.5},           {"solo12_stand_pd.yaml", 1.0},
    {"box_off_a_step.yaml", 1.0},        {"anymal_wbc.yaml", 1.0},
    {"talos_wbc_squat.yaml", 0.5},       {"anymal_trot.yaml", 1.5},
    {"solo12_trot.yaml", 1.5},
};

bool has_scenarios(const fs::path& dir) {
  std::error_code ec;
  return fs::exists(dir / kScenarios[0].file, ec);
}

// --scenarios, else $RODYN_SCENARIOS, else ./examples/sim, else examples/sim in a folder above
// the executable (the build tree lies inside or next to the source tree), else the compiled-in
// source tree (RODYN_SOURCE_DIR when the build defines it).
fs::path find_scenarios(const std::string& given) {
  if (!given.empty()) {
    if (!has_scenarios(given))
      throw ParseError("--scenarios " + given + ": no " + kScenarios[0].file + " there");
    return fs::path(given);
  }
  std::vector<fs::path> tried;
  if (const char* env = std::getenv("RODYN_SCENARIOS")) tried.emplace_back(env);
  tried.emplace_back(fs::path("examples") / "sim");
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec)
    for (fs::path p = exe.parent_path(); !p.empty() && p != p.root_path(); p = p.parent_path())
      tried.push_back(p / "examples" / "sim");
#ifdef RODYN_SOURCE_DIR
  tried.push_back(fs::path(RODYN_SOURCE_DIR) / "examples" / "sim");
#endif
  for (const fs::path& p : tried)
    if (has_scenarios(p)) return fs::absolute(p);
  std::string list;
  for (const fs::path& p : tried) list += "\n  " + p.string();
  throw ParseError("cannot find the demo scenarios (examples/sim); give --scenarios DIR. Tried:" +
                   list);
}

std::string num(double x, const char* f = "%.3g") {
  if (!std::isfinite(x)) return "-";
  char b[64];
  std::snprintf(b, sizeof b, f, x);
  return b;
}

struct Row {
  std::string scenario, controller, status, steps, rms, max_err, max_tau, sat, drift, rtf, note;
};

}  // namespace

int demo_command(const DemoOptions& opt) {
  const fs::path dir = find_scenarios(opt.scenarios);
  const fs::path out = fs::absolute(opt.out);
  fs::create_directories(out);
  std::printf("rodyn demo: scenarios from %s%s\n", dir.string().c_str(),
              opt.quick ? " (quick: shortened runs, no plots)" : "");

  std::vector<Row> rows;
  bool all_ok = true;
  for (const DemoScenario& s : kScenarios) {
    const fs::path file = dir / s.file;
    const std::string stem = fs::path(s.file).stem().string();
    Row row;
    row.scenario = stem;
    if (!fs::exists(file)) {
      row.status = "missing";
      row.note = file.string() + " not found";
      rows.push_back(row);
      all_ok = false;
      continue;
    }
    SimOptions so;
    so.scenario = file.string();
    so.out = (out / stem).string();
    so.quiet = true;
    so.no_plots = opt.no_plots || opt.quick;
    if (opt.quick) so.duration = s.quick_duration;
    std::printf("  running %-28s ...", stem.c_str());
    std::fflush(stdout);
    int rc = 0;
    RunSummary sum;  // the run's summary, kept in memory (summary.json is for the user)
    bool have_summary = false;
    so.summary = &sum;
    try {
      rc = sim_command(so);
      have_summary = !sum.name.empty();
    } catch (const std::exception& e) {
      row.status = "error";
      row.note = e.what();
      rows.push_back(row);
      all_ok = false;
      std::printf(" error\n");
      continue;
    }
    if (rc != 0) all_ok = false;
    if (!have_summary) {
      row.status = rc == 0 ? "completed" : "stopped";
      row.note = "no summary";
      rows.push_back(row);
      std::printf(" %s\n", row.status.c_str());
      continue;
    }
    const RunResult& r = sum.run;
    row.controller = sum.controller;
    if (sum.system != "robot") row.controller += " (" + sum.model + ")";
    row.status = to_string(r.status);
    row.steps = std::to_string(r.steps);
    // tracking: the settled statistics (after the transient), the first error declared; its
    // unit says what is tracked (m, rad, N)
    row.rms = row.max_err = "-";
    if (!r.tracking.empty()) {
      const TrackingStatistic& t = r.tracking.front();
      row.rms = num(t.settled_rms);
      row.max_err = num(t.settled_max_abs) + " (" + (t.unit.empty() ? t.name : t.unit) + ")";
      for (const TrackingStatistic& e : r.tracking)
        if (e.unit == "N") row.note = e.name + " RMS " + num(e.settled_rms) + " N";
    }
    row.max_tau = sum.max_actuator ? num(*sum.max_actuator, "%.4g") + " (act)"  // aerial
                                   : num(sum.max_abs_tau.value_or(0.0), "%.4g");
    row.sat = num(r.saturation_time, "%.3g");
    for (const FlagStatistic& f : r.flags)  // conditions inside the controller (QP limits)
      if (f.active_time > 0.0) row.sat += " (" + f.name + " " + num(f.active_time, "%.3g") + ")";
    if (sum.energy)
      row.drift = sum.energy->passive ? num(sum.energy->relative_drift()) + " rel"
                                      : num(sum.energy->max_gain) + " J gain";
    else row.drift = "-";
    row.rtf = num(r.real_time_factor());
    if (rc != 0) row.note = r.message;
    rows.push_back(row);
    std::printf(" %s (%s steps, %.2f s wall)\n", row.status.c_str(), row.steps.c_str(),
                r.wall_time_s);
  }

  // table
  const std::vector<std::string> head{"scenario", "controller", "status",  "steps",  "RMS err",
                                      "max err",  "max|tau|",   "sat [s]", "energy", "RTF"};
  std::vector<std::vector<std::string>> cells;
  for (const Row& r : rows)
    cells.push_back({r.scenario, r.controller, r.status, r.steps, r.rms, r.max_err, r.max_tau,
                     r.sat, r.drift, r.rtf});
  std::vector<std::size_t> w(head.size());
  for (std::size_t c = 0; c < head.size(); ++c) {
    w[c] = head[c].size();
    for (const auto& r : cells) w[c] = std::max(w[c], r[c].size());
  }
  auto line = [&](const std::vector<std::string>& r) {
    std::string s;
    for (std::size_t c = 0; c < r.size(); ++c) {
      s += r[c] + std::string(w[c] - r[c].size(), ' ');
      if (c + 1 < r.size()) s += "  ";
    }
    std::printf("%s\n", s.c_str());
  };
  std::printf("\n");
  line(head);
  std::size_t total = 0;
  for (std::size_t c : w) total += c + 2;
  std::printf("%s\n", std::string(total - 2, '-').c_str());
  for (const auto& r : cells) line(r);
  std::printf(
      "\nRMS/max err: tracking error after the controller's settle_time (m, rad or N, "
      "see the name); energy: relative drift of passive runs, else max E - E0 - W_act; "
      "RTF: real-time factor; (act): max rotor speed [rad/s] or max throttle of an aerial run.\n");
  for (const Row& r : rows)
    if (!r.note.empty()) std::printf("  %s: %s\n", r.scenario.c_str(), r.note.c_str());
  std::printf("logs, summaries and plots: %s/<scenario>/\n", out.string().c_str());
  return all_ok ? 0 : 1;
}

}  // namespace cli
}  // namespace rodyn
