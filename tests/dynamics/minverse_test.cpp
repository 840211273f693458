#include "rodyn/dynamics/minverse.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/aba.hpp"
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/model/builder.hpp"
#include "rodyn/model/configuration.hpp"
#include "support/no_alloc.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::sci;

using test::rel_err;

/// The two M⁻¹ algorithms: LᵀDL of the CRBA entries, and the direct articulated-body recursion.
using MinverseFn = const Eigen::MatrixXd& (*)(const Model&, Data&,
                                              const Eigen::Ref<const Eigen::VectorXd>&);
const MinverseFn kAlgorithms[] = {&compute_minverse, &compute_minverse_articulated};

TEST(Minverse, TimesMassMatrixIsIdentity) {
  std::mt19937_64 rng(401);
  double worst = 0.0;
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    for (int s = 0; s < 5; ++s) {
      const Eigen::VectorXd q = test::random_state(m, rng).q;
      const Eigen::MatrixXd M = crba(m, d, q);
      const Eigen::MatrixXd Minv = compute_minverse(m, d, q);
      EXPECT_EQ(Minv, Minv.transpose()) << nm.name;
      const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(m.nv, m.nv);
      const double e = std::max(rel_err(Minv * M, I), rel_err(M * Minv, I));
      worst = std::max(worst, e);
      EXPECT_LT(e, 1e-10) << nm.name;
    }
  }
  RecordProperty("worst_rel_err", sci(worst));
}

TEST(Minverse, ColumnsEqualAbaOfUnitTorquesWithoutVelocityAndGravity) {
  std::mt19937_64 rng(402);
  for (const auto& nm : test::test_models()) {
    Model m = nm.model;
    m.gravity.setZero();
    Data d(m);
    const Eigen::VectorXd q = test::random_state(m, rng).q;
    const Eigen::MatrixXd Minv = compute_minverse(m, d, q);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.nv);
    for (int k = 0; k < m.nv; ++k) {
      Eigen::VectorXd e = zero;
      e[k] = 1.0;
      EXPECT_LT(rel_err(aba(m, d, q, zero, e), Minv.col(k)), 1e-12) << nm.name << " col " << k;
    }
  }
}

TEST(Minverse, PivotsEqualArticulatedBodyPivotsOfAba) {
  // D_k of M = Lᵀ D L is the Schur complement of the subtree of k: the articulated-body
  // D_k = S_kᵀ IA_k S_k that aba forms for a 1-dof joint [RBDA 6.5]
  std::mt19937_64 rng(405);
  double worst = 0.0;
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    const test::State x = test::random_state(m, rng);
    compute_minverse(m, d, x.q);  // data.minverse.D_inv = 1/D_k of M = Lᵀ D L
    aba(m, d, x.q, x.u, Eigen::VectorXd::Zero(m.nv));  // data.aba.D_inv = D_i⁻¹ of 1-dof joints
    for (int i = 1; i < m.nbodies; ++i) {
      if (m.joint_type[i] == JointType::FreeFlyer) continue;
      const int k = m.idx_v[i];
      const double e = std::abs(d.minverse.D_inv[k] - d.aba.D_inv[k]) / std::abs(d.aba.D_inv[k]);
      worst = std::max(worst, e);
      EXPECT_LT(e, 1e-10) << nm.name << " joint " << m.joint_name[i];
    }
  }
  RecordProperty("worst_rel_err", sci(worst));
}

TEST(MinverseArticulated, EqualsLtdlInverseAndInvertsTheMassMatrix) {
  // the direct articulated-body recursion (M never formed) against the LᵀDL of crba's M
  std::mt19937_64 rng(406);
  double worst = 0.0;
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    for (int s = 0; s < 3; ++s) {
      const Eigen::VectorXd q = test::random_state(m, rng).q;
      const Eigen::MatrixXd P_ltdl = compute_minverse(m, d, q);
      const Eigen::MatrixXd P_aba = compute_minverse_articulated(m, d, q);
      const Eigen::MatrixXd M = crba(m, d, q);
      EXPECT_EQ(P_aba, P_aba.transpose()) << nm.name;
      const double e = rel_err(P_aba, P_ltdl);
      worst = std::max(worst, e);
      EXPECT_LT(e, 1e-11) << nm.name;
      EXPECT_LT(rel_err(P_aba * M, Eigen::MatrixXd::Identity(m.nv, m.nv)), 1e-10) << nm.name;
    }
  }
  RecordProperty("worst_rel_err", sci(worst));
}

TEST(Minverse, BothAlgorithmsDoNotAllocateAndAreRepeatable) {
  std::mt19937_64 rng(403);
  for (const MinverseFn minverse : kAlgorithms) {
    for (const auto& nm : test::test_models()) {
      const Model& m = nm.model;
      Data d(m);
      const Eigen::VectorXd q = test::random_state(m, rng).q;
      minverse(m, d, q);
      const Eigen::MatrixXd first = d.Minv;
      {
        const test::NoAllocGuard guard;
        minverse(m, d, q);
      }
      EXPECT_EQ(d.Minv, first) << nm.name;
    }
  }
}

TEST(Minverse, RejectsBadInputAndSingularArticulatedInertia) {
  // both algorithms: the LᵀDL and the direct articulated-body recursion
  ModelBuilder b("massless_leaf");
  const int b1 =
      b.add_joint(0, JointType::Revolute, "j1", Transform(), Vector3::UnitZ(), "l1",
                  SpatialInertia::from_com(1.0, Vector3(0.5, 0, 0), Matrix3::Identity()));
  b.add_joint(b1, JointType::Prismatic, "j2", Transform(), Vector3::UnitX(), "l2",
              SpatialInertia::Zero());
  const Model ml = b.build();
  for (const MinverseFn minverse : kAlgorithms) {
    const Model& m = test::test_models()[1].model;
    Data d(m);
    EXPECT_THROW(minverse(m, d, Eigen::VectorXd::Zero(m.nq + 1)), SizeError);
    Eigen::VectorXd q = neutral(m);
    q[1] = std::nan("");
    EXPECT_THROW(minverse(m, d, q), DomainError);
    Data dl(ml);
    EXPECT_THROW(minverse(ml, dl, Eigen::VectorXd::Zero(2)), DomainError);
  }
}

}  // namespace
}  // namespace rodyn
