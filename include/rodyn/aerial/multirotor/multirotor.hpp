#pragma once
/// Multirotor description: rotor layout, mass properties, rotor coefficients and limits.
///
/// Axes: rodyn's world I is z-up (ENU-like: x forward/east, y left/north, z up), gravity
/// I_g = (0, 0, −9.81). The body frame B has its origin at the centre of mass, x forward,
/// y left, z up; every rotor thrusts along +B_z. Rotor model [notes §6 Rotorcraft]:
///   T_i = b ω_i²  (b = k_thrust),   Q_i = d ω_i²  (d = k_drag),   ω_i ∈ [ω_min, ω_max]
/// Spin convention: s_i = +1 means the propeller turns clockwise seen from above (its angular
/// velocity is along −B_z), so its drag reaction torque on the body is +d ω_i² about +B_z;
/// s_i = −1 is counter-clockwise (reaction −d ω_i² about B_z).
/// Ref: [notes §6 Rotorcraft], [Mahony, Kumar, Corke 2012, "Multirotor aerial vehicles"].

#include <array>
#include <string>

#include "rodyn/math/types.hpp"

namespace rodyn {

/// Largest number of rotors a Multirotor holds (fixed-size storage, no heap in hot paths).
constexpr int kMaxRotors = 8;

/// Per-rotor vector (ω_i, ω_i², T_i ...) with inline storage of at most kMaxRotors entries.
using RotorVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRotors, 1>;

/// Standard symmetric layouts (arm length ℓ from the CoM, all rotors in the plane z = 0):
///   QuadX:    θ_i = 45° + 90° i      QuadPlus: θ_i = 90° i
///   Hexa:     θ_i = 30° + 60° i      Octo:     θ_i = 22.5° + 45° i
/// rotor i at B_r_i = ℓ (cos θ_i, sin θ_i, 0), spins alternating s_i = (−1)^i (adjacent rotors
/// counter-rotate), so the layout is yaw-balanced at equal speeds.
enum class RotorLayout { QuadX, QuadPlus, Hexa, Octo };

/// A multirotor: rigid body (m, Θ about the CoM in body axes) with n rotors.
struct Multirotor {
  std::string name;
  int n = 0;                          ///< number of rotors (1..kMaxRotors)
  double mass = 0.0;                  ///< m (kg), total
  Matrix3 inertia = Matrix3::Zero();  ///< Θ_C (kg m²), about the CoM, body axes
  double k_thrust = 0.0;              ///< b (N/(rad/s)²): T_i = b ω_i²
  double k_drag = 0.0;                ///< d (N m/(rad/s)²): Q_i = d ω_i²
  double omega_min = 0.0;             ///< ω_min (rad/s)
  double omega_max = 0.0;             ///< ω_max (rad/s)
  double motor_time_constant = 0.0;   ///< τ_m (s) of ω̇ = (ω_cmd − ω)/τ_m; 0 = ideal motors
  Matrix3 linear_drag = Matrix3::Zero();  ///< D (N s/m): body drag force B_F_d = −D B_v
  double arm_length = 0.0;                ///< ℓ (m), informative (layout factories)
  std::array<Vector3, kMaxRotors> rotor_position{};  ///< B_r_i (m), body axes from the CoM
  std::array<int, kMaxRotors> spin{};                ///< s_i = ±1 (see header comment)
  /// η_i ∈ [0, 1]: rotor i delivers η_i b ω_i² and η_i d ω_i² (1 healthy, 0 lost, between:
  /// a damaged propeller or a weak motor). Set it on the simulated plant to inject a fault, and
  /// on the controller's copy when the fault is known (fault-aware allocation).
  std::array<double, kMaxRotors> efficiency{1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0};
  Vector3 gravity{0.0, 0.0, -9.81};  ///< I_g (m/s²), world frame
};

/// Rotor geometry of a standard layout (see RotorLayout) with everything else set:
///   B_r_i = ℓ (cos θ_i, sin θ_i, 0),  s_i = (−1)^i
/// Ref: this header. Allocates the name only.
/// @throws DomainError if ℓ, m, b, d or ω_max are not positive and finite, or Θ is not
///         symmetric positive definite.
Multirotor make_multirotor(RotorLayout layout, double arm_length, double mass,
                           const Matrix3& inertia, double k_thrust, double k_drag, double omega_max,
                           double omega_min = 0.0);

/// A published parameter set, by name: "crazyflie", "hummingbird" or "firefly" (the values of
/// data/vehicles/multirotors.yaml, sources in src/aerial/multirotor/multirotor.cpp).
///   vehicle = preset(name)
/// Ref: RotorPy (crazyflie, hummingbird), RotorS (firefly).
/// @throws NameError for an unknown name (the message lists the known ones).
Multirotor multirotor_preset(const std::string& name);

/// Mass m and inertia Θ_C about the composite CoM from a URDF (all links merged at the neutral
/// configuration, body axes = the root link's axes); rotor geometry and coefficients are taken
/// from `base`; the rotor positions are shifted so that B_r_i is measured from the new CoM:
///   m = Σ m_k,  c = Σ m_k c_k / m,  Θ_C = Σ (C_k Θ_k C_kᵀ + m_k S(c_k − c)ᵀ S(c_k − c))
/// Ref: [RBDA 2.13]. Allocates (loads the model).
/// @throws ModelError / NameError from load_urdf; DomainError if the total mass is not positive.
Multirotor multirotor_from_urdf(const std::string& path, const Multirotor& base);

/// Validates a description (n, positive m, b, d ≥ 0, ω ranges, SPD Θ, s_i = ±1, finite values).
///   ok ⇔ 1 ≤ n ≤ kMaxRotors ∧ m > 0 ∧ Θ ≻ 0 ∧ 0 ≤ ω_min < ω_max ∧ η_i ∈ [0, 1]
/// Ref: this header. No heap allocation unless throwing.
/// @throws DomainError naming the offending field.
void check_multirotor(const Multirotor& vehicle);

/// Hover rotor speed of a layout whose rotors all point up (all equal at hover):
///   ω_hover = √(m |g| / (n b))
/// Ref: [notes §6]. No heap allocation.
double hover_rotor_speed(const Multirotor& vehicle);

}  // namespace rodyn
