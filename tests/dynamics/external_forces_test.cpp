#include "rodyn/dynamics/external_forces.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/rnea.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/kinematics/jacobian.hpp"
#include "rodyn/model/configuration.hpp"
#include "support/no_alloc.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::sci;

using test::rel_err;

Vector3 random_vector(std::mt19937_64& rng, double scale = 1.0) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return scale * Vector3(u(rng), u(rng), u(rng));
}

std::vector<ForceApplication> random_applications(const Model& m, std::mt19937_64& rng, int n) {
  std::uniform_int_distribution<int> body(1, m.nbodies - 1);
  std::vector<ForceApplication> apps;
  for (int k = 0; k < n; ++k)
    apps.push_back({body(rng), random_vector(rng, 0.3), random_vector(rng, 10.0),
                    random_vector(rng, 2.0)});
  return apps;
}

// uᵀ τ_ext = Σ_k F_k·v_P,k + T_k·ω_k  (power of the applied forces)
TEST(GeneralizedForce, PowerEqualsPowerOfAppliedForces) {
  std::mt19937_64 rng(61);
  double worst = 0.0;
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    const test::State x = test::random_state(m, rng);
    const std::vector<ForceApplication> apps = random_applications(m, rng, 4);
    const Eigen::VectorXd tau = generalized_force(m, d, x.q, apps);
    forward_kinematics(m, d, x.q, x.u);
    double P = 0.0;
    for (const ForceApplication& a : apps)
      P += a.I_F.dot(point_velocity(m, d, a.body, a.B_r_BP)) +
           a.I_T.dot(d.T_IB[a.body].C * d.v[a.body].w);
    const double e = std::abs(x.u.dot(tau) - P) / std::max(1.0, std::abs(P));
    worst = std::max(worst, e);
    EXPECT_LT(e, 1e-12) << nm.name;
  }
  RecordProperty("worst_rel_err", sci(worst));
}

// τ_ext = J_P(P)ᵀ F + J_Rᵀ T with the kinematics module's point Jacobian, and
// rnea(q,u,u̇) − rnea(q,u,u̇, f_ext) = τ_ext with the same forces as body wrenches.
TEST(GeneralizedForce, EqualsPointJacobianTransposeAndRneaWithExternalWrenches) {
  std::mt19937_64 rng(62);
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    const test::State x = test::random_state(m, rng);
    const std::vector<ForceApplication> apps = random_applications(m, rng, 3);
    const Eigen::VectorXd tau = generalized_force(m, d, x.q, apps);
    Eigen::VectorXd tau_J = Eigen::VectorXd::Zero(m.nv);
    Matrix6X J(6, m.nv);
    std::vector<Force> f_ext(m.nbodies);
    for (const ForceApplication& a : apps) {
      point_jacobian(m, d, a.body, a.B_r_BP, ReferenceFrame::World, J);
      tau_J += J.topRows<3>().transpose() * a.I_F + J.bottomRows<3>().transpose() * a.I_T;
      f_ext[a.body] += body_wrench(m, d, a);
      const Force w =
          body_wrench_from_world(m, d, a.body, a.I_F, a.I_T, d.T_IB[a.body].act(a.B_r_BP));
      EXPECT_LT(rel_err(body_wrench(m, d, a).vector(), w.vector()), 1e-14);
    }
    EXPECT_LT(rel_err(tau, tau_J), 1e-12) << nm.name;
    const Eigen::VectorXd tau0 = rnea(m, d, x.q, x.u, x.du);
    const Eigen::VectorXd tau1 = rnea(m, d, x.q, x.u, x.du, f_ext);
    EXPECT_LT(rel_err(tau0 - tau1, tau), 1e-12) << nm.name;
  }
}

// A torque T between body k and its parent (revolute joint k) produces only τ_k = a_Iᵀ T.
TEST(ActuatorGeneralizedForce, RevoluteActuatorTorqueIsAxisComponent) {
  std::mt19937_64 rng(63);
  for (const char* stem : {"panda", "ur5_robot", "solo12"}) {
    const Model& m = test::shared_model(stem);
    Data d(m);
    const test::State x = test::random_state(m, rng);
    compute_joint_jacobians(m, d, x.q);
    for (int b = 1; b < m.nbodies; ++b) {
      if (m.joint_type[b] != JointType::Revolute && m.joint_type[b] != JointType::Continuous)
        continue;
      const Vector3 T = random_vector(rng, 5.0);
      // the point is irrelevant for a pure torque; any two points
      const std::vector<Actuation> act{
          {b, random_vector(rng), m.parent[b], random_vector(rng), Vector3::Zero(), T}};
      Eigen::VectorXd tau(m.nv);
      actuator_generalized_force(m, d, act, tau);
      Eigen::VectorXd expected = Eigen::VectorXd::Zero(m.nv);
      expected[m.idx_v[b]] = (d.T_IB[b].C * m.joint_axis[b]).dot(T);
      EXPECT_LT(rel_err(tau, expected), 1e-13) << stem << " joint " << m.joint_name[b];
    }
  }
}

// A linear actuator between any two bodies, force along the line QP: the pair has zero net
// force and moment, so the free-flyer components of τ vanish; the power is F·(v_P − v_Q).
TEST(ActuatorGeneralizedForce, InternalForcePairHasNoBaseComponentAndConsistentPower) {
  std::mt19937_64 rng(64);
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    const test::State x = test::random_state(m, rng);
    std::uniform_int_distribution<int> body(1, m.nbodies - 1);
    const int A = body(rng), B = body(rng);
    const Vector3 pA = random_vector(rng, 0.3), pB = random_vector(rng, 0.3);
    forward_kinematics(m, d, x.q, x.u);
    const Vector3 P = d.T_IB[A].act(pA), Q = d.T_IB[B].act(pB);
    const Vector3 F = 7.0 * (Q - P);  // on A, pulling towards Q
    const Eigen::VectorXd tau =
        actuator_generalized_force(m, d, x.q, {{A, pA, B, pB, F, Vector3::Zero()}});
    if (m.floating_base) {
      EXPECT_LT(tau.head<6>().norm(), 1e-12 * std::max(1.0, tau.norm())) << nm.name;
    }
    forward_kinematics(m, d, x.q, x.u);
    const double power = F.dot(point_velocity(m, d, A, pA) - point_velocity(m, d, B, pB));
    EXPECT_NEAR(x.u.dot(tau), power, 1e-12 * std::max(1.0, std::abs(power))) << nm.name;
  }
}

TEST(GeneralizedForce, AtFrameUsesTheFramesPlacement) {
  const Model& m = test::shared_model("panda");
  Data d(m);
  std::mt19937_64 rng(65);
  const test::State x = test::random_state(m, rng);
  const int f = m.frame_id("panda_hand");
  const Vector3 F_r(0.01, 0.02, 0.1), I_F(1, 2, 3), I_T(0.1, 0.2, 0.3);
  const ForceApplication a = ForceApplication::at_frame(m, f, F_r, I_F, I_T);
  compute_joint_jacobians(m, d, x.q);
  EXPECT_LT((d.T_IB[a.body].act(a.B_r_BP) - frame_placement(m, d, f).act(F_r)).norm(), 1e-14);
}

TEST(GeneralizedForce, DoesNotAllocateAndNeedsJacobians) {
  std::mt19937_64 rng(66);
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    const test::State x = test::random_state(m, rng);
    const std::vector<ForceApplication> apps = random_applications(m, rng, 3);
    const std::vector<Actuation> acts{
        {1, Vector3::Zero(), 0, Vector3::Zero(), Vector3(1, 2, 3), Vector3(3, 2, 1)}};
    Eigen::VectorXd tau(m.nv);
    EXPECT_THROW(generalized_force(m, d, apps, tau), StateError);
    compute_joint_jacobians(m, d, x.q);
    const test::NoAllocGuard guard;
    generalized_force(m, d, apps, tau);
    actuator_generalized_force(m, d, acts, tau);
  }
}

TEST(GeneralizedForce, RejectsBadInput) {
  const Model& m = test::shared_model("panda");
  Data d(m);
  compute_joint_jacobians(m, d, neutral(m));
  Eigen::VectorXd tau(m.nv), bad(m.nv + 1);
  EXPECT_THROW(generalized_force(m, d,
                                 {{m.nbodies, Vector3::Zero(), Vector3::Zero(), Vector3::Zero()}},
                                 tau),
               NameError);
  EXPECT_THROW(generalized_force(m, d, {}, bad), SizeError);
  EXPECT_THROW(ForceApplication::at_frame(m, -1, Vector3::Zero(), Vector3::Zero(), Vector3::Zero()),
               NameError);
}

}  // namespace
}  // namespace rodyn
