// Tests of rodyn/math/angle_axis.hpp.
#include "rodyn/math/angle.hpp"
#include "rodyn/math/angle_axis.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>

#include "rodyn/core/error.hpp"
#include "rodyn/math/euler.hpp"
#include "rodyn/math/quaternion.hpp"
#include "rodyn/math/rotation.hpp"
#include "rodyn/math/rotation_vector.hpp"
#include "support/math_helpers.hpp"

namespace {

using rodyn::Matrix3;
using rodyn::Vector3;


using namespace rodyn::test::math;  // rng, uniform, random_*, is_close

}  // namespace

using namespace rodyn;

TEST(AngleAxis, RoundTripsWithMatrixRotationVectorAndQuaternion) {
  for (int k = 0; k < 1000; ++k) {
    const Matrix3 C = random_rotation();
    const AngleAxis aa = angle_axis_from_rotation(C);
    EXPECT_GE(aa.angle, 0.0);
    EXPECT_LE(aa.angle, kPi);
    EXPECT_NEAR(aa.axis.norm(), 1.0, 1e-15);
    EXPECT_TRUE(is_close(rotation_from_angle_axis(aa), C, 0, 2e-15));
    EXPECT_TRUE(is_close(rotation_vector_from_angle_axis(aa), log_so3(C), 0, 1e-15));
    const AngleAxis aa2 = angle_axis_from_rotation_vector(rotation_vector_from_angle_axis(aa));
    EXPECT_NEAR(aa2.angle, aa.angle, 1e-15);
    EXPECT_TRUE(is_close(aa2.axis, aa.axis, 0, 1e-15));
    const Quaternion q = quat_from_angle_axis(aa);
    EXPECT_TRUE(is_close(q.rotation_matrix(), C, 0, 2e-15));
    const AngleAxis aa3 = angle_axis_from_quat(q);
    EXPECT_NEAR(aa3.angle, aa.angle, 1e-14);
    EXPECT_TRUE(is_close(aa3.axis, aa.axis, 0, 1e-12));
    // angle-axis ↔ Euler through the matrix, all sequences
    for (EulerSequence seq : kAllEulerSequences)
      EXPECT_TRUE(is_close(rotation_from_angle_axis(angle_axis_from_rotation(
                               rotation_from_euler(seq, euler_from_rotation(seq, C)))),
                           C, 0, 4e-15));
  }
}

TEST(AngleAxis, IdentityHasZeroAngleAndTheDefaultAxisEx) {
  const AngleAxis aa = angle_axis_from_rotation(Matrix3::Identity());
  EXPECT_EQ(aa.angle, 0.0);
  EXPECT_TRUE(is_close(aa.axis, Vector3::UnitX(), 0, 0));
  EXPECT_EQ(angle_axis_from_rotation_vector(Vector3::Zero()).angle, 0.0);
}

TEST(AngleAxis, HalfTurnsRoundTrip) {
  for (int k = 0; k < 100; ++k) {
    const Vector3 n = random_unit_vector();
    const Matrix3 C = rotation_from_angle_axis({kPi, n});
    const AngleAxis aa = angle_axis_from_rotation(C);
    EXPECT_NEAR(aa.angle, kPi, 1e-15);
    EXPECT_NEAR(std::abs(aa.axis.dot(n)), 1.0, 1e-15);
    EXPECT_TRUE(is_close(rotation_from_angle_axis(aa), C, 0, 2e-15));
  }
}

// Notes error: n = (c32 − c23, c31 − c13, c21 − c12)/(2 sin θ) has the wrong sign in its
// second component; it must be c13 − c31.
TEST(AngleAxis, NotesAxisFormulaHasWrongSignInSecondComponent) {
  const Vector3 n = Vector3(0.3, 0.5, -0.2).normalized();
  const double t = 0.8;
  const Matrix3 c = rotation_from_angle_axis({t, n});
  const Vector3 correct = Vector3(c(2, 1) - c(1, 2), c(0, 2) - c(2, 0), c(1, 0) - c(0, 1)) /
                          (2 * std::sin(t));
  const Vector3 notes = Vector3(c(2, 1) - c(1, 2), c(2, 0) - c(0, 2), c(1, 0) - c(0, 1)) /
                        (2 * std::sin(t));
  EXPECT_TRUE(is_close(correct, n, 0, 1e-15));
  EXPECT_NEAR(notes[1], -n[1], 1e-15);
  EXPECT_TRUE(is_close(angle_axis_from_rotation(c).axis, n, 0, 1e-15));
}

TEST(AngleAxis, NonUnitAxisIsNormalizedWithinToleranceAndRejectedBeyond) {
  const Vector3 n = random_unit_vector();
  const Matrix3 C = rotation_from_angle_axis({0.7, n});
  EXPECT_TRUE(is_close(rotation_from_angle_axis({0.7, (1 + 1e-7) * n}), C, 0, 1e-15));
  EXPECT_THROW(rotation_from_angle_axis({0.7, 1.1 * n}), DomainError);
  EXPECT_THROW(rotation_from_angle_axis({0.7, Vector3::Zero()}), DomainError);
  EXPECT_THROW(rotation_from_angle_axis({std::nan(""), n}), DomainError);
  EXPECT_THROW(quat_from_angle_axis({0.7, 2.0 * n}), DomainError);
  try {
    normalize_checked(AngleAxis{0.1, 2.0 * n}, 1e-6, "target");
    FAIL();
  } catch (const DomainError& e) {
    EXPECT_NE(std::string(e.what()).find("target"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("2.0"), std::string::npos);
  }
}
