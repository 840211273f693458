#include "rodyn/aerial/multirotor/dynamics.hpp"

#include <Eigen/LU>
#include <cmath>

#include "rodyn/aerial/multirotor/allocation.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/math/rotation_rates.hpp"
#include "rodyn/math/runge_kutta.hpp"

namespace rodyn {
namespace {

void check_rotors(const Multirotor& v, const RotorVector& w, const char* what) {
  if (w.size() != v.n)
    throw SizeError(std::string("multirotor_dynamics: ") + what + " has size " +
                    std::to_string(w.size()) + ", expected " + std::to_string(v.n));
}

}  // namespace

Vector3 world_velocity(const MultirotorState& x) { return x.xi.rotate(x.v); }

MultirotorStateDot multirotor_dynamics(const Multirotor& veh, const MultirotorState& x,
                                       const RotorVector& omega_cmd,
                                       const MultirotorDisturbance& dist) {
  check_rotors(veh, omega_cmd, "omega_cmd");
  check_rotors(veh, x.omega, "state omega");
  const RotorVector cmd = omega_cmd.cwiseMax(veh.omega_min).cwiseMin(veh.omega_max);
  MultirotorStateDot d;
  RotorVector spd;
  if (veh.motor_time_constant > 0.0) {
    spd = x.omega.cwiseMax(veh.omega_min).cwiseMin(veh.omega_max);
    d.domega = (cmd - x.omega) / veh.motor_time_constant;
  } else {
    spd = cmd;
    d.domega = RotorVector::Zero(veh.n);
  }
  const Vector4 w = wrench_matrix(veh) * spd.cwiseAbs2();
  const Quaternion xi_c = x.xi.conjugate();
  const Vector3 F = Vector3(0.0, 0.0, w[0]) + xi_c.rotate(veh.mass * veh.gravity + dist.I_F) -
                    veh.linear_drag * x.v;
  const Vector3 M = w.tail<3>() + dist.B_M;
  d.dr = x.xi.rotate(x.v);
  d.w = x.w;
  d.dv = F / veh.mass - x.w.cross(x.v);
  d.dw = veh.inertia.inverse() * (M - x.w.cross(veh.inertia * x.w));
  return d;
}

void multirotor_rk4_step(const Multirotor& veh, MultirotorState& x, const RotorVector& omega_cmd,
                         double dt, const MultirotorDisturbance& dist) {
  if (!std::isfinite(dt) || dt <= 0.0)
    throw DomainError("multirotor_rk4_step: dt must be positive and finite");
  check_rotors(veh, x.omega, "state omega");
  // RK4 in local coordinates z = (r, v, θ, ω_B, Ω) with ξ = ξ₀ ⊗ exp(θ), θ̇ = E⁻¹(θ) ω_B
  // (body rotation vector), a vector-space ODE; θ = 0 at the start of the step.
  using Local = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 12 + kMaxRotors, 1>;
  const MultirotorState x0 = x;
  const int n = veh.n;
  MultirotorState s = x0;
  auto f = [&](const Local& z) {
    s.r = z.segment<3>(0);
    s.v = z.segment<3>(3);
    const Vector3 theta = z.segment<3>(6);
    s.w = z.segment<3>(9);
    s.omega = z.tail(n);
    s.xi = quat_integrate(x0.xi, theta, 1.0, ReferenceFrame::Body);
    const MultirotorStateDot k = multirotor_dynamics(veh, s, omega_cmd, dist);
    Local dz(12 + n);
    dz << k.dr, k.dv, E_R_rotation_vector_inverse(theta, ReferenceFrame::Body) * k.w, k.dw,
        k.domega;
    return dz;
  };
  Local z0(12 + n);
  z0 << x0.r, x0.v, Vector3::Zero(), x0.w, x0.omega;
  const Local z = rk4_step(f, z0, dt);
  x.r = z.segment<3>(0);
  x.v = z.segment<3>(3);
  x.w = z.segment<3>(9);
  x.omega = z.tail(n);
  if (veh.motor_time_constant > 0.0)
    x.omega = x.omega.cwiseMax(veh.omega_min).cwiseMin(veh.omega_max);
  else x.omega = omega_cmd.cwiseMax(veh.omega_min).cwiseMin(veh.omega_max);
  x.xi = quat_integrate(x0.xi, Vector3(z.segment<3>(6)), 1.0, ReferenceFrame::Body).normalized();
}

}  // namespace rodyn
