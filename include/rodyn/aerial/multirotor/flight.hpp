#pragma once
/// Closed-loop multirotor flight: the plant (multirotor_dynamics, SO(3) RK4), the cascaded
/// position controller with prioritized allocation, a flat-output reference and rotor faults,
/// stepped at a fixed dt with the controller held over each step (zero-order hold):
///   ω_cmd = position_control(model_c, x, ref(t)).allocation.ω,   x ← RK4(plant, x, ω_cmd, dt)
/// where `plant` carries the true rotor efficiencies η_i (faults) and `model_c`, the
/// controller's copy, only the faults known to it.
/// Ref: dynamics.hpp, control.hpp, allocation.hpp (this folder).

#include <functional>
#include <vector>

#include "rodyn/aerial/multirotor/flight_reference.hpp"
#include "rodyn/aerial/flight_result.hpp"
#include "rodyn/sim/logger.hpp"

namespace rodyn {

/// A rotor fault: from time t on, rotor `rotor` delivers efficiency η of its thrust and drag
/// (0: lost). `known` makes the controller's allocation aware of it from t + detect_delay.
struct RotorFault {
  double t = 0.0;
  int rotor = 0;
  double efficiency = 0.0;
  bool known = true;
  double detect_delay = 0.0;  ///< s
};

/// dt, duration (default 10 s), log_every, settle_time: RunOptions (sim/run.hpp).
struct MultirotorFlightOptions : RunOptions {
  MultirotorFlightOptions() { duration = 10.0; }
  /// The run stops (Diverged) when the position error exceeds this (m): a lost vehicle.
  double max_position_error = 100.0;
};

/// The closed-loop flight, a SteppedSystem of the run loop (sim/run.hpp). Construction
/// validates and copies everything; step() does no heap allocation. Declared diagnostics
/// (tracking errors): position_error = ‖r − r_ref‖ (m), yaw_error = wrap(ψ − ψ_ref) (rad).
class MultirotorFlight final : public SteppedSystem {
 public:
  /// @throws DomainError (vehicle, dt, duration, fault efficiency ∉ [0,1], negative times),
  ///         SizeError (fault rotor index ∉ [0, n))
  MultirotorFlight(const Multirotor& vehicle, FlightReference reference,
                   PositionControlGains gains = {}, std::vector<RotorFault> faults = {},
                   MultirotorFlightOptions options = {});

  /// Sets the state and time, clears the statistics, restores healthy rotors (faults re-arm).
  /// Default start (constructor): at the reference's r(0), ṙ(0) and yaw, rotors at hover speed.
  /// @throws SizeError (omega), DomainError (non-finite)
  void reset(const MultirotorState& x0, double t0 = 0.0);

  /// One step of dt (SteppedSystem::step): the controller at the current state (faults
  /// known by then), then RK4 with the plant's faults. Returns Running or the stop status.
  using SteppedSystem::step;

  /// Runs to the duration through run_logged (sim/run.hpp): a row for the initial state,
  /// every log_every steps and the final (or offending) state; columns: see columns().
  /// Figures: min_yaw_scale, min_roll_pitch_scale, final_position_error_m.
  FlightResult run(Logger& log, const std::function<void(double, double)>& progress = {});

  /// t; r:x|y|z; v:x|y|z (world); rpy:roll|pitch|yaw (ZYX, rad); w:x|y|z (body);
  /// ref:x|y|z|yaw; error:position, error:yaw; rotor:0..n−1 (rad/s);
  /// wrench:T|Mx|My|Mz (achieved on the plant); alloc:saturated, alloc:yaw_scale,
  /// alloc:roll_pitch_scale; eta:0..n−1 (plant efficiencies).
  std::vector<std::string> columns() override;

  double t() const override { return t_; }
  long steps() const override { return steps_; }
  const MultirotorState& state() const { return x_; }
  const Multirotor& plant() const { return plant_; }
  const Multirotor& controller_model() const { return model_c_; }
  const MultirotorCommand& last_command() const { return cmd_; }
  const FlightResult& result() const { return result_; }

  // ---- SteppedSystem ---------------------------------------------------------------------
  const RunOptions& run_options() const override { return options_; }
  RunStatus prepare() override;  ///< the reference at t and the position controller, once per state
  RunStatus advance() override;  ///< RK4 over dt, faults due at the new time, the checks
  bool saturated() const override { return cmd_.allocation.saturated; }
  void fill_row(double* row) override;
  std::vector<DiagnosticSpec> diagnostic_specs() override;
  void diagnostic_values(Eigen::VectorXd& values) override;
  RunResult& run_result() override { return result_; }

 private:
  void apply_faults();
  RunStatus fail(RunStatus s, const std::string& msg);

  Multirotor vehicle_, plant_, model_c_;
  FlightReference ref_;
  PositionControlGains gains_;
  std::vector<RotorFault> faults_;
  MultirotorFlightOptions options_;
  MultirotorState x_;
  MultirotorCommand cmd_;
  FlatOutput ref_now_;
  double t_ = 0.0;
  long steps_ = 0;
  bool prepared_ = false;
  double min_yaw_scale_ = 1.0, min_rp_scale_ = 1.0;
  FlightResult result_;
};

}  // namespace rodyn
