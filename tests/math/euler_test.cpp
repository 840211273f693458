// Tests of rodyn/math/euler.hpp.
#include "rodyn/math/angle.hpp"
#include "rodyn/math/euler.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>

#include "rodyn/core/error.hpp"
#include "rodyn/math/quaternion.hpp"
#include "rodyn/math/rotation.hpp"
#include "support/math_helpers.hpp"

namespace {

using rodyn::Matrix3;
using rodyn::Vector3;


using namespace rodyn::test::math;  // rng, uniform, random_*, is_close

}  // namespace

using namespace rodyn;

namespace {

// Angles in the documented range of euler_from_rotation, away from gimbal lock.
Vector3 random_euler(EulerSequence seq) {
  const double lo = is_proper_euler(seq) ? 0.01 : -kPi / 2 + 0.01;
  const double hi = is_proper_euler(seq) ? kPi - 0.01 : kPi / 2 - 0.01;
  return {uniform(-kPi, kPi), uniform(lo, hi), uniform(-kPi, kPi)};
}

void expect_in_range(EulerSequence seq, const Vector3& chi) {
  EXPECT_GT(chi[0], -kPi - 1e-15);
  EXPECT_LE(chi[0], kPi);
  EXPECT_GT(chi[2], -kPi - 1e-15);
  EXPECT_LE(chi[2], kPi);
  if (is_proper_euler(seq)) {
    EXPECT_GE(chi[1], 0.0);
    EXPECT_LE(chi[1], kPi);
  } else {
    EXPECT_GE(chi[1], -kPi / 2);
    EXPECT_LE(chi[1], kPi / 2);
  }
}

}  // namespace

TEST(EulerAngles, RotationIsTheIntrinsicProductOfElementaryRotations) {
  const Vector3 chi(0.3, -0.7, 1.1);
  EXPECT_TRUE(is_close(rotation_from_euler(EulerSequence::ZYX, chi),
                       C_z(0.3) * C_y(-0.7) * C_x(1.1), 0, 1e-16));
  EXPECT_TRUE(is_close(rotation_from_euler(EulerSequence::XYZ, chi),
                       C_x(0.3) * C_y(-0.7) * C_z(1.1), 0, 1e-16));
  EXPECT_TRUE(is_close(rotation_from_euler(EulerSequence::ZYZ, chi),
                       C_z(0.3) * C_y(-0.7) * C_z(1.1), 0, 1e-16));
  EXPECT_TRUE(is_close(rotation_from_euler(EulerSequence::YZX, chi),
                       C_y(0.3) * C_z(-0.7) * C_x(1.1), 0, 1e-16));
}

TEST(EulerAngles, RoundTripAllSequences) {
  double worst_C = 0, worst_chi = 0;
  for (EulerSequence seq : kAllEulerSequences) {
    SCOPED_TRACE(to_string(seq));
    for (int k = 0; k < 1000; ++k) {
      // matrix → angles → matrix
      const Matrix3 C = random_rotation();
      const Vector3 chi = euler_from_rotation(seq, C);
      expect_in_range(seq, chi);
      const Matrix3 C2 = rotation_from_euler(seq, chi);
      ASSERT_TRUE(is_close(C2, C, 0, 1e-14));
      worst_C = std::max(worst_C, (C2 - C).cwiseAbs().maxCoeff());
      // angles in range → matrix → the same angles
      const Vector3 chi0 = random_euler(seq);
      const Vector3 chi1 = euler_from_rotation(seq, rotation_from_euler(seq, chi0));
      ASSERT_TRUE(is_close(chi1, chi0, 0, 1e-12));
      worst_chi = std::max(worst_chi, (chi1 - chi0).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LT(worst_C, 1e-14);
  EXPECT_LT(worst_chi, 1e-12);
}

TEST(EulerAngles, IdentityGivesZeroAnglesForEverySequence) {
  for (EulerSequence seq : kAllEulerSequences) {
    const Vector3 chi = euler_from_rotation(seq, Matrix3::Identity());
    EXPECT_TRUE(is_close(rotation_from_euler(seq, chi), Matrix3::Identity(), 0, 1e-16));
    // (proper sequences: the identity is a gimbal lock, χ2 = 0, so χ3 = 0 and χ1 = 0 too)
    EXPECT_TRUE(is_close(chi, Vector3::Zero(), 0, 0));
  }
}

TEST(EulerAngles, HalfTurnsAboutCoordinateAndRandomAxesRoundTrip) {
  for (EulerSequence seq : kAllEulerSequences) {
    SCOPED_TRACE(to_string(seq));
    for (int ax = 0; ax < 3; ++ax) {
      const Matrix3 C = elementary_rotation(static_cast<Axis>(ax), kPi);
      EXPECT_TRUE(is_close(rotation_from_euler(seq, euler_from_rotation(seq, C)), C, 0, 1e-15));
    }
    for (int k = 0; k < 50; ++k) {
      const Matrix3 C = Quaternion(0.0, random_unit_vector()).rotation_matrix();
      EXPECT_TRUE(is_close(rotation_from_euler(seq, euler_from_rotation(seq, C)), C, 0, 1e-15));
    }
  }
}

// Gimbal lock of every sequence: χ2 = ±π/2 (Tait-Bryan) or 0, π (proper). The documented
// choice is χ3 = 0 with χ1 absorbing the rotation about the locked axis.
TEST(EulerAngles, GimbalLockOfEverySequenceSetsThirdAngleZeroAndReproducesTheRotation) {
  double worst = 0;
  for (EulerSequence seq : kAllEulerSequences) {
    SCOPED_TRACE(to_string(seq));
    const double locks_tb[2] = {kPi / 2, -kPi / 2}, locks_pr[2] = {0.0, kPi};
    const double* locks = is_proper_euler(seq) ? locks_pr : locks_tb;
    for (int l = 0; l < 2; ++l)
      for (int k = 0; k < 100; ++k) {
        const Vector3 chi0(uniform(-kPi, kPi), locks[l], uniform(-kPi, kPi));
        EXPECT_TRUE(is_gimbal_lock(seq, chi0));
        const Matrix3 C = rotation_from_euler(seq, chi0);
        const Vector3 chi = euler_from_rotation(seq, C);
        EXPECT_EQ(chi[2], 0.0);
        EXPECT_NEAR(chi[1], locks[l], 1e-12);
        expect_in_range(seq, chi);
        const Matrix3 C2 = rotation_from_euler(seq, chi);
        EXPECT_TRUE(is_close(C2, C, 0, 1e-14));
        worst = std::max(worst, (C2 - C).cwiseAbs().maxCoeff());
        // χ1 = χ1⁰ ± χ3⁰ (mod 2π)
        const double d1 = std::remainder(chi[0] - chi0[0] - chi0[2], 2 * kPi);
        const double d2 = std::remainder(chi[0] - chi0[0] + chi0[2], 2 * kPi);
        EXPECT_LT(std::min(std::abs(d1), std::abs(d2)), 1e-12);
      }
  }
  EXPECT_LT(worst, 1e-14);
}

TEST(EulerAngles, NearGimbalLockTheRotationIsStillReproducedToRoundingError) {
  for (EulerSequence seq : kAllEulerSequences) {
    SCOPED_TRACE(to_string(seq));
    const double lock = is_proper_euler(seq) ? 0.0 : kPi / 2;
    for (double d : {1e-6, 1e-9, 1e-11, 1e-12, 2e-12, 1e-13, 1e-15})
      for (int k = 0; k < 20; ++k) {
        const Vector3 chi0(uniform(-kPi, kPi), lock + (is_proper_euler(seq) ? d : -d),
                           uniform(-kPi, kPi));
        const Matrix3 C = rotation_from_euler(seq, chi0);
        EXPECT_TRUE(is_close(rotation_from_euler(seq, euler_from_rotation(seq, C)), C, 0, 1e-14))
            << "d = " << d;
      }
  }
}

TEST(EulerAngles, IsGimbalLockDetectsOnlyTheSingularMiddleAngle) {
  EXPECT_TRUE(is_gimbal_lock(EulerSequence::ZYX, Vector3(0.2, kPi / 2, 0.3)));
  EXPECT_TRUE(is_gimbal_lock(EulerSequence::XYZ, Vector3(0.2, -kPi / 2, 0.3)));
  EXPECT_FALSE(is_gimbal_lock(EulerSequence::ZYX, Vector3(0.2, 0.0, 0.3)));
  EXPECT_TRUE(is_gimbal_lock(EulerSequence::ZYZ, Vector3(0.2, 0.0, 0.3)));
  EXPECT_TRUE(is_gimbal_lock(EulerSequence::ZXZ, Vector3(0.2, kPi, 0.3)));
  EXPECT_FALSE(is_gimbal_lock(EulerSequence::ZYZ, Vector3(0.2, kPi / 2, 0.3)));
  EXPECT_FALSE(is_gimbal_lock(EulerSequence::ZYX, Vector3(0.2, kPi / 2 - 1e-6, 0.3)));
  EXPECT_TRUE(is_gimbal_lock(EulerSequence::ZYX, Vector3(0.2, kPi / 2 - 1e-6, 0.3), 1e-5));
}

// The course notes' closed forms for ZYX, ZYZ and ZXZ are right; check them literally.
TEST(EulerAngles, NotesFormulasForZyxZyzZxzAgree) {
  for (int k = 0; k < 200; ++k) {
    const Matrix3 c = random_rotation();
    const Vector3 zyx(std::atan2(c(1, 0), c(0, 0)),
                      std::atan2(-c(2, 0), std::hypot(c(2, 1), c(2, 2))),
                      std::atan2(c(2, 1), c(2, 2)));
    EXPECT_TRUE(is_close(euler_from_rotation(EulerSequence::ZYX, c), zyx, 0, 1e-12));
    const Vector3 zyz(std::atan2(c(1, 2), c(0, 2)),
                      std::atan2(std::hypot(c(0, 2), c(1, 2)), c(2, 2)),
                      std::atan2(c(2, 1), -c(2, 0)));
    EXPECT_TRUE(is_close(euler_from_rotation(EulerSequence::ZYZ, c), zyz, 0, 1e-12));
    const Vector3 zxz(std::atan2(c(0, 2), -c(1, 2)),
                      std::atan2(std::hypot(c(0, 2), c(1, 2)), c(2, 2)),
                      std::atan2(c(2, 0), c(2, 1)));
    EXPECT_TRUE(is_close(euler_from_rotation(EulerSequence::ZXZ, c), zxz, 0, 1e-12));
  }
}

// Notes error: the notes give the Cardan XYZ third angle as atan2(c12, −c11); the correct
// expression for C = C_x C_y C_z is atan2(−c12, c11).
TEST(EulerAngles, CardanXyzThirdAngleIsAtan2MinusC12C11NotTheNotesFormula) {
  const Vector3 chi(0.4, -0.3, 0.9);
  const Matrix3 c = rotation_from_euler(EulerSequence::XYZ, chi);
  EXPECT_NEAR(std::atan2(-c(0, 1), c(0, 0)), chi[2], 1e-15);
  EXPECT_GT(std::abs(std::remainder(std::atan2(c(0, 1), -c(0, 0)) - chi[2], 2 * kPi)), 1.0);
  // first and second angle of the notes are right
  EXPECT_NEAR(std::atan2(-c(1, 2), c(2, 2)), chi[0], 1e-15);
  EXPECT_NEAR(std::atan2(c(0, 2), std::hypot(c(0, 0), c(0, 1))), chi[1], 1e-15);
  EXPECT_TRUE(is_close(euler_from_rotation(EulerSequence::XYZ, c), chi, 0, 1e-15));
}

TEST(EulerAngles, QuaternionConversionsAgreeWithMatrixConversions) {
  for (EulerSequence seq : kAllEulerSequences) {
    for (int k = 0; k < 200; ++k) {
      const Vector3 chi = random_euler(seq);
      const Quaternion q = quat_from_euler(seq, chi);
      EXPECT_TRUE(is_close(q.rotation_matrix(), rotation_from_euler(seq, chi), 0, 3e-15));
      EXPECT_TRUE(is_close(euler_from_quat(seq, q), chi, 0, 1e-12));
    }
  }
}

TEST(EulerAngles, NamesRoundTripAndUnknownNamesThrowNameError) {
  for (EulerSequence seq : kAllEulerSequences)
    EXPECT_EQ(euler_sequence_from_string(to_string(seq)), seq);
  EXPECT_EQ(to_string(EulerSequence::ZYX), "ZYX");
  EXPECT_EQ(euler_sequence_from_string("XZX"), EulerSequence::XZX);
  EXPECT_THROW(euler_sequence_from_string("ZZY"), NameError);
  EXPECT_THROW(euler_sequence_from_string("zyx"), NameError);
  try {
    euler_sequence_from_string("XYX2");
    FAIL();
  } catch (const NameError& e) {
    EXPECT_NE(std::string(e.what()).find("XYX2"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("ZYZ"), std::string::npos);
  }
}

TEST(EulerAngles, BadInputThrowsDomainError) {
  EXPECT_THROW(euler_from_rotation(EulerSequence::ZYX, 1.1 * Matrix3::Identity()), DomainError);
  EXPECT_THROW(euler_from_rotation(EulerSequence::ZYX, -Matrix3::Identity()), DomainError);
  EXPECT_THROW(rotation_from_euler(EulerSequence::ZYX, Vector3(0, std::nan(""), 0)), DomainError);
}
