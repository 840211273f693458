#pragma once
/// Fixed-wing propulsion: the electric motor driving a fixed-pitch propeller, its operating
/// point (speed, thrust, torque) at an airspeed and throttle.
/// Ref: Beard & McLain, propeller supplement (2019 update of ch. 4).

#include "rodyn/aerial/fixed_wing/fixed_wing.hpp"

namespace rodyn {

/// Propeller/motor operating point.
struct Propulsion {
  double T_p = 0.0;    ///< thrust (N)
  double Q_p = 0.0;    ///< shaft torque (N m)
  double Omega = 0.0;  ///< speed (rad/s)
  double J = 0.0;      ///< advance ratio J = 2π V_a / (Ω D)
};

/// Motor/propeller operating point at airspeed V_a and throttle δ_t. Ω solves the torque
/// balance Q_motor = Q_p with V_in = V_max δ_t:
///   a Ω² + b Ω + c = 0,  a = ρD⁵C_Q0/(2π)²,  b = ρD⁴C_Q1 V_a/(2π) + K_Q K_V/R,
///   c = ρD³C_Q2 V_a² − K_Q V_in/R + K_Q i0,   Ω = (−b + √(b² − 4ac)) / (2a)
///   J = 2π V_a/(Ω D),  T_p = ρ (Ω/2π)² D⁴ C_T(J),  Q_p = ρ (Ω/2π)² D⁵ C_Q(J)
/// When no positive root exists (c ≥ 0), Ω = 0 and T_p, Q_p take their n → 0 limits
/// ρ C_T2 V_a² D², ρ C_Q2 V_a² D³ (the expanded polynomials; continuous in δ_t).
/// Ref: Beard & McLain, propeller supplement (ch. 4 update, eq. 4.4–4.6). No heap allocation.
/// @throws DomainError for non-finite arguments or coefficients without an admissible root.
Propulsion propulsion(const FixedWing& aircraft, double V_a, double delta_t);

}  // namespace rodyn
