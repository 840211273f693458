#pragma once
/// Closed-loop multirotor flight: the plant (multirotor_dynamics, SO(3) RK4), the cascaded
/// position controller with prioritized allocation, a flat-output reference and rotor faults,
/// stepped at a fixed dt with the controller held over each step (zero-order hold):
///   ω_cmd = position_control(model_c, x, ref(t)).allocation.ω,   x ← RK4(plant, x, ω_cmd, dt)
/// where `plant` carries the true rotor efficiencies η_i (faults) and `model_c`, the
/// controller's copy, only the faults known to it.
/// Ref: multirotor_dynamics.hpp, multirotor_control.hpp, allocation.hpp.

#include <functional>
#include <vector>

#include "rodyn/aerial/flight_reference.hpp"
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

struct MultirotorFlightOptions {
  double dt = 1e-3;          ///< s (> 0)
  double duration = 10.0;    ///< s (≥ 0)
  int log_every = 1;
  double settle_time = 0.0;  ///< tracking statistics over t ≥ settle_time
  /// The run stops (Diverged) when the position error exceeds this (m): a lost vehicle.
  double max_position_error = 100.0;
};

/// The closed-loop flight. Construction validates and copies everything; step() does no heap
/// allocation.
class MultirotorFlight {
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

  /// One step of dt: faults due, controller, RK4. Returns Running or the stop status.
  SimulationStatus step();

  /// Runs to the duration; streams a row for the initial state, every log_every steps and the
  /// final (or offending) state; columns: see columns(). `progress(t, T)` every 64 steps.
  FlightResult run(Logger& log, const std::function<void(double, double)>& progress = {});

  /// t; r:x|y|z; v:x|y|z (world); rpy:roll|pitch|yaw (ZYX, rad); w:x|y|z (body);
  /// ref:x|y|z|yaw; error:position, error:yaw; rotor:0..n−1 (rad/s);
  /// wrench:T|Mx|My|Mz (achieved on the plant); alloc:saturated, alloc:yaw_scale,
  /// alloc:roll_pitch_scale; eta:0..n−1 (plant efficiencies).
  std::vector<std::string> columns() const;

  double t() const { return t_; }
  const MultirotorState& state() const { return x_; }
  const Multirotor& plant() const { return plant_; }
  const Multirotor& controller_model() const { return model_c_; }
  const MultirotorCommand& last_command() const { return cmd_; }
  const FlightResult& result() const { return result_; }

 private:
  void apply_faults();
  SimulationStatus control();
  void fill_row(double* row) const;
  SimulationStatus fail(SimulationStatus s, const std::string& msg);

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
  ErrorAccumulator e_pos_, e_yaw_;
  double min_yaw_scale_ = 1.0, min_rp_scale_ = 1.0;
  FlightResult result_;
};

}  // namespace rodyn
