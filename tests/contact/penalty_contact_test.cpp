// The penalty contact model (contact/penalty_contact.hpp): forces from the closed form,
// generalized forces J_Pᵀ F, stiffness/damping Jacobians against finite differences, the
// explicit stick-slip state, the measured wrench.
#include "rodyn/contact/penalty_contact.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "rodyn/core/error.hpp"
#include "rodyn/model/builder.hpp"
#include "rodyn/model/configuration.hpp"

namespace rodyn {
namespace {

// A point mass on three prismatic joints x, y, z (the contact point is its origin).
Model slider() {
  ModelBuilder b("slider");
  const int bx = b.add_joint(0, JointType::Prismatic, "x", Transform(), Vector3::UnitX(), "cx",
                             SpatialInertia());
  const int by = b.add_joint(bx, JointType::Prismatic, "y", Transform(), Vector3::UnitY(), "cy",
                             SpatialInertia());
  b.add_joint(by, JointType::Prismatic, "z", Transform(), Vector3::UnitZ(), "block",
              SpatialInertia::from_com(2.0, Vector3::Zero(), Matrix3::Identity() * 0.01));
  return b.build();
}

Environment ground(FrictionModel friction) {
  Environment env;
  ContactPlane p;
  p.name = "ground";
  p.stiffness = 1e4;
  p.damping = 50.0;
  p.mu = 0.5;
  p.friction = friction;
  env.planes.push_back(p);
  ContactPoint c;
  c.body = "block";
  c.name = "foot";
  env.points.push_back(c);
  return env;
}

TEST(PenaltyContact, NormalSpringDamperAndRegularizedFrictionInClosedForm) {
  const Model m = slider();
  Data d(m);
  PenaltyContact contact(m, ground(FrictionModel::Regularized));
  PenaltyContactState st = contact.initial_state();
  Eigen::VectorXd q(3), u(3), tau = Eigen::VectorXd::Zero(3);
  q << 0.3, -0.2, -0.01;  // 1 cm into the ground
  u << 0.2, 0.0, -0.1;    // sliding along x, moving down
  contact.evaluate(m, d, q, u, st, true, tau, nullptr, nullptr);
  ASSERT_EQ(contact.pairs().size(), 1u);
  const ContactForce& c = contact.pairs()[0];
  EXPECT_EQ(c.name, "foot@ground");
  const double Fn = 1e4 * 0.01 + 50.0 * 0.1;  // k pen + d ṗen
  EXPECT_NEAR(c.normal_force, Fn, 1e-12);
  EXPECT_NEAR(c.penetration, 0.01, 1e-15);
  // F_t = −μ F_n tanh(s/v_ε) v̂_t, s = 0.2, v_ε = 1e-3
  EXPECT_NEAR(c.I_F.x(), -0.5 * Fn * std::tanh(0.2 / 1e-3), 1e-12);
  EXPECT_NEAR(tau[0], c.I_F.x(), 1e-14);  // J_P = I for the slider
  EXPECT_NEAR(tau[2], Fn, 1e-12);
  EXPECT_NEAR(contact.potential_energy(st), 0.5 * 1e4 * 1e-4, 1e-15);
  // wrench about the world origin: [F; p × F]
  const Vector6 W = contact.wrench(Vector3::Zero());
  EXPECT_NEAR((W.tail<3>() - c.I_r_IP.cross(c.I_F)).norm(), 0.0, 1e-12);
  // above the ground: nothing
  q[2] = 0.1;
  tau.setZero();
  contact.evaluate(m, d, q, u, st, true, tau, nullptr, nullptr);
  EXPECT_FALSE(contact.pairs()[0].active);
  EXPECT_EQ(tau.norm(), 0.0);
}

TEST(PenaltyContact, JacobiansMatchFiniteDifferencesOfTheForces) {
  const Model m = slider();
  Data d(m);
  for (FrictionModel f : {FrictionModel::None, FrictionModel::StickSlip}) {
    PenaltyContact contact(m, ground(f));
    PenaltyContactState st = contact.initial_state();
    Eigen::VectorXd q(3), u(3);
    q << 0.0, 0.0, -0.01;
    u << 1e-3, -2e-3, -0.05;
    Eigen::VectorXd tau = Eigen::VectorXd::Zero(3);
    contact.evaluate(m, d, q, u, st, true, tau, nullptr, nullptr);  // places the anchor
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(3, 3), D = Eigen::MatrixXd::Zero(3, 3);
    tau.setZero();
    contact.evaluate(m, d, q, u, st, false, tau, &K, &D);
    ASSERT_TRUE(contact.pairs()[0].active);
    if (f == FrictionModel::StickSlip) {
      ASSERT_TRUE(contact.pairs()[0].sticking);
    }
    const double h = 1e-7;
    for (int k = 0; k < 3; ++k) {
      Eigen::VectorXd e = Eigen::VectorXd::Zero(3), tp = e, tm = e;
      e[k] = h;
      contact.evaluate(m, d, q + e, u, st, false, tp, nullptr, nullptr);
      contact.evaluate(m, d, q - e, u, st, false, tm, nullptr, nullptr);
      EXPECT_LT(((tp - tm) / (2 * h) - K.col(k)).norm(), 1e-5 * K.norm())
          << to_string(f) << " q" << k;
      tp.setZero();
      tm.setZero();
      contact.evaluate(m, d, q, u + e, st, false, tp, nullptr, nullptr);
      contact.evaluate(m, d, q, u - e, st, false, tm, nullptr, nullptr);
      EXPECT_LT(((tp - tm) / (2 * h) - D.col(k)).norm(), 1e-5 * D.norm())
          << to_string(f) << " u" << k;
    }
  }
}

TEST(PenaltyContact, StickSlipAnchorIsExplicitStateAdvancedOnlyWhenAsked) {
  const Model m = slider();
  Data d(m);
  PenaltyContact contact(m, ground(FrictionModel::StickSlip));
  PenaltyContactState st = contact.initial_state();
  Eigen::VectorXd q(3), u = Eigen::VectorXd::Zero(3), tau = Eigen::VectorXd::Zero(3);
  q << 0.1, 0.0, -0.001;
  contact.evaluate(m, d, q, u, st, false, tau, nullptr, nullptr);
  EXPECT_FALSE(st.anchored[0]);  // a stage evaluation leaves the state alone
  contact.evaluate(m, d, q, u, st, true, tau, nullptr, nullptr);
  ASSERT_TRUE(st.anchored[0]);
  EXPECT_NEAR((st.anchor[0] - Vector3(0.1, 0.0, 0.0)).norm(), 0.0, 1e-15);  // touch-down point
  // moved 0.1 mm along x: the anchor spring pulls back with k_t · 0.1 mm = 1 N < μ F_n = 5 N
  q[0] += 1e-4;
  tau.setZero();
  contact.evaluate(m, d, q, u, st, true, tau, nullptr, nullptr);
  EXPECT_TRUE(contact.pairs()[0].sticking);
  EXPECT_NEAR(tau[0], -1e4 * 1e-4, 1e-9);
  EXPECT_NEAR(contact.potential_energy(st), 0.5 * 1e4 * 1e-6 + 0.5 * 1e4 * 1e-8, 1e-12);
  // 2 mm: beyond the cone, it slips with μ F_n and the anchor is dragged to carry exactly that
  q[0] += 2e-3;
  tau.setZero();
  contact.evaluate(m, d, q, u, st, true, tau, nullptr, nullptr);
  EXPECT_FALSE(contact.pairs()[0].sticking);
  EXPECT_NEAR(tau[0], -0.5 * 10.0, 1e-9);
  EXPECT_NEAR(1e4 * std::abs(q[0] - st.anchor[0].x()), 0.5 * 10.0, 1e-9);
  // lift off: the anchor is released
  q[2] = 0.01;
  contact.evaluate(m, d, q, u, st, true, tau, nullptr, nullptr);
  EXPECT_FALSE(st.anchored[0]);
}

TEST(PenaltyContact, BadEnvironmentsAreNamed) {
  const Model m = slider();
  Environment env = ground(FrictionModel::Regularized);
  env.planes[0].I_n.setZero();
  EXPECT_THROW(PenaltyContact(m, env), DomainError);
  env = ground(FrictionModel::Regularized);
  env.points[0].body = "nope";
  EXPECT_THROW(PenaltyContact(m, env), NameError);
  env = ground(FrictionModel::StickSlip);
  env.planes[0].tangential_stiffness = 0.0;
  EXPECT_THROW(PenaltyContact(m, env), DomainError);
}

}  // namespace
}  // namespace rodyn
