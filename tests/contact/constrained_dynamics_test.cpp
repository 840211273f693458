// Support-consistent dynamics and impacts (contact/constrained_dynamics.hpp) against Pinocchio
// 3.7's constraintDynamics and impulseDynamics (../shared/refs-ext), an independent dense KKT
// solve, the projected (N_c) equations, the constraint after the solve, restitution and the
// energy loss, redundant contacts, Baumgarte, bad input and allocation.
#include "rodyn/contact/constrained_dynamics.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include "rodyn/contact/contact_jacobian.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/dynamics/energy.hpp"
#include "rodyn/dynamics/nonlinear_effects.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/kinematics/jacobian.hpp"
#include "rodyn/model/configuration.hpp"
#include "support/no_alloc.hpp"
#include "support/pinocchio_contact_refs.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::rel_err;

const auto& kRefCases = test::contact_reference_cases();

ContactType type_of(bool surface) { return surface ? ContactType::Surface : ContactType::Point; }

// J_c's axes → world axes for the stacked forces (surface rows are in the frame's axes).
Eigen::VectorXd world_axes(const Model& m, const Data& d, const ContactSet& c,
                           const Eigen::VectorXd& x) {
  Eigen::VectorXd out = x;
  for (int k = 0; k < c.size(); ++k)
    if (c.contact(k).type == ContactType::Surface) {
      const Matrix3 C = frame_placement(m, d, c.frame(k)).C;
      out.segment<3>(c.row(k)) = C * x.segment<3>(c.row(k));
      out.segment<3>(c.row(k) + 3) = C * x.segment<3>(c.row(k) + 3);
    }
  return out;
}

TEST(ConstrainedDynamics, MatchesPinocchioConstraintDynamics) {
  for (const test::ContactRefCase& rc : kRefCases) {
    const Model& m = test::shared_model(rc.stem);
    const test::ContactRef ref = test::load_contact_reference(rc.stem, m, rc.surface);
    const ContactSet contacts(m, ref.frames, type_of(rc.surface));
    Data d(m);
    ContactData cd(m, contacts);
    double e_du = 0, e_lambda = 0, residual = 0;
    for (const test::ContactRefSample& s : ref.samples) {
      constrained_forward_dynamics(m, d, contacts, cd, s.q, s.u, s.tau);
      e_du = std::max(e_du, rel_err(cd.du, s.du));
      e_lambda = std::max(e_lambda, rel_err(world_axes(m, d, contacts, cd.lambda), s.lambda));
      residual = std::max(residual, cd.residual);
    }
    const std::string key = rc.stem + (rc.surface ? "_6d" : "_3d");
    test::record("constrained_du_vs_pinocchio_" + key, e_du);
    test::record("constrained_lambda_vs_pinocchio_" + key, e_lambda);
    test::record("constrained_residual_" + key, residual);
    EXPECT_LT(e_du, 1e-9) << key;
    EXPECT_LT(e_lambda, 1e-9) << key;
    EXPECT_LT(residual, 1e-9) << key;
  }
}

TEST(ImpulseDynamics, MatchesPinocchioImpulseDynamics) {
  for (const test::ContactRefCase& rc : kRefCases) {
    const Model& m = test::shared_model(rc.stem);
    const test::ContactRef ref = test::load_contact_reference(rc.stem, m, rc.surface);
    const ContactSet contacts(m, ref.frames, type_of(rc.surface));
    Data d(m);
    ContactData cd(m, contacts);
    double e_u = 0, e_p = 0, e_ke = 0;
    for (const test::ContactRefSample& s : ref.samples) {
      impulse_dynamics(m, d, contacts, cd, s.q, s.u);
      e_u = std::max(e_u, rel_err(cd.u_plus, s.u_plus));
      e_p = std::max(e_p, rel_err(world_axes(m, d, contacts, cd.impulse), s.impulse));
      // KE⁻ − KE⁺ both from Pinocchio's M, the loss from rodyn's impulse
      e_ke = std::max(e_ke, std::abs(cd.energy_loss - (s.ke_before - s.ke_after)) /
                                std::max(1.0, s.ke_before));
    }
    const std::string key = rc.stem + (rc.surface ? "_6d" : "_3d");
    test::record("impulse_u_plus_vs_pinocchio_" + key, e_u);
    test::record("impulse_vs_pinocchio_" + key, e_p);
    test::record("impulse_energy_loss_vs_pinocchio_" + key, e_ke);
    EXPECT_LT(e_u, 1e-9) << key;
    EXPECT_LT(e_p, 1e-9) << key;
    EXPECT_LT(e_ke, 1e-9) << key;
  }
}

// The same u̇, λ from the dense KKT system (an LU, nothing shared with the Cholesky path)
//   [M  −J_cᵀ; J_c  0] [u̇; λ] = [τ − b − g; −J̇_c u]
// and from the projected equations  u̇ = N_c M⁻¹ (τ − b − g) − M⁻¹ J_cᵀ Λ_c J̇_c u.
TEST(ConstrainedDynamics, KktAndProjectedFormulationsAgree) {
  std::mt19937_64 rng(3);
  double e_kkt = 0, e_proj = 0, e_projected_eq = 0, e_JN = 0, e_NN = 0;
  for (const test::ContactRefCase& rc : kRefCases) {
    const Model& m = test::shared_model(rc.stem);
    const test::ContactRef ref = test::load_contact_reference(rc.stem, m, rc.surface);
    const ContactSet contacts(m, ref.frames, type_of(rc.surface));
    Data d(m);
    ContactData cd(m, contacts);
    for (int i = 0; i < 5; ++i) {
      const test::State x = test::random_state(m, rng);
      Eigen::VectorXd tau = Eigen::VectorXd::Random(m.nv);
      tau.head(6).setZero();
      constrained_forward_dynamics(m, d, contacts, cd, x.q, x.u, tau);
      const int n = m.nv, k = cd.m;
      Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + k, n + k);
      K.topLeftCorner(n, n) = d.M;
      K.topRightCorner(n, k) = -cd.J_c.transpose();
      K.bottomLeftCorner(k, n) = cd.J_c;
      Eigen::VectorXd rhs(n + k);
      rhs << tau - d.nle, -cd.dJ_c_u;
      const Eigen::VectorXd z = K.fullPivLu().solve(rhs);
      e_kkt = std::max(e_kkt, rel_err(cd.du, z.head(n)));
      e_kkt = std::max(e_kkt, rel_err(cd.lambda, z.tail(k)));
      const Eigen::MatrixXd N_c = dynamically_consistent_projector(cd);
      const Eigen::MatrixXd Lambda = contact_inertia(cd);
      const Eigen::MatrixXd Minv = d.M.inverse();
      const Eigen::VectorXd du = N_c * Minv * (tau - d.nle) -
                                 Minv * cd.J_c.transpose() * Lambda * cd.dJ_c_u;
      e_proj = std::max(e_proj, rel_err(cd.du, du));
      e_projected_eq = std::max(e_projected_eq, rel_err(N_c.transpose() * (d.M * cd.du + d.nle),
                                                        N_c.transpose() * tau));
      e_JN = std::max(e_JN, (cd.J_c * N_c).cwiseAbs().maxCoeff());
      e_NN = std::max(e_NN, (N_c * N_c - N_c).cwiseAbs().maxCoeff());
    }
  }
  test::record("constrained_vs_kkt", e_kkt);
  test::record("constrained_vs_projected", e_proj);
  EXPECT_LT(e_kkt, 1e-9);
  EXPECT_LT(e_proj, 1e-9);
  EXPECT_LT(e_projected_eq, 1e-9);
  EXPECT_LT(e_JN, 1e-10);
  EXPECT_LT(e_NN, 1e-10);
}

// After the solve the contact points do not accelerate: their classical acceleration from a
// second forward-kinematics pass at (q, u, u̇) is zero.
TEST(ConstrainedDynamics, ContactPointsDoNotAccelerate) {
  const Model& m = test::shared_model("anymal");
  const ContactSet contacts(m, {"LF_FOOT", "RF_FOOT", "LH_FOOT"}, ContactType::Point);
  Data d(m);
  ContactData cd(m, contacts);
  std::mt19937_64 rng(9);
  double worst = 0;
  for (int i = 0; i < 10; ++i) {
    const test::State x = test::random_state(m, rng);
    const Eigen::VectorXd tau = Eigen::VectorXd::Random(m.nv);
    constrained_forward_dynamics(m, d, contacts, cd, x.q, x.u, tau);
    forward_kinematics(m, d, x.q, x.u, cd.du);
    for (int k = 0; k < contacts.size(); ++k)
      worst = std::max(worst, frame_acceleration(m, d, contacts.frame(k), ReferenceFrame::World)
                                  .head<3>()
                                  .cwiseAbs()
                                  .maxCoeff());
  }
  EXPECT_LT(worst, 1e-10);
}

// J_c u⁺ = −e J_c u⁻, M (u⁺ − u⁻) = J_cᵀ Λ and KE⁻ − KE⁺ = ½ (1 − e²) ṙ⁻ᵀ Λ_c ṙ⁻. The course
// writes ½ ṙ⁻ᵀ M ṙ⁻: M is nv×nv and ṙ⁻ has m entries, the contact-space inertia Λ_c is meant;
// for e = 0 the same loss is ½ Δuᵀ M Δu.
TEST(ImpulseDynamics, RestitutionAndEnergyLoss) {
  const Model& m = test::shared_model("solo12");
  const ContactSet contacts(m, {"FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"}, ContactType::Point);
  Data d(m);
  ContactData cd(m, contacts);
  std::mt19937_64 rng(4);
  for (double e : {0.0, 0.4, 1.0}) {
    for (int i = 0; i < 5; ++i) {
      const test::State x = test::random_state(m, rng);
      ImpulseOptions o;
      o.restitution = e;
      impulse_dynamics(m, d, contacts, cd, x.q, x.u, o);
      const Eigen::VectorXd rdot = cd.J_c * x.u;
      EXPECT_LT(rel_err(cd.J_c * cd.u_plus, -e * rdot), 1e-12);
      EXPECT_LT(rel_err(d.M * (cd.u_plus - x.u), cd.J_c.transpose() * cd.impulse), 1e-12);
      const double ke_m = 0.5 * x.u.dot(d.M * x.u), ke_p = 0.5 * cd.u_plus.dot(d.M * cd.u_plus);
      const Eigen::MatrixXd Lambda = contact_inertia(cd);
      const double loss = 0.5 * (1 - e * e) * rdot.dot(Lambda * rdot);
      EXPECT_NEAR(ke_m - ke_p, loss, 1e-12 * std::max(1.0, ke_m));
      EXPECT_NEAR(cd.energy_loss, loss, 1e-12 * std::max(1.0, ke_m));
      EXPECT_GE(cd.energy_loss, -1e-12);
      EXPECT_NE(Lambda.rows(), d.M.rows());  // the course's M cannot be meant
      if (e == 0.0) {
        const Eigen::VectorXd du = cd.u_plus - x.u;
        EXPECT_NEAR(0.5 * du.dot(d.M * du), loss, 1e-12 * std::max(1.0, ke_m));
        // u⁺ = N_c u⁻
        EXPECT_LT(rel_err(dynamically_consistent_projector(cd) * x.u, cd.u_plus), 1e-12);
      }
    }
  }
}

// A redundant set (a 6-D sole plus a 3-D point on the same foot body): one Cholesky refuses
// it, the proximal iteration solves it; the motion is the one the sole alone gives.
TEST(ConstrainedDynamics, RedundantContactsNeedTheProximalSolve) {
  const Model& m = test::shared_model("talos_reduced");
  const ContactSet soles(m, {"left_sole_link", "right_sole_link"}, ContactType::Surface);
  const ContactSet redundant(m, {{"left_sole_link", ContactType::Surface},
                                 {"right_sole_link", ContactType::Surface},
                                 {"leg_left_6_link", ContactType::Point},
                                 {"leg_right_6_link", ContactType::Point}});
  Data d(m);
  ContactData c1(m, soles), c2(m, redundant);
  std::mt19937_64 rng(2);
  test::State x = test::random_state(m, rng);
  // the rows agree only where the feet are still (a point's classical acceleration and the
  // sole's spatial one differ by ω × v): u = N u₀
  compute_joint_jacobians(m, d, x.q);
  contact_jacobian(m, d, soles, c1);
  x.u = contact_null_space(c1.J_c) * x.u;
  Eigen::VectorXd tau = Eigen::VectorXd::Random(m.nv);
  tau.head(6).setZero();
  EXPECT_THROW(constrained_forward_dynamics(m, d, redundant, c2, x.q, x.u, tau),
               SingularContactError);
  constrained_forward_dynamics(m, d, soles, c1, x.q, x.u, tau);
  ConstrainedDynamicsOptions o;
  o.solve.proximal = 1e-6;
  o.solve.max_iterations = 200;
  constrained_forward_dynamics(m, d, redundant, c2, x.q, x.u, tau, o);
  test::record("redundant_proximal_iterations", c2.iterations);
  EXPECT_LT(c2.iterations, o.solve.max_iterations);
  EXPECT_LT(c2.residual, 1e-9);
  EXPECT_LT(rel_err(c2.du, c1.du), 1e-8);
  // the generalized contact force is the same even though λ is not unique
  EXPECT_LT(rel_err(c2.J_c.transpose() * c2.lambda, c1.J_c.transpose() * c1.lambda), 1e-8);
  EXPECT_THROW(contact_inertia(c2), SingularContactError);
}

// Baumgarte: J_c u̇ + J̇_c u = −K_d J_c u − K_p e, e measured from the held placements.
TEST(ConstrainedDynamics, BaumgarteImposesTheStabilisedAcceleration) {
  const Model& m = test::shared_model("talos_reduced");
  const ContactSet contacts(m, {{"left_sole_link", ContactType::Surface},
                                {"right_sole_link", ContactType::Point}});
  Data d(m);
  ContactData cd(m, contacts);
  const Eigen::VectorXd q0 = neutral(m);
  forward_kinematics(m, d, q0);
  set_contact_references(m, d, contacts, cd);
  std::mt19937_64 rng(8);
  Eigen::VectorXd dq = 1e-3 * test::gaussian(rng, m.nv, 1);
  const Eigen::VectorXd q = integrate(m, q0, dq, 1.0);
  const Eigen::VectorXd u = test::gaussian(rng, m.nv, 1);
  ConstrainedDynamicsOptions o;
  o.baumgarte_kp = 100;
  o.baumgarte_kd = 20;
  constrained_forward_dynamics(m, d, contacts, cd, q, u, Eigen::VectorXd::Zero(m.nv), o);
  forward_kinematics(m, d, q, u);
  Eigen::VectorXd target = -20.0 * cd.J_c * u;
  const Transform TL = frame_placement(m, d, contacts.frame(0));
  const Transform TR = frame_placement(m, d, contacts.frame(1));
  target.segment<3>(0) -= 100.0 * TL.C.transpose() * (TL.r - cd.T_ref[0].r);
  target.segment<3>(6) -= 100.0 * (TR.r - cd.T_ref[1].r);
  EXPECT_LT(rel_err(cd.a_des.head(3), target.head(3)), 1e-12);
  EXPECT_LT(rel_err(cd.a_des.tail(3), target.tail(3)), 1e-12);
  EXPECT_LT(rel_err(cd.J_c * cd.du + cd.dJ_c_u, cd.a_des), 1e-10);
  EXPECT_GT(cd.a_des.norm(), 1.0);  // the gains act
}

TEST(ConstrainedDynamics, BadInputIsATypedError) {
  const Model& m = test::shared_model("anymal");
  const ContactSet contacts(m, {"LF_FOOT", "RF_FOOT"}, ContactType::Point);
  Data d(m);
  ContactData cd(m, contacts);
  const Eigen::VectorXd q = neutral(m), u = Eigen::VectorXd::Zero(m.nv);
  EXPECT_THROW(constrained_forward_dynamics(m, d, contacts, cd, q, u, Eigen::VectorXd::Zero(3)),
               SizeError);
  Eigen::VectorXd bad = u;
  bad[4] = std::nan("");
  EXPECT_THROW(constrained_forward_dynamics(m, d, contacts, cd, q, bad, u), DomainError);
  ConstrainedDynamicsOptions kp;
  kp.baumgarte_kp = 10;  // no references held
  EXPECT_THROW(constrained_forward_dynamics(m, d, contacts, cd, q, u, u, kp), DomainError);
  ImpulseOptions e;
  e.restitution = 1.5;
  EXPECT_THROW(impulse_dynamics(m, d, contacts, cd, q, u, e), DomainError);
  EXPECT_THROW(contact_inertia(ContactData(m, contacts)), StateError);
}

TEST(ConstrainedDynamics, AllocatesNothing) {
  const Model& m = test::shared_model("anymal");
  const ContactSet contacts(m, {"LF_FOOT", "RF_FOOT", "LH_FOOT", "RH_FOOT"}, ContactType::Point);
  Data d(m);
  ContactData cd(m, contacts);
  std::mt19937_64 rng(1);
  const test::State x = test::random_state(m, rng);
  constrained_forward_dynamics(m, d, contacts, cd, x.q, x.u, x.du);  // warm
  {
    const test::NoAllocGuard guard;
    constrained_forward_dynamics(m, d, contacts, cd, x.q, x.u, x.du);
    impulse_dynamics(m, d, contacts, cd, x.q, x.u);
  }
}

}  // namespace
}  // namespace rodyn
