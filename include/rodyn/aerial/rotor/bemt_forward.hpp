#pragma once
/// Blade element theory of a rigid (non-flapping) rotor or propeller in forward / oblique
/// flight, with Glauert's uniform momentum inflow: thrust T, hub force H, side force Y, torque
/// Q, rolling moment R_m and pitching moment M_p, and their coefficients.
///
/// Rotor frame: z along the thrust (shaft) axis, x along the in-plane flight velocity V_x
/// (air comes from +x), the rotor turns counter-clockwise about +z (mirror y, Y, R_m, M_p for a
/// clockwise rotor). Blade azimuth ψ is measured from the downstream direction (−x) in the
/// sense of rotation, so the blade advances into the wind at ψ = 90° (on the −y side). At (r, ψ):
///   U_T = ω r + V_x sin ψ,   U_P = V_z + v_i,   φ = atan2(U_P, U_T),   α = θ(r) − φ
///   dL = ½ρ U² c c_l(α),  dD = ½ρ U² c c_d(α),   U² = U_T² + U_P²  (radial flow U_R ignored)
///   dT = dL cos φ − dD sin φ   (along +z),   dF = dL sin φ + dD cos φ  (in-plane, against U_T)
/// averaged over the azimuth and summed over the B blades:
///   T = B ⟨∫ dT⟩,  Q = B ⟨∫ r dF⟩,  H = B ⟨∫ dF sin ψ⟩ (positive rearward, against V_x),
///   Y = −B ⟨∫ dF cos ψ⟩ (along +y),  R_m = B ⟨∫ r dT sin ψ⟩ (positive: advancing side up, a
///   moment −R_m about +x),  M_p = −B ⟨∫ r dT cos ψ⟩ (about +y),   ⟨·⟩ = (1/2π) ∫₀^{2π} · dψ
/// Glauert inflow (momentum theory in forward flight), solved by bisection for T > 0:
///   v_i = T / (2ρA √(V_x² + (V_z + v_i)²))      (v_i = 0 when T ≤ 0 at v_i = 0)
/// or a prescribed inflow ratio λ = (V_z + v_i)/(ωR). Coefficients as propeller.hpp:
///   C_T = T/(ρ/2 A (ωR)²), C_H = H/(ρ/2 A (ωR)²), C_Q = Q/(ρ/2 A (ωR)² R), C_R = R_m/(ρ/2 A (ωR)² R)
/// Small-angle closed form (constant chord, θ = θ₀, no hub, linear lift, c_d = c_d0, given λ,
/// σ = Bc/(πR), a = lift slope) — the check of the tests:
///   C_T = σa[θ₀(1/3 + μ²/2) − λ/2],  C_H = σμ(aθ₀λ + c_d0)/2,  C_R = σaμ(θ₀/3 − λ/4),
///   C_Q = σ[aλ(θ₀/3 − λ/2) + c_d0(1 + μ²)/4]
/// Limits: no blade flapping or lag (a rigid propeller), uniform inflow (no tip loss, no
/// Drees/Pitt–Peters linear inflow), reverse flow (U_T < 0) through the airfoil model's
/// full-range α (use StallModel::FlatPlate at high μ).
/// Ref: [notes §6 Propeller aerodynamics], [Leishman 2006, §3.2, §4.2 (Glauert)],
/// [Johnson, Helicopter Theory 1980, §5.2 (no-flapping rotor forces)].

#include "rodyn/aerial/rotor/bemt.hpp"

#include <limits>

namespace rodyn {

struct ForwardFlightOptions {
  int n_radial = 40;  ///< midpoint stations from r_hub to R
  int n_azimuth =
      36;  ///< equally spaced azimuths (exact for trigonometric polynomials of lower order)
  /// Prescribed λ = (V_z + v_i)/(ωR); NaN: Glauert's uniform inflow.
  double inflow_ratio = std::numeric_limits<double>::quiet_NaN();
  double tol = 1e-12;  ///< bisection tolerance on v_i relative to ωR
  int max_iter = 200;
};

struct ForwardFlightResult {
  double omega = 0, V_x = 0, V_z = 0;  ///< operating point (rad/s, m/s in-plane, m/s axial)
  double mu = 0, mu_z = 0;             ///< V_x/(ωR), V_z/(ωR)
  double lambda = 0, v_i = 0;          ///< inflow ratio (V_z + v_i)/(ωR), induced velocity (m/s)
  double T = 0, H = 0, Y = 0;          ///< thrust, hub force, side force (N)
  double Q = 0, P = 0;                 ///< torque (N m), shaft power Q ω (W)
  double R_m = 0, M_p = 0;  ///< rolling moment (advancing side up), pitching moment (N m)
  double C_T = 0, C_H = 0, C_Q = 0, C_R = 0;
  bool converged = false;
};

/// Forces and moments of the rotor at speed ω > 0 with in-plane speed V_x ≥ 0 and axial speed
/// V_z (along +z, any sign with a prescribed λ; ≥ 0 with Glauert inflow). Allocates nothing
/// beyond the result (stations are evaluated on the fly).
/// @throws DomainError for ω ≤ 0, V_x < 0, non-finite input, V_z < 0 with Glauert inflow (the
///         vortex-ring state is outside momentum theory), bad geometry (as bemt_solve),
///         n_radial < 1, n_azimuth < 4.
ForwardFlightResult bemt_forward_flight(const RotorGeometry& geom, const Airfoil& af, double omega,
                                        double V_x, double V_z = 0.0,
                                        const ForwardFlightOptions& opt = {},
                                        double rho = kAirDensity);

}  // namespace rodyn
