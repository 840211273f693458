#include "rodyn/dynamics/coriolis.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/dynamics/nonlinear_effects.hpp"
#include "rodyn/model/configuration.hpp"
#include "support/no_alloc.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::sci;

using test::rel_err;

using test::mass_matrix_rate;

TEST(CoriolisMatrix, TimesVelocityEqualsCoriolisCentrifugalForces) {
  std::mt19937_64 rng(501);
  double worst = 0.0;
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    for (int s = 0; s < 3; ++s) {
      const test::State x = test::random_state(m, rng);
      const Eigen::MatrixXd C = coriolis_matrix(m, d, x.q, x.u);
      const double e = rel_err(C * x.u, coriolis_centrifugal(m, d, x.q, x.u));
      worst = std::max(worst, e);
      EXPECT_LT(e, 1e-12) << nm.name;
    }
  }
  RecordProperty("worst_rel_err", sci(worst));
}

TEST(CoriolisMatrix, MassMatrixRateMinusTwiceCIsSkewSymmetric) {
  // Ṁ − 2C skew ⇔ Ṁ = C + Cᵀ; Ṁ by finite differences along the manifold curve q ⊕ u t
  std::mt19937_64 rng(502);
  double worst_skew = 0.0, worst_rate = 0.0;
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    const test::State x = test::random_state(m, rng);
    const Eigen::MatrixXd C = coriolis_matrix(m, d, x.q, x.u);
    const Eigen::MatrixXd dM = mass_matrix_rate(m, x.q, x.u, 1e-3);
    const Eigen::MatrixXd N = dM - 2.0 * C;
    const double scale = std::max(1.0, dM.cwiseAbs().maxCoeff());
    const double e_skew = (N + N.transpose()).cwiseAbs().maxCoeff() / scale;
    const double e_rate = rel_err(C + C.transpose(), dM);
    worst_skew = std::max(worst_skew, e_skew);
    worst_rate = std::max(worst_rate, e_rate);
    EXPECT_LT(e_skew, 1e-10) << nm.name;
    EXPECT_LT(e_rate, 1e-10) << nm.name;
  }
  RecordProperty("worst_skew", sci(worst_skew));
  RecordProperty("worst_rate", sci(worst_rate));
}

TEST(CoriolisMatrix, EqualsChristoffelSymbolsOfMassMatrixForFixedBase) {
  // C_ij = Σ_k Γ_ijk u_k,  Γ_ijk = ½ (∂_k M_ij + ∂_j M_ik − ∂_i M_jk)   (holonomic q only)
  std::mt19937_64 rng(503);
  double worst = 0.0;
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    if (m.floating_base) continue;
    Data d(m);
    const test::State x = test::random_state(m, rng);
    std::vector<Eigen::MatrixXd> dM(m.nv);
    for (int k = 0; k < m.nv; ++k) {
      Eigen::VectorXd e = Eigen::VectorXd::Zero(m.nv);
      e[k] = 1.0;
      dM[k] = mass_matrix_rate(m, x.q, e, 1e-3);
    }
    Eigen::MatrixXd C_ref = Eigen::MatrixXd::Zero(m.nv, m.nv);
    for (int i = 0; i < m.nv; ++i)
      for (int j = 0; j < m.nv; ++j)
        for (int k = 0; k < m.nv; ++k)
          C_ref(i, j) += 0.5 * (dM[k](i, j) + dM[j](i, k) - dM[i](j, k)) * x.u[k];
    const double e = rel_err(coriolis_matrix(m, d, x.q, x.u), C_ref);
    worst = std::max(worst, e);
    EXPECT_LT(e, 1e-10) << nm.name;
  }
  RecordProperty("worst_rel_err", sci(worst));
}

TEST(CoriolisMatrix, DoesNotAllocate) {
  std::mt19937_64 rng(504);
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    const test::State x = test::random_state(m, rng);
    coriolis_matrix(m, d, x.q, x.u);
    const Eigen::MatrixXd first = d.C;
    {
      const test::NoAllocGuard guard;
      coriolis_matrix(m, d, x.q, x.u);
    }
    EXPECT_EQ(d.C, first) << nm.name;
  }
}

TEST(CoriolisMatrix, RejectsBadInput) {
  const Model& m = test::test_models()[1].model;
  Data d(m);
  const Eigen::VectorXd q = neutral(m);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(m.nv);
  EXPECT_THROW(coriolis_matrix(m, d, q, u.head(2)), SizeError);
  u[0] = std::nan("");
  EXPECT_THROW(coriolis_matrix(m, d, q, u), DomainError);
}

}  // namespace
}  // namespace rodyn
