#include "rodyn/dynamics/aba.hpp"

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include <cstdio>

#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/dynamics/nonlinear_effects.hpp"
#include "rodyn/dynamics/rnea.hpp"
#include "rodyn/model/builder.hpp"
#include "rodyn/model/configuration.hpp"
#include "support/no_alloc.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::sci;

using test::rel_err;

TEST(Aba, InvertsRnea) {
  std::mt19937_64 rng(301);
  double worst = 0.0;
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    for (int s = 0; s < 5; ++s) {
      const test::State x = test::random_state(m, rng);
      const Eigen::VectorXd tau = rnea(m, d, x.q, x.u, x.du);
      const double e = rel_err(aba(m, d, x.q, x.u, tau), x.du);
      worst = std::max(worst, e);
      EXPECT_LT(e, 1e-10) << nm.name;
    }
  }
  RecordProperty("worst_rel_err", sci(worst));
}

TEST(Aba, EqualsMassMatrixSolveOfTauMinusNonlinearEffects) {
  std::mt19937_64 rng(302);
  std::uniform_real_distribution<double> uni(-10.0, 10.0);
  double worst = 0.0;
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    const test::State x = test::random_state(m, rng);
    const Eigen::VectorXd tau = Eigen::VectorXd::NullaryExpr(m.nv, [&]() { return uni(rng); });
    const Eigen::MatrixXd M = crba(m, d, x.q);
    const Eigen::VectorXd nle = nonlinear_effects(m, d, x.q, x.u);
    const Eigen::VectorXd du_ref = M.llt().solve(tau - nle);
    const double e = rel_err(aba(m, d, x.q, x.u, tau), du_ref);
    worst = std::max(worst, e);
    EXPECT_LT(e, 1e-10) << nm.name;
  }
  RecordProperty("worst_rel_err", sci(worst));
}

TEST(Aba, WithExternalWrenchesInvertsRneaWithExternalWrenches) {
  std::mt19937_64 rng(303);
  std::uniform_real_distribution<double> uni(-5.0, 5.0);
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    const test::State x = test::random_state(m, rng);
    std::vector<Force> f_ext(m.nbodies);
    for (int i = 1; i < m.nbodies; ++i)
      f_ext[i] =
          Force(Vector3(uni(rng), uni(rng), uni(rng)), Vector3(uni(rng), uni(rng), uni(rng)));
    const Eigen::VectorXd tau = rnea(m, d, x.q, x.u, x.du, f_ext);
    EXPECT_LT(rel_err(aba(m, d, x.q, x.u, tau, f_ext), x.du), 1e-10) << nm.name;
  }
}

// Two revolute z joints; body 2 (a leaf) has the given inertia, body 1 a unit-ish rod.
Model two_link(const SpatialInertia& I2, const SpatialInertia& I1) {
  ModelBuilder b("two_link");
  const int b1 = b.add_joint(0, JointType::Revolute, "j1", Transform(), Vector3::UnitZ(), "l1", I1);
  b.add_joint(b1, JointType::Revolute, "j2", Transform(Matrix3::Identity(), Vector3(1, 0, 0)),
              Vector3::UnitX(), "l2", I2);
  return b.build();
}

TEST(Aba, MasslessLeafOnRevoluteJointThrowsSingularArticulatedInertia) {
  const SpatialInertia rod =
      SpatialInertia::from_com(1.0, Vector3(0.5, 0, 0), Vector3(0.01, 0.1, 0.1).asDiagonal());
  const Model m = two_link(SpatialInertia::Zero(), rod);
  Data d(m);
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(m.nv);
  try {
    aba(m, d, z, z, z);
    FAIL() << "expected DomainError";
  } catch (const DomainError& e) {
    EXPECT_NE(std::string(e.what()).find("singular articulated inertia at joint 'j2'"),
              std::string::npos)
        << e.what();
  }
  // a point mass on the axis of its revolute joint is just as singular
  const Model m2 = two_link(SpatialInertia::from_com(1.0, Vector3::Zero(), Matrix3::Zero()), rod);
  Data d2(m2);
  EXPECT_THROW(aba(m2, d2, z, z, z), DomainError);
}

TEST(Aba, MasslessIntermediateBodyIsFine) {
  // j1 moves a massless body carrying a massive leaf (a universal joint split in two)
  const SpatialInertia rod =
      SpatialInertia::from_com(1.0, Vector3(0.5, 0.1, 0), Vector3(0.01, 0.1, 0.1).asDiagonal());
  const Model m = two_link(rod, SpatialInertia::Zero());
  Data d(m);
  std::mt19937_64 rng(304);
  const test::State x = test::random_state(m, rng);
  const Eigen::VectorXd tau = rnea(m, d, x.q, x.u, x.du);
  EXPECT_LT(rel_err(aba(m, d, x.q, x.u, tau), x.du), 1e-12);
}

TEST(Aba, DoesNotAllocateAndIsRepeatable) {
  std::mt19937_64 rng(305);
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    const test::State x = test::random_state(m, rng);
    const std::vector<Force> f_ext(m.nbodies, Force(Vector3(1, 2, 3), Vector3(4, 5, 6)));
    aba(m, d, x.q, x.u, x.du);
    aba(m, d, x.q, x.u, x.du, f_ext);
    aba(m, d, x.q, x.u, x.du);
    const Eigen::VectorXd first = d.du;
    {
      const test::NoAllocGuard guard;
      aba(m, d, x.q, x.u, x.du);
      aba(m, d, x.q, x.u, x.du, f_ext);
    }
    aba(m, d, x.q, x.u, x.du);
    EXPECT_EQ(d.du, first) << nm.name;
  }
}

TEST(Aba, RejectsBadSizesAndNonFiniteInputs) {
  const Model& m = test::test_models()[3].model;  // solo12(ff)
  Data d(m);
  const Eigen::VectorXd q = neutral(m), u = Eigen::VectorXd::Zero(m.nv);
  Eigen::VectorXd bad = u;
  bad[0] = std::nan("");
  EXPECT_THROW(aba(m, d, q.head(m.nv), u, u), SizeError);
  EXPECT_THROW(aba(m, d, q, u, Eigen::VectorXd::Zero(m.nv + 1)), SizeError);
  EXPECT_THROW(aba(m, d, q, u, bad), DomainError);
  EXPECT_THROW(aba(m, d, q, bad, u), DomainError);
  EXPECT_THROW(aba(m, d, q, u, u, std::vector<Force>(1)), SizeError);
}

}  // namespace
}  // namespace rodyn
