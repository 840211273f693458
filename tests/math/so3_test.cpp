// Tests of rodyn/math/so3.hpp.
#include "rodyn/math/angle.hpp"
#include "rodyn/math/so3.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "rodyn/core/error.hpp"
#include "rodyn/math/quaternion.hpp"
#include "rodyn/math/rotation.hpp"
#include "rodyn/math/rotation_vector.hpp"
#include "rodyn/math/skew.hpp"
#include "support/math_helpers.hpp"

namespace {

using rodyn::Matrix3;
using rodyn::Vector3;


using namespace rodyn::test::math;  // rng, uniform, random_*, is_close

}  // namespace

using namespace rodyn;

TEST(BoxPlusMinus, MinusUndoesPlusInWorldAndBodyFrames) {
  for (int k = 0; k < 1000; ++k) {
    const Matrix3 C = random_rotation();
    const Vector3 phi = uniform(0.0, kPi - 1e-6) * random_unit_vector();
    EXPECT_TRUE(is_close(boxminus(boxplus(C, phi), C), phi, 0, 1e-14));
    EXPECT_TRUE(is_close(boxminus_body(boxplus_body(C, phi), C), phi, 0, 1e-14));
    const Matrix3 Cs = random_rotation();
    EXPECT_TRUE(is_close(boxplus(C, boxminus(Cs, C)), Cs, 0, 2e-15));
    EXPECT_TRUE(is_close(boxplus_body(C, boxminus_body(Cs, C)), Cs, 0, 2e-15));
    // the body error is the world error expressed in the body: B_Δφ = Cᵀ I_Δφ
    EXPECT_TRUE(is_close(boxminus_body(Cs, C), C.transpose() * boxminus(Cs, C), 0, 1e-13));
  }
}

TEST(BoxPlusMinus, WorldPerturbationIsLeftMultiplicationByExp) {
  const Matrix3 C = random_rotation();
  const Vector3 phi = random_vector();
  EXPECT_TRUE(is_close(boxplus(C, phi), exp_so3(phi) * C, 0, 2e-16));
  EXPECT_TRUE(is_close(boxplus_body(C, phi), C * exp_so3(phi), 0, 2e-16));
}

// For small errors the IK orientation error log(C* Cᵀ) ≈ vee(C* Cᵀ − I) (first order).
TEST(BoxPlusMinus, SmallErrorsAgreeWithTheLinearizedRotationError) {
  for (int k = 0; k < 100; ++k) {
    const Matrix3 C = random_rotation();
    const Vector3 dphi = 1e-6 * random_unit_vector();
    const Matrix3 Cs = exp_so3(dphi) * C;
    EXPECT_TRUE(is_close(boxminus(Cs, C), unskew(Cs * C.transpose()), 1e-11, 1e-18));
  }
}

TEST(BoxPlusMinus, QuaternionVersionsAgreeWithMatrixVersionsForEitherSign) {
  for (int k = 0; k < 1000; ++k) {
    const Quaternion q = Quaternion::from_rotation_matrix(random_rotation());
    const Quaternion qs = Quaternion::from_rotation_matrix(random_rotation());
    const Quaternion nq(Vector4(-q.wxyz()));
    const Vector3 phi = random_vector(-2, 2);
    EXPECT_TRUE(is_close(boxplus(q, phi).rotation_matrix(), boxplus(q.rotation_matrix(), phi), 0,
                         2e-15));
    EXPECT_TRUE(is_close(boxplus_body(q, phi).rotation_matrix(),
                         boxplus_body(q.rotation_matrix(), phi), 0, 2e-15));
    const Vector3 e = boxminus(qs.rotation_matrix(), q.rotation_matrix());
    EXPECT_TRUE(is_close(boxminus(qs, q), e, 0, 1e-13));
    EXPECT_TRUE(is_close(boxminus(qs, nq), e, 0, 1e-13));
    EXPECT_TRUE(is_close(boxminus_body(qs, q),
                         boxminus_body(qs.rotation_matrix(), q.rotation_matrix()), 0, 1e-13));
  }
}

TEST(BoxPlusMinus, BadInputThrowsDomainError) {
  EXPECT_THROW(boxplus(2.0 * Matrix3::Identity(), Vector3::Zero()), DomainError);
  EXPECT_THROW(boxminus(Matrix3::Identity(), -Matrix3::Identity()), DomainError);
  EXPECT_THROW(boxminus(Quaternion(2, 0, 0, 0), Quaternion()), DomainError);
  EXPECT_THROW(boxplus(Quaternion(), Vector3(std::nan(""), 0, 0)), DomainError);
}
