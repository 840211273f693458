// Tests of rodyn/math/rotation_rates.hpp.
#include "rodyn/math/angle.hpp"
#include "rodyn/math/rotation_rates.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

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

namespace {

constexpr ReferenceFrame kFrames[2] = {ReferenceFrame::World, ReferenceFrame::Body};

const char* name(ReferenceFrame f) { return f == ReferenceFrame::World ? "inertial" : "body"; }

// Angular velocity of the rotation path s ↦ C(s) at s = 0 by central differences:
//   S(I_ω) = Ċ Cᵀ,  S(B_ω) = Cᵀ Ċ.
Vector3 fd_omega(const std::function<Matrix3(double)>& C, ReferenceFrame f, double h = 1e-5) {
  const Matrix3 dC = (C(h) - C(-h)) / (2 * h);
  const Matrix3 C0 = C(0.0);
  return f == ReferenceFrame::World ? unskew(dC * C0.transpose()) : unskew(C0.transpose() * dC);
}

Vector3 random_euler_angles(EulerSequence seq, double margin = 0.05) {
  const double lo = is_proper_euler(seq) ? margin : -kPi / 2 + margin;
  const double hi = is_proper_euler(seq) ? kPi - margin : kPi / 2 - margin;
  return {uniform(-kPi, kPi), uniform(lo, hi), uniform(-kPi, kPi)};
}

Eigen::Vector4d random_unit_quat() {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Vector4d(n(rng()), n(rng()), n(rng()), n(rng())).normalized();
}

// Random parameters of p in the regular region.
Eigen::VectorXd random_parameters(RotationParametrization p) {
  EulerSequence seq;
  if (is_euler(p, &seq)) return random_euler_angles(seq);
  if (p == RotationParametrization::RotationVector)
    return uniform(0.0, 1.9 * kPi) * random_unit_vector();
  return random_unit_quat();
}

}  // namespace

TEST(EulerRates, EveryEulerSequenceAndFrameMatchesFiniteDifferences) {
  double worst = 0;
  for (EulerSequence seq : kAllEulerSequences)
    for (ReferenceFrame f : kFrames) {
      SCOPED_TRACE(to_string(seq) + " " + name(f));
      for (int k = 0; k < 200; ++k) {
        const Vector3 chi = random_euler_angles(seq), dchi = random_vector(-2, 2);
        const Vector3 w_fd =
            fd_omega([&](double s) { return rotation_from_euler(seq, chi + s * dchi); }, f);
        const Vector3 w = E_R_euler(seq, chi, f) * dchi;
        ASSERT_TRUE(is_close(w, w_fd, 1e-8, 1e-9));
        worst = std::max(worst, (w - w_fd).cwiseAbs().maxCoeff() / std::max(1.0, w.norm()));
        // the inverse map recovers χ̇
        EXPECT_TRUE(is_close(E_R_euler_inverse(seq, chi, f) * w, dchi, 1e-10, 1e-11));
      }
    }
  EXPECT_LT(worst, 2e-9);
}

TEST(EulerRates, BodyMapIsTheInertialMapRotatedIntoTheBody) {
  for (EulerSequence seq : kAllEulerSequences) {
    const Vector3 chi = random_euler_angles(seq);
    EXPECT_TRUE(is_close(E_R_euler(seq, chi, ReferenceFrame::Body),
                         rotation_from_euler(seq, chi).transpose() *
                             E_R_euler(seq, chi, ReferenceFrame::World),
                         0, 1e-15));
  }
}

// Notes error: the Tait-Bryan body-rate matrix J_r (χ̇ = (φ̇, θ̇, ψ̇), roll-pitch-yaw order)
// is printed with sφcθ at (3,3); the correct entry is cφcθ:
//   J_r = [1 0 −sθ; 0 cφ sφcθ; 0 −sφ cφcθ]
TEST(EulerRates, TaitBryanBodyJrHasCosPhiCosThetaNotTheNotesSinPhiCosTheta) {
  const double psi = 0.7, theta = -0.4, phi = 1.2;
  const Matrix3 E = E_R_euler(EulerSequence::ZYX, Vector3(psi, theta, phi), ReferenceFrame::Body);
  // E's columns are (ψ̇, θ̇, φ̇); reorder them to the notes' (φ̇, θ̇, ψ̇)
  Matrix3 J;
  J << E.col(2), E.col(1), E.col(0);
  Matrix3 correct;
  correct << 1, 0, -std::sin(theta),                      //
      0, std::cos(phi), std::sin(phi) * std::cos(theta),  //
      0, -std::sin(phi), std::cos(phi) * std::cos(theta);
  EXPECT_TRUE(is_close(J, correct, 0, 1e-15));
  EXPECT_GT(std::abs(J(2, 2) - std::sin(phi) * std::cos(theta)), 0.5);  // the notes' value
}

TEST(EulerRates, InverseThrowsDomainErrorAtGimbalLockOfEverySequence) {
  for (EulerSequence seq : kAllEulerSequences)
    for (ReferenceFrame f : kFrames) {
      const double lock = is_proper_euler(seq) ? kPi : -kPi / 2;
      const Vector3 chi(0.3, lock, -0.2);
      try {
        E_R_euler_inverse(seq, chi, f);
        ADD_FAILURE() << to_string(seq) << " did not throw";
      } catch (const DomainError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find(to_string(seq)), std::string::npos) << m;
        EXPECT_NE(m.find(is_proper_euler(seq) ? "3.14159" : "-1.5707963"), std::string::npos) << m;
      }
      EXPECT_THROW(E_R_inverse(rotation_parametrization_from_string(to_string(seq)), chi, f),
                   DomainError);
      // E_R itself is fine there and has rank 2
      EXPECT_NEAR(E_R_euler(seq, chi, f).determinant(), 0.0, 1e-15);
    }
}

TEST(RotationVectorRates, LeftAndRightJacobiansMatchFiniteDifferencesInBothFrames) {
  double worst = 0;
  for (ReferenceFrame f : kFrames)
    for (int k = 0; k < 500; ++k) {
      const double t = k < 12 ? std::pow(10.0, -k) : uniform(0.0, 1.95 * kPi);
      const Vector3 phi = t * random_unit_vector(), dphi = random_vector(-2, 2);
      const Vector3 w_fd = fd_omega([&](double s) { return exp_so3(phi + s * dphi); }, f);
      const Vector3 w = E_R_rotation_vector(phi, f) * dphi;
      ASSERT_TRUE(is_close(w, w_fd, 1e-8, 1e-9)) << name(f) << " theta = " << t;
      worst = std::max(worst, (w - w_fd).cwiseAbs().maxCoeff() / std::max(1.0, w.norm()));
      EXPECT_TRUE(is_close(E_R_rotation_vector_inverse(phi, f) * w, dphi, 1e-9, 1e-10));
    }
  EXPECT_LT(worst, 2e-9);
}

TEST(RotationVectorRates, InverseThrowsAtTwoPiK) {
  const Vector3 n = random_unit_vector();
  for (ReferenceFrame f : kFrames) {
    EXPECT_THROW(E_R_rotation_vector_inverse(2 * kPi * n, f), DomainError);
    EXPECT_THROW(E_R_inverse(RotationParametrization::RotationVector, 2 * kPi * n, f), DomainError);
    EXPECT_NO_THROW(E_R_rotation_vector_inverse(kPi * n, f));
  }
}

// Quaternion: perturb along a tangent ξ̇ ⊥ ξ; C(s) = C(normalize(ξ + s ξ̇)).
TEST(QuaternionRates, ThreeByFourMapMatchesFiniteDifferencesAndInverseIsRightInverse) {
  double worst = 0;
  for (ReferenceFrame f : kFrames)
    for (int k = 0; k < 500; ++k) {
      const Eigen::Vector4d q = random_unit_quat();
      Eigen::Vector4d dq =
          Eigen::Vector4d(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
      const Eigen::Vector4d dq_t = dq - q.dot(dq) * q;
      const Vector3 w_fd = fd_omega(
          [&](double s) {
            return Quaternion(Vector4((q + s * dq_t).normalized())).rotation_matrix();
          },
          f);
      const Vector3 w = E_R_quaternion(Quaternion(q), f) * dq_t;
      ASSERT_TRUE(is_close(w, w_fd, 1e-8, 1e-9)) << name(f);
      worst = std::max(worst, (w - w_fd).cwiseAbs().maxCoeff() / std::max(1.0, w.norm()));
      // a radial ξ̇ does not rotate; E_R E_R⁻¹ = I; E_R⁻¹ ω = quaternion_rate
      EXPECT_TRUE(is_close(E_R_quaternion(Quaternion(q), f) * q, Vector3::Zero(), 0, 1e-15));
      EXPECT_TRUE(is_close(E_R_quaternion(Quaternion(q), f) *
                               E_R_quaternion_inverse(Quaternion(q), f),
                           Matrix3::Identity(), 0, 1e-15));
      EXPECT_TRUE(is_close(E_R_quaternion_inverse(Quaternion(q), f) * w,
                           quaternion_rate(Quaternion(q), w, f), 0, 1e-15));
      EXPECT_TRUE(is_close(E_R_quaternion_inverse(Quaternion(q), f) * w, dq_t, 1e-12, 1e-12));
    }
  EXPECT_LT(worst, 2e-9);
}

TEST(AngleAxisRates, FourParameterMapMatchesFiniteDifferencesAndInverseRecoversRates) {
  for (ReferenceFrame f : kFrames)
    for (int k = 0; k < 300; ++k) {
      const Vector3 n = random_unit_vector();
      const double t = uniform(0.05, 2 * kPi - 0.05);
      Vector3 dn = random_vector();
      dn -= n.dot(dn) * n;  // tangent to the unit sphere
      const double dt = uniform(-2, 2);
      const Vector3 w_fd = fd_omega(
          [&](double s) {
            return rotation_from_angle_axis({t + s * dt, (n + s * dn).normalized()});
          },
          f);
      Eigen::Vector4d dchi;
      dchi << dt, dn;
      const Vector3 w = E_R_angle_axis({t, n}, f) * dchi;
      ASSERT_TRUE(is_close(w, w_fd, 1e-8, 1e-9)) << name(f);
      EXPECT_TRUE(is_close(E_R_angle_axis_inverse({t, n}, f) * w, dchi, 1e-9, 1e-10));
    }
  EXPECT_THROW(E_R_angle_axis_inverse({0.0, Vector3::UnitZ()}, ReferenceFrame::Body), DomainError);
  EXPECT_THROW(E_R_angle_axis_inverse({2 * kPi, Vector3::UnitZ()}, ReferenceFrame::World),
               DomainError);
}

TEST(UniformInterface, EveryParametrizationAndFrameMatchesFiniteDifferences) {
  for (RotationParametrization p : kAllRotationParametrizations)
    for (ReferenceFrame f : kFrames) {
      SCOPED_TRACE(to_string(p) + " " + name(f));
      const int n = parametrization_size(p);
      for (int k = 0; k < 100; ++k) {
        const Eigen::VectorXd chi = random_parameters(p);
        Eigen::VectorXd dchi(n);
        for (int i = 0; i < n; ++i) dchi[i] = uniform(-2, 2);
        if (p == RotationParametrization::Quaternion) dchi -= chi.dot(dchi) * chi;
        const Vector3 w_fd = fd_omega(
            [&](double s) {
              Eigen::VectorXd c = chi + s * dchi;
              if (p == RotationParametrization::Quaternion) c.normalize();
              return rotation_from_parameters(p, c);
            },
            f);
        const Eigen::MatrixXd E = E_R(p, chi, f);
        ASSERT_EQ(E.rows(), 3);
        ASSERT_EQ(E.cols(), n);
        ASSERT_TRUE(is_close(E * dchi, w_fd, 1e-8, 1e-9));
        const Eigen::MatrixXd Einv = E_R_inverse(p, chi, f);
        ASSERT_EQ(Einv.rows(), n);
        ASSERT_EQ(Einv.cols(), 3);
        EXPECT_TRUE(is_close(E * Einv, Matrix3::Identity(), 1e-10, 1e-10));
      }
    }
}

TEST(UniformInterface, ParametrizeRoundTripsForThousandRandomRotations) {
  for (RotationParametrization p : kAllRotationParametrizations) {
    SCOPED_TRACE(to_string(p));
    for (int k = 0; k < 1000; ++k) {
      const Matrix3 C = random_rotation();
      const Eigen::VectorXd chi = parametrize(p, C);
      ASSERT_EQ(chi.size(), parametrization_size(p));
      ASSERT_TRUE(is_close(rotation_from_parameters(p, chi), C, 0, 2e-15));
    }
    // edge cases: identity, half turns about coordinate and random axes
    std::vector<Matrix3> edge = {Matrix3::Identity(),
                                 C_x(kPi),
                                 C_y(kPi),
                                 C_z(kPi),
                                 exp_so3(kPi * random_unit_vector()),
                                 exp_so3((kPi - 1e-9) * random_unit_vector())};
    for (const Matrix3& C : edge)
      EXPECT_TRUE(is_close(rotation_from_parameters(p, parametrize(p, C)), C, 0, 2e-15));
  }
}

// Every pair of parametrizations (matrix, 12 Euler, rotation vector, quaternion): a → C → b → C.
TEST(UniformInterface, EveryPairOfParametrizationsConvertsConsistently) {
  for (RotationParametrization a : kAllRotationParametrizations)
    for (RotationParametrization b : kAllRotationParametrizations)
      for (int k = 0; k < 20; ++k) {
        const Matrix3 C = rotation_from_parameters(a, random_parameters(a));
        const Eigen::VectorXd chi_b = parametrize(b, C);
        ASSERT_TRUE(is_close(rotation_from_parameters(b, chi_b), C, 0, 4e-15))
            << to_string(a) << " -> " << to_string(b);
        ASSERT_TRUE(is_close(parametrize(a, rotation_from_parameters(b, chi_b)), parametrize(a, C),
                             0, 1e-9))
            << to_string(a) << " -> " << to_string(b);
      }
}

TEST(UniformInterface, NamesRoundTripAndBadInputThrowsTypedErrors) {
  for (RotationParametrization p : kAllRotationParametrizations)
    EXPECT_EQ(rotation_parametrization_from_string(to_string(p)), p);
  EXPECT_EQ(rotation_parametrization_from_string("ZYX"), RotationParametrization::EulerZYX);
  EXPECT_EQ(rotation_parametrization_from_string("EulerZYZ"), RotationParametrization::EulerZYZ);
  EXPECT_EQ(rotation_parametrization_from_string("rotation_vector"),
            RotationParametrization::RotationVector);
  EXPECT_EQ(rotation_parametrization_from_string("quaternion"),
            RotationParametrization::Quaternion);
  EXPECT_THROW(rotation_parametrization_from_string("rpy"), NameError);
  EXPECT_EQ(parametrization_size(RotationParametrization::Quaternion), 4);
  EXPECT_EQ(parametrization_size(RotationParametrization::EulerXYX), 3);
  const Eigen::VectorXd three = Eigen::VectorXd::Zero(3), four = Eigen::VectorXd::Zero(4);
  EXPECT_THROW(E_R(RotationParametrization::Quaternion, three, ReferenceFrame::Body), SizeError);
  EXPECT_THROW(E_R(RotationParametrization::EulerZYX, four, ReferenceFrame::Body), SizeError);
  EXPECT_THROW(rotation_from_parameters(RotationParametrization::RotationVector, four), SizeError);
  // quaternion parameters: zero or far from unit norm
  EXPECT_THROW(rotation_from_parameters(RotationParametrization::Quaternion, four), DomainError);
  EXPECT_THROW(E_R_inverse(RotationParametrization::Quaternion, 2 * Eigen::Vector4d(1, 0, 0, 0),
                           ReferenceFrame::World),
               DomainError);
  Eigen::VectorXd nan3 = three;
  nan3[1] = std::nan("");
  EXPECT_THROW(E_R(RotationParametrization::EulerZYX, nan3, ReferenceFrame::Body), DomainError);
  EXPECT_THROW(parametrize(RotationParametrization::Quaternion, 2 * Matrix3::Identity()),
               DomainError);
}
