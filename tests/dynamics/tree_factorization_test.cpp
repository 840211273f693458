// The branch-sparse M = Lᵀ D L (dynamics/tree_factorization.hpp) against dense algebra on the
// test models and random trees (fixed and floating, prismatic, continuous, branching): M⁻¹ x,
// Bᵀ B = M⁻¹, the Delassus operator J M⁻¹ Jᵀ of a random sparse J, a singular M refused.
#include "rodyn/dynamics/tree_factorization.hpp"

#include <gtest/gtest.h>

#include <random>

#include "rodyn/dynamics/crba.hpp"
#include "rodyn/model/builder.hpp"
#include "support/no_alloc.hpp"
#include "support/record.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::rel_err;

std::vector<Model> models() {
  std::vector<Model> all;
  for (const auto& nm : test::test_models()) all.push_back(nm.model);
  for (std::uint64_t seed = 1; seed <= 6; ++seed)
    all.push_back(test::random_tree(9, seed, seed % 2 == 1));
  return all;
}

TEST(TreeFactorization, SolvesWithMAndGivesTheDelassusOperator) {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  double worst_solve = 0, worst_B = 0, worst_G = 0;
  for (const Model& m : models()) {
    Data d(m);
    TreeFactorization f(m);
    for (int s = 0; s < 3; ++s) {
      const Eigen::MatrixXd M = crba(m, d, test::random_state(m, rng).q);
      ASSERT_TRUE(f.compute(M));
      EXPECT_EQ(f.singular_coordinate(), -1);
      const Eigen::LLT<Eigen::MatrixXd> llt(M);
      // M⁻¹ x
      const Eigen::VectorXd x = Eigen::VectorXd::NullaryExpr(m.nv, [&] { return uni(rng); });
      Eigen::VectorXd y = x;
      {
        test::NoAllocGuard no_alloc;
        f.solve_in_place(y);
      }
      worst_solve = std::max(worst_solve, rel_err(y, llt.solve(x)));
      // Bᵀ B = M⁻¹, with Bᵀ = I Bᵀ from right_apply_Bt; apply_Bt is the same map
      Eigen::MatrixXd Bt = Eigen::MatrixXd::Identity(m.nv, m.nv);
      f.right_apply_Bt(Bt);
      worst_B = std::max(worst_B, rel_err(Bt * Bt.transpose(),
                                          llt.solve(Eigen::MatrixXd::Identity(m.nv, m.nv))));
      Eigen::VectorXd z = x;
      f.apply_Bt(z);
      worst_B = std::max(worst_B, rel_err(z, Bt * x));
      // a sparse J (rows on random coordinates, some zero columns): G = J M⁻¹ Jᵀ
      const int rows = 5;
      Eigen::MatrixXd J = Eigen::MatrixXd::Zero(rows, m.nv);
      for (int r = 0; r < rows; ++r)
        for (int c = 0; c < m.nv; ++c)
          if (uni(rng) > 0.0) J(r, c) = uni(rng);
      Eigen::MatrixXd Z(rows, m.nv), G(rows, rows);
      {
        test::NoAllocGuard no_alloc;
        f.delassus(J, Z, G);
      }
      const Eigen::MatrixXd G_dense = J * llt.solve(J.transpose());
      worst_G = std::max(worst_G, rel_err(G, G_dense));
      EXPECT_EQ(G, G.transpose());
    }
  }
  test::record("tree_factorization_solve_rel_err", worst_solve);
  test::record("tree_factorization_BtB_rel_err", worst_B);
  test::record("tree_factorization_delassus_rel_err", worst_G);
  EXPECT_LT(worst_solve, 1e-10);
  EXPECT_LT(worst_B, 1e-10);
  EXPECT_LT(worst_G, 1e-10);
}

// A massless end of a chain makes M singular: compute() says so and names the coordinate.
TEST(TreeFactorization, SingularMassMatrixIsReported) {
  ModelBuilder b("chain");
  const int l1 =
      b.add_joint(0, JointType::Revolute, "j1", Transform(), Vector3::UnitZ(), "l1",
                  SpatialInertia::from_com(1.0, Vector3(0.5, 0, 0), Matrix3::Identity() * 0.1));
  b.add_joint(l1, JointType::Revolute, "j2", Transform(Matrix3::Identity(), Vector3(1, 0, 0)),
              Vector3::UnitZ(), "l2", SpatialInertia());
  const Model m = b.build();
  Eigen::MatrixXd M = Eigen::MatrixXd::Identity(2, 2);
  M(1, 1) = 0.0;  // the massless last link about its axis
  M(0, 1) = M(1, 0) = 0.0;
  TreeFactorization f(m);
  EXPECT_FALSE(f.compute(M));
  EXPECT_EQ(f.singular_coordinate(), 1);
}

}  // namespace
}  // namespace rodyn
