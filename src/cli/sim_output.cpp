#include "cli/sim_output.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace rodyn {
namespace cli {

namespace fs = std::filesystem;

void ProgressBar::update(double t, double duration) {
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

void ProgressBar::finish() {
  if (drawn_) std::printf("\n");
}

namespace {

std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::vector<std::string> csv_header(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> cols;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) cols.push_back(c);
  return cols;
}

}  // namespace

std::vector<std::string> make_plots(const std::string& log_path, const fs::path& dir,
                                    const std::vector<PlotSpec>& specs, std::string& note) {
  std::vector<std::string> made;
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) {
    note = "gnuplot not found: plots skipped (install gnuplot-nox)";
    return made;
  }
  const std::vector<std::string> cols = csv_header(log_path);
  std::vector<std::vector<int>> columns(specs.size());
  for (std::size_t i = 1; i < cols.size(); ++i)
    for (std::size_t g = 0; g < specs.size(); ++g) {
      const bool match =
          std::any_of(specs[g].prefixes.begin(), specs[g].prefixes.end(),
                      [&](const std::string& p) { return cols[i].rfind(p, 0) == 0; });
      if (match) {
        columns[g].push_back(static_cast<int>(i));
        break;
      }
    }
  fs::create_directories(dir);
  const fs::path script = dir / "plots.gp";
  std::ofstream gp(script);
  gp << "# made by `rodyn sim`; re-run with: gnuplot " << script.string() << "\n"
     << "set datafile separator ','\nset termoption noenhanced\nset grid\n"
     << "set key outside right\nset xlabel 't [s]'\n";
  for (std::size_t g = 0; g < specs.size(); ++g) {
    if (columns[g].empty()) continue;
    const fs::path out = dir / specs[g].file;
    gp << "set terminal svg size 960,540 dynamic background rgb 'white'\n"
       << "set output " << quote(out.string()) << "\nset ylabel " << quote(specs[g].ylabel)
       << "\nplot ";
    for (std::size_t k = 0; k < columns[g].size(); ++k) {
      if (k > 0) gp << ", \\\n     ";
      gp << quote(log_path) << " using 1:" << columns[g][k] + 1 << " skip 1 with lines title "
         << quote(cols[columns[g][k]]);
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

void print_summary(const RunSummary& s) {
  const RunResult& r = s.run;
  auto row = [](const std::string& k, const std::string& v) {
    std::printf("  %-24s %s\n", k.c_str(), v.c_str());
  };
  char buf[192];
  const std::string system = s.system == "robot" ? s.model : s.system + " " + s.model;
  std::printf("rodyn sim: %s (%s, controller %s)\n", s.name.c_str(), system.c_str(),
              s.controller.c_str());
  row("status", to_string(r.status));
  std::snprintf(buf, sizeof buf, "%.6g s of %.6g s", r.t_end, s.duration);
  row("simulated", buf);
  std::snprintf(buf, sizeof buf, "%ld (dt = %g s, %s)", r.steps, s.dt, s.integrator.c_str());
  row("steps", buf);
  std::snprintf(buf, sizeof buf, "%.3g s (real-time factor %.3g)", r.wall_time_s,
                r.real_time_factor());
  row("wall time", buf);
  if (s.max_abs_tau) {
    std::snprintf(buf, sizeof buf, "%.6g", *s.max_abs_tau);
    row("max |tau|", buf);
  }
  if (s.max_actuator) {
    std::snprintf(buf, sizeof buf, "%.6g %s", *s.max_actuator, s.max_actuator_unit.c_str());
    row("max actuator", buf);
  }
  std::snprintf(buf, sizeof buf, "%.6g s", r.saturation_time);
  row("saturation time", buf);
  if (s.energy && s.energy->passive) {
    std::snprintf(buf, sizeof buf, "%.3g J (relative %.3g)", s.energy->max_drift,
                  s.energy->relative_drift());
    row("energy drift (passive)", buf);
  } else if (s.energy) {
    std::snprintf(buf, sizeof buf, "%.3g J (E - E0 - W_act, max)", s.energy->max_gain);
    row("energy gain", buf);
  }
  for (const TrackingStatistic& t : r.tracking) {
    std::snprintf(buf, sizeof buf, "RMS %.4g, max %.4g %s", t.rms, t.max_abs, t.unit.c_str());
    row("tracking " + t.name, buf);
  }
  for (const TrackingStatistic& t : r.tracking) {
    std::snprintf(buf, sizeof buf, "RMS %.4g, max %.4g %s (t >= %g s)", t.settled_rms,
                  t.settled_max_abs, t.unit.c_str(), r.settle_time);
    row("settled " + t.name, buf);
  }
  for (const FlagStatistic& f : r.flags) {
    std::snprintf(buf, sizeof buf, "%.6g s", f.active_time);
    row("active " + f.name, buf);
  }
  for (const RunFigure& f : r.figures) {
    std::snprintf(buf, sizeof buf, "%.6g %s", f.value, f.unit.c_str());
    row(f.name, buf);
  }
  row("log", s.outputs.log.empty() ? "(none)" : s.outputs.log);
  row("plots", s.outputs.plots.empty() ? s.outputs.plots_note
                                       : std::to_string(s.outputs.plots.size()) + " SVG in " +
                                             s.outputs.directory + "/plots");
  if (!s.completed()) {
    row("stopped", r.message);
    row("hint", s.hint);
  }
}

}  // namespace cli
}  // namespace rodyn
