#include <gtest/gtest.h>

#include <cmath>
#include <Eigen/Eigenvalues>

#include "support/no_alloc.hpp"
#include "support/record.hpp"
#include "rodyn/aerial/fixed_wing/linearization.hpp"

namespace rodyn {
namespace {

TEST(FixedWingLinearization, ExactJacobiansMatchFiniteDifferences) {
  const FixedWing ac = fixed_wing_preset("aerosonde");
  for (const FixedWingTrim& t :
       {fixed_wing_trim(ac, 25.0), fixed_wing_trim(ac, 30.0, 0.05, -200.0)}) {
    const FixedWingLinearization L = fixed_wing_linearize(ac, t);
    const FixedWingLinearization F = fixed_wing_linearize_fd(ac, t.state, t.controls);
    const double eA = (L.A - F.A).cwiseAbs().maxCoeff() / std::max(1.0, L.A.cwiseAbs().maxCoeff());
    const double eB = (L.B - F.B).cwiseAbs().maxCoeff() / std::max(1.0, L.B.cwiseAbs().maxCoeff());
    EXPECT_LT(eA, 1e-6);
    EXPECT_LT(eB, 1e-6);
    // sub-models are the right blocks: ḣ = −ṗ_d row, e.g. ∂ḣ/∂θ = V_a cos(θ − α) at β ≈ 0
    EXPECT_NEAR(L.A_lon(4, 3), -L.A(2, 7), 1e-15);
    EXPECT_NEAR(L.A_lat(3, 1), L.A(6, 9), 1e-15);
  }
  // at a non-trim point too (general state, wind): relative 1e-6
  FixedWingEulerState x;
  x.B_v = Vector3(22.0, 2.0, 3.0);
  x.Theta = Vector3(0.3, 0.2, -1.0);
  x.B_omega = Vector3(0.1, 0.2, -0.1);
  FixedWingWind w;
  w.N_w_s = Vector3(3.0, -2.0, 0.0);
  const FixedWingControls u{-0.1, 0.05, 0.02, 0.8};
  const FixedWingLinearization L = fixed_wing_linearize(ac, x, u, w);
  const FixedWingLinearization F = fixed_wing_linearize_fd(ac, x, u, 1e-6, w);
  EXPECT_LT((L.A - F.A).cwiseAbs().maxCoeff() / L.A.cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((L.B - F.B).cwiseAbs().maxCoeff() / L.B.cwiseAbs().maxCoeff(), 1e-6);
}

TEST(FixedWingLinearization, LinearizationDoesNotAllocate) {
  const FixedWing ac = fixed_wing_preset("aerosonde");
  const FixedWingTrim t = fixed_wing_trim(ac, 25.0);
  FixedWingLinearization L = fixed_wing_linearize(ac, t);
  const test::NoAllocGuard guard;
  L = fixed_wing_linearize(ac, t.state, t.controls);
  EXPECT_TRUE(L.A.allFinite());
}

TEST(FixedWingModes, EigenvaluesOfExactAndFiniteDifferenceModelsAgree) {
  const FixedWing ac = fixed_wing_preset("aerosonde");
  const FixedWingTrim t = fixed_wing_trim(ac, 25.0);
  const FixedWingModes m = fixed_wing_modes(fixed_wing_linearize(ac, t));
  const FixedWingModes f = fixed_wing_modes(fixed_wing_linearize_fd(ac, t.state, t.controls));
  for (int i = 0; i < 5; ++i) {
    EXPECT_LT(std::abs(m.lon_eigenvalues[i] - f.lon_eigenvalues[i]),
              1e-6 * std::max(1.0, std::abs(m.lon_eigenvalues[i])));
    EXPECT_LT(std::abs(m.lat_eigenvalues[i] - f.lat_eigenvalues[i]),
              1e-6 * std::max(1.0, std::abs(m.lat_eigenvalues[i])));
  }
  // the full 12-state A has the sub-models' modes to within the (weak) lon/lat coupling
  Eigen::EigenSolver<Eigen::Matrix<double, 12, 12>> es(fixed_wing_linearize(ac, t).A);
  double best = 1e9;
  for (int i = 0; i < 12; ++i)
    best = std::min(best, std::abs(es.eigenvalues()[i] - m.short_period.lambda));
  EXPECT_LT(best, 1e-3 * m.short_period.omega_n);
}

TEST(FixedWingModes, AerosondeHasTheFiveClassicalModes) {
  const FixedWing ac = fixed_wing_preset("aerosonde");
  const FixedWingModes m = fixed_wing_modes(fixed_wing_linearize(ac, fixed_wing_trim(ac, 25.0)));
  ASSERT_TRUE(m.all_found());
  test::record("short_period_real_1_per_s", m.short_period.lambda.real());
  test::record("short_period_imag_rad_per_s", m.short_period.lambda.imag());
  test::record("short_period_natural_frequency_rad_per_s", m.short_period.omega_n);
  test::record("short_period_damping_ratio", m.short_period.zeta);
  test::record("phugoid_real_1_per_s", m.phugoid.lambda.real());
  test::record("phugoid_imag_rad_per_s", m.phugoid.lambda.imag());
  test::record("phugoid_natural_frequency_rad_per_s", m.phugoid.omega_n);
  test::record("phugoid_damping_ratio", m.phugoid.zeta);
  test::record("roll_eigenvalue_1_per_s", m.roll.lambda.real());
  test::record("spiral_eigenvalue_1_per_s", m.spiral.lambda.real());
  test::record("dutch_roll_real_1_per_s", m.dutch_roll.lambda.real());
  test::record("dutch_roll_imag_rad_per_s", m.dutch_roll.lambda.imag());
  test::record("dutch_roll_natural_frequency_rad_per_s", m.dutch_roll.omega_n);
  test::record("dutch_roll_damping_ratio", m.dutch_roll.zeta);
  // time-scale ordering of the classical picture
  EXPECT_GT(m.short_period.omega_n, 10.0 * m.phugoid.omega_n);
  EXPECT_GT(m.short_period.zeta, m.phugoid.zeta);
  EXPECT_LT(m.roll.lambda.real(), -5.0);             // fast, stable roll
  EXPECT_LT(std::abs(m.spiral.lambda.real()), 0.2);  // slow spiral (unstable here)
  EXPECT_GT(m.dutch_roll.lambda.imag(), 1.0);
  EXPECT_LT(m.dutch_roll.lambda.real(), 0.0);
  // phugoid ≈ Lanchester's √2 g / V_a
  EXPECT_NEAR(m.phugoid.omega_n, std::sqrt(2.0) * ac.gravity / 25.0, 0.1);
  // values of docs/fixed_wing.md
  EXPECT_NEAR(m.short_period.lambda.real(), -4.8777, 1e-3);
  EXPECT_NEAR(m.short_period.lambda.imag(), 9.8690, 1e-3);
  EXPECT_NEAR(m.roll.lambda.real(), -22.441, 1e-2);
  EXPECT_NEAR(m.spiral.lambda.real(), 0.0894, 1e-3);
}

}  // namespace
}  // namespace rodyn
