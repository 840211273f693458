// Tests of rodyn/math/so3.hpp.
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

namespace {

using rodyn::Matrix3;
using rodyn::Vector3;

constexpr double kPi = 3.14159265358979323846;

// Seeded generator (STYLE.md §6: never Eigen::Random), reseeded at the start of every test
// from the test's name so that each test draws the same numbers in any order or filter.
std::mt19937& rng() {
  static std::mt19937 g;
  static const ::testing::TestInfo* current = nullptr;
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  if (info != current) {
    current = info;
    std::uint32_t h = 2166136261u;  // FNV-1a of "suite.name", xor the file's seed
    for (const char* s : {info ? info->test_suite_name() : "", ".", info ? info->name() : ""})
      for (; *s; ++s) h = (h ^ static_cast<unsigned char>(*s)) * 16777619u;
    g.seed(h ^ 1007u);
  }
  return g;
}
double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng()); }
[[maybe_unused]] Vector3 random_vector(double a = -1.0, double b = 1.0) {
  return {uniform(a, b), uniform(a, b), uniform(a, b)};
}
[[maybe_unused]] Vector3 random_unit_vector() {
  std::normal_distribution<double> n(0.0, 1.0);
  Vector3 v;
  do v = Vector3(n(rng()), n(rng()), n(rng()));
  while (v.norm() < 1e-3);
  return v.normalized();
}
// Uniform on SO(3): normalized 4-D Gaussian as a quaternion (Shoemake).
[[maybe_unused]] Matrix3 random_rotation() {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Vector4d q(n(rng()), n(rng()), n(rng()), n(rng()));
  q.normalize();
  return rodyn::Quaternion(q).rotation_matrix();
}

// Elementwise |a − b| ≤ atol + rtol·max(|a|, |b|) (RBDL IsClose), reporting the worst entry.
::testing::AssertionResult is_close(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                    double rtol, double atol) {
  if (a.rows() != b.rows() || a.cols() != b.cols())
    return ::testing::AssertionFailure() << "shape " << a.rows() << "x" << a.cols() << " vs "
                                         << b.rows() << "x" << b.cols();
  double worst = 0.0;
  Eigen::Index wi = 0, wj = 0;
  bool ok = true;
  for (Eigen::Index j = 0; j < a.cols(); ++j)
    for (Eigen::Index i = 0; i < a.rows(); ++i) {
      const double e = std::abs(a(i, j) - b(i, j));
      const double lim = atol + rtol * std::max(std::abs(a(i, j)), std::abs(b(i, j)));
      if (!(e <= lim)) ok = false;
      if (!(e <= worst)) {
        worst = e;
        wi = i;
        wj = j;
      }
    }
  if (ok) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "max error " << worst << " at (" << wi << "," << wj
                                       << ")\n a =\n" << a << "\n b =\n" << b;
}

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
    EXPECT_TRUE(is_close(boxplus(q, phi).rotation_matrix(), boxplus(q.rotation_matrix(), phi), 0, 2e-15));
    EXPECT_TRUE(is_close(boxplus_body(q, phi).rotation_matrix(),
                         boxplus_body(q.rotation_matrix(), phi), 0, 2e-15));
    const Vector3 e = boxminus(qs.rotation_matrix(), q.rotation_matrix());
    EXPECT_TRUE(is_close(boxminus(qs, q), e, 0, 1e-13));
    EXPECT_TRUE(is_close(boxminus(qs, nq), e, 0, 1e-13));
    EXPECT_TRUE(is_close(boxminus_body(qs, q), boxminus_body(qs.rotation_matrix(), q.rotation_matrix()), 0, 1e-13));
  }
}

TEST(BoxPlusMinus, BadInputThrowsDomainError) {
  EXPECT_THROW(boxplus(2.0 * Matrix3::Identity(), Vector3::Zero()), DomainError);
  EXPECT_THROW(boxminus(Matrix3::Identity(), -Matrix3::Identity()), DomainError);
  EXPECT_THROW(boxminus(Quaternion(2, 0, 0, 0), Quaternion()), DomainError);
  EXPECT_THROW(boxplus(Quaternion(), Vector3(std::nan(""), 0, 0)), DomainError);
}
