#pragma once
// Scalar-generic right-hand side of the fixed-wing equations of motion. Not public API:
// defined in dynamics.cpp and explicitly instantiated there for double and the fixed-size
// AutoDiff scalar of linearization.cpp; used by the Euler-form dynamics and RK4 step, the trim
// and the linearization.

#include <Eigen/Core>

#include "rodyn/aerial/fixed_wing/dynamics.hpp"

namespace rodyn {
namespace internal {

/// Euler-form right-hand side on a generic scalar (double, AutoDiff): dx = f(x, u) with the
/// vector layouts of rodyn/aerial/fixed_wing/dynamics.hpp. Throws DomainError at θ = ±90°.
template <class S>
void euler_rhs_t(const FixedWing& ac, const Eigen::Matrix<S, 12, 1>& x,
                 const Eigen::Matrix<S, 4, 1>& u, const FixedWingWind& wind,
                 Eigen::Matrix<S, 12, 1>& dx);

}  // namespace internal
}  // namespace rodyn
