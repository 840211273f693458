// Spatial algebra against its 6×6 matrix forms.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <random>

#include "rodyn/math/quaternion.hpp"
#include "rodyn/spatial/inertia.hpp"
#include "rodyn/spatial/motion.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::rel_err;

struct Rng {
  std::mt19937_64 g{7};
  std::uniform_real_distribution<double> u{-1.0, 1.0};
  double operator()() { return u(g); }
  Vector3 v3() { return Vector3((*this)(), (*this)(), (*this)()); }
  Vector6 v6() {
    Vector6 x;
    x << v3(), v3();
    return x;
  }
  Transform T() {
    return {Quaternion((*this)(), (*this)(), (*this)(), (*this)()).normalized().rotation_matrix(),
            v3()};
  }
  SpatialInertia I() {
    const Vector3 d(0.2 + std::abs((*this)()), 0.2 + std::abs((*this)()),
                    0.2 + std::abs((*this)()));
    const Matrix3 R = T().C;
    const Vector3 l(d.y() + d.z(), d.x() + d.z(), d.x() + d.y());  // box-like: triangle holds
    return SpatialInertia::from_com(1.0 + std::abs((*this)()), v3(),
                                    R * l.asDiagonal() * R.transpose());
  }
};

TEST(Spatial, MotionActionEqualsAdjointMatrix) {
  Rng r;
  for (int k = 0; k < 100; ++k) {
    const Transform T = r.T();
    const Motion m(r.v6());
    EXPECT_LT(rel_err(act(T, m).vector(), adjoint(T) * m.vector()), 1e-15);
    EXPECT_LT(rel_err(act_inv(T, m).vector(), adjoint(T).inverse() * m.vector()), 1e-14);
    EXPECT_LT(rel_err(act_inv(T, act(T, m)).vector(), m.vector()), 1e-14);
  }
}

TEST(Spatial, ForceActionEqualsDualAdjointAndPreservesPower) {
  Rng r;
  for (int k = 0; k < 100; ++k) {
    const Transform T = r.T();
    const Motion m(r.v6());
    const Force f(r.v6());
    EXPECT_LT(rel_err(act(T, f).vector(), dual_adjoint(T) * f.vector()), 1e-15);
    EXPECT_LT(rel_err(dual_adjoint(T), adjoint(T).inverse().transpose()), 1e-14);
    EXPECT_LT(rel_err(act_inv(T, f).vector(), dual_adjoint(T).inverse() * f.vector()), 1e-14);
    EXPECT_NEAR(dot(act(T, m), act(T, f)), dot(m, f), 1e-14);  // power is frame-invariant
  }
}

TEST(Spatial, CrossProductsEqualTheirMatrices) {
  Rng r;
  for (int k = 0; k < 100; ++k) {
    const Motion a(r.v6()), b(r.v6());
    const Force f(r.v6());
    EXPECT_LT(rel_err(cross(a, b).vector(), motion_cross_matrix(a) * b.vector()), 1e-15);
    EXPECT_LT(rel_err(cross(a, f).vector(), force_cross_matrix(a) * f.vector()), 1e-15);
    EXPECT_LT(rel_err(force_cross_matrix(a), -motion_cross_matrix(a).transpose()), 1e-15);
    // Ad(T) (a × b) = (Ad a) × (Ad b)
    const Transform T = r.T();
    EXPECT_LT(rel_err(act(T, cross(a, b)).vector(), cross(act(T, a), act(T, b)).vector()), 1e-14);
  }
}

TEST(SpatialInertia, MatrixIsSymmetricPositiveDefiniteAndMatchesProduct) {
  Rng r;
  for (int k = 0; k < 100; ++k) {
    const SpatialInertia I = r.I();
    const Matrix6 M = I.matrix();
    EXPECT_LT(rel_err(M, M.transpose()), 1e-15);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix6>(M).eigenvalues().minCoeff(), 0.0);
    const Motion m(r.v6());
    EXPECT_LT(rel_err((I * m).vector(), M * m.vector()), 1e-14);
    EXPECT_NEAR(I.kinetic_energy(m), 0.5 * m.vector().dot(M * m.vector()), 1e-13);
  }
}

TEST(SpatialInertia, TransformEqualsCongruenceWithDualAdjoint) {
  // I_A = Ad*(T_AB) I_B Ad(T_AB)⁻¹ = Ad(T_AB)⁻ᵀ I_B Ad(T_AB)⁻¹
  Rng r;
  for (int k = 0; k < 100; ++k) {
    const SpatialInertia I = r.I();
    const Transform T = r.T();
    const Matrix6 Ainv = adjoint(T).inverse();
    EXPECT_LT(rel_err(I.transformed(T).matrix(), Ainv.transpose() * I.matrix() * Ainv), 1e-13);
    EXPECT_LT(rel_err(I.transformed(T).com(), T.act(I.com())), 1e-14);
    EXPECT_LT(rel_err(I.transformed(T).inertia_com(), T.C * I.inertia_com() * T.C.transpose()),
              1e-13);
  }
}

TEST(SpatialInertia, AddTransformedEqualsSumWithTransformedAndStaysSymmetric) {
  Rng r;
  for (int t = 0; t < 50; ++t) {
    const Matrix3 A = Matrix3::NullaryExpr([&]() { return r(); });
    const SpatialInertia I_A =
        SpatialInertia::from_com(1.0 + r() * r(), r.v3(), A * A.transpose() + Matrix3::Identity());
    const SpatialInertia I_B =
        SpatialInertia::from_com(2.0 + r(), r.v3(), A.transpose() * A + 0.5 * Matrix3::Identity());
    const Transform T = r.T();
    SpatialInertia sum = I_A;
    sum.add_transformed(I_B, T);
    EXPECT_LT(rel_err(sum.matrix(), (I_A + I_B.transformed(T)).matrix()), 1e-14);
    EXPECT_EQ(sum.inertia_origin(), sum.inertia_origin().transpose());
  }
}

TEST(SpatialInertia, AdditionAndParametersRoundTrip) {
  Rng r;
  const SpatialInertia a = r.I(), b = r.I();
  EXPECT_LT(rel_err((a + b).matrix(), a.matrix() + b.matrix()), 1e-15);
  EXPECT_LT(rel_err(SpatialInertia::from_parameters(a.parameters()).matrix(), a.matrix()), 1e-15);
  // CoM of the sum is the mass-weighted mean
  EXPECT_LT(rel_err((a + b).com(),
                    (a.mass() * a.com() + b.mass() * b.com()) / (a.mass() + b.mass())),
            1e-14);
}

}  // namespace
}  // namespace rodyn
