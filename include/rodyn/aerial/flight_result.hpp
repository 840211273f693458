#pragma once
/// Outcome of an aerial-vehicle simulation run (multirotor or fixed wing): status, timing,
/// tracking statistics and actuator figures, in the same terms as the robot simulator's
/// SimulationResult (sim/simulator.hpp) so that `rodyn sim` and `rodyn demo` report both alike.

#include <string>
#include <vector>

#include "rodyn/sim/simulator.hpp"

namespace rodyn {

/// Result of a flight run. A stop is never silent: `message` names the time and the cause.
struct FlightResult {
  SimulationStatus status = SimulationStatus::Running;
  double t_end = 0.0;         ///< time of the last valid (or offending) state, s
  long steps = 0;
  std::string message;
  double wall_time_s = 0.0;
  /// Tracking errors ("error_position" m, "error_yaw" rad, "error_altitude" m, ...): RMS and
  /// max |·| over the steps with t ≥ settle_time.
  std::vector<TrackingStatistic> tracking;
  double settle_time = 0.0;   ///< start of the tracking statistics, s
  double saturation_time = 0.0;  ///< simulated time with the actuators saturated, s
  double max_actuator = 0.0;  ///< max rotor speed (rad/s) or max |control| (fixed wing)
  std::vector<std::pair<std::string, double>> figures;  ///< vehicle-specific named figures
  double real_time_factor() const { return wall_time_s > 0.0 ? t_end / wall_time_s : 0.0; }
};

/// RMS / max accumulator of one tracked error.
struct ErrorAccumulator {
  std::string name;
  double sum_sq = 0.0, max_abs = 0.0;
  long n = 0;
  void add(double e) {
    const double a = e < 0.0 ? -e : e;
    sum_sq += a * a;
    max_abs = a > max_abs ? a : max_abs;
    ++n;
  }
  TrackingStatistic statistic() const;
};

}  // namespace rodyn
