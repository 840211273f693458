#pragma once
// The Simulator's set-up, out of its run loop (src/sim/simulator.cpp).

#include "rodyn/sim/simulator.hpp"

namespace rodyn {
namespace internal {

/// `o` after checking every field (DomainError naming it) and the integrator against the model.
const SimulationOptions& validated(const SimulationOptions& o, const Model& model);

/// The joint passive forces the options switch on (limit springs set at reset).
JointPassiveForces passive_of(const SimulationOptions& o);

/// Default (or stated) position-limit springs at q: ω_l = 0.3/dt critically damped on the
/// effective inertia m_j = 1/(M⁻¹)_jj of every 1-dof joint with lower < upper:
///   k_l = m_j ω_l²,  d_l = 2 m_j ω_l
void limit_springs(const Model& model, Data& data, const Eigen::VectorXd& q,
                   const SimulationOptions& o, Eigen::VectorXd& k, Eigen::VectorXd& d);

}  // namespace internal
}  // namespace rodyn
