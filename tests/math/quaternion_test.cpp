// Tests of rodyn/math/quaternion.hpp.
#include "rodyn/math/angle.hpp"
#include "rodyn/math/quaternion.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include "rodyn/core/error.hpp"
#include "rodyn/math/rotation.hpp"
#include "rodyn/math/rotation_vector.hpp"
#include "rodyn/math/skew.hpp"
#include "support/math_helpers.hpp"
#include "support/no_alloc.hpp"

namespace {

using rodyn::Matrix3;
using rodyn::Vector3;


using namespace rodyn::test::math;  // rng, uniform, random_*, is_close

}  // namespace

using namespace rodyn;

namespace {

Quaternion random_quat() {
  std::normal_distribution<double> n(0.0, 1.0);
  return Quaternion(n(rng()), n(rng()), n(rng()), n(rng())).normalized();
}

// ξ and −ξ are the same rotation.
::testing::AssertionResult same_rotation(const Quaternion& a, const Quaternion& b, double tol) {
  const double e = std::min((a.wxyz() - b.wxyz()).cwiseAbs().maxCoeff(),
                            (a.wxyz() + b.wxyz()).cwiseAbs().maxCoeff());
  if (e <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "error " << e << ": " << a.wxyz().transpose() << " vs " << b.wxyz().transpose();
}

}  // namespace

TEST(Quaternion, ProductComposesRotationsAndRotateMatchesTheMatrix) {
  for (int k = 0; k < 1000; ++k) {
    const Quaternion a = random_quat(), b = random_quat();
    const Vector3 v = random_vector();
    EXPECT_TRUE(is_close((a * b).rotation_matrix(), a.rotation_matrix() * b.rotation_matrix(), 0,
                         3e-15));
    EXPECT_TRUE(is_close(a.rotate(v), a.rotation_matrix() * v, 0, 1e-15));
    EXPECT_TRUE(is_close((a * Quaternion(0.0, v) * a.conjugate()).vec(), a.rotate(v), 0, 1e-15));
    EXPECT_TRUE(is_close((a * a.inverse()).wxyz(), Quaternion().wxyz(), 0, 1e-15));
  }
}

TEST(Quaternion, LeftAndRightProductMatricesReproduceTheHamiltonProduct) {
  for (int k = 0; k < 200; ++k) {
    const Quaternion a = random_quat(), b = random_quat();
    EXPECT_TRUE(is_close(quat_left_matrix(a) * b.wxyz(), (a * b).wxyz(), 0, 1e-15));
    EXPECT_TRUE(is_close(quat_right_matrix(b) * a.wxyz(), (a * b).wxyz(), 0, 1e-15));
    EXPECT_TRUE(is_close(quat_left_matrix(a.conjugate()), quat_left_matrix(a).transpose(), 0, 0));
    // left and right multiplications commute
    EXPECT_TRUE(is_close(quat_left_matrix(a) * quat_right_matrix(b),
                         quat_right_matrix(b) * quat_left_matrix(a), 0, 1e-15));
  }
  // the notes' matrix [ξ0 −ξ1 −ξ2 −ξ3; ξ1 ξ0 −ξ3 ξ2; ξ2 ξ3 ξ0 −ξ1; ξ3 −ξ2 ξ1 ξ0] is M_l
  const Quaternion q(0.1, 0.2, 0.3, 0.4);
  Eigen::Matrix4d notes;
  notes << 0.1, -0.2, -0.3, -0.4, 0.2, 0.1, -0.4, 0.3, 0.3, 0.4, 0.1, -0.2, 0.4, -0.3, 0.2, 0.1;
  EXPECT_TRUE(is_close(quat_left_matrix(q), notes, 0, 0));
}

TEST(Quaternion, MatrixRoundTripForThousandRandomRotations) {
  double worst = 0;
  for (int k = 0; k < 1000; ++k) {
    const Quaternion q = random_quat();
    const Quaternion q2 = Quaternion::from_rotation_matrix(q.rotation_matrix());
    EXPECT_GE(q2.w(), 0.0);
    EXPECT_TRUE(same_rotation(q2, q, 1e-15));
    const Matrix3 C = random_rotation();
    worst =
        std::max(worst,
                 (Quaternion::from_rotation_matrix(C).rotation_matrix() - C).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 2e-15);
}

// Traces near −1 (θ near π): the naive ξ₀ = ½√(1 + tr C) loses all digits there.
TEST(Quaternion, ShepperdIsAccurateForTracesNearMinusOne) {
  double worst = 0;
  for (int k = 0; k < 200; ++k) {
    const Vector3 n = random_unit_vector();
    for (double d : {1e-2, 1e-5, 1e-8, 1e-10, 1e-13, 0.0}) {
      const Quaternion q = quat_exp((kPi - d) * n);
      const Matrix3 C = q.rotation_matrix();
      const Quaternion q2 = Quaternion::from_rotation_matrix(C);
      EXPECT_TRUE(same_rotation(q2, q, 1e-15)) << "d = " << d;
      EXPECT_NEAR(q2.norm(), 1.0, 1e-15);
      worst = std::max(worst, (q2.rotation_matrix() - C).cwiseAbs().maxCoeff());
    }
  }
  for (int ax = 0; ax < 3; ++ax) {  // exact half turns about the coordinate axes
    const Quaternion q2 =
        Quaternion::from_rotation_matrix(elementary_rotation(static_cast<Axis>(ax), kPi));
    EXPECT_TRUE(same_rotation(q2, Quaternion(0.0, Vector3::Unit(ax)), 1e-16));
  }
  EXPECT_LT(worst, 2e-15);
}

TEST(Quaternion, ExpAndLogAgreeWithSo3AndInvertEachOther) {
  for (int k = 0; k < 1000; ++k) {
    const Vector3 phi = uniform(0.0, kPi - 1e-9) * random_unit_vector();
    const Quaternion q = quat_exp(phi);
    EXPECT_NEAR(q.norm(), 1.0, 1e-15);
    EXPECT_TRUE(is_close(q.rotation_matrix(), exp_so3(phi), 0, 2e-15));
    EXPECT_TRUE(is_close(quat_log(q), phi, 0, 2e-15));
    EXPECT_TRUE(is_close(quat_log(Quaternion(Vector4(-q.wxyz()))), phi, 0, 2e-15));
    const Matrix3 C = random_rotation();
    EXPECT_TRUE(is_close(quat_log(Quaternion::from_rotation_matrix(C)), log_so3(C), 0, 1e-14));
  }
  for (double t : {0.0, 1e-300, 1e-12, 0.99e-4, 1.01e-4}) {
    const Vector3 phi = t * random_unit_vector();
    EXPECT_TRUE(is_close(quat_log(quat_exp(phi)), phi, 1e-15, 1e-300));
  }
  const Vector3 n = random_unit_vector();
  // exactly π: ±φ are the same rotation; the result is one of them
  const Vector3 phi_pi = quat_log(quat_exp(kPi * n));
  EXPECT_TRUE(is_close(phi_pi.cwiseAbs(), kPi * n.cwiseAbs(), 0, 1e-15));
  EXPECT_TRUE(is_close(exp_so3(phi_pi), exp_so3(kPi * n), 0, 1e-15));
}

TEST(Slerp, EndpointsAreTheInputsAndMidpointIsHalfTheRelativeRotation) {
  for (int k = 0; k < 500; ++k) {
    const Quaternion a = random_quat(), b = random_quat();
    EXPECT_TRUE(same_rotation(slerp(a, b, 0.0), a, 1e-15));
    EXPECT_TRUE(same_rotation(slerp(a, b, 1.0), b, 1e-14));
    const Vector3 phi = quat_log(a.conjugate() * b);
    EXPECT_TRUE(same_rotation(slerp(a, b, 0.5), a * quat_exp(0.5 * phi), 1e-15));
    // classic formula (sin((1−t)Ω) a + sin(tΩ) b)/sin Ω on the shorter arc
    const Quaternion bb = a.wxyz().dot(b.wxyz()) < 0 ? Quaternion(Vector4(-b.wxyz())) : b;
    const double Om = std::acos(std::min(1.0, a.wxyz().dot(bb.wxyz())));
    if (Om > 1e-3) {
      const double t = uniform(0, 1);
      const Vector4 ref = (std::sin((1 - t) * Om) * a.wxyz() + std::sin(t * Om) * bb.wxyz()) /
                          std::sin(Om);
      EXPECT_TRUE(same_rotation(slerp(a, b, t), Quaternion(ref), 1e-12));
    }
  }
}

TEST(Slerp, TakesTheShorterArcForEitherSignOfTheTarget) {
  for (int k = 0; k < 100; ++k) {
    const Quaternion a = random_quat(), b = random_quat();
    const Quaternion nb(Vector4(-b.wxyz()));
    const double t = uniform(0, 1);
    EXPECT_TRUE(same_rotation(slerp(a, b, t), slerp(a, nb, t), 1e-15));
    EXPECT_NEAR(quat_log(a.conjugate() * slerp(a, b, t)).norm(),
                t * quat_log(a.conjugate() * b).norm(), 1e-14);
    EXPECT_LE(quat_log(a.conjugate() * b).norm(), kPi + 1e-15);
  }
}

TEST(Slerp, HasConstantAngularRate) {
  for (int k = 0; k < 100; ++k) {
    const Quaternion a = random_quat(), b = random_quat();
    const double total = quat_log(a.conjugate() * b).norm();
    Quaternion prev = a;
    Vector3 omega_prev = Vector3::Zero();
    for (int i = 1; i <= 20; ++i) {
      const Quaternion cur = slerp(a, b, i / 20.0);
      const Vector3 omega = quat_log(prev.conjugate() * cur);  // body-frame increment
      EXPECT_NEAR(omega.norm(), total / 20.0, 1e-13);
      if (i > 1) {
        EXPECT_TRUE(is_close(omega, omega_prev, 0, 1e-13));  // same axis in the body
      }
      omega_prev = omega;
      prev = cur;
    }
  }
}

TEST(Slerp, IsAccurateForNearlyParallelInputs) {
  for (int k = 0; k < 100; ++k) {
    const Quaternion a = random_quat();
    const Vector3 phi = 1e-12 * random_unit_vector();
    const Quaternion b = a * quat_exp(phi);
    const Quaternion m = slerp(a, b, 0.25);
    EXPECT_TRUE(m.wxyz().allFinite());
    EXPECT_NEAR(m.norm(), 1.0, 1e-15);
    // b itself carries rounding of 1e-16, so the relative rotation is known to that level
    EXPECT_TRUE(is_close(quat_log(a.conjugate() * m), 0.25 * phi, 0, 1e-15));
    EXPECT_TRUE(same_rotation(m, a * quat_exp(0.25 * phi), 4.5e-16));
    EXPECT_TRUE(same_rotation(slerp(a, a, 0.3), a, 2.3e-16));
  }
}

// Oracle: the closed form ξ(t) = ξ₀ ⊗ exp(B_ω t) (body) / exp(I_ω t) ⊗ ξ₀ (inertial); its
// central difference equals quaternion_rate.
TEST(QuaternionRate, MatchesFiniteDifferenceOfTheClosedFormInBothFrames) {
  const double h = 1e-6;
  for (int k = 0; k < 300; ++k) {
    const Quaternion q = random_quat();
    const Vector3 w = random_vector(-3, 3);
    for (ReferenceFrame f : {ReferenceFrame::Body, ReferenceFrame::World}) {
      const Vector4 fd = (quat_integrate(q, w, h, f).wxyz() - quat_integrate(q, w, -h, f).wxyz()) /
                         (2 * h);
      EXPECT_TRUE(is_close(quaternion_rate(q, w, f), fd, 1e-8, 1e-9));
      EXPECT_TRUE(is_close(angular_velocity_from_quaternion_rate(q, quaternion_rate(q, w, f), f), w,
                           0, 1e-14));
    }
    // body and inertial are related by I_ω = C B_ω
    EXPECT_TRUE(is_close(quaternion_rate(q, w, ReferenceFrame::Body),
                         quaternion_rate(q, q.rotate(w), ReferenceFrame::World), 1e-15, 1e-15));
  }
}

// RK4 integration of ξ̇ = ½ ξ ⊗ (0, ω) for constant ω converges to exp (fourth order).
TEST(QuaternionRate, Rk4IntegrationOfConstantOmegaConvergesToTheClosedFormExp) {
  for (ReferenceFrame f : {ReferenceFrame::Body, ReferenceFrame::World}) {
    const Quaternion q0 = random_quat();
    const Vector3 w = random_vector(-2, 2);
    const double T = 1.5;
    double prev_err = 0;
    for (int n : {50, 100, 200}) {
      const double dt = T / n;
      Vector4 x = q0.wxyz();
      auto rate = [&](const Vector4& y) {  // without renormalization: pure ODE
        const Quaternion o(0.0, w), yq(y);
        return Vector4(0.5 * (f == ReferenceFrame::Body ? yq * o : o * yq).wxyz());
      };
      for (int i = 0; i < n; ++i) {
        const Vector4 k1 = rate(x), k2 = rate(x + 0.5 * dt * k1), k3 = rate(x + 0.5 * dt * k2),
                      k4 = rate(x + dt * k3);
        x += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      }
      const double err = (x - quat_integrate(q0, w, T, f).wxyz()).cwiseAbs().maxCoeff();
      EXPECT_LT(err, 1e-6);
      if (prev_err > 0) {
        EXPECT_GT(prev_err / err, 12.0);  // ≈ 16 for fourth order
      }
      prev_err = err;
    }
  }
}

TEST(NormalizeChecked, NormalizesWithinToleranceAndThrowsBeyondNamingTheArgument) {
  const Quaternion q = random_quat();
  const Quaternion q_off(Vector4((1 + 5e-7) * q.wxyz()));
  const Quaternion n = normalize_checked(q_off);
  EXPECT_NEAR(n.norm(), 1.0, 2.3e-16);
  EXPECT_TRUE(is_close(q_off.wxyz(), (1 + 5e-7) * q.wxyz(), 0, 0));  // input unchanged
  EXPECT_THROW(normalize_checked(Quaternion(Vector4(1.01 * q.wxyz()))), DomainError);
  EXPECT_NO_THROW(normalize_checked(Quaternion(Vector4(1.01 * q.wxyz())), 0.02));
  EXPECT_THROW(normalize_checked(Quaternion(0, 0, 0, 0)), DomainError);
  EXPECT_THROW(normalize_checked(Quaternion(std::nan(""), 0, 0, 0)), DomainError);
  EXPECT_THROW(normalize_checked(Quaternion(1, std::numeric_limits<double>::infinity(), 0, 0)),
               DomainError);
  try {
    normalize_checked(Quaternion(2, 0, 0, 0), 1e-6, "xi_IB");
    FAIL();
  } catch (const DomainError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("xi_IB"), std::string::npos) << m;
    EXPECT_NE(m.find("2.0"), std::string::npos) << m;
  }
  // every quaternion entry point applies the policy
  const Quaternion bad(2, 0, 0, 0);
  EXPECT_THROW(quat_log(bad), DomainError);
  EXPECT_THROW(slerp(bad, q, 0.5), DomainError);
  EXPECT_THROW(slerp(q, bad, 0.5), DomainError);
  EXPECT_THROW(quaternion_rate(bad, Vector3::Zero(), ReferenceFrame::Body), DomainError);
  EXPECT_THROW(angular_velocity_from_quaternion_rate(bad, Vector4::Zero(), ReferenceFrame::Body),
               DomainError);
  EXPECT_THROW(euler_from_quat(EulerSequence::ZYX, bad), DomainError);
  EXPECT_THROW(quat_integrate(bad, Vector3::Zero(), 0.1, ReferenceFrame::Body), DomainError);
  EXPECT_THROW(quat_exp(Vector3(std::nan(""), 0, 0)), DomainError);
}

TEST(Quaternion, FixedSizeOperationsDoNotAllocate) {
  const Quaternion a = random_quat(), b = random_quat();
  const Vector3 w = random_vector();
  Vector4 sink = Vector4::Zero();
  {
    const test::NoAllocGuard guard;
    sink += quat_left_matrix(a) * b.wxyz();
    sink += slerp(a, b, 0.3).wxyz();
    sink += quat_exp(quat_log(a)).wxyz();
    sink += quaternion_rate(a, w, ReferenceFrame::Body);
    sink += quat_from_euler(EulerSequence::ZYX, w).wxyz();
    sink.head<3>() += euler_from_quat(EulerSequence::ZYZ, a);
    sink.head<3>() += log_so3(exp_so3(w));
    sink += Quaternion::from_rotation_matrix(a.rotation_matrix()).wxyz();
  }
  EXPECT_TRUE(sink.allFinite());
}
