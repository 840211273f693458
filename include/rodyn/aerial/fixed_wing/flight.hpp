#pragma once
/// Closed-loop (or open-loop) fixed-wing flight: the 6-DoF equations of dynamics.hpp
/// (quaternion attitude, RK4) flown from a trim by the successive-loop-closure autopilot with
/// timed command changes, or with the trim controls held (open loop), at a fixed dt:
///   δ = autopilot(t, x, cmd(t))  (or δ = δ*),   x ← RK4(f, x, δ, dt)   (zero-order hold)
/// Axes: the aircraft runs in NED / FRD (fixed_wing.hpp); the log reports rodyn's world frame
/// (z up, world = P·NED, P = diag(1, −1, −1)) next to the aircraft quantities.
/// Ref: dynamics.hpp, autopilot.hpp, trim.hpp (this folder).

#include <functional>
#include <limits>
#include <vector>

#include "rodyn/aerial/fixed_wing/autopilot.hpp"
#include "rodyn/aerial/fixed_wing/dynamics.hpp"
#include "rodyn/aerial/fixed_wing/trim.hpp"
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

/// dt (default 0.005 s), duration (default 30 s), log_every, settle_time: RunOptions.
struct FixedWingFlightOptions : RunOptions {
  FixedWingFlightOptions() {
    dt = 0.005;
    duration = 30.0;
  }
  double min_altitude = 0.0;  ///< m: below it the run stops (ground impact)
  FixedWingWind wind;
};

/// The flight, a SteppedSystem of the run loop (sim/run.hpp). Construction validates and
/// designs the autopilot; step() does no heap allocation. Declared diagnostics (tracking
/// errors): altitude_error = h_c − h (m), airspeed_error = V_a,c − V_a (m/s),
/// course_error = wrap(χ_c − χ) (rad).
class FixedWingFlight final : public SteppedSystem {
 public:
  /// Starts at the trim state at altitude h0 heading ψ0 (rad); the initial command is
  /// (V_a*, h0, ψ0) and `steps` change it over time (sorted by t).
  /// @throws DomainError (aircraft, trim not converged, dt, duration, negative or unsorted
  ///         step times, non-finite values) and as FixedWingAutopilot.
  FixedWingFlight(const FixedWing& aircraft, const FixedWingTrim& trim, double h0, double psi0,
                  FixedWingControlMode mode = FixedWingControlMode::Autopilot,
                  std::vector<AutopilotStep> steps = {}, AutopilotGains gains = {},
                  FixedWingFlightOptions options = {});

  /// One step of dt (SteppedSystem::step). Returns Running or the stop status.
  using SteppedSystem::step;

  /// Runs to the duration through run_logged (sim/run.hpp), streaming rows (initial, every
  /// log_every steps, final/offending). Figures: trim_alpha_deg, trim_delta_e_deg,
  /// trim_delta_t, final_altitude_m and, open loop, max_trim_derivative_deviation.
  FlightResult run(Logger& log, const std::function<void(double, double)>& progress = {});

  /// t; r:x|y|z (world, z up); h; V_a; alpha; beta; rpy:roll|pitch|yaw (NED Euler angles);
  /// chi (course); w:p|q|r (body FRD); cmd:V_a|h|chi; ctrl:delta_e|delta_a|delta_r|delta_t;
  /// error:altitude|airspeed|course; prop:Omega|thrust; xdot_dev (max |ẋ − ẋ*| of the trim
  /// derivative over u, v, w, φ̇, θ̇, ψ̇, p, q, r, ḣ).
  std::vector<std::string> columns() override;

  double t() const override { return t_; }
  long steps() const override { return steps_; }
  const FixedWingState& state() const { return x_; }
  const FixedWingControls& controls() const { return u_; }
  const AutopilotCommand& command() const { return cmd_; }
  const FixedWingAutopilot& autopilot() const { return autopilot_; }
  const FixedWingTrim& trim() const { return trim_; }
  const FixedWingFlightOptions& options() const { return options_; }
  const FlightResult& result() const { return result_; }
  /// max over the run of the trim-derivative deviation (see columns()).
  double max_trim_deviation() const { return max_dev_; }

  // ---- SteppedSystem ---------------------------------------------------------------------
  const RunOptions& run_options() const override { return options_; }
  RunStatus prepare() override;     ///< the commands due at t and the autopilot, once per state
  RunStatus advance() override;     ///< RK4 over dt, then the checks (finite, above ground)
  bool saturated() const override;  ///< a control surface or the throttle at its limit
  void fill_row(double* row) override;
  std::vector<DiagnosticSpec> diagnostic_specs() override;
  void diagnostic_values(Eigen::VectorXd& values) override;
  RunResult& run_result() override { return result_; }

 private:
  void update_command();
  /// The commands due at t, then δ from the autopilot (or the trim) and the run's figures.
  /// @throws DomainError from the autopilot
  void control();
  double trim_deviation() const;
  RunStatus fail(RunStatus s, const std::string& msg);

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
  bool prepared_ = false;
  double max_dev_ = 0.0;
  FlightResult result_;
};

}  // namespace rodyn
