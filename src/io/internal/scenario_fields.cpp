// Fields shared by robot and flight scenarios (src/io/internal/scenario_fields.hpp).
#include "io/internal/scenario_fields.hpp"

#include <cmath>
#include <filesystem>
#include <string>

namespace rodyn {
namespace internal {

std::string resolve_path(const std::string& base_dir, const std::string& p) {
  const std::filesystem::path path(p);
  if (path.is_absolute() || base_dir.empty()) return p;
  return (std::filesystem::path(base_dir) / path).lexically_normal().string();
}

double positive(const ConfigNode& n, bool allow_zero) {
  const double x = n.as_double();
  if (!std::isfinite(x) || x < 0.0 || (!allow_zero && x == 0.0))
    n.fail(std::string("expected a finite value ") + (allow_zero ? ">= 0" : "> 0") + ", got " +
           n.as_string());
  return x;
}

double positive_or(const ConfigNode& n, double fallback, bool allow_zero) {
  return n.is_null() ? fallback : positive(n, allow_zero);
}

void parse_duration_and_dt(const ConfigNode& r, RunOptions& o) {
  o.duration = positive(r.at("duration"), true);  // required: at() throws naming it
  if (r.has("dt")) o.dt = positive(r.at("dt"));
  if (o.duration > 0.0 && o.dt > o.duration)
    r.at("dt").fail("dt = " + r.at("dt").as_string() + " s is longer than the duration");
}

void parse_log_every(const ConfigNode& n, RunOptions& o) {
  if (!n.has("log_every")) return;
  o.log_every = n.at("log_every").as_int();
  if (o.log_every < 1) n.at("log_every").fail("expected an integer >= 1");
}

ScenarioOutputs parse_outputs(const ConfigNode& out) {
  ScenarioOutputs s;
  out.check_keys({"log", "log_file", "summary", "plots"});
  s.log = out.get("log", s.log);
  s.log_file = out.get("log_file", s.log_file);
  s.summary = out.get("summary", s.summary);
  s.plots = out.get("plots", s.plots);
  return s;
}

}  // namespace internal
}  // namespace rodyn
