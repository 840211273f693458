// Fixed-wing 6-DoF equations of motion (NED / body FRD), Euler and quaternion attitude.
//
//   N_ṗ = C_NB B_v                                                         (1) [Beard 3.14]
//   B_v̇ = −B_ω × B_v + f/m                                                 (2) [Beard 3.15]
//   (φ̇, θ̇, ψ̇) = E(φ, θ) B_ω,  E = [1 sφtθ cφtθ; 0 cφ −sφ; 0 sφ/cθ cφ/cθ]   (3) [Beard 3.16]
//   ξ̇ = ½ ξ ⊗ (0, B_ω)                                                     (3')
//   ṗ = Γ1 pq − Γ2 qr + Γ3 ℓ + Γ4 n,  q̇ = Γ5 pr − Γ6 (p² − r²) + m/Jy,
//   ṙ = Γ7 pq − Γ1 qr + Γ4 ℓ + Γ8 n                                         (4) [Beard 3.17]
// (4) is J B_ω̇ = −B_ω × J B_ω + M solved with J = [Jx 0 −Jxz; 0 Jy 0; −Jxz 0 Jz].
#include "rodyn/aerial/fixed_wing/dynamics.hpp"

#include <cmath>
#include <string>
#include <unsupported/Eigen/AutoDiff>

#include "aerial/fixed_wing/internal/aero.hpp"
#include "aerial/fixed_wing/internal/dynamics.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/math/runge_kutta.hpp"

namespace rodyn {
namespace {

using AdScalar = Eigen::AutoDiffScalar<Eigen::Matrix<double, 16, 1>>;

inline double value_of(double x) { return x; }
inline double value_of(const AdScalar& x) { return x.value(); }

template <class S>
Eigen::Matrix<S, 3, 3> C_NB_t(const S& phi, const S& theta, const S& psi) {
  using std::cos;
  using std::sin;
  const S cf = cos(phi), sf = sin(phi), ct = cos(theta), st = sin(theta), cp = cos(psi),
          sp = sin(psi);
  Eigen::Matrix<S, 3, 3> C;
  C << ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp,  //
      ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp,   //
      -st, sf * ct, cf * ct;
  return C;
}

template <class S>
Eigen::Matrix<S, 3, 1> euler_rates_t(const S& phi, const S& theta,
                                     const Eigen::Matrix<S, 3, 1>& w) {
  using std::cos;
  using std::sin;
  const S ct = cos(theta);
  if (std::abs(value_of(ct)) < kFixedWingEulerSingularityTol)
    throw DomainError("fixed wing Euler kinematics: theta = " + std::to_string(value_of(theta)) +
                      " rad is at the ±90° singularity (use the quaternion form)");
  const S cf = cos(phi), sf = sin(phi), tt = sin(theta) / ct;
  // (3)
  Eigen::Matrix<S, 3, 1> d;
  d[0] = w[0] + (w[1] * sf + w[2] * cf) * tt;
  d[1] = w[1] * cf - w[2] * sf;
  d[2] = (w[1] * sf + w[2] * cf) / ct;
  return d;
}

template <class S>
void rigid_body_t(const FixedWing& ac, const Eigen::Matrix<S, 3, 1>& v,
                  const Eigen::Matrix<S, 3, 1>& w, const Eigen::Matrix<S, 3, 1>& F,
                  const Eigen::Matrix<S, 3, 1>& M, Eigen::Matrix<S, 3, 1>& dv,
                  Eigen::Matrix<S, 3, 1>& dw) {
  const FixedWingGamma& G = ac.Gamma;
  const S p = w[0], q = w[1], r = w[2];
  // (2)
  dv[0] = r * v[1] - q * v[2] + F[0] / ac.mass;
  dv[1] = p * v[2] - r * v[0] + F[1] / ac.mass;
  dv[2] = q * v[0] - p * v[1] + F[2] / ac.mass;
  // (4)
  dw[0] = G.G1 * p * q - G.G2 * q * r + G.G3 * M[0] + G.G4 * M[2];
  dw[1] = G.G5 * p * r - G.G6 * (p * p - r * r) + M[1] / ac.Jy;
  dw[2] = G.G7 * p * q - G.G1 * q * r + G.G4 * M[0] + G.G8 * M[2];
}

void check_controls(const FixedWingControls& u) {
  if (!u.vector().allFinite()) throw DomainError("fixed_wing_dynamics: non-finite controls");
}

}  // namespace

namespace internal {

template <class S>
void euler_rhs_t(const FixedWing& ac, const Eigen::Matrix<S, 12, 1>& x,
                 const Eigen::Matrix<S, 4, 1>& u, const FixedWingWind& wind,
                 Eigen::Matrix<S, 12, 1>& dx) {
  const Eigen::Matrix<S, 3, 1> v = x.template segment<3>(3);
  const Eigen::Matrix<S, 3, 1> w = x.template segment<3>(9);
  const Eigen::Matrix<S, 3, 3> C = C_NB_t<S>(x[6], x[7], x[8]);
  Eigen::Matrix<S, 3, 1> F, M, dv, dw;
  Eigen::Matrix<S, 6, 1> air;
  body_wrench_t<S>(ac, v, w, C, u, wind, F, M, air);
  rigid_body_t<S>(ac, v, w, F, M, dv, dw);
  dx.template segment<3>(0) = C * v;  // (1)
  dx.template segment<3>(3) = dv;
  dx.template segment<3>(6) = euler_rates_t<S>(x[6], x[7], w);
  dx.template segment<3>(9) = dw;
}

template void euler_rhs_t<double>(const FixedWing&, const Eigen::Matrix<double, 12, 1>&,
                                  const Eigen::Matrix<double, 4, 1>&, const FixedWingWind&,
                                  Eigen::Matrix<double, 12, 1>&);
template void euler_rhs_t<AdScalar>(const FixedWing&, const Eigen::Matrix<AdScalar, 12, 1>&,
                                    const Eigen::Matrix<AdScalar, 4, 1>&, const FixedWingWind&,
                                    Eigen::Matrix<AdScalar, 12, 1>&);

}  // namespace internal

Vector12 FixedWingEulerState::vector() const {
  Vector12 x;
  x << N_p, B_v, Theta, B_omega;
  return x;
}

FixedWingEulerState FixedWingEulerState::from_vector(const Vector12& x) {
  FixedWingEulerState s;
  s.N_p = x.segment<3>(0);
  s.B_v = x.segment<3>(3);
  s.Theta = x.segment<3>(6);
  s.B_omega = x.segment<3>(9);
  return s;
}

Vector12 FixedWingEulerStateDot::vector() const {
  Vector12 x;
  x << dp, dv, dTheta, domega;
  return x;
}

Matrix3 C_NB_from_euler(const Vector3& Theta) {
  return C_NB_t<double>(Theta[0], Theta[1], Theta[2]);
}

Vector3 euler_rates(const Vector3& Theta, const Vector3& B_omega) {
  return euler_rates_t<double>(Theta[0], Theta[1], B_omega);
}

namespace {

// Quaternion-form right-hand side for a raw ξ: C from ξ/‖ξ‖, ξ̇ = ½ ξ ⊗ (0, B_ω) from ξ itself
// (the extended ODE preserves ‖ξ‖ exactly, so RK4 stages need no renormalization).
FixedWingStateDot quaternion_rhs(const FixedWing& ac, const FixedWingState& x, const Vector4& u,
                                 const FixedWingWind& wind) {
  const double n = x.xi_NB.norm();
  if (!(std::abs(n - 1.0) < 0.1))
    throw DomainError("fixed_wing_rk4_step: quaternion norm " + std::to_string(n) +
                      " drifted (non-finite or far from 1)");
  const Matrix3 C = Quaternion(Vector4(x.xi_NB.wxyz() / n)).rotation_matrix();
  Vector3 F, M;
  Eigen::Matrix<double, 6, 1> air;
  internal::body_wrench_t<double>(ac, x.B_v, x.B_omega, C, u, wind, F, M, air);
  FixedWingStateDot d;
  rigid_body_t<double>(ac, x.B_v, x.B_omega, F, M, d.dv, d.domega);
  d.dp = C * x.B_v;                                             // (1)
  d.dxi = 0.5 * (x.xi_NB * Quaternion(0.0, x.B_omega)).wxyz();  // (3')
  return d;
}

}  // namespace

FixedWingStateDot fixed_wing_dynamics(const FixedWing& ac, const FixedWingState& x,
                                      const FixedWingControls& controls,
                                      const FixedWingWind& wind) {
  check_controls(controls);
  FixedWingState xn = x;
  xn.xi_NB = normalize_checked(x.xi_NB, 1e-6, "fixed_wing_dynamics: xi_NB");
  return quaternion_rhs(ac, xn, controls.vector(), wind);
}

FixedWingEulerStateDot fixed_wing_dynamics(const FixedWing& ac, const FixedWingEulerState& x,
                                           const FixedWingControls& controls,
                                           const FixedWingWind& wind) {
  check_controls(controls);
  Vector12 dx;
  internal::euler_rhs_t<double>(ac, x.vector(), controls.vector(), wind, dx);
  FixedWingEulerStateDot d;
  d.dp = dx.segment<3>(0);
  d.dv = dx.segment<3>(3);
  d.dTheta = dx.segment<3>(6);
  d.domega = dx.segment<3>(9);
  return d;
}

namespace {
/// The inputs both fixed_wing_rk4_step forms check: dt > 0 and finite, valid controls.
void check_step(double dt, const FixedWingControls& controls) {
  if (!std::isfinite(dt) || dt <= 0.0)
    throw DomainError("fixed_wing_rk4_step: dt = " + std::to_string(dt) +
                      " must be positive and finite");
  check_controls(controls);
}
}  // namespace

void fixed_wing_rk4_step(const FixedWing& ac, FixedWingState& x, const FixedWingControls& controls,
                         double dt, const FixedWingWind& wind) {
  check_step(dt, controls);
  // the extended ODE in z = (N_p, B_v, ξ, B_ω) ∈ R¹³ (ξ unnormalized in the stages)
  using Vector13 = Eigen::Matrix<double, 13, 1>;
  const Quaternion xi0 = normalize_checked(x.xi_NB, 1e-6, "fixed_wing_rk4_step: xi_NB");
  const Vector4 u = controls.vector();
  auto f = [&](const Vector13& z) {
    FixedWingState s;
    s.N_p = z.segment<3>(0);
    s.B_v = z.segment<3>(3);
    s.xi_NB = Quaternion(Vector4(z.segment<4>(6)));
    s.B_omega = z.segment<3>(10);
    const FixedWingStateDot d = quaternion_rhs(ac, s, u, wind);
    Vector13 dz;
    dz << d.dp, d.dv, d.dxi, d.domega;
    return dz;
  };
  Vector13 z0;
  z0 << x.N_p, x.B_v, xi0.wxyz(), x.B_omega;
  const Vector13 z = rk4_step(f, z0, dt);
  x.N_p = z.segment<3>(0);
  x.B_v = z.segment<3>(3);
  x.xi_NB = Quaternion(Vector4(z.segment<4>(6) / z.segment<4>(6).norm()));
  x.B_omega = z.segment<3>(10);
}

void fixed_wing_rk4_step(const FixedWing& ac, FixedWingEulerState& x,
                         const FixedWingControls& controls, double dt, const FixedWingWind& wind) {
  check_step(dt, controls);
  const Vector4 u = controls.vector();
  auto f = [&](const Vector12& z) {
    Vector12 dz;
    internal::euler_rhs_t<double>(ac, z, u, wind, dz);
    return dz;
  };
  x = FixedWingEulerState::from_vector(rk4_step(f, x.vector(), dt));
}

FixedWingEulerState to_euler_state(const FixedWingState& x) {
  FixedWingEulerState e;
  e.N_p = x.N_p;
  e.B_v = x.B_v;
  e.B_omega = x.B_omega;
  const Vector3 zyx = euler_from_rotation(EulerSequence::ZYX, x.xi_NB.rotation_matrix());
  e.Theta = Vector3(zyx[2], zyx[1], zyx[0]);  // (ψ, θ, φ) → (φ, θ, ψ)
  return e;
}

FixedWingState to_quaternion_state(const FixedWingEulerState& x) {
  FixedWingState s;
  s.N_p = x.N_p;
  s.B_v = x.B_v;
  s.B_omega = x.B_omega;
  s.xi_NB = Quaternion::from_rotation_matrix(C_NB_from_euler(x.Theta));
  return s;
}

Vector3 world_from_ned(const Vector3& N_p) { return Vector3(N_p.x(), -N_p.y(), -N_p.z()); }
Vector3 ned_from_world(const Vector3& W_r) { return Vector3(W_r.x(), -W_r.y(), -W_r.z()); }

Matrix3 world_attitude(const Matrix3& C_NB) {
  const Eigen::Vector3d P(1.0, -1.0, -1.0);
  return P.asDiagonal() * C_NB * P.asDiagonal();
}

Quaternion world_attitude(const Quaternion& xi_NB) {
  return Quaternion(xi_NB.w(), xi_NB.x(), -xi_NB.y(), -xi_NB.z());
}

double course_angle(const FixedWingState& x) {
  const Vector3 v = x.xi_NB.rotate(x.B_v);
  return std::atan2(v.y(), v.x());
}

}  // namespace rodyn
