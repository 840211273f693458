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
  Eigen::VectorXd q;                    ///< (nq) generalized positions
  Eigen::VectorXd u;                    ///< (nv) generalized velocities
  Vector6 I_F_contact = Vector6::Zero();  ///< [F; T] measured contact wrench, world axes
};

/// A named scalar a controller exposes for logging (task error, Lyapunov function, ...).
using Diagnostic = std::pair<std::string, double>;

/// A feedback law τ = k(t, x). Implementations own their gains and workspace (allocated at
/// construction), so compute() allocates nothing.
///
/// Diagnostics come as a name list and a value vector in the same order (docs/control.md):
/// diagnostic_names() once at set-up (it allocates the strings), diagnostic_values() at every
/// logged step (no heap allocation). Their number is fixed after construction. A controller
/// implements either that pair (preferred) or only the older diagnostics(); each side's
/// default is built from the other, so both kinds work everywhere, but the values of a
/// controller that implements only diagnostics() are copied out of freshly built
/// (name, value) pairs, which allocates on every call once a name exceeds std::string's
/// small buffer (15 characters in libstdc++).
class Controller {
 public:
  virtual ~Controller() = default;
  /// The actuation τ (nv; free-flyer rows zero) for the state x. The reference is stored in
  /// the controller (set-point or a reference trajectory object).
  virtual const Eigen::VectorXd& compute(const RobotState& x) = 0;
  /// Short name used in logs and summaries ("pd_gravity", "osc", ...).
  virtual std::string name() const = 0;
  /// Appends the names of the controller's diagnostics to `out`, in the order of
  /// diagnostic_values(); the list is fixed after construction. Allocates (strings): call it
  /// once at set-up. Default: the names of diagnostics().
  virtual void diagnostic_names(std::vector<std::string>& out) const;
  /// Writes the current diagnostic values (last compute(); the initial values before the
  /// first call) into `out`, one per name of diagnostic_names(), same order:
  ///   out_i = value of diagnostic_names()_i
  /// @param out  (number of diagnostic names)
  /// No heap allocation in every controller of rodyn. Default: the values of diagnostics()
  /// (allocates; entries it does not provide are NaN).
  /// @throws SizeError when out's size differs from the number of names (rodyn controllers)
  virtual void diagnostic_values(Eigen::Ref<Eigen::VectorXd> out) const;
  /// Appends the (name, value) pairs for logging: names stable across calls. Convenience
  /// (allocates): the default zips diagnostic_names() with diagnostic_values().
  virtual void diagnostics(std::vector<Diagnostic>& out) const;
};

}  // namespace rodyn
