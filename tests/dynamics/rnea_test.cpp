#include "rodyn/dynamics/rnea.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/dynamics/nonlinear_effects.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/jacobian.hpp"
#include "rodyn/model/builder.hpp"
#include "rodyn/model/configuration.hpp"
#include "support/no_alloc.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::sci;

using test::rel_err;

TEST(Rnea, EqualsMassMatrixTimesAccelerationPlusNonlinearEffects) {
  std::mt19937_64 rng(101);
  double worst = 0.0;
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    for (int s = 0; s < 5; ++s) {
      const test::State x = test::random_state(m, rng);
      const Eigen::VectorXd tau = rnea(m, d, x.q, x.u, x.du);
      const Eigen::MatrixXd M = crba(m, d, x.q);
      const Eigen::VectorXd nle = nonlinear_effects(m, d, x.q, x.u);
      const double e = rel_err(tau, M * x.du + nle);
      worst = std::max(worst, e);
      EXPECT_LT(e, 1e-12) << nm.name;
    }
  }
  RecordProperty("worst_rel_err", sci(worst));
}

TEST(Rnea, NonlinearEffectsGravityAndCoriolisAreRneaSpecialCases) {
  std::mt19937_64 rng(102);
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    const test::State x = test::random_state(m, rng);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.nv);
    const Eigen::VectorXd nle = nonlinear_effects(m, d, x.q, x.u);
    const Eigen::VectorXd g = generalized_gravity(m, d, x.q);
    const Eigen::VectorXd b = coriolis_centrifugal(m, d, x.q, x.u);
    EXPECT_LT(rel_err(nle, rnea(m, d, x.q, x.u, zero)), 1e-14) << nm.name;
    EXPECT_LT(rel_err(g, rnea(m, d, x.q, zero, zero)), 1e-14) << nm.name;
    EXPECT_LT(rel_err(b, nle - g), 1e-13) << nm.name;
    // b is quadratic in u: b(q, 2u) = 4 b(q, u)
    EXPECT_LT(rel_err(coriolis_centrifugal(m, d, x.q, 2.0 * x.u), 4.0 * b), 1e-13) << nm.name;
  }
}

TEST(Rnea, GravityIsMinusSumOfCentreOfMassJacobiansTimesWeights) {
  // g(q) = −Σ_i J_C,iᵀ m_i I_g, with J_C,i the world-axes point Jacobian of body i's CoM
  std::mt19937_64 rng(103);
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    const test::State x = test::random_state(m, rng);
    compute_joint_jacobians(m, d, x.q);
    Eigen::VectorXd g_ref = Eigen::VectorXd::Zero(m.nv);
    Matrix6X J(6, m.nv);
    for (int i = 1; i < m.nbodies; ++i) {
      point_jacobian(m, d, i, m.inertia[i].com(), ReferenceFrame::World, J);
      g_ref -= J.topRows<3>().transpose() * (m.inertia[i].mass() * m.gravity);
    }
    EXPECT_LT(rel_err(generalized_gravity(m, d, x.q), g_ref), 1e-12) << nm.name;
  }
}

TEST(Rnea, ExternalWrenchSubtractsJacobianTransposeTimesWrench) {
  // τ(f_ext) = τ − J_Pᵀ I_F − J_Rᵀ I_T for a world force I_F at a world point P of body i
  // (point_jacobian at P, world axes) and a world torque I_T.
  std::mt19937_64 rng(104);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  auto rvec = [&]() { return Vector3(uni(rng), uni(rng), uni(rng)); };
  double worst = 0.0;
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    const test::State x = test::random_state(m, rng);
    compute_joint_jacobians(m, d, x.q);
    std::vector<Force> f_ext(m.nbodies);
    Eigen::VectorXd JtF = Eigen::VectorXd::Zero(m.nv);
    Matrix6X J(6, m.nv);
    for (int i = 1; i < m.nbodies; ++i) {
      const Vector3 B_r_BP = 0.5 * rvec(), I_F = 10.0 * rvec(), I_T = rvec();
      const Vector3 I_r_IP = d.T_IB[i].act(B_r_BP);
      f_ext[i] = body_wrench_from_world(m, d, i, I_F, I_T, I_r_IP);
      point_jacobian(m, d, i, B_r_BP, ReferenceFrame::World, J);
      JtF += J.topRows<3>().transpose() * I_F + J.bottomRows<3>().transpose() * I_T;
    }
    f_ext[0] = Force(rvec(), rvec());  // the world body's entry is ignored
    const Eigen::VectorXd tau0 = rnea(m, d, x.q, x.u, x.du);
    const Eigen::VectorXd tau = rnea(m, d, x.q, x.u, x.du, f_ext);
    const double e = rel_err(tau, tau0 - JtF);
    worst = std::max(worst, e);
    EXPECT_LT(e, 1e-12) << nm.name;
  }
  RecordProperty("worst_rel_err", sci(worst));
}

TEST(Rnea, FreeFlyerBaseForceIsWorldForceAndBodyTorque) {
  // A single free body (iris): τ_b = [I_F; B_T] = [m (I_a_C − I_g); Θ_B ω̇ + ω × Θ_B ω + ...];
  // with the CoM at the origin: I_F = m (d/dt I_v − I_g), B_T = Θ ω̇ + ω × Θ ω.
  ModelBuilder b("body");
  const Matrix3 Theta = Vector3(0.1, 0.2, 0.3).asDiagonal();
  b.add_joint(0, JointType::FreeFlyer, "root", Transform(), Vector3::Zero(), "base",
              SpatialInertia::from_com(2.0, Vector3::Zero(), Theta));
  const Model m = b.build();
  Data d(m);
  std::mt19937_64 rng(105);
  const test::State x = test::random_state(m, rng);
  const Eigen::VectorXd tau = rnea(m, d, x.q, x.u, x.du);
  const Vector3 w = x.u.tail<3>(), dw = x.du.tail<3>();
  EXPECT_LT(rel_err(tau.head<3>(), 2.0 * (x.du.head<3>() - m.gravity)), 1e-14);
  EXPECT_LT(rel_err(tau.tail<3>(), Theta * dw + w.cross(Theta * w)), 1e-14);
}

TEST(Rnea, DoesNotAllocate) {
  std::mt19937_64 rng(106);
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    const test::State x = test::random_state(m, rng);
    const std::vector<Force> f_ext(m.nbodies, Force(Vector3(1, 2, 3), Vector3(4, 5, 6)));
    rnea(m, d, x.q, x.u, x.du);
    rnea(m, d, x.q, x.u, x.du, f_ext);
    nonlinear_effects(m, d, x.q, x.u);
    generalized_gravity(m, d, x.q);
    coriolis_centrifugal(m, d, x.q, x.u);
    const Eigen::VectorXd first = rnea(m, d, x.q, x.u, x.du);
    {
      const test::NoAllocGuard guard;
      rnea(m, d, x.q, x.u, x.du);
      rnea(m, d, x.q, x.u, x.du, f_ext);
      nonlinear_effects(m, d, x.q, x.u);
      generalized_gravity(m, d, x.q);
      coriolis_centrifugal(m, d, x.q, x.u);
    }
    rnea(m, d, x.q, x.u, x.du);
    EXPECT_EQ(d.tau, first) << nm.name;  // second call bit-identical
  }
}

TEST(Rnea, RejectsBadSizesNonFiniteInputsAndForeignData) {
  const Model& m = test::test_models()[1].model;  // panda
  const Model& other = test::test_models()[0].model;
  Data d(m), d_other(other);
  const Eigen::VectorXd q = neutral(m), u = Eigen::VectorXd::Zero(m.nv);
  Eigen::VectorXd bad = u;
  bad[2] = std::nan("");
  EXPECT_THROW(rnea(m, d, Eigen::VectorXd::Zero(m.nq + 1), u, u), SizeError);
  EXPECT_THROW(rnea(m, d, q, Eigen::VectorXd::Zero(m.nv - 1), u), SizeError);
  EXPECT_THROW(rnea(m, d, q, u, bad), DomainError);
  EXPECT_THROW(rnea(m, d, q, bad, u), DomainError);
  EXPECT_THROW(rnea(m, d_other, q, u, u), SizeError);
  EXPECT_THROW(rnea(m, d, q, u, u, std::vector<Force>(2)), SizeError);
  std::vector<Force> f_nan(m.nbodies);
  f_nan[1].f.x() = std::nan("");
  EXPECT_THROW(rnea(m, d, q, u, u, f_nan), DomainError);
  EXPECT_THROW(nonlinear_effects(m, d, q, bad), DomainError);
  EXPECT_THROW(generalized_gravity(m, d, Eigen::VectorXd::Zero(3)), SizeError);
  EXPECT_THROW(coriolis_centrifugal(m, d, q, Eigen::VectorXd::Zero(1)), SizeError);
  const Model& ff = test::test_models()[3].model;  // solo12(ff)
  Data dff(ff);
  Eigen::VectorXd qff = neutral(ff);
  qff[3] = 2.0;  // quaternion far off unit norm
  EXPECT_THROW(rnea(ff, dff, qff, Eigen::VectorXd::Zero(ff.nv), Eigen::VectorXd::Zero(ff.nv)),
               DomainError);
  EXPECT_THROW(body_wrench_from_world(m, Data(m), 1, Vector3::Zero(), Vector3::Zero(),
                                      Vector3::Zero()),
               StateError);
}

}  // namespace
}  // namespace rodyn
