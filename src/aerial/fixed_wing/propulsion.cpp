// Electric motor + fixed-pitch propeller of the Beard & McLain propeller supplement.
//
//   Q_m = K_Q ((V_in − K_V Ω)/R − i0),  V_in = V_max δ_t                  (1) motor torque
//   Q_p = ρ (Ω/2π)² D⁵ C_Q(J),  T_p = ρ (Ω/2π)² D⁴ C_T(J),  J = 2π V_a/(Ω D) (2) propeller
//   Q_m = Q_p  ⇔  a Ω² + b Ω + c = 0 with                                 (3)
//     a = ρ D⁵ C_Q0 / (2π)²,  b = ρ D⁴ C_Q1 V_a / (2π) + K_Q K_V / R,
//     c = ρ D³ C_Q2 V_a² − K_Q V_in / R + K_Q i0
//   Ω = (−b + √(b² − 4ac)) / (2a) = −2c / (b + √(b² − 4ac))               (4)
// (4) uses the second, cancellation-free form (also valid for a = 0). A positive root exists
// iff c < 0 (a ≥ 0, b > 0); otherwise Ω = 0. With n² C(J) expanded, T_p and Q_p are
// polynomials in (n, V_a), finite at every Ω ≥ 0 and continuous through Ω → 0.
#include "rodyn/aerial/fixed_wing/propulsion.hpp"

#include <cmath>
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "aerial/fixed_wing/internal/propulsion.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/math/angle.hpp"

namespace rodyn {
namespace {

using AdScalar = Eigen::AutoDiffScalar<Eigen::Matrix<double, 16, 1>>;

}  // namespace

namespace internal {

template <class S>
void propulsion_t(const FixedWing& ac, const S& V_a, const S& delta_t, S& T_p, S& Q_p, S& Omega) {
  using std::sqrt;
  const double D = ac.D_prop, rho = ac.rho;
  const S V_in = ac.V_max * delta_t;
  // (3)
  const double a = rho * std::pow(D, 5) * ac.C_Q[0] / (4.0 * kPi * kPi);
  const S b = rho * std::pow(D, 4) * ac.C_Q[1] * V_a / (2.0 * kPi) + ac.K_Q * ac.K_V / ac.R_motor;
  const S c = rho * std::pow(D, 3) * ac.C_Q[2] * V_a * V_a - ac.K_Q * V_in / ac.R_motor +
              ac.K_Q * ac.i0;
  const S disc = b * b - 4.0 * a * c;
  if (!(b > 0.0) || !(disc >= 0.0))
    throw DomainError(
        "propulsion: motor/propeller torque balance has no admissible root "
        "(check propulsion.C_Q, motor constants)");
  // (4); no positive root (c ≥ 0): the motor cannot drive the propeller, Ω = 0
  Omega = c < 0.0 ? S(-2.0 * c / (b + sqrt(disc))) : S(0.0);
  // (2) with n² C(J) expanded: n = Ω/2π, J = V_a/(n D)
  const S n = Omega / (2.0 * kPi);
  T_p = rho * (ac.C_T[0] * n * n * std::pow(D, 4) + ac.C_T[1] * n * V_a * std::pow(D, 3) +
               ac.C_T[2] * V_a * V_a * D * D);
  Q_p = rho * (ac.C_Q[0] * n * n * std::pow(D, 5) + ac.C_Q[1] * n * V_a * std::pow(D, 4) +
               ac.C_Q[2] * V_a * V_a * std::pow(D, 3));
}

template void propulsion_t<double>(const FixedWing&, const double&, const double&, double&, double&,
                                   double&);
template void propulsion_t<AdScalar>(const FixedWing&, const AdScalar&, const AdScalar&, AdScalar&,
                                     AdScalar&, AdScalar&);

}  // namespace internal

Propulsion propulsion(const FixedWing& aircraft, double V_a, double delta_t) {
  if (!std::isfinite(V_a) || !std::isfinite(delta_t))
    throw DomainError("propulsion: non-finite V_a or delta_t");
  Propulsion p;
  internal::propulsion_t(aircraft, V_a, delta_t, p.T_p, p.Q_p, p.Omega);
  p.J = p.Omega > 0.0 ? 2.0 * kPi * V_a / (p.Omega * aircraft.D_prop) : 0.0;
  return p;
}

}  // namespace rodyn
