#pragma once
/// The fixed-step run shared by every simulated system — robots (sim/simulator.hpp),
/// multirotors and fixed wings (aerial/) — its options, status, result and one logged loop:
///   for k = 0 … N (N = ⌈duration/dt⌉):  prepare(x_k) → log row k, statistics(x_k) → x_k+1 = advance(x_k)
/// `prepare` evaluates the controller at x_k (its command is held over the step: zero-order
/// hold) and `advance` integrates one dt and checks the new state.
/// Ref: Drake's Simulator / SimulatorStatus (the loop kept apart from the model and the printing).

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "rodyn/control/controller.hpp"
#include "rodyn/sim/diagnostic_statistics.hpp"
#include "rodyn/sim/logger.hpp"

namespace rodyn {

/// The settings every fixed-step run has.
struct RunOptions {
  double dt = 1e-3;          ///< fixed step h, s (> 0)
  double duration = 1.0;     ///< simulated time, s (≥ 0)
  int log_every = 1;         ///< a log row every n steps (the first and the last state always)
  double settle_time = 0.0;  ///< start of the settled tracking statistics, s (≥ 0)
  /// N = ⌈duration/dt⌉ (a duration within 1e-9 steps of a multiple of dt is that multiple).
  long step_count() const;
};

/// @throws DomainError "WHO: dt must be positive and finite, got -1" (and alike for duration,
///         log_every, settle_time)
void check_run_options(const RunOptions& options, const std::string& who);

enum class RunStatus {
  Running,          ///< the last step succeeded; more may follow
  Completed,        ///< the run reached its duration
  Diverged,         ///< non-finite state, runaway energy, a lost vehicle, a singular system
  ControllerError,  ///< the controller returned a command of the wrong size, non-finite, or threw
  Failed            ///< a rodyn::Error inside the dynamics (its message is kept)
};
/// "running", "completed", "diverged", "controller_error", "failed".
const char* to_string(RunStatus status);

/// A named figure of a run that only its kind of system has ("min_yaw_scale", ...).
struct RunFigure {
  std::string name;
  double value = 0.0;
  std::string unit;
};

/// Outcome of a run. A stop is never silent: `message` says when and why, in the one format
/// "t = 0.512 s (step 512): CAUSE" (stop()).
struct RunResult {
  RunStatus status = RunStatus::Running;
  double t_end = 0.0;  ///< time of the last valid (or the offending) state, s
  long steps = 0;      ///< steps taken
  std::string message;
  double wall_time_s = 0.0;      ///< run(): wall-clock time
  double settle_time = 0.0;      ///< start of the settled statistics, s
  double saturation_time = 0.0;  ///< simulated time with at least one actuator saturated, s
  std::vector<TrackingStatistic> tracking;  ///< one per TrackingError diagnostic
  std::vector<FlagStatistic> flags;         ///< one per Flag diagnostic
  std::vector<RunFigure> figures;           ///< the system's own figures
  /// simulated time / wall time (0 when wall_time_s = 0).
  double real_time_factor() const { return wall_time_s > 0.0 ? t_end / wall_time_s : 0.0; }
  /// Records a stop at (t, step): status, t_end, steps and message "t = T s (step N): CAUSE".
  RunStatus stop(RunStatus s, double t, long step, const std::string& cause);
  /// The figure called `name`; @throws NameError when there is none.
  double figure(const std::string& name) const;
};

/// A system the run loop steps. Implementations keep their state, time and result; the loop
/// keeps the log, the diagnostics' statistics, the saturation time and the wall clock.
class SteppedSystem {
 public:
  virtual ~SteppedSystem() = default;
  virtual double t() const = 0;
  virtual long steps() const = 0;
  virtual const RunOptions& run_options() const = 0;
  /// Evaluates the controller at the current state, once per state (a second call at the
  /// same state does nothing). Running, or the stop status (recorded in the result).
  virtual RunStatus prepare() = 0;
  /// Integrates one dt with the prepared command and checks the new state.
  virtual RunStatus advance() = 0;
  /// Whether an actuator is saturated under the prepared command.
  virtual bool saturated() const = 0;
  /// The log's column names and one row of them at the current state.
  virtual std::vector<std::string> columns() = 0;
  virtual void fill_row(double* row) = 0;
  /// The declared diagnostics (name, kind, unit) and their values at the current state, in
  /// that order; diagnostic_values() must not allocate once `values` has the right size.
  virtual std::vector<DiagnosticSpec> diagnostic_specs() = 0;
  virtual void diagnostic_values(Eigen::VectorXd& values) = 0;
  /// The result the loop completes (status, time, statistics).
  virtual RunResult& run_result() = 0;

  /// prepare() then advance(), counting the saturation time. Returns Running or the stop.
  RunStatus step();
};

/// Runs `system` from its current state to its duration or to the first failed step. Streams
/// a row to `log` for state 0, every log_every steps, the final state and, after a failed
/// step, the offending state (so the cause is in the log); log.end() also when an exception
/// escapes. The statistics follow the diagnostics' kinds, sampled at every prepared state:
/// TrackingError → RMS and max |·| (all, and over t ≥ settle_time), Flag → active time.
/// Between log.begin() and log.end() the loop allocates nothing of its own.
/// `progress(t, duration)` is called every 64 steps and at the end when set.
/// Returns the system's run_result(), completed (status Completed unless a step stopped it).
const RunResult& run_logged(SteppedSystem& system, Logger& log,
                            const std::function<void(double, double)>& progress = {});

}  // namespace rodyn
