#include "rodyn/dynamics/crba.hpp"

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include <cstdio>

#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/nonlinear_effects.hpp"
#include "rodyn/dynamics/rnea.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/model/configuration.hpp"
#include "support/no_alloc.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::sci;

using test::rel_err;

TEST(Crba, MassMatrixIsSymmetricPositiveDefinite) {
  std::mt19937_64 rng(201);
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    for (int s = 0; s < 5; ++s) {
      const test::State x = test::random_state(m, rng);
      const Eigen::MatrixXd M = crba(m, d, x.q);
      EXPECT_EQ(M, M.transpose()) << nm.name;  // both triangles, exactly symmetric
      const Eigen::LLT<Eigen::MatrixXd> llt(M);
      EXPECT_EQ(llt.info(), Eigen::Success) << nm.name;
    }
  }
}

TEST(Crba, ColumnsEqualRneaOfUnitAccelerationsMinusGravity) {
  std::mt19937_64 rng(202);
  double worst = 0.0;
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    const test::State x = test::random_state(m, rng);
    const Eigen::MatrixXd M = crba(m, d, x.q);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.nv);
    const Eigen::VectorXd g = generalized_gravity(m, d, x.q);
    Eigen::MatrixXd M_rnea(m.nv, m.nv);
    for (int k = 0; k < m.nv; ++k) {
      Eigen::VectorXd e = zero;
      e[k] = 1.0;
      M_rnea.col(k) = rnea(m, d, x.q, zero, e) - g;
    }
    const double err = rel_err(M, M_rnea);
    worst = std::max(worst, err);
    EXPECT_LT(err, 1e-12) << nm.name;
  }
  RecordProperty("worst_rel_err", sci(worst));
}

TEST(Crba, EntriesOfCoordinatesOnDifferentBranchesAreZero) {
  std::mt19937_64 rng(203);
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    const Eigen::MatrixXd M = crba(m, d, test::random_state(m, rng).q);
    for (int j = 0; j < m.nv; ++j)
      for (int k = 0; k < m.nv; ++k) {
        const int bj = m.dof_body[j], bk = m.dof_body[k];
        if (!m.supports(bj, bk) && !m.supports(bk, bj)) {
          EXPECT_EQ(M(j, k), 0.0) << nm.name;
        }
      }
  }
}

TEST(Crba, KineticEnergyEqualsSumOfBodyKineticEnergies) {
  // ½ uᵀ M u = Σ_i ½ v_iᵀ I_i v_i with v_i from forward kinematics (body axes)
  std::mt19937_64 rng(204);
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    const test::State x = test::random_state(m, rng);
    forward_kinematics(m, d, x.q, x.u);
    double T = 0.0;
    for (int i = 1; i < m.nbodies; ++i) T += m.inertia[i].kinetic_energy(d.v[i]);
    const Eigen::MatrixXd M = crba(m, d, x.q);
    EXPECT_NEAR(0.5 * x.u.dot(M * x.u), T, 1e-12 * std::max(1.0, T)) << nm.name;
  }
}

TEST(Crba, DoesNotAllocateAndIsRepeatable) {
  std::mt19937_64 rng(205);
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    const test::State x = test::random_state(m, rng);
    crba(m, d, x.q);
    const Eigen::MatrixXd first = d.M;
    {
      const test::NoAllocGuard guard;
      crba(m, d, x.q);
    }
    EXPECT_EQ(d.M, first) << nm.name;
  }
}

TEST(Crba, RejectsBadSizesAndNonFiniteConfiguration) {
  const Model& m = test::test_models()[1].model;
  Data d(m);
  Eigen::VectorXd q = neutral(m);
  EXPECT_THROW(crba(m, d, Eigen::VectorXd::Zero(m.nq + 2)), SizeError);
  q[0] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(crba(m, d, q), DomainError);
  EXPECT_THROW(crba(m, d, q.head(1)), SizeError);
  const Model& other = test::test_models()[2].model;
  Data d_other(other);
  EXPECT_THROW(crba(m, d_other, neutral(m)), SizeError);
}

}  // namespace
}  // namespace rodyn
