#pragma once
// Scalar-generic cores of the fixed-wing force model. Not public API: defined and explicitly
// instantiated for double and the fixed-size AutoDiff scalar of linearization.cpp in aero.cpp
// (lift, drag, body wrench). Same equations as the public functions of
// rodyn/aerial/fixed_wing/aero.hpp.

#include <Eigen/Core>

#include "rodyn/aerial/fixed_wing/aero.hpp"

namespace rodyn {
namespace internal {

template <class S>
S lift_coefficient_t(const FixedWing& ac, const S& alpha);
template <class S>
S drag_coefficient_t(const FixedWing& ac, const S& alpha);
/// F, M (body) and air = (V_a, α, β, T_p, Q_p, Ω).
template <class S>
void body_wrench_t(const FixedWing& ac, const Eigen::Matrix<S, 3, 1>& B_v,
                   const Eigen::Matrix<S, 3, 1>& B_omega, const Eigen::Matrix<S, 3, 3>& C_NB,
                   const Eigen::Matrix<S, 4, 1>& delta, const FixedWingWind& wind,
                   Eigen::Matrix<S, 3, 1>& F, Eigen::Matrix<S, 3, 1>& M,
                   Eigen::Matrix<S, 6, 1>& air);

}  // namespace internal
}  // namespace rodyn
