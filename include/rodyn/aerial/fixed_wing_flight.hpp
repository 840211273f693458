#pragma once
/// Closed-loop (or open-loop) fixed-wing flight: the 6-DoF equations of fixed_wing_dynamics.hpp
/// (quaternion attitude, RK4) flown from a trim by the successive-loop-closure autopilot with
/// timed command changes, or with the trim controls held (open loop), at a fixed dt:
///   δ = autopilot(t, x, cmd(t))  (or δ = δ*),   x ← RK4(f, x, δ, dt)   (zero-order hold)
/// Axes: the aircraft runs in NED / FRD (fixed_wing.hpp); the log reports rodyn's world frame
/// (z up, world = P·NED, P = diag(1, −1, −1)) next to the aircraft quantities.
/// Ref: fixed_wing_dynamics.hpp, fixed_wing_autopilot.hpp, fixed_wing_trim.hpp.

#include <functional>
#include <limits>
#include <vector>

#include "rodyn/aerial/fixed_wing_autopilot.hpp"
#include "rodyn/aerial/fixed_wing_dynamics.hpp"
#include "rodyn/aerial/fixed_wing_trim.hpp"
#include "rodyn/aerial/flight_result.hpp"
#include "rodyn/sim/logger.hpp"

namespace rodyn {

/// A command change from time t on; NaN fields keep the previous value.
struct AutopilotStep {
  double t = 0.0;
  double V_a = std::numeric_limits<double>::quiet_NaN();  ///< m/s
  double h = std::numeric_limits<double>::quiet_NaN();    ///< m
  double chi = std::numeric_limits<double>::quiet_NaN();  ///< rad, from north, clockwise
};

enum class FixedWingControlMode {
  Autopilot,  ///< FixedWingAutopilot on the commands
  OpenLoop    ///< the trim controls held (the trim check: ẋ stays ẋ*)
};

struct FixedWingFlightOptions {
  double dt = 0.005;         ///< s (> 0)
  double duration = 30.0;    ///< s (≥ 0)
  int log_every = 1;
  double settle_time = 0.0;  ///< tracking statistics over t ≥ settle_time
  double min_altitude = 0.0; ///< m: below it the run stops (ground impact)
  FixedWingWind wind;
};

/// The flight. Construction validates and designs the autopilot; step() does no heap allocation.
class FixedWingFlight {
 public:
  /// Starts at the trim state at altitude h0 heading ψ0 (rad); the initial command is
  /// (V_a*, h0, ψ0) and `steps` change it over time (sorted by t).
  /// @throws DomainError (aircraft, trim not converged, dt, duration, negative or unsorted
  ///         step times, non-finite values) and as FixedWingAutopilot.
  FixedWingFlight(const FixedWing& aircraft, const FixedWingTrim& trim, double h0, double psi0,
                  FixedWingControlMode mode = FixedWingControlMode::Autopilot,
                  std::vector<AutopilotStep> steps = {}, AutopilotGains gains = {},
                  FixedWingFlightOptions options = {});

  /// One step of dt. Returns Running or the stop status.
  SimulationStatus step();

  /// Runs to the duration, streaming rows (initial, every log_every steps, final/offending).
  FlightResult run(Logger& log, const std::function<void(double, double)>& progress = {});

  /// t; r:x|y|z (world, z up); h; V_a; alpha; beta; rpy:roll|pitch|yaw (NED Euler angles);
  /// chi (course); w:p|q|r (body FRD); cmd:V_a|h|chi; ctrl:delta_e|delta_a|delta_r|delta_t;
  /// error:altitude|airspeed|course; prop:Omega|thrust; xdot_dev (max |ẋ − ẋ*| of the trim
  /// derivative over u, v, w, φ̇, θ̇, ψ̇, p, q, r, ḣ).
  std::vector<std::string> columns() const;

  double t() const { return t_; }
  const FixedWingState& state() const { return x_; }
  const FixedWingControls& controls() const { return u_; }
  const AutopilotCommand& command() const { return cmd_; }
  const FixedWingAutopilot& autopilot() const { return autopilot_; }
  const FixedWingTrim& trim() const { return trim_; }
  const FixedWingFlightOptions& options() const { return options_; }
  const FlightResult& result() const { return result_; }
  /// max over the run of the trim-derivative deviation (see columns()).
  double max_trim_deviation() const { return max_dev_; }

 private:
  void update_command();
  void control();
  double trim_deviation() const;
  void fill_row(double* row) const;
  SimulationStatus fail(SimulationStatus s, const std::string& msg);

  FixedWing ac_;
  FixedWingTrim trim_;
  FixedWingControlMode mode_;
  std::vector<AutopilotStep> steps_in_;
  FixedWingFlightOptions options_;
  FixedWingAutopilot autopilot_;
  FixedWingState x_;
  FixedWingControls u_;
  AutopilotCommand cmd_;
  double t_ = 0.0;
  long steps_ = 0;
  std::size_t next_step_ = 0;
  ErrorAccumulator e_h_, e_V_, e_chi_;
  double max_dev_ = 0.0;
  FlightResult result_;
};

}  // namespace rodyn
