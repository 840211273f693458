#include "rodyn/dynamics/crba.hpp"

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include <cstdio>

#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/nonlinear_effects.hpp"
#include "rodyn/dynamics/rnea.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/jacobian.hpp"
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

TEST(Crba, LeavesKinematicsResultsAndStageAsTheyWere) {
  // crba works on its own placements (data.crba.T_pB): poses and Jacobians of an earlier q stay
  std::mt19937_64 rng(206);
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    const Eigen::VectorXd q1 = test::random_state(m, rng).q;
    const Eigen::VectorXd q2 = test::random_state(m, rng).q;
    compute_joint_jacobians(m, d, q1);
    const std::uint32_t stage = d.stage;
    const std::vector<Transform> T_IB = d.T_IB, T_pB = d.T_pB;
    const Matrix6X J = d.J, S = d.S;
    const Eigen::MatrixXd M2 = crba(m, d, q2);
    EXPECT_EQ(d.stage, stage) << nm.name;
    EXPECT_EQ(d.J, J) << nm.name;
    EXPECT_EQ(d.S, S) << nm.name;
    for (int i = 0; i < m.nbodies; ++i) {
      EXPECT_EQ(d.T_IB[i].C, T_IB[i].C) << nm.name;
      EXPECT_EQ(d.T_IB[i].r, T_IB[i].r) << nm.name;
      EXPECT_EQ(d.T_pB[i].C, T_pB[i].C) << nm.name;
    }
    Data fresh(m);
    EXPECT_EQ(crba(m, fresh, q2), M2) << nm.name;  // no dependence on what Data held
  }
}

TEST(Crba, CompositeInertiasEqualSubtreeSumsInBodyAxes) {
  // data.Ic[i] = Σ_{b ∈ subtree(i)} I_b moved into body i's axes, from forward kinematics
  std::mt19937_64 rng(207);
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    const Eigen::VectorXd q = test::random_state(m, rng).q;
    forward_kinematics(m, d, q);
    crba(m, d, q);
    for (int i = 1; i < m.nbodies; ++i) {
      Matrix6 sum = Matrix6::Zero();
      for (int b = i; b < m.nbodies; ++b)
        if (m.supports(i, b))
          sum += m.inertia[b].transformed(d.T_IB[i].inv_times(d.T_IB[b])).matrix();
      EXPECT_LT(rel_err(d.Ic[i].matrix(), sum), 1e-12) << nm.name << " body " << i;
    }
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
