#include "rodyn/aerial/multirotor/multirotor.hpp"

#include <cmath>
#include <Eigen/Eigenvalues>

#include "rodyn/core/error.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/math/angle.hpp"
#include "rodyn/math/skew.hpp"
#include "rodyn/model/configuration.hpp"
#include "rodyn/model/data.hpp"
#include "rodyn/model/urdf.hpp"

namespace rodyn {
namespace {


bool positive(double x) { return std::isfinite(x) && x > 0.0; }

}  // namespace

void check_multirotor(const Multirotor& v) {
  const std::string who = "multirotor '" + v.name + "': ";
  if (v.n < 1 || v.n > kMaxRotors)
    throw DomainError(who + "rotor count n = " + std::to_string(v.n) + " outside [1, 8]");
  if (!positive(v.mass)) throw DomainError(who + "mass must be positive and finite");
  if (!v.inertia.allFinite() ||
      (v.inertia - v.inertia.transpose()).norm() > 1e-12 * v.inertia.norm())
    throw DomainError(who + "inertia must be finite and symmetric");
  Eigen::SelfAdjointEigenSolver<Matrix3> es(v.inertia, Eigen::EigenvaluesOnly);
  if (!(es.eigenvalues().minCoeff() > 0.0))
    throw DomainError(who + "inertia must be positive definite");
  if (!positive(v.k_thrust)) throw DomainError(who + "k_thrust must be positive");
  if (!std::isfinite(v.k_drag) || v.k_drag < 0.0) throw DomainError(who + "k_drag must be >= 0");
  if (!std::isfinite(v.omega_min) || v.omega_min < 0.0 || !positive(v.omega_max) ||
      v.omega_min >= v.omega_max)
    throw DomainError(who + "need 0 <= omega_min < omega_max");
  if (!std::isfinite(v.motor_time_constant) || v.motor_time_constant < 0.0)
    throw DomainError(who + "motor_time_constant must be >= 0");
  if (!v.linear_drag.allFinite() || !v.gravity.allFinite())
    throw DomainError(who + "linear_drag and gravity must be finite");
  for (int i = 0; i < v.n; ++i) {
    if (!v.rotor_position[i].allFinite())
      throw DomainError(who + "rotor_position[" + std::to_string(i) + "] not finite");
    if (v.spin[i] != 1 && v.spin[i] != -1)
      throw DomainError(who + "spin[" + std::to_string(i) + "] must be +1 or -1");
    if (!(v.efficiency[i] >= 0.0 && v.efficiency[i] <= 1.0))
      throw DomainError(who + "efficiency[" + std::to_string(i) + "] must be in [0, 1]");
  }
}

Multirotor make_multirotor(RotorLayout layout, double arm_length, double mass,
                           const Matrix3& inertia, double k_thrust, double k_drag, double omega_max,
                           double omega_min) {
  if (!positive(arm_length)) throw DomainError("make_multirotor: arm_length must be positive");
  Multirotor v;
  int n = 4;
  double offset = 0.0;
  switch (layout) {
    case RotorLayout::QuadX:
      n = 4;
      offset = kPi / 4.0;
      v.name = "quad_x";
      break;
    case RotorLayout::QuadPlus:
      n = 4;
      offset = 0.0;
      v.name = "quad_plus";
      break;
    case RotorLayout::Hexa:
      n = 6;
      offset = kPi / 6.0;
      v.name = "hexa";
      break;
    case RotorLayout::Octo:
      n = 8;
      offset = kPi / 8.0;
      v.name = "octo";
      break;
  }
  v.n = n;
  v.mass = mass;
  v.inertia = inertia;
  v.k_thrust = k_thrust;
  v.k_drag = k_drag;
  v.omega_min = omega_min;
  v.omega_max = omega_max;
  v.arm_length = arm_length;
  for (int i = 0; i < n; ++i) {
    const double th = offset + 2.0 * kPi * i / n;
    v.rotor_position[i] = Vector3(arm_length * std::cos(th), arm_length * std::sin(th), 0.0);
    v.spin[i] = (i % 2 == 0) ? 1 : -1;
  }
  check_multirotor(v);
  return v;
}

Multirotor multirotor_preset(const std::string& name) {
  if (name == "crazyflie") {
    // Mass, k_thrust, k_drag, omega_max: RotorPy crazyflie_params (values copied in
    // /work/shared/vehicles/multirotors.yaml). Arm length 0.046 m and inertia
    // diag(1.43e-5, 1.43e-5, 2.89e-5) kg m²: published Crazyflie 2.x values as used by RotorPy
    // (Förster 2015 system identification); X layout as the Crazyflie flies.
    Multirotor v = make_multirotor(RotorLayout::QuadX, 0.046, 0.03,
                                   Vector3(1.43e-5, 1.43e-5, 2.89e-5).asDiagonal(), 2.3e-8, 7.8e-10,
                                   2500.0, 0.0);
    v.name = "crazyflie";
    return v;
  }
  if (name == "hummingbird") {
    // Mass, k_thrust, k_drag, omega_max: RotorPy hummingbird_params (multirotors.yaml).
    // Arm 0.17 m and inertia diag(0.0036, 0.0036, 0.0072) kg m²: RotorPy hummingbird_params.
    // Layout taken as X (assumption of this preset).
    Multirotor v = make_multirotor(RotorLayout::QuadX, 0.17, 0.5,
                                   Vector3(0.0036, 0.0036, 0.0072).asDiagonal(), 5.57e-6, 1.36e-7,
                                   1500.0, 0.0);
    v.name = "hummingbird";
    return v;
  }
  if (name == "firefly") {
    // RotorS AscTec Firefly (multirotors.yaml): body 1.5 kg + 6 rotors × 0.005 kg = 1.53 kg,
    // arm 0.215 m, rotors at 30° + 60° i, k_thrust 8.54858e-6,
    // k_drag = moment_constant · k_thrust = 0.016 · 8.54858e-6, omega_max 838 rad/s.
    // Inertia diag(0.0347563, 0.0458929, 0.0977) kg m²: RotorS firefly.xacro body inertia.
    // Motor time constant 0.0125 s: RotorS time_constant_up (the asymmetric down-constant
    // 0.025 s is not modelled).
    Multirotor v = make_multirotor(RotorLayout::Hexa, 0.215, 1.5 + 6 * 0.005,
                                   Vector3(0.0347563, 0.0458929, 0.0977).asDiagonal(), 8.54858e-6,
                                   0.016 * 8.54858e-6, 838.0, 0.0);
    v.motor_time_constant = 0.0125;
    v.name = "firefly";
    return v;
  }
  throw NameError("multirotor_preset: unknown vehicle '" + name +
                  "' (known: crazyflie, hummingbird, firefly)");
}

Multirotor multirotor_from_urdf(const std::string& path, const Multirotor& base) {
  // Free-flyer root: the root link is body 1 (with a fixed root it would merge into the world
  // body and its mass would be lost); at the neutral configuration T_IB[1] = identity.
  const Model model = load_urdf(path, RootJoint::FreeFlyer);
  Data data(model);
  forward_kinematics(model, data, neutral(model));
  SpatialInertia total;
  for (int i = 0; i < model.nbodies; ++i) total += model.inertia[i].transformed(data.T_IB[i]);
  if (!(total.mass() > 0.0)) throw DomainError("multirotor_from_urdf: '" + path + "' has no mass");
  Multirotor v = base;
  v.name = model.name.empty() ? base.name : model.name;
  v.mass = total.mass();
  v.inertia = total.inertia_com();
  v.inertia = 0.5 * (v.inertia + v.inertia.transpose()).eval();
  const Vector3 c = total.com();
  for (int i = 0; i < v.n; ++i) v.rotor_position[i] -= c;
  check_multirotor(v);
  return v;
}

double hover_rotor_speed(const Multirotor& v) {
  return std::sqrt(v.mass * v.gravity.norm() / (v.n * v.k_thrust));
}

}  // namespace rodyn
