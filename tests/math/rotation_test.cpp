// Tests of rodyn/math/rotation.hpp (and the small skew.hpp, transform.hpp).
#include "rodyn/math/angle.hpp"
#include "rodyn/math/rotation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include "rodyn/core/error.hpp"
#include "rodyn/math/quaternion.hpp"
#include "rodyn/math/skew.hpp"
#include "rodyn/math/transform.hpp"
#include "support/math_helpers.hpp"

namespace {

using rodyn::Matrix3;
using rodyn::Vector3;


using namespace rodyn::test::math;  // rng, uniform, random_*, is_close

}  // namespace

using namespace rodyn;

// Oracle: C_axis(a) = I + sin a S(e) + (1 − cos a) S(e)² (Rodrigues about a unit axis).
TEST(ElementaryRotations, EqualRodriguesAboutTheCoordinateAxis) {
  for (int k = 0; k < 100; ++k) {
    const double a = uniform(-4.0, 4.0);
    for (int ax = 0; ax < 3; ++ax) {
      const Matrix3 S = skew(Vector3::Unit(ax));
      const Matrix3 R = Matrix3::Identity() + std::sin(a) * S + (1 - std::cos(a)) * S * S;
      EXPECT_TRUE(is_close(elementary_rotation(static_cast<Axis>(ax), a), R, 0, 1e-15));
    }
    EXPECT_TRUE(is_close(C_x(a), elementary_rotation(Axis::X, a), 0, 0));
    EXPECT_TRUE(is_close(C_y(a), elementary_rotation(Axis::Y, a), 0, 0));
    EXPECT_TRUE(is_close(C_z(a), elementary_rotation(Axis::Z, a), 0, 0));
  }
}

TEST(ElementaryRotations, PassiveUseReexpressesAVectorInTheRotatedFrame) {
  // Frame B is A turned by +90° about z: B's x axis is A's y axis, so A_r = C_AB B_r maps
  // B_e_x to A_e_y (passive); applied actively to A_e_x it rotates it onto A_e_y as well.
  const Matrix3 C_AB = C_z(kPi / 2);
  EXPECT_TRUE(is_close(C_AB * Vector3::UnitX(), Vector3::UnitY(), 0, 1e-16));
  EXPECT_TRUE(is_close(C_AB.transpose() * Vector3::UnitY(), Vector3::UnitX(), 0, 1e-16));
}

TEST(RotationMatrix, CompositionIsProductAndInverseIsTranspose) {
  for (int k = 0; k < 200; ++k) {
    const Matrix3 C_AB = random_rotation(), C_BC = random_rotation();
    const Vector3 C_r = random_vector();
    const Matrix3 C_AC = C_AB * C_BC;
    EXPECT_TRUE(is_rotation_matrix(C_AC, 1e-14));
    EXPECT_TRUE(is_close(C_AC * C_r, C_AB * (C_BC * C_r), 0, 1e-15));
    EXPECT_TRUE(is_close(C_AB.transpose(), C_AB.inverse(), 0, 1e-14));
  }
}

TEST(RotationMatrix, IsRotationMatrixRejectsReflectionsScalingsAndNaN) {
  EXPECT_TRUE(is_rotation_matrix(Matrix3::Identity()));
  EXPECT_TRUE(is_rotation_matrix(random_rotation(), 1e-14));
  EXPECT_FALSE(is_rotation_matrix(-Matrix3::Identity()));
  EXPECT_FALSE(is_rotation_matrix(1.001 * random_rotation()));
  Matrix3 N = random_rotation();
  N(1, 2) = std::nan("");
  EXPECT_FALSE(is_rotation_matrix(N));
  EXPECT_THROW(check_rotation_matrix("C", -Matrix3::Identity()), DomainError);
  EXPECT_THROW(check_rotation_matrix("C", N), DomainError);
  try {
    check_rotation_matrix("my_C", 2.0 * Matrix3::Identity());
    FAIL();
  } catch (const DomainError& e) {
    EXPECT_NE(std::string(e.what()).find("my_C"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("det"), std::string::npos);
  }
}

TEST(ProjectToRotation, RecoversAPerturbedRotationAndIsIdempotent) {
  double worst = 0;
  for (int k = 0; k < 200; ++k) {
    const Matrix3 C = random_rotation();
    Matrix3 noise;
    for (int i = 0; i < 9; ++i) noise(i) = uniform(-1e-7, 1e-7);
    const Matrix3 P = project_to_rotation(C + noise);
    EXPECT_TRUE(is_rotation_matrix(P, 1e-14));
    worst = std::max(worst, (P - C).cwiseAbs().maxCoeff());
    EXPECT_TRUE(is_close(project_to_rotation(C), C, 0, 1e-14));
  }
  EXPECT_LT(worst, 3e-7);
}

TEST(ProjectToRotation, IsTheNearestRotationInFrobeniusNorm) {
  for (int k = 0; k < 50; ++k) {
    Matrix3 M;
    for (int i = 0; i < 9; ++i) M(i) = uniform(-1, 1);
    if (std::abs(M.determinant()) < 1e-2) continue;
    const Matrix3 P = project_to_rotation(M);
    ASSERT_TRUE(is_rotation_matrix(P, 1e-13));
    const double d = (M - P).norm();
    for (int j = 0; j < 20; ++j)  // no nearby or random rotation is closer
      EXPECT_LE(d, (M -
                    P * rodyn::Quaternion(1, 1e-3 * random_vector()).normalized().rotation_matrix())
                           .norm() +
                       1e-12);
  }
}

TEST(ProjectToRotation, FlipsReflectionsToProperRotations) {
  const Matrix3 R = Vector3(1, 1, -1).asDiagonal();  // det −1
  const Matrix3 P = project_to_rotation(R);
  EXPECT_TRUE(is_rotation_matrix(P, 1e-14));
}

TEST(ProjectToRotation, ThrowsForRankDeficientOrNonFiniteInput) {
  Matrix3 M = Matrix3::Zero();
  M(0, 0) = 1.0;  // rank 1
  EXPECT_THROW(project_to_rotation(M), DomainError);
  Matrix3 N = Matrix3::Identity();
  N(0, 0) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(project_to_rotation(N), DomainError);
}

TEST(Skew, CrossProductAndUnskewRoundTrip) {
  for (int k = 0; k < 100; ++k) {
    const Vector3 a = random_vector(), b = random_vector();
    EXPECT_TRUE(is_close(skew(a) * b, a.cross(b), 0, 1e-15));
    EXPECT_TRUE(is_close(unskew(skew(a)), a, 0, 0));
    EXPECT_TRUE(is_close(skew(a).transpose(), -skew(a), 0, 0));
  }
}

TEST(Transform, InverseAndCompositionAgreeWithHomogeneousMatrices) {
  for (int k = 0; k < 100; ++k) {
    const Transform T_AB(random_rotation(), random_vector()),
        T_BC(random_rotation(), random_vector());
    const Vector3 B_r = random_vector();
    EXPECT_TRUE(is_close((T_AB * T_BC).matrix(), T_AB.matrix() * T_BC.matrix(), 0, 1e-14));
    EXPECT_TRUE(is_close(T_AB.inverse().matrix(), T_AB.matrix().inverse(), 0, 1e-13));
    EXPECT_TRUE(is_close(T_AB.act_inv(T_AB.act(B_r)), B_r, 0, 1e-14));
    EXPECT_TRUE(is_close(T_AB.inv_times(T_AB * T_BC).matrix(), T_BC.matrix(), 0, 1e-14));
  }
}
