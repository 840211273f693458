// The Simulator's set-up (src/sim/internal/simulation_setup.hpp): option checks, the plant's
// model and passive forces, the default joint-limit springs.
#include "sim/internal/simulation_setup.hpp"

#include <cmath>

#include "rodyn/core/check.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/core/format.hpp"
#include "rodyn/dynamics/minverse.hpp"

namespace rodyn {

namespace internal {

const SimulationOptions& validated(const SimulationOptions& o, const Model& model) {
  check_run_options(o, "SimulationOptions");
  if (!(o.friction_velocity > 0.0))
    throw DomainError("SimulationOptions.friction_velocity: expected > 0, got " +
                      format_number(o.friction_velocity));
  if (!std::isnan(o.limit_stiffness))
    check_nonnegative("SimulationOptions.limit_stiffness", o.limit_stiffness);
  if (!std::isnan(o.limit_damping))
    check_nonnegative("SimulationOptions.limit_damping", o.limit_damping);
  if (o.integrator == IntegratorType::Variational && model.floating_base)
    throw DomainError(
        "SimulationOptions.integrator: 'variational' is implemented for "
        "fixed-base models only, and model '" +
        model.name + "' has a floating base — use rk4, semi_implicit_euler or implicit_euler");
  return o;
}

JointPassiveForces passive_of(const SimulationOptions& o) {
  JointPassiveForces p;
  p.damping = o.joint_damping;
  p.friction = o.joint_friction;
  p.friction_velocity = o.friction_velocity;
  return p;
}

void limit_springs(const Model& m, Data& data, const Eigen::VectorXd& q, const SimulationOptions& o,
                   Eigen::VectorXd& k, Eigen::VectorXd& d) {
  const Eigen::MatrixXd& Minv = compute_minverse(m, data, q);
  const double w = 0.3 / o.dt;
  for (int i = 1; i < m.nbodies; ++i) {
    if (m.joint_type[i] == JointType::FreeFlyer) continue;
    const int iq = m.idx_q[i], iv = m.idx_v[i];
    const double lo = m.lower_position_limit[iq], up = m.upper_position_limit[iq];
    // no limit: both infinite, or degenerate lo ≥ up (URDFs write lower = upper = 0 for "none")
    if ((!std::isfinite(lo) && !std::isfinite(up)) || !(lo < up)) continue;
    const double mj = 1.0 / Minv(iv, iv);
    k[iv] = std::isnan(o.limit_stiffness) ? mj * w * w : o.limit_stiffness;
    d[iv] = std::isnan(o.limit_damping) ? 2.0 * mj * w : o.limit_damping;
  }
}

}  // namespace internal
}  // namespace rodyn
