#pragma once
// Output helpers shared by `rodyn sim` for robots and for aerial vehicles: the terminal
// progress bar, the gnuplot plots of a CSV log and the printed summary table.

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "rodyn/io/summary.hpp"

namespace rodyn {
namespace cli {

/// A progress bar on stdout, redrawn at most every 100 ms (only when enabled: a terminal).
class ProgressBar {
 public:
  explicit ProgressBar(bool enabled) : enabled_(enabled) {}
  void update(double t, double duration);
  void finish();

 private:
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point last_{};
};

/// One plot: the log columns whose names start with one of `prefixes` (or equal one of them).
struct PlotSpec {
  std::string file;  ///< SVG name, e.g. "q.svg"
  std::string ylabel;
  std::vector<std::string> prefixes;
};

/// Plots of the log's columns (one SVG per spec with at least one column) through one gnuplot
/// script kept next to them (plots.gp, to re-make or restyle). Returns the SVG files made;
/// `note` says why none were made (gnuplot missing or failing).
std::vector<std::string> make_plots(const std::string& log_path, const std::filesystem::path& dir,
                                    const std::vector<PlotSpec>& specs, std::string& note);

/// The summary table on stdout: status, time, steps, wall time, the system's figures,
/// tracking (whole run and settled), flags, outputs, and after a stop its cause and hint.
void print_summary(const RunSummary& summary);

}  // namespace cli
}  // namespace rodyn
