#include "rodyn/aerial/rotor/propeller.hpp"

#include <cmath>
#include <string>

#include "rodyn/core/error.hpp"
#include "rodyn/math/angle.hpp"

namespace rodyn {
namespace {


void check_geometry(double R, double rho) {
  if (!(R > 0.0) || !std::isfinite(R))
    throw DomainError("R: rotor radius must be finite and > 0, got " + std::to_string(R));
  if (!(rho > 0.0) || !std::isfinite(rho))
    throw DomainError("rho: air density must be finite and > 0, got " + std::to_string(rho));
}

void check_omega(double omega) {
  if (omega == 0.0 || !std::isfinite(omega))
    throw DomainError("omega: rotor speed must be finite and nonzero, got " +
                      std::to_string(omega));
}

void check_thrust(double T) {
  if (!(T >= 0.0) || !std::isfinite(T))
    throw DomainError("T: thrust must be finite and >= 0 for momentum theory, got " +
                      std::to_string(T));
}

// ρ/2 A (ωR)²
double dynamic_force(double omega, double R, double rho) {
  check_geometry(R, rho);
  const double vt = omega * R;
  return 0.5 * rho * kPi * R * R * vt * vt;
}

}  // namespace

double disk_area(double R) {
  check_geometry(R, kAirDensity);
  return kPi * R * R;
}

double rotor_thrust(double C_T, double omega, double R, double rho) {
  return dynamic_force(omega, R, rho) * C_T;
}
double rotor_torque(double C_Q, double omega, double R, double rho) {
  return dynamic_force(omega, R, rho) * C_Q * R;
}
double rotor_power(double C_Q, double omega, double R, double rho) {
  return rotor_torque(C_Q, omega, R, rho) * omega;
}
double hub_force(double C_H, double omega, double R, double rho) {
  return dynamic_force(omega, R, rho) * C_H;
}
double rolling_moment(double C_R, double omega, double R, double rho) {
  return dynamic_force(omega, R, rho) * C_R * R;
}

double thrust_coefficient(double T, double omega, double R, double rho) {
  check_omega(omega);
  return T / dynamic_force(omega, R, rho);
}
double torque_coefficient(double Q, double omega, double R, double rho) {
  check_omega(omega);
  return Q / (dynamic_force(omega, R, rho) * R);
}

double advance_ratio(double V, double omega, double R) {
  check_geometry(R, kAirDensity);
  check_omega(omega);
  return V / (omega * R);
}
double propeller_advance_ratio(double V, double omega, double R) {
  check_geometry(R, kAirDensity);
  check_omega(omega);
  return V / (omega / (2.0 * kPi) * 2.0 * R);
}

double propeller_ct_from_lecture(double C_T) { return C_T * kPi * kPi * kPi / 8.0; }
double lecture_ct_from_propeller(double C_t) { return C_t * 8.0 / (kPi * kPi * kPi); }
double propeller_cq_from_lecture(double C_Q) { return C_Q * kPi * kPi * kPi / 16.0; }
double lecture_cq_from_propeller(double C_q) { return C_q * 16.0 / (kPi * kPi * kPi); }
double propeller_cp_from_lecture(double C_Q) { return 2.0 * kPi * propeller_cq_from_lecture(C_Q); }
double lecture_cq_from_propeller_cp(double C_p) {
  return lecture_cq_from_propeller(C_p / (2.0 * kPi));
}
double helicopter_ct_from_lecture(double C_T) { return 0.5 * C_T; }
double lecture_ct_from_helicopter(double C_T_heli) { return 2.0 * C_T_heli; }

double hover_induced_velocity(double T, double R, double rho) {
  check_geometry(R, rho);
  check_thrust(T);
  return std::sqrt(T / (2.0 * rho * kPi * R * R));
}

double ideal_hover_power(double T, double R, double rho) {
  return T * hover_induced_velocity(T, R, rho);
}

double ideal_vehicle_hover_power(double m, int n, double R, double rho, double g) {
  if (!(m >= 0.0) || !std::isfinite(m)) throw DomainError("m: mass must be finite and >= 0");
  if (n < 1) throw DomainError("n: rotor count must be >= 1, got " + std::to_string(n));
  if (!(g >= 0.0) || !std::isfinite(g)) throw DomainError("g: gravity must be finite and >= 0");
  return n * ideal_hover_power(m * g / n, R, rho);
}

double figure_of_merit(double T, double P, double R, double rho) {
  if (!(P > 0.0) || !std::isfinite(P))
    throw DomainError("P: actual power must be finite and > 0, got " + std::to_string(P));
  return ideal_hover_power(T, R, rho) / P;
}

double axial_induced_velocity(double T, double V_c, double R, double rho) {
  if (!(V_c >= 0.0) || !std::isfinite(V_c))
    throw DomainError("V_c: climb speed must be finite and >= 0 (descent not modelled), got " +
                      std::to_string(V_c));
  const double vh = hover_induced_velocity(T, R, rho);
  const double h = 0.5 * V_c;
  return -h + std::sqrt(h * h + vh * vh);
}

}  // namespace rodyn
