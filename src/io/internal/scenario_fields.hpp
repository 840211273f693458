#pragma once
// The fields robot and flight scenario files share (src/io/scenario.cpp,
// src/io/flight_scenario.cpp): numbers, the run settings and the outputs block, parsed once.

#include <string>

#include "rodyn/io/config_node.hpp"
#include "rodyn/io/scenario.hpp"
#include "rodyn/sim/run.hpp"

namespace rodyn {
namespace internal {

/// A path of the file relative to its folder `base_dir` (absolute paths, and any path when
/// base_dir is empty, as given), lexically normalized.
std::string resolve_path(const std::string& base_dir, const std::string& path);

/// n as a finite number > 0 (≥ 0 with allow_zero); else ParseError naming the field.
double positive(const ConfigNode& n, bool allow_zero = false);
/// Same; `fallback` when n is absent (Null).
double positive_or(const ConfigNode& n, double fallback, bool allow_zero = false);

/// `duration` (required, ≥ 0) and `dt` (> 0, not longer than the duration) of a scenario map.
void parse_duration_and_dt(const ConfigNode& root, RunOptions& options);
/// `log_every` (an integer ≥ 1) from `n` when present.
void parse_log_every(const ConfigNode& n, RunOptions& options);
/// The `outputs` map {log, log_file, summary, plots}; defaults where absent.
ScenarioOutputs parse_outputs(const ConfigNode& n);

}  // namespace internal
}  // namespace rodyn
