// Tests of rodyn/math/rotation_vector.hpp.
#include "rodyn/math/angle.hpp"
#include "rodyn/math/rotation_vector.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>

#include "rodyn/core/error.hpp"
#include "rodyn/math/quaternion.hpp"
#include "rodyn/math/rotation.hpp"
#include "rodyn/math/skew.hpp"
#include "support/math_helpers.hpp"

namespace {

using rodyn::Matrix3;
using rodyn::Vector3;


using namespace rodyn::test::math;  // rng, uniform, random_*, is_close

}  // namespace

using namespace rodyn;

TEST(RotationVector, ExpEqualsRodriguesAndTheQuaternionExp) {
  for (int k = 0; k < 1000; ++k) {
    const Vector3 n = random_unit_vector();
    const double t = uniform(0.0, 2 * kPi);
    const Matrix3 S = skew(n);
    const Matrix3 R = Matrix3::Identity() + std::sin(t) * S + (1 - std::cos(t)) * S * S;
    EXPECT_TRUE(is_close(exp_so3(t * n), R, 0, 2e-15));
    EXPECT_TRUE(is_close(exp_so3(t * n), quat_exp(t * n).rotation_matrix(), 0, 2e-15));
  }
}

TEST(RotationVector, ExpSmallAngleSeriesMatchesExactValueAcrossTheSwitch) {
  for (double t : {0.0, 1e-300, 1e-16, 1e-12, 1e-8, 0.99e-4, 1.01e-4, 1e-3, 1e-2}) {
    const Vector3 phi = t * random_unit_vector();
    const Matrix3 S = skew(phi);
    // Taylor oracle to θ⁶: I + (1 − θ²/6 + θ⁴/120) S + (1/2 − θ²/24 + θ⁴/720) S²
    const double t2 = t * t;
    const Matrix3 R = Matrix3::Identity() + (1 - t2 / 6 + t2 * t2 / 120) * S +
                      (0.5 - t2 / 24 + t2 * t2 / 720) * S * S;
    EXPECT_TRUE(is_close(exp_so3(phi), R, 0, 1e-16)) << "theta = " << t;
    EXPECT_TRUE(is_rotation_matrix(exp_so3(phi), 1e-15));
  }
}

TEST(RotationVector, LogInvertsExpForThousandRandomRotations) {
  double worst = 0;
  for (int k = 0; k < 1000; ++k) {
    const Matrix3 C = random_rotation();
    const Vector3 phi = log_so3(C);
    EXPECT_LE(phi.norm(), kPi + 1e-15);
    worst = std::max(worst, (exp_so3(phi) - C).cwiseAbs().maxCoeff());
    const Vector3 phi0 = uniform(0.0, kPi - 1e-6) * random_unit_vector();
    EXPECT_TRUE(is_close(log_so3(exp_so3(phi0)), phi0, 0, 1e-14));
  }
  EXPECT_LT(worst, 2e-15);
}

TEST(RotationVector, LogIsExactNearTheIdentity) {
  for (double t : {0.0, 1e-300, 1e-15, 1e-12, 1e-10, 1e-8, 1e-5}) {
    const Vector3 phi0 = t * random_unit_vector();
    const Vector3 phi = log_so3(exp_so3(phi0));
    EXPECT_TRUE(is_close(phi, phi0, 1e-9, 1e-300)) << "theta = " << t;
  }
  EXPECT_TRUE(is_close(log_so3(Matrix3::Identity()), Vector3::Zero(), 0, 0));
}

// acos((tr C − 1)/2) loses half the digits near π and n = vee(C − Cᵀ)/(2 sin θ) divides 0 by 0.
TEST(RotationVector, LogIsCorrectNearAndExactlyAtPi) {
  double worst_C = 0, worst_theta = 0;
  for (int k = 0; k < 200; ++k) {
    const Vector3 n = random_unit_vector();
    for (double t : {kPi - 1e-3, kPi - 1e-6, kPi - 1e-9, kPi - 1e-12, kPi}) {
      const Matrix3 C = exp_so3(t * n);
      const Vector3 phi = log_so3(C);
      worst_C = std::max(worst_C, (exp_so3(phi) - C).cwiseAbs().maxCoeff());
      worst_theta = std::max(worst_theta, std::abs(phi.norm() - t));
      // the axis is ±n (sign free only at exactly π)
      if (t < kPi) EXPECT_TRUE(is_close(phi, t * n, 0, 1e-8)) << "theta = pi - " << kPi - t;
      else EXPECT_TRUE(is_close(phi.cwiseAbs(), kPi * n.cwiseAbs(), 0, 1e-14));
    }
  }
  for (int ax = 0; ax < 3; ++ax) {
    const Matrix3 C = elementary_rotation(static_cast<Axis>(ax), kPi);
    const Vector3 phi = log_so3(C);
    EXPECT_TRUE(is_close(phi, kPi * Vector3::Unit(ax), 0, 1e-15));
  }
  EXPECT_LT(worst_C, 1e-15 * 4);
  EXPECT_LT(worst_theta, 1e-14);
}

TEST(RotationVector, LogRejectsNonRotations) {
  EXPECT_THROW(log_so3(2.0 * Matrix3::Identity()), DomainError);
  Matrix3 N = Matrix3::Identity();
  N(2, 2) = std::nan("");
  EXPECT_THROW(log_so3(N), DomainError);
  EXPECT_THROW(exp_so3(Vector3(0, std::nan(""), 0)), DomainError);
}

// Oracle: exp(φ + h δ) = exp(φ) exp(h J_r δ) + O(h²) (right) and exp(h J_l δ) exp(φ) (left);
// central differences give J_r δ = vee(exp(φ)ᵀ (exp(φ + hδ) − exp(φ − hδ)))/(2h).
TEST(RotationVector, RightAndLeftJacobiansMatchFiniteDifferences) {
  const double h = 1e-5;
  for (int k = 0; k < 300; ++k) {
    const double t = k < 20 ? std::pow(10.0, -k) : uniform(0.0, 3.0 * kPi);
    const Vector3 phi = t * random_unit_vector();
    const Vector3 d = random_unit_vector();
    const Matrix3 C = exp_so3(phi);
    const Matrix3 dC = (exp_so3(phi + h * d) - exp_so3(phi - h * d)) / (2 * h);
    EXPECT_TRUE(is_close(J_r_so3(phi) * d, unskew(C.transpose() * dC), 1e-8, 1e-9)) << t;
    EXPECT_TRUE(is_close(J_l_so3(phi) * d, unskew(dC * C.transpose()), 1e-8, 1e-9)) << t;
    EXPECT_TRUE(is_close(J_l_so3(phi), J_r_so3(-phi), 0, 1e-15));
    EXPECT_TRUE(is_close(J_l_so3(phi), C * J_r_so3(phi), 0, 1e-14));
  }
}

TEST(RotationVector, JacobianInversesAreInversesAwayFromTwoPiK) {
  double worst = 0;
  for (int k = 0; k < 500; ++k) {
    const double t = k < 20 ? std::pow(10.0, -k) : uniform(0.0, 2 * kPi - 1e-2);
    const Vector3 phi = t * random_unit_vector();
    const Matrix3 Er = J_r_so3_inverse(phi) * J_r_so3(phi) - Matrix3::Identity();
    const Matrix3 El = J_l_so3_inverse(phi) * J_l_so3(phi) - Matrix3::Identity();
    worst = std::max({worst, Er.cwiseAbs().maxCoeff(), El.cwiseAbs().maxCoeff()});
  }
  EXPECT_LT(worst, 1e-12);
  // series branch (θ < 1e-2) and closed form agree at the switch
  const Vector3 n = random_unit_vector();
  const Vector3 below = 1e-2 * (1 - 1e-13) * n, above = 1e-2 * (1 + 1e-13) * n;  // 2e-15 apart
  EXPECT_TRUE(is_close(J_l_so3_inverse(below), J_l_so3_inverse(above), 0, 1e-15));
  EXPECT_TRUE(is_close(J_r_so3_inverse(below), J_r_so3_inverse(above), 0, 1e-15));
  EXPECT_TRUE(is_close(J_r_so3(below), J_r_so3(above), 0, 1e-15));
  EXPECT_TRUE(is_close(J_l_so3(below), J_l_so3(above), 0, 1e-15));
}

TEST(RotationVector, JacobianInverseThrowsDomainErrorAtTwoPiK) {
  const Vector3 n = random_unit_vector();
  EXPECT_THROW(J_r_so3_inverse(2 * kPi * n), DomainError);
  EXPECT_THROW(J_l_so3_inverse(4 * kPi * n), DomainError);
  EXPECT_NO_THROW(J_l_so3_inverse(Vector3::Zero()));
  EXPECT_NO_THROW(J_l_so3_inverse(kPi * n));
  try {
    J_l_so3_inverse(2 * kPi * n);
    FAIL();
  } catch (const DomainError& e) {
    EXPECT_NE(std::string(e.what()).find("6.28"), std::string::npos) << e.what();
  }
}
