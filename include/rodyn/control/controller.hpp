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
class Controller {
 public:
  virtual ~Controller() = default;
  /// The actuation τ (nv; free-flyer rows zero) for the state x. The reference is stored in
  /// the controller (set-point or a reference trajectory object).
  virtual const Eigen::VectorXd& compute(const RobotState& x) = 0;
  /// Short name used in logs and summaries ("pd_gravity", "osc", ...).
  virtual std::string name() const = 0;
  /// Appends the controller's internals for logging (names stable across calls).
  virtual void diagnostics(std::vector<Diagnostic>& out) const { (void)out; }
};

}  // namespace rodyn
