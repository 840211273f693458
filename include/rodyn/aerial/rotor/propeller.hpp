#pragma once
/// Propeller / rotor aerodynamics in coefficient form and ideal momentum theory (SI units).
///
/// Convention (lecture, [notes §6 Propeller aerodynamics]): with disk area A = πR², tip speed ωR,
///   T = ρ/2 · A · C_T · (ωR)²,   Q = ρ/2 · A · C_Q · (ωR)² · R,   P = Q ω,
///   H = ρ/2 · A · C_H · (ωR)²,   R_m = ρ/2 · A · C_R · (ωR)² · R,   μ = V/(ωR).
/// Note the factor ρ/2: the helicopter convention (Leishman) uses T = ρ A C_T' (ωR)², so
/// C_T' = C_T/2 and C_Q' = C_P' = C_Q/2. The propeller convention uses n = ω/(2π) rev/s and
/// D = 2R: T = C_t ρ n² D⁴, Q = C_q ρ n² D⁵, P = C_p ρ n³ D⁵ (C_p = 2π C_q), J = V/(nD) = π μ;
/// hence C_t = (π³/8) C_T, C_q = (π³/16) C_Q, C_p = (π⁴/8) C_Q.
/// Notes typos: the notes print the hub force as |H| = ρ/2 A C_H (ωR)² R_p — the trailing R_p
/// is wrong (H is a force; R_p belongs to the rolling moment only). The notes' ideal hover
/// power (mg)^{3/2}/√(2ρA_R) is the power of ONE rotor carrying the whole weight; a vehicle
/// with n rotors needs n · (mg/n)^{3/2}/√(2ρA) = (mg)^{3/2}/√(2ρ n A).
/// Ref: [notes §6 Propeller aerodynamics], [Leishman, Principles of Helicopter Aerodynamics,
/// 2006, §2.3–2.8]. Every function: no heap allocation.

namespace rodyn {

/// Standard sea-level air density (kg/m³).
constexpr double kAirDensity = 1.225;

/// Rotor disk area A = π R² (m²).  @throws DomainError if R ≤ 0 or not finite.
double disk_area(double R);

/// Thrust T = ρ/2 A C_T (ωR)² (N); ω in rad/s, R in m.  @throws DomainError if R ≤ 0, ρ ≤ 0.
double rotor_thrust(double C_T, double omega, double R, double rho = kAirDensity);

/// Drag torque Q = ρ/2 A C_Q (ωR)² R (N m).  @throws DomainError if R ≤ 0, ρ ≤ 0.
double rotor_torque(double C_Q, double omega, double R, double rho = kAirDensity);

/// Shaft power P = Q ω = ρ/2 A C_Q (ωR)³ (W).  @throws DomainError if R ≤ 0, ρ ≤ 0.
double rotor_power(double C_Q, double omega, double R, double rho = kAirDensity);

/// Hub force H = ρ/2 A C_H (ωR)² (N) (no trailing R: the notes' R_p is a typo).
/// @throws DomainError if R ≤ 0, ρ ≤ 0.
double hub_force(double C_H, double omega, double R, double rho = kAirDensity);

/// Rolling moment R_m = ρ/2 A C_R (ωR)² R (N m).  @throws DomainError if R ≤ 0, ρ ≤ 0.
double rolling_moment(double C_R, double omega, double R, double rho = kAirDensity);

/// Thrust coefficient of a measured thrust: C_T = T / (ρ/2 A (ωR)²).
/// @throws DomainError if R ≤ 0, ρ ≤ 0 or ω = 0.
double thrust_coefficient(double T, double omega, double R, double rho = kAirDensity);

/// Torque coefficient of a measured torque: C_Q = Q / (ρ/2 A (ωR)² R).
/// @throws DomainError if R ≤ 0, ρ ≤ 0 or ω = 0.
double torque_coefficient(double Q, double omega, double R, double rho = kAirDensity);

/// Advance ratio μ = V/(ωR) (V: flight speed, axial or in-plane as the caller means it).
/// @throws DomainError if R ≤ 0 or ω = 0.
double advance_ratio(double V, double omega, double R);

/// Propeller advance ratio J = V/(n D), n = ω/(2π), D = 2R; J = π μ.
/// @throws DomainError if R ≤ 0 or ω = 0.
double propeller_advance_ratio(double V, double omega, double R);

/// Conversions lecture (ρ/2 A (ωR)² form) ↔ propeller (ρ n² D⁴ form) coefficients:
///   C_t = (π³/8) C_T,  C_q = (π³/16) C_Q,  C_p = 2π C_q = (π⁴/8) C_Q.
double propeller_ct_from_lecture(double C_T);
double lecture_ct_from_propeller(double C_t);
double propeller_cq_from_lecture(double C_Q);
double lecture_cq_from_propeller(double C_q);
double propeller_cp_from_lecture(double C_Q);
double lecture_cq_from_propeller_cp(double C_p);
/// Conversions lecture ↔ helicopter (ρ A (ωR)² form): C_T' = C_T/2, C_Q' = C_P' = C_Q/2.
double helicopter_ct_from_lecture(double C_T);
double lecture_ct_from_helicopter(double C_T_heli);

/// Ideal hover induced velocity v_h = √(T/(2ρA)) (m/s).
/// @throws DomainError if T < 0, R ≤ 0, ρ ≤ 0.
double hover_induced_velocity(double T, double R, double rho = kAirDensity);

/// Ideal (momentum-theory) hover power of one rotor P_ideal = T v_h = T^{3/2}/√(2ρA) (W).
/// @throws DomainError if T < 0, R ≤ 0, ρ ≤ 0.
double ideal_hover_power(double T, double R, double rho = kAirDensity);

/// Ideal hover power of a vehicle of mass m with n equal rotors of radius R:
///   P = n (mg/n)^{3/2}/√(2ρA) = (mg)^{3/2}/√(2ρ n A)   (the notes drop n: see header).
/// @throws DomainError if m < 0, n < 1, g < 0, R ≤ 0, ρ ≤ 0.
double ideal_vehicle_hover_power(double m, int n, double R, double rho = kAirDensity,
                                 double g = 9.81);

/// Figure of merit FM = P_ideal / P_actual = T^{3/2}/(√(2ρA) P).
/// @throws DomainError if T < 0, P ≤ 0, R ≤ 0, ρ ≤ 0.
double figure_of_merit(double T, double P, double R, double rho = kAirDensity);

/// Momentum-theory induced velocity in axial climb V_c ≥ 0:
///   v_i = −V_c/2 + √((V_c/2)² + v_h²),  v_h = √(T/(2ρA)).
/// @throws DomainError if V_c < 0 (descent: momentum theory invalid in the vortex-ring
/// state), T < 0, R ≤ 0, ρ ≤ 0.
double axial_induced_velocity(double T, double V_c, double R, double rho = kAirDensity);

}  // namespace rodyn
