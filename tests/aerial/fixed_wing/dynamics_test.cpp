#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/no_alloc.hpp"
#include "rodyn/aerial/fixed_wing/dynamics.hpp"
#include "rodyn/core/error.hpp"

namespace rodyn {
namespace {

FixedWingEulerState cruise_state() {
  FixedWingEulerState x;
  x.N_p = Vector3(10.0, -5.0, -100.0);
  x.B_v = Vector3(24.0, 1.0, 2.0);
  x.Theta = Vector3(0.2, 0.1, 0.4);
  x.B_omega = Vector3(0.05, -0.02, 0.1);
  return x;
}

TEST(FixedWingDynamics, EulerAndQuaternionFormsGiveTheSameTrajectory) {
  // 4 s of manoeuvring flight (aileron + elevator deflected), RK4 at 1 ms in both forms.
  const FixedWing ac = fixed_wing_preset("aerosonde");
  const FixedWingControls u{-0.1, 0.05, 0.02, 0.7};
  FixedWingEulerState xe = cruise_state();
  FixedWingState xq = to_quaternion_state(xe);
  FixedWingWind wind;
  wind.N_w_s = Vector3(2.0, -1.0, 0.3);
  const double dt = 1e-3;
  double max_dev = 0.0;
  for (int k = 0; k < 4000; ++k) {
    fixed_wing_rk4_step(ac, xe, u, dt, wind);
    fixed_wing_rk4_step(ac, xq, u, dt, wind);
    if (k % 100 == 99) {
      const FixedWingEulerState c = to_euler_state(xq);
      const Vector3 dTheta(std::remainder(c.Theta[0] - xe.Theta[0], 2 * M_PI),
                           c.Theta[1] - xe.Theta[1],
                           std::remainder(c.Theta[2] - xe.Theta[2], 2 * M_PI));
      max_dev = std::max({max_dev, (c.N_p - xe.N_p).norm() / 100.0, (c.B_v - xe.B_v).norm(),
                          dTheta.norm(), (c.B_omega - xe.B_omega).norm()});
    }
  }
  EXPECT_GT((xe.B_omega - cruise_state().B_omega).norm(), 0.1);  // it did manoeuvre
  EXPECT_LT(max_dev, 1e-9);
}

TEST(FixedWingDynamics, EulerFormRightHandSideEqualsQuaternionForm) {
  const FixedWing ac = fixed_wing_preset("aerosonde");
  const FixedWingControls u{-0.05, 0.02, -0.01, 0.6};
  const FixedWingEulerState xe = cruise_state();
  const FixedWingState xq = to_quaternion_state(xe);
  const FixedWingEulerStateDot de = fixed_wing_dynamics(ac, xe, u);
  const FixedWingStateDot dq = fixed_wing_dynamics(ac, xq, u);
  EXPECT_LT((de.dp - dq.dp).norm(), 1e-12);
  EXPECT_LT((de.dv - dq.dv).norm(), 1e-12);
  EXPECT_LT((de.domega - dq.domega).norm(), 1e-12);
  // ξ̇ maps to the same angular velocity: B_ω = 2 (ξ* ⊗ ξ̇)̌
  const Quaternion w2 = xq.xi_NB.conjugate() * Quaternion(dq.dxi);
  EXPECT_LT((2.0 * w2.vec() - xe.B_omega).norm(), 1e-14);
}

TEST(FixedWingDynamics, EulerRateMapMatchesFiniteDifferencesOfTheAttitude) {
  // C(Θ + h Θ̇) ≈ C(Θ) exp(h S(B_ω)):  (Cᵀ Ċ)∨ = B_ω with Ċ by central differences.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int k = 0; k < 50; ++k) {
    const Vector3 Theta(3.0 * U(rng), 1.4 * U(rng), 3.0 * U(rng));
    const Vector3 w(U(rng), U(rng), U(rng));
    const Vector3 dTheta = euler_rates(Theta, w);
    const double h = 1e-6;
    const Matrix3 Cd = (C_NB_from_euler(Theta + h * dTheta) - C_NB_from_euler(Theta - h * dTheta)) /
                       (2 * h);
    const Matrix3 W = C_NB_from_euler(Theta).transpose() * Cd;
    EXPECT_LT((Vector3(W(2, 1), W(0, 2), W(1, 0)) - w).norm(), 1e-8) << k;
  }
  EXPECT_THROW(euler_rates(Vector3(0.1, M_PI / 2, 0.0), Vector3(0, 0.1, 0)), DomainError);
  FixedWingEulerState x = cruise_state();
  x.Theta[1] = -M_PI / 2;
  EXPECT_THROW(fixed_wing_dynamics(fixed_wing_preset("aerosonde"), x, FixedWingControls{}),
               DomainError);
}

TEST(FixedWingDynamics, TorqueFreeBodyConservesEnergyAndMomentum) {
  // Aerodynamics and gravity off (ρ = 0, g = 0): a free rigid body with the Jxz cross term.
  // Kinetic energy, N-frame linear and angular momentum are constant up to RK4's error.
  FixedWing ac = fixed_wing_preset("aerosonde");
  ac.rho = 0.0;
  ac.gravity = 0.0;
  Matrix3 J;
  J << ac.Jx, 0, -ac.Jxz, 0, ac.Jy, 0, -ac.Jxz, 0, ac.Jz;
  FixedWingState x;
  x.B_v = Vector3(20.0, 1.0, -2.0);
  x.B_omega = Vector3(0.5, 2.0, -1.0);  // near the intermediate axis: tumbling
  const auto energy = [&](const FixedWingState& s) {
    return 0.5 * ac.mass * s.B_v.squaredNorm() + 0.5 * s.B_omega.dot(J * s.B_omega);
  };
  const auto H = [&](const FixedWingState& s) { return s.xi_NB.rotate(J * s.B_omega); };
  const auto P = [&](const FixedWingState& s) { return s.xi_NB.rotate(ac.mass * s.B_v); };
  const double E0 = energy(x);
  const Vector3 H0 = H(x), P0 = P(x);
  for (int k = 0; k < 5000; ++k) fixed_wing_rk4_step(ac, x, FixedWingControls{}, 1e-3);
  EXPECT_LT(std::abs(energy(x) - E0) / E0, 1e-10);
  EXPECT_LT((H(x) - H0).norm() / H0.norm(), 1e-10);
  EXPECT_LT((P(x) - P0).norm() / P0.norm(), 1e-11);
  EXPECT_NEAR(x.xi_NB.norm(), 1.0, 1e-15);
}

TEST(FixedWingDynamics, GravityOnlyGivesFreeFallInNed) {
  FixedWing ac = fixed_wing_preset("aerosonde");
  ac.rho = 0.0;  // no air forces
  FixedWingState x = to_quaternion_state(cruise_state());
  x.B_omega.setZero();
  const Vector3 N_v0 = x.xi_NB.rotate(x.B_v), N_p0 = x.N_p;
  const double T = 2.0;
  for (int k = 0; k < 200; ++k) fixed_wing_rk4_step(ac, x, FixedWingControls{}, T / 200);
  const Vector3 ref = N_p0 + N_v0 * T + 0.5 * T * T * Vector3(0, 0, ac.gravity);
  EXPECT_LT((x.N_p - ref).norm(), 1e-10);
  EXPECT_NEAR(altitude(x), -ref.z(), 1e-10);
}

TEST(FixedWingDynamics, WorldFrameIsNedFlippedByP) {
  const Vector3 N_p(3.0, 4.0, -100.0);
  EXPECT_LT((world_from_ned(N_p) - Vector3(3.0, -4.0, 100.0)).norm(), 0.0 + 1e-15);
  EXPECT_LT((ned_from_world(world_from_ned(N_p)) - N_p).norm(), 1e-15);
  const Matrix3 C = C_NB_from_euler(Vector3(0.3, -0.2, 1.1));
  const Quaternion xi = Quaternion::from_rotation_matrix(C);
  const Matrix3 CW = world_attitude(C);
  EXPECT_LT((world_attitude(xi).rotation_matrix() - CW).norm(), 1e-14);
  EXPECT_NEAR(CW.determinant(), 1.0, 1e-14);
  // the nose (FRD x = FLU x) points the same way in both; FRD down = FLU −z
  EXPECT_LT((CW * Vector3::UnitX() - world_from_ned(C * Vector3::UnitX())).norm(), 1e-14);
  EXPECT_LT((CW * Vector3::UnitZ() - world_from_ned(C * -Vector3::UnitZ())).norm(), 1e-14);
}

TEST(FixedWingDynamics, StepAndRightHandSideDoNotAllocate) {
  const FixedWing ac = fixed_wing_preset("aerosonde");
  const FixedWingControls u{-0.1, 0.0, 0.0, 0.7};
  FixedWingState xq = to_quaternion_state(cruise_state());
  FixedWingEulerState xe = cruise_state();
  fixed_wing_rk4_step(ac, xq, u, 0.01);
  const test::NoAllocGuard guard;
  for (int k = 0; k < 10; ++k) {
    fixed_wing_rk4_step(ac, xq, u, 0.01);
    fixed_wing_rk4_step(ac, xe, u, 0.01);
    const FixedWingStateDot d = fixed_wing_dynamics(ac, xq, u);
    const FixedWingForces f =
        fixed_wing_forces(ac, xq.B_v, xq.B_omega, xq.xi_NB.rotation_matrix(), u);
    EXPECT_TRUE(d.dv.allFinite() && f.F.allFinite());
  }
}

TEST(FixedWingDynamics, BadInputThrowsDomainError) {
  const FixedWing ac = fixed_wing_preset("aerosonde");
  FixedWingState x = to_quaternion_state(cruise_state());
  EXPECT_THROW(fixed_wing_rk4_step(ac, x, FixedWingControls{}, 0.0), DomainError);
  EXPECT_THROW(fixed_wing_rk4_step(ac, x, FixedWingControls{std::nan(""), 0, 0, 0}, 0.01),
               DomainError);
  x.xi_NB = Quaternion(1.1, 0, 0, 0);
  EXPECT_THROW(fixed_wing_dynamics(ac, x, FixedWingControls{}), DomainError);
  x = FixedWingState{};  // at rest: V_a = 0
  EXPECT_THROW(fixed_wing_dynamics(ac, x, FixedWingControls{}), DomainError);
}

}  // namespace
}  // namespace rodyn
