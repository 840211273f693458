// Joint armature (M + diag(a)) in every dynamics algorithm, and the typed report of a
// singular mass matrix (issue 11, part 2).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/aba.hpp"
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/dynamics/energy.hpp"
#include "rodyn/dynamics/minverse.hpp"
#include "rodyn/dynamics/nonlinear_effects.hpp"
#include "rodyn/dynamics/rnea.hpp"
#include "rodyn/model/builder.hpp"
#include "rodyn/model/configuration.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::rel_err;

// One revolute joint about z carrying a point mass m at distance r (no rotational inertia).
Model pendulum(double m, double r) {
  ModelBuilder b("pendulum");
  b.set_gravity(Vector3(0, -9.81, 0));
  b.add_joint(0, JointType::Revolute, "j", Transform(), Vector3::UnitZ(), "l",
              SpatialInertia::from_com(m, Vector3(r, 0, 0), Matrix3::Identity() * 1e-4));
  return b.build();
}

TEST(Armature, ClosedFormPendulum) {
  Model model = pendulum(2.0, 0.5);
  const double a = 0.3, I = 2.0 * 0.25 + 1e-4;  // m r² + Θ_zz
  set_armature(model, "j", a);
  Data d(model);
  Eigen::VectorXd q(1), u(1), du(1), tau(1);
  q << 0.4;
  u << 1.5;
  du << -0.7;
  const double g = 2.0 * 9.81 * 0.5 * std::cos(0.4);  // m g r cos θ (gravity along −y)
  EXPECT_NEAR(rnea(model, d, q, u, du)[0], (I + a) * du[0] + g, 1e-12);
  EXPECT_NEAR(crba(model, d, q)(0, 0), I + a, 1e-14);
  EXPECT_NEAR(compute_minverse(model, d, q)(0, 0), 1.0 / (I + a), 1e-14);
  EXPECT_NEAR(compute_minverse_articulated(model, d, q)(0, 0), 1.0 / (I + a), 1e-14);
  tau << 1.0;
  EXPECT_NEAR(aba(model, d, q, u, tau)[0], (1.0 - g) / (I + a), 1e-12);
  EXPECT_NEAR(kinetic_energy(model, d, q, u), 0.5 * (I + a) * u[0] * u[0], 1e-13);
  // nle does not see the armature (no velocity product, no gravity)
  EXPECT_NEAR(nonlinear_effects(model, d, q, u)[0], g, 1e-12);
}

TEST(Armature, EveryAlgorithmAgreesOnRandomTrees) {
  std::mt19937_64 rng(1101);
  std::uniform_real_distribution<double> U(0.0, 0.5);
  for (bool floating : {false, true}) {
    Model m = test::random_tree(10, 77, floating);
    Eigen::VectorXd a(m.nv);
    for (int k = 0; k < m.nv; ++k) a[k] = U(rng);
    set_armature(m, a);
    Data d(m);
    for (int s = 0; s < 3; ++s) {
      const test::State x = test::random_state(m, rng);
      const Eigen::MatrixXd M = crba(m, d, x.q);
      Model bare = m;
      bare.armature.setZero();
      Data db(bare);
      EXPECT_LT(rel_err(M, crba(bare, db, x.q) + Eigen::MatrixXd(a.asDiagonal())), 1e-13);
      const Eigen::VectorXd tau = rnea(m, d, x.q, x.u, x.du);
      EXPECT_LT(rel_err(tau, M * x.du + nonlinear_effects(m, d, x.q, x.u)), 1e-12);
      EXPECT_LT(rel_err(aba(m, d, x.q, x.u, tau), x.du), 1e-10);
      const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(m.nv, m.nv);
      EXPECT_LT(rel_err(compute_minverse(m, d, x.q) * M, I), 1e-11);
      EXPECT_LT(rel_err(compute_minverse_articulated(m, d, x.q) * M, I), 1e-11);
      EXPECT_NEAR(kinetic_energy(m, d, x.q, x.u), 0.5 * x.u.dot(M * x.u), 1e-11);
    }
  }
}

TEST(Armature, RejectsBadValues) {
  Model m = pendulum(1.0, 1.0);
  EXPECT_THROW(set_armature(m, "j", -1.0), DomainError);
  EXPECT_THROW(set_armature(m, "j", std::nan("")), DomainError);
  EXPECT_THROW(set_armature(m, "nope", 1.0), NameError);
  EXPECT_THROW(set_armature(m, Eigen::VectorXd::Zero(2)), SizeError);
}

// A massless chain: j1 moves a massless link carrying j2's massless leaf. M is singular at
// both joints; aba and compute_minverse say where, and armature makes it solvable.
Model massless_chain() {
  ModelBuilder b("chain");
  const SpatialInertia arm =
      SpatialInertia::from_com(1.0, Vector3(0.5, 0, 0), Vector3(0.01, 0.1, 0.1).asDiagonal());
  const int b1 =
      b.add_joint(0, JointType::Revolute, "j0", Transform(), Vector3::UnitZ(), "arm", arm);
  const int b2 = b.add_joint(b1, JointType::Revolute, "j1",
                             Transform(Matrix3::Identity(), Vector3(1, 0, 0)), Vector3::UnitZ(),
                             "finger1", SpatialInertia::Zero());
  b.add_joint(b2, JointType::Prismatic, "j2", Transform(), Vector3::UnitX(), "finger2",
              SpatialInertia::Zero());
  return b.build();
}

TEST(SingularInertia, AbaAndMinverseNameTheJoint) {
  Model m = massless_chain();
  ASSERT_EQ(m.warnings.size(), 2u);  // both massless bodies are reported at load
  EXPECT_EQ(m.warnings[1].kind, ModelWarningKind::MasslessBody);
  Data d(m);
  const Eigen::VectorXd q = neutral(m), z = Eigen::VectorXd::Zero(m.nv);
  try {
    aba(m, d, q, z, z);
    FAIL() << "aba answered on a singular M";
  } catch (const SingularInertiaError& e) {
    EXPECT_EQ(e.joint(), "j2");  // the leaf pivot fails first
    EXPECT_NE(std::string(e.what()).find("aba: singular articulated inertia at joint 'j2'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(compute_minverse(m, d, q), SingularInertiaError);
  EXPECT_THROW(compute_minverse_articulated(m, d, q), SingularInertiaError);
  // rnea, crba and the energies still compute
  EXPECT_TRUE(rnea(m, d, q, z, z).allFinite());
  EXPECT_EQ(crba(m, d, q)(2, 2), 0.0);
  // armature on the massless joints: M + diag(a) is positive definite, aba inverts rnea
  set_armature(m, "j1", 1e-3);
  set_armature(m, "j2", 1e-3);
  Data d2(m);
  std::mt19937_64 rng(5);
  const test::State x = test::random_state(m, rng);
  const Eigen::VectorXd tau = rnea(m, d2, x.q, x.u, x.du);
  EXPECT_LT(rel_err(aba(m, d2, x.q, x.u, tau), x.du), 1e-10);
  EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(crba(m, d2, x.q)).info(), Eigen::Success);
}

}  // namespace
}  // namespace rodyn
