#pragma once
/// The controller interface shared by every controller and by the simulator.

#include <string>
#include <utility>
#include <vector>

#include "rodyn/math/types.hpp"

namespace rodyn {

/// What a controller sees at time t: the measured state and, when the simulation has an
/// environment, the measured contact wrench at the controlled frame.
struct RobotState {
  double t = 0.0;
  Eigen::VectorXd q;                      ///< (nq) generalized positions
  Eigen::VectorXd u;                      ///< (nv) generalized velocities
  Vector6 I_F_contact = Vector6::Zero();  ///< [F; T] measured contact wrench, world axes
};

/// What the run loop does with a diagnostic besides logging it (docs/control.md):
///   Value          logged only
///   TrackingError  a tracking-error norm: RMS and max |·| over the run and over t ≥ the
///                  settle time (SimulationOptions::settle_time) go into the result
///   Flag           a condition, active while the value is > 0: the simulated time it is
///                  active (zero-order hold) goes into the result
enum class DiagnosticKind { Value, TrackingError, Flag };

/// "value", "tracking_error", "flag".
const char* to_string(DiagnosticKind kind);

/// The declaration of one diagnostic: a stable name (log column "ctrl:NAME"), its kind and
/// its unit ("m", "rad", "N", "J", "" for counts and ratios).
struct DiagnosticSpec {
  std::string name;
  DiagnosticKind kind = DiagnosticKind::Value;
  std::string unit;
};

/// A feedback law τ = k(t, x). Implementations own their gains and workspace (allocated at
/// construction), so compute() allocates nothing.
///
/// Diagnostics are declared once and read as values (docs/control.md): diagnostic_specs()
/// at set-up (it allocates the strings), diagnostic_values() at every logged step (no heap
/// allocation). Their number is fixed after construction. Nothing outside the run loop
/// interprets a diagnostic's name; what a value means for the statistics is its kind.
class Controller {
 public:
  virtual ~Controller() = default;

  /// The actuation τ (nv; free-flyer rows zero) for the state x. The reference is stored in
  /// the controller (set-point or a reference trajectory object).
  virtual const Eigen::VectorXd& compute(const RobotState& x) = 0;

  /// Short name used in logs and summaries ("pd_gravity", "osc", ...).
  virtual std::string name() const = 0;

  /// Appends the declarations of the controller's diagnostics to `out`, in the order of
  /// diagnostic_values(); fixed after construction. Allocates: call it once at set-up.
  /// Default: none.
  virtual void diagnostic_specs(std::vector<DiagnosticSpec>& out) const { (void)out; }

  /// Writes the current diagnostic values (last compute(); the initial values before the
  /// first call) into `out`, one per declaration of diagnostic_specs(), same order.
  /// @param out  (number of declarations)
  /// No heap allocation in every controller of rodyn.
  /// @throws SizeError when out's size differs from the number of declarations
  virtual void diagnostic_values(Eigen::Ref<Eigen::VectorXd> out) const { (void)out; }
};

/// The names of diagnostic_specs(), in order (allocates).
std::vector<std::string> diagnostic_names(const Controller& controller);

/// (name, value) of every diagnostic now, for printing and tests (allocates).
std::vector<std::pair<std::string, double>> diagnostic_snapshot(const Controller& controller);

}  // namespace rodyn
