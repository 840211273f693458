#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "rodyn/aerial/fixed_wing/aero.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/math/angle.hpp"

namespace rodyn {
namespace {

TEST(FixedWingAero, LiftCurveIsContinuousThroughStall) {
  // Sampled every 1e-5 rad over ±π/2: a continuous C_L has jumps ≤ max|dC_L/dα|·Δα; the
  // blend's slope peaks at ±α0 (σ' = M/4 times the linear/flat-plate gap): measured 2.8e-4
  // (28 per rad), so 4e-4 bounds it, while a step of even 0.01 in C_L would fail.
  const FixedWing a = fixed_wing_preset("aerosonde");
  const double h = 1e-5;
  double max_jump = 0.0, prev = lift_coefficient(a, -kPi / 2);
  for (double al = -kPi / 2 + h; al <= kPi / 2; al += h) {
    const double cl = lift_coefficient(a, al);
    ASSERT_TRUE(std::isfinite(cl));
    max_jump = std::max(max_jump, std::abs(cl - prev));
    prev = cl;
  }
  EXPECT_LT(max_jump, 4e-4);
  // across α0 itself, from both sides at 1e-12: the values agree to 1e-10
  EXPECT_NEAR(lift_coefficient(a, a.alpha0 - 1e-12), lift_coefficient(a, a.alpha0 + 1e-12), 1e-10);
  EXPECT_NEAR(lift_coefficient(a, -1e-13), lift_coefficient(a, 1e-13), 1e-11);
  // σ(α0) = ½ − tiny: the blend is half way at the stall angle
  EXPECT_NEAR(stall_blending(a, a.alpha0), 0.5, 1e-9);
}

TEST(FixedWingAero, LiftEqualsLinearModelAtSmallAlphaAndFlatPlateDeepInStall) {
  const FixedWing a = fixed_wing_preset("aerosonde");
  // |α| ≤ 0.1 rad: σ ≤ e^{−M(α0 − |α|)} ≈ 1e-8 (measured deviation ≤ 1e-8)
  for (double al = -0.1; al <= 0.1 + 1e-12; al += 0.005)
    EXPECT_NEAR(lift_coefficient(a, al), a.C_L_0 + a.C_L_alpha * al, 1e-8) << al;
  for (double al : {0.8, 1.0, 1.3, -0.9}) {
    const double s = std::sin(al);
    EXPECT_NEAR(lift_coefficient(a, al), 2.0 * (al > 0 ? 1 : -1) * s * s * std::cos(al), 1e-6);
  }
  EXPECT_NEAR(drag_coefficient(a, 0.1),
              a.C_D_p + std::pow(a.C_L_0 + a.C_L_alpha * 0.1, 2) / (kPi * a.e * a.AR), 1e-15);
}

TEST(FixedWingAero, WindAxesMapAirspeedOntoRelativeVelocity) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int k = 0; k < 20; ++k) {
    const Vector3 B_v(20.0 + 5.0 * U(rng), 3.0 * U(rng), 3.0 * U(rng));
    const Vector3 N_w(2.0 * U(rng), 2.0 * U(rng), 0.5 * U(rng));
    const Matrix3 C =
        Eigen::AngleAxisd(U(rng), Vector3(U(rng), U(rng), 1.0).normalized()).toRotationMatrix();
    FixedWingWind wind;
    wind.N_w_s = N_w;
    wind.B_w_g = Vector3(U(rng), U(rng), U(rng));
    const AirData d = air_data(B_v, C, wind);
    EXPECT_LT((C_BW(d.alpha, d.beta) * Vector3(d.V_a, 0, 0) - d.B_v_r).norm(), 1e-12);
    EXPECT_LT((d.B_v_r - (B_v - C.transpose() * N_w - wind.B_w_g)).norm(), 1e-12);
    EXPECT_LT(
        (C_BW(d.alpha, d.beta).transpose() * C_BW(d.alpha, d.beta) - Matrix3::Identity()).norm(),
        1e-14);
  }
  EXPECT_THROW(air_data(Vector3::Zero(), Matrix3::Identity()), DomainError);
}

}  // namespace
}  // namespace rodyn
