// The logged run loop of every fixed-step system (include/rodyn/sim/run.hpp).
#include "rodyn/sim/run.hpp"

#include <chrono>
#include <cmath>

#include "rodyn/core/check.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/core/format.hpp"

namespace rodyn {

long RunOptions::step_count() const { return static_cast<long>(std::ceil(duration / dt - 1e-9)); }

void check_run_options(const RunOptions& o, const std::string& who) {
  if (!(o.dt > 0.0) || !std::isfinite(o.dt))
    throw DomainError(who + ".dt: expected a finite step > 0, got " + format_number(o.dt));
  if (!(o.duration >= 0.0) || !std::isfinite(o.duration))
    throw DomainError(who + ".duration: expected a finite value >= 0, got " +
                      format_number(o.duration));
  if (o.log_every < 1)
    throw DomainError(who + ".log_every: expected >= 1, got " + std::to_string(o.log_every));
  check_nonnegative(who + ".settle_time", o.settle_time);
}

const char* to_string(RunStatus status) {
  switch (status) {
    case RunStatus::Running: return "running";
    case RunStatus::Completed: return "completed";
    case RunStatus::Diverged: return "diverged";
    case RunStatus::ControllerError: return "controller_error";
    case RunStatus::Failed: return "failed";
  }
  return "?";
}

RunStatus RunResult::stop(RunStatus s, double t, long step, const std::string& cause) {
  status = s;
  t_end = t;
  steps = step;
  message = "t = " + format_number(t) + " s (step " + std::to_string(step) + "): " + cause;
  return s;
}

double RunResult::figure(const std::string& name) const {
  for (const RunFigure& f : figures)
    if (f.name == name) return f.value;
  std::string known;
  for (const RunFigure& f : figures) known += (known.empty() ? "" : ", ") + f.name;
  throw NameError("run result: no figure '" + name + "' (known: " + known + ")");
}

namespace {

// advance() with the saturation time of the held command: Σ dt over the steps taken with an
// actuator saturated (zero-order hold of the prepared command).
RunStatus advance_counted(SteppedSystem& system) {
  const bool saturated = system.saturated();
  const long before = system.steps();
  const RunStatus s = system.advance();
  if (saturated && system.steps() > before)
    system.run_result().saturation_time += system.run_options().dt;
  return s;
}

}  // namespace

RunStatus SteppedSystem::step() {
  if (run_result().status != RunStatus::Running) return run_result().status;
  const RunStatus s = prepare();
  if (s != RunStatus::Running) return s;
  return advance_counted(*this);
}

const RunResult& run_logged(SteppedSystem& system, Logger& log,
                            const std::function<void(double, double)>& progress) {
  const auto wall0 = std::chrono::steady_clock::now();
  const RunOptions& o = system.run_options();
  const long n = o.step_count();
  const std::vector<std::string> columns = system.columns();
  std::vector<double> row(columns.size(), 0.0);
  const std::vector<DiagnosticSpec> specs = system.diagnostic_specs();
  Eigen::VectorXd values = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(specs.size()));
  DiagnosticStatistics stats;
  stats.set_up(specs, o.settle_time);
  RunResult& r = system.run_result();

  // set-up done: the loop below allocates nothing of its own
  struct EndLog {
    Logger& log;
    bool ended = false;
    void end() {
      if (!ended) log.end();
      ended = true;
    }
    ~EndLog() { end(); }
  } end_log{log};
  log.begin(columns);
  auto write_row = [&]() {
    system.fill_row(row.data());
    log.row(row.data());
  };

  // row k: state k with the command prepared there; after a failed step the offending state
  RunStatus s = r.status;
  while (s == RunStatus::Running) {
    s = system.prepare();
    if (s != RunStatus::Running) {
      write_row();
      break;
    }
    if (stats.wanted()) {
      system.diagnostic_values(values);
      stats.sample(system.t(), values);
    }
    if (system.steps() % o.log_every == 0 || system.steps() >= n) write_row();
    if (system.steps() >= n) break;
    s = advance_counted(system);
    if (s != RunStatus::Running) write_row();
    if (progress && system.steps() % 64 == 0) progress(system.t(), o.duration);
  }
  end_log.end();  // the log is complete before the summary below (which builds strings)

  if (s == RunStatus::Running) {
    r.status = RunStatus::Completed;
    r.t_end = system.t();
    r.steps = system.steps();
    r.message = "completed " + std::to_string(r.steps) + " steps to t = " + format_number(r.t_end) +
                " s";
  }
  if (progress) progress(system.t(), o.duration);
  r.settle_time = o.settle_time;
  r.tracking = stats.tracking();
  r.flags = stats.flags();
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

}  // namespace rodyn
