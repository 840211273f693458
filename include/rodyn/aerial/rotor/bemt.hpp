#pragma once
/// Blade element momentum theory (BEMT) of a propeller / rotor in axial flight (hover, climb).
/// Per annulus at radius r (width dr), with U_T = ω r, U_P = V + v_i, φ = atan(U_P/U_T),
/// α = θ(r) − φ, U² = U_T² + U_P², the inflow v_i solves (bisection)
///   dT_momentum = 4π ρ F r (V + v_i) v_i dr  =  dT_blade = B ½ρ U² c (c_l cos φ − c_d sin φ) dr
///   dQ = B ½ρ U² c (c_l sin φ + c_d cos φ) r dr,   P = ω Σ dQ
/// with Prandtl's tip-loss factor F = (2/π) acos(exp(−B (R − r)/(2 r φ))) (the small-angle
/// form of Leishman (3.104); optional). Coefficients follow the lecture convention of
/// propeller.hpp: C_T = T/(ρ/2 A (ωR)²), C_Q = Q/(ρ/2 A (ωR)² R), FM = T^{3/2}/(√(2ρA) P),
/// A = πR² (full disk, hub included).
/// Scope: axial flight only (V ≥ 0). Forward flight (in-plane speed, hub force, rolling moment)
/// is NOT modelled here. The 2-D airfoil is Reynolds-independent, hence BEMT results are
/// exactly invariant under scaling of R (with c/R, r_hub/R fixed) and ω at fixed V/(ωR).
/// Ref: [notes §6 Propeller aerodynamics, BEMT], [Leishman 2006, §3.3–3.4].
/// These functions allocate (per-station output vectors); not for hot loops.

#include <vector>

#include "rodyn/aerial/rotor/propeller.hpp"

namespace rodyn {

/// Post-stall behaviour of the 2-D airfoil.
enum class StallModel {
  Saturate,   ///< |α − α0| beyond the stall angle: c_l held at ±a(α_stall − α0)
  FlatPlate,  ///< beyond stall: c_l = 2 sinα cosα, c_d = max(polar, 2 sin²α) (flat plate)
  None        ///< linear c_l for every α (analysis only)
};

/// 2-D airfoil model: c_l = a (α − α0) below stall, c_d = c_d0 + c_d2 (α − α_dmin)².
struct Airfoil {
  double lift_slope = 6.283185307179586;  ///< a (1/rad), thin-airfoil 2π
  double alpha0 = 0.0;                    ///< zero-lift angle α0 (rad)
  double cd0 = 0.01;                      ///< minimum drag c_d0
  double cd2 = 1.0;                       ///< quadratic drag coefficient c_d2 (1/rad²)
  double alpha_dmin = 0.0;                ///< α of minimum drag (rad)
  double alpha_stall = 0.25;              ///< stall angle α_s (rad), measured from 0 (α > α0)
  StallModel stall = StallModel::Saturate;
};

/// Lift coefficient c_l(α) of the airfoil (stall model applied). No heap allocation.
double airfoil_cl(const Airfoil& af, double alpha);
/// Drag coefficient c_d(α) of the airfoil (stall model applied). No heap allocation.
double airfoil_cd(const Airfoil& af, double alpha);

/// Blade geometry: B blades from r_hub to R; chord c(r) (m) and twist θ(r) (rad, from the
/// rotor plane, collective included) given at increasing stations r (m), linearly
/// interpolated (held constant outside the stations).
struct RotorGeometry {
  double R = 0.1;             ///< tip radius (m)
  double r_hub = 0.01;        ///< hub (root cut-out) radius (m)
  int B = 2;                  ///< number of blades
  std::vector<double> r;      ///< stations (m), increasing
  std::vector<double> chord;  ///< c(r) (m)
  std::vector<double> twist;  ///< θ(r) (rad)
};

/// Linearly tapered, linearly twisted blade (two stations): c(r_hub) = c_root, c(R) = c_tip,
/// θ(r_hub) = θ_root, θ(R) = θ_tip.  @throws DomainError if R ≤ 0, r_hub ∉ [0, R), B < 1,
/// chord ≤ 0.
RotorGeometry linear_blade(double R, double r_hub, int B, double c_root, double c_tip,
                           double theta_root, double theta_tip);

/// Constant chord c with hyperbolic ("ideal") twist θ(r) = θ_tip R/r, sampled at n stations;
/// in the small-angle limit this gives uniform inflow.  @throws DomainError as linear_blade,
/// or n < 2, or r_hub = 0.
RotorGeometry ideal_twist_blade(double R, double r_hub, int B, double c, double theta_tip, int n);

/// Options of the BEMT solve.
struct BemtOptions {
  int n_annuli = 60;     ///< equal-width annuli from r_hub to R (midpoint rule)
  bool tip_loss = true;  ///< Prandtl tip-loss factor F (false: F = 1)
  double tol = 1e-12;    ///< bisection tolerance on v_i relative to ωR
  int max_iter = 200;    ///< bisection iterations per annulus
};

/// Per-annulus result.
struct BemtStation {
  double r = 0;       ///< annulus midpoint (m)
  double v_i = 0;     ///< induced velocity (m/s)
  double lambda = 0;  ///< inflow ratio (V + v_i)/(ωR)
  double phi = 0;     ///< inflow angle φ (rad)
  double alpha = 0;   ///< angle of attack α (rad)
  double F = 1;       ///< tip-loss factor
  double dT = 0;      ///< thrust of the annulus (N)
  double dQ = 0;      ///< torque of the annulus (N m)
  bool converged = false;
};

/// Result of one BEMT solve.
struct BemtResult {
  double omega = 0, V = 0;     ///< operating point (rad/s, m/s)
  double T = 0, Q = 0, P = 0;  ///< thrust (N), torque (N m), power P = Q ω (W)
  double P_induced = 0;        ///< induced power Σ dT v_i (W)
  double P_profile = 0;        ///< profile power P − Σ dT (V + v_i) (W)
  double C_T = 0, C_Q = 0;     ///< lecture coefficients (propeller.hpp)
  double FM = 0;           ///< T^{3/2}/(√(2ρA) P) (meaningful in hover; 0 if T ≤ 0 or P ≤ 0)
  double mu = 0;           ///< advance ratio V/(ωR)
  double J = 0;            ///< propeller advance ratio V/(nD)
  double efficiency = 0;   ///< propulsive efficiency T V / P (0 if P ≤ 0)
  bool converged = false;  ///< every annulus found a bracketed root
  std::vector<BemtStation> stations;
};

/// BEMT solve at rotor speed ω (rad/s, > 0) and axial speed V ≥ 0 (m/s, along the thrust
/// direction: climb / propeller advance).
/// @throws DomainError if ω ≤ 0, V < 0, ρ ≤ 0, bad geometry (R ≤ 0, r_hub ∉ [0,R), B < 1,
/// station vectors empty / of different sizes / not increasing, chord ≤ 0), n_annuli < 1.
BemtResult bemt_solve(const RotorGeometry& geom, const Airfoil& af, double omega, double V,
                      const BemtOptions& opt = {}, double rho = kAirDensity);

/// Sweep over rotor speeds ω_k at fixed axial speed V.
std::vector<BemtResult> bemt_sweep_speed(const RotorGeometry& geom, const Airfoil& af,
                                         const std::vector<double>& omegas, double V,
                                         const BemtOptions& opt = {}, double rho = kAirDensity);

/// Sweep over advance ratios μ_k = V/(ωR) (V = μ_k ω R, μ_k ≥ 0) at fixed ω.
std::vector<BemtResult> bemt_sweep_advance(const RotorGeometry& geom, const Airfoil& af,
                                           double omega, const std::vector<double>& mus,
                                           const BemtOptions& opt = {}, double rho = kAirDensity);

/// Copy of geom with every twist station offset by Δθ (collective pitch change).
RotorGeometry with_collective(const RotorGeometry& geom, double delta_theta);

}  // namespace rodyn
