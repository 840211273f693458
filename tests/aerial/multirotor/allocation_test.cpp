#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/no_alloc.hpp"
#include "rodyn/aerial/multirotor/allocation.hpp"
#include "rodyn/core/error.hpp"

namespace rodyn {
namespace {

Multirotor layout(RotorLayout l) {
  return make_multirotor(l, 0.2, 1.2, Vector3(0.01, 0.012, 0.02).asDiagonal(), 6e-6, 1.2e-7, 1200.0,
                         50.0);
}

TEST(Allocation, WrenchMatrixTimesPseudoInverseIsIdentityForAllLayouts) {
  for (RotorLayout l :
       {RotorLayout::QuadX, RotorLayout::QuadPlus, RotorLayout::Hexa, RotorLayout::Octo}) {
    const Multirotor v = layout(l);
    const WrenchMatrix A = wrench_matrix(v);
    const AllocationMatrix P = allocation_matrix(v);
    EXPECT_LT((A * P - Matrix4::Identity()).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(Allocation, AllocateThenWrenchRoundTripsFeasibleWrenchesQuadAndHexa) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (RotorLayout l : {RotorLayout::QuadX, RotorLayout::Hexa}) {
    const Multirotor v = layout(l);
    for (int k = 0; k < 50; ++k) {
      const Vector4 w(v.mass * 9.81 * (1.0 + 0.2 * U(rng)), 0.1 * U(rng), 0.1 * U(rng),
                      0.01 * U(rng));
      const Allocation a = allocate(v, w);
      ASSERT_FALSE(a.saturated);
      EXPECT_LT((a.wrench - w).cwiseAbs().maxCoeff(), 1e-10 * w[0]);
      EXPECT_LT((rotor_wrench(v, a.omega) - w).cwiseAbs().maxCoeff(), 1e-10 * w[0]);
    }
  }
}

TEST(Allocation, MomentSignsFollowBodyAxes) {
  // Rotor on +y produces +roll (M_x > 0); rotor on +x produces −pitch; s = +1 gives +yaw.
  const Multirotor v = layout(RotorLayout::QuadPlus);  // rotor 0 on +x, 1 on +y
  const WrenchMatrix A = wrench_matrix(v);
  EXPECT_NEAR(A(2, 0), -v.k_thrust * 0.2, 1e-15);
  EXPECT_NEAR(A(1, 1), v.k_thrust * 0.2, 1e-15);
  EXPECT_DOUBLE_EQ(A(3, 0), v.k_drag);
  EXPECT_DOUBLE_EQ(A(3, 1), -v.k_drag);
}

TEST(Allocation, SaturationReducesYawFirstThenScalesRollPitchKeepingThrust) {
  const Multirotor v = layout(RotorLayout::QuadX);
  const double T = v.mass * 9.81;
  // Large yaw request: thrust and roll kept, yaw reduced.
  const Allocation a = allocate(v, Vector4(T, 0.05, 0.0, 5.0));
  EXPECT_TRUE(a.saturated);
  EXPECT_LT(a.yaw_scale, 1.0);
  EXPECT_DOUBLE_EQ(a.roll_pitch_scale, 1.0);
  EXPECT_NEAR(a.wrench[0], T, 1e-9 * T);
  EXPECT_NEAR(a.wrench[1], 0.05, 1e-9);
  // Huge roll/pitch: yaw dropped, thrust kept, direction of (M_x, M_y) kept.
  const Allocation b = allocate(v, Vector4(T, 50.0, -25.0, 0.1));
  EXPECT_EQ(b.yaw_scale, 0.0);
  EXPECT_LT(b.roll_pitch_scale, 1.0);
  EXPECT_NEAR(b.wrench[0], T, 1e-9 * T);
  EXPECT_NEAR(b.wrench[1] / b.wrench[2], -2.0, 1e-9);
  // Rotor limits respected.
  for (const Allocation* r : {&a, &b})
    for (int i = 0; i < v.n; ++i) {
      EXPECT_GE(r->omega[i], v.omega_min - 1e-9);
      EXPECT_LE(r->omega[i], v.omega_max + 1e-9);
    }
  // Infeasible thrust is clamped.
  const Allocation c = allocate(v, Vector4(1e6, 0, 0, 0));
  EXPECT_TRUE(c.thrust_clamped);
  EXPECT_NEAR(c.wrench[0], v.n * v.k_thrust * v.omega_max * v.omega_max, 1e-6);
}

// Firefly (hexa, alternating spins) without rotor 0: the pseudo-inverse of the remaining five
// asks rotor 3 (opposite) for a negative ω²; the cascaded inverse fixes it at its bound and
// redistributes, so hover is exact, and tilt requests stay exact in (T, M_x, M_y) with yaw freed.
TEST(Allocation, LostHexaRotorIsRedistributedKeepingThrustAndTiltExact) {
  Multirotor v = multirotor_preset("firefly");
  v.efficiency[0] = 0.0;
  const double T = v.mass * 9.81;
  const Allocation h = allocate(v, Vector4(T, 0, 0, 0));
  EXPECT_FALSE(h.saturated);
  EXPECT_EQ(h.omega[0], 0.0);
  EXPECT_LT(h.omega[3], 1e-3 * h.omega[1]);
  EXPECT_LT((h.wrench - Vector4(T, 0, 0, 0)).norm(), 1e-9 * T);
  for (const Vector3& m :
       {Vector3(0.05, 0.0, 0.0), Vector3(0.0, -0.08, 0.0), Vector3(-0.03, 0.04, 0.0)}) {
    const Allocation a = allocate(v, Vector4(T, m.x(), m.y(), 0.0));
    EXPECT_NEAR(a.wrench[0], T, 1e-9 * T);
    EXPECT_NEAR(a.wrench[1], m.x(), 1e-9);
    EXPECT_NEAR(a.wrench[2], m.y(), 1e-9);
    EXPECT_EQ(a.roll_pitch_scale, 1.0);
    for (int i = 0; i < v.n; ++i) EXPECT_LE(a.omega[i], v.omega_max * (1 + 1e-12));
  }
  // Healthy efficiencies scale the wrench matrix: η = 0.5 halves that rotor's column.
  Multirotor w = multirotor_preset("firefly");
  const WrenchMatrix A1 = wrench_matrix(w);
  w.efficiency[2] = 0.5;
  EXPECT_LT((wrench_matrix(w).col(2) - 0.5 * A1.col(2)).norm(), 1e-20);
  w.efficiency[2] = 1.5;
  EXPECT_THROW(check_multirotor(w), DomainError);
}

TEST(Allocation, AllocateDoesNotAllocate) {
  const Multirotor v = layout(RotorLayout::Octo);
  Allocation a;
  {
    test::NoAllocGuard guard;
    a = allocate(v, Vector4(v.mass * 9.81, 0.3, -0.2, 0.05));
  }
  EXPECT_EQ(a.omega.size(), 8);
}

}  // namespace
}  // namespace rodyn
