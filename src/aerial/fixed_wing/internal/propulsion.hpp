#pragma once
// Scalar-generic core of the fixed-wing motor / propeller model. Not public API: defined and
// explicitly instantiated in propulsion.cpp for double and the fixed-size AutoDiff scalar of
// linearization.cpp; used by the body wrench of aero.cpp. Same equations as propulsion() of
// rodyn/aerial/fixed_wing/propulsion.hpp.

#include "rodyn/aerial/fixed_wing/fixed_wing.hpp"

namespace rodyn {
namespace internal {

/// T_p, Q_p, Ω at (V_a, δ_t).
template <class S>
void propulsion_t(const FixedWing& ac, const S& V_a, const S& delta_t, S& T_p, S& Q_p, S& Omega);

}  // namespace internal
}  // namespace rodyn
