#include "rodyn/model/configuration.hpp"

#include <gtest/gtest.h>

#include "rodyn/core/error.hpp"
#include "rodyn/math/quaternion.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::rel_err;

TEST(Configuration, RandomConfigurationIsWithinLimitsAndDeterministic) {
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    std::mt19937_64 rng(3);
    for (int s = 0; s < 50; ++s) {
      const Eigen::VectorXd q = random_configuration(m, rng);
      for (int i = 1; i < m.nbodies; ++i) {
        const int iq = m.idx_q[i];
        if (m.joint_type[i] == JointType::FreeFlyer) {
          EXPECT_NEAR(q.segment<4>(iq + 3).norm(), 1.0, 1e-15);
        } else if (std::isfinite(m.lower_position_limit[iq]) &&
                   m.lower_position_limit[iq] < m.upper_position_limit[iq]) {
          EXPECT_GE(q[iq], m.lower_position_limit[iq]) << nm.name;
          EXPECT_LE(q[iq], m.upper_position_limit[iq]) << nm.name;
        } else {
          EXPECT_LE(std::abs(q[iq]), 3.14159265358979323846 + 1.0) << nm.name;
        }
      }
    }
    EXPECT_EQ(random_configuration(m, 5), random_configuration(m, 5));
  }
}

TEST(Configuration, IntegrateThenDifferenceIsIdentity) {
  std::mt19937_64 rng(4);
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    for (int s = 0; s < 20; ++s) {
      const test::State x = test::random_state(m, rng);
      const Eigen::VectorXd q1 = integrate(m, x.q, x.u, 0.7);
      EXPECT_LT(rel_err(difference(m, x.q, q1), 0.7 * x.u), 1e-13) << nm.name;
      EXPECT_LT(rel_err(integrate(m, x.q, difference(m, x.q, q1)), q1), 1e-13) << nm.name;
    }
  }
}

TEST(Configuration, IntegrateIsExactForConstantVelocity) {
  // integrate(q, u, a + b) == integrate(integrate(q, u, a), u, b): the flow of a constant u
  std::mt19937_64 rng(5);
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    const test::State x = test::random_state(m, rng);
    EXPECT_LT(rel_err(integrate(m, integrate(m, x.q, x.u, 0.3), x.u, 0.5),
                      integrate(m, x.q, x.u, 0.8)),
              1e-13);
  }
}

TEST(Configuration, EfbMapsQdotToU) {
  // u = E_fb(q) q̇ with q̇ from central differences of q(t) = q ⊕ u t
  std::mt19937_64 rng(6);
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    const test::State x = test::random_state(m, rng);
    const double h = 1e-6;
    const Eigen::VectorXd qdot = (integrate(m, x.q, x.u, h) - integrate(m, x.q, x.u, -h)) / (2 * h);
    EXPECT_LT(rel_err(E_fb(m, x.q) * qdot, x.u), 1e-8) << nm.name;
    EXPECT_LT(rel_err(E_fb_inverse(m, x.q) * x.u, qdot), 1e-8) << nm.name;
    EXPECT_LT(rel_err(E_fb(m, x.q) * E_fb_inverse(m, x.q), Eigen::MatrixXd::Identity(m.nv, m.nv)),
              1e-14);
  }
}

TEST(Configuration, NormalizeAndQuaternionPolicy) {
  const Model& m = test::shared_models()[3].model;  // solo12 (ff)
  Eigen::VectorXd q = neutral(m);
  q.segment<4>(3) << 2.0, 0.0, 0.0, 0.0;
  EXPECT_THROW(integrate(m, q, Eigen::VectorXd::Zero(m.nv)), DomainError);
  const Eigen::VectorXd qn = normalize(m, q);
  EXPECT_DOUBLE_EQ(qn[3], 1.0);
  EXPECT_DOUBLE_EQ(q[3], 2.0);  // input untouched
  q.segment<4>(3).setZero();
  EXPECT_THROW(normalize(m, q), DomainError);
  EXPECT_THROW(integrate(m, neutral(m), Eigen::VectorXd::Zero(m.nv + 1)), SizeError);
}

TEST(Configuration, NeutralIsInsideLimits) {
  for (const auto& nm : test::test_models()) {
    const Eigen::VectorXd q = neutral(nm.model);
    EXPECT_LT(rel_err(clamp_to_limits(nm.model, q), q), 1e-16) << nm.name;
  }
}

}  // namespace
}  // namespace rodyn
