#pragma once
// The logged run loop shared by MultirotorFlight and FixedWingFlight: a row for the initial
// state, every log_every steps and the final (or offending) state; progress every 64 steps;
// log.end() also when an exception escapes. It also fills the run's status (Completed unless
// a step stopped it), end time, step count and wall time.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "rodyn/aerial/flight_result.hpp"
#include "rodyn/sim/logger.hpp"
#include "rodyn/sim/simulator.hpp"

namespace rodyn {
namespace flight {

/// x with 6 significant digits, for the messages of a stopped run.
inline std::string format_number(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}

/// step() → SimulationStatus, steps() → steps taken, t() → time, fill(double*) → one row.
template <class Step, class Steps, class Time, class Fill>
void run_logged(Logger& log, const std::vector<std::string>& columns, double duration, double dt,
                int log_every, Step step, Steps steps, Time t, Fill fill,
                const std::function<void(double, double)>& progress, FlightResult& result) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<double> row(columns.size());
  log.begin(columns);
  struct EndLog {
    Logger& l;
    ~EndLog() { l.end(); }
  } end_log{log};
  const long n_steps = static_cast<long>(std::ceil(duration / dt - 1e-9));
  fill(row.data());
  log.row(row.data());
  bool logged_last = true;
  while (steps() < n_steps) {
    const SimulationStatus s = step();
    logged_last = false;
    if (s != SimulationStatus::Running || steps() % log_every == 0 || steps() == n_steps) {
      fill(row.data());
      log.row(row.data());
      logged_last = true;
    }
    if (s != SimulationStatus::Running) break;
    if (progress && steps() % 64 == 0) progress(t(), duration);
  }
  if (!logged_last) {
    fill(row.data());
    log.row(row.data());
  }
  if (progress) progress(t(), duration);
  if (result.status == SimulationStatus::Running) result.status = SimulationStatus::Completed;
  result.t_end = t();
  result.steps = steps();
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace flight
}  // namespace rodyn
