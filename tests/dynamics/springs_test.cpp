#include "rodyn/dynamics/springs.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/energy.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/model/configuration.hpp"
#include "support/no_alloc.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::sci;

using test::rel_err;

Vector3 random_vector(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return scale * Vector3(u(rng), u(rng), u(rng));
}

std::vector<Spring> random_springs(const Model& m, std::mt19937_64& rng) {
  std::uniform_int_distribution<int> body(0, m.nbodies - 1);
  std::vector<Spring> s;
  s.push_back(Spring::linear(body(rng), random_vector(rng, 0.3), body(rng), random_vector(rng, 0.3),
                             150.0, 0.2));
  s.push_back(Spring::linear(0, Vector3(0.1, 0.2, 0.3), m.nbodies - 1, random_vector(rng, 0.3),
                             80.0, 0.0));
  for (int b = 1; b < m.nbodies; ++b)
    if (m.nv_joint[b] == 1) {
      s.push_back(Spring::on_joint(b, 12.0, 0.3));
      break;
    }
  return s;
}

// τ_s = −∂U_s/∂q in u-space: uᵀ τ_s = −d/dt U_s(q ⊕ t u), central differences.
TEST(SpringGeneralizedForce, IsMinusGradientOfSpringEnergy) {
  std::mt19937_64 rng(71);
  double worst = 0.0;
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    const std::vector<Spring> springs = random_springs(m, rng);
    for (int s = 0; s < 2; ++s) {
      const test::State x = test::random_state(m, rng);
      const Eigen::VectorXd tau = spring_generalized_force(m, d, x.q, springs);
      Eigen::VectorXd grad(m.nv);
      const double h = 1e-6;
      for (int k = 0; k < m.nv; ++k) {
        const Eigen::VectorXd e = h * Eigen::VectorXd::Unit(m.nv, k);
        grad[k] = (spring_potential_energy(m, d, integrate(m, x.q, e), springs) -
                   spring_potential_energy(m, d, integrate(m, x.q, -e), springs)) /
                  (2 * h);
      }
      const double err = rel_err(tau, -grad);
      worst = std::max(worst, err);
      EXPECT_LT(err, 1e-7) << nm.name;
    }
  }
  RecordProperty("worst_rel_err", sci(worst));
}

TEST(SpringPotentialEnergy, ClosedFormForAJointSpringAndAddsToGravity) {
  const Model& m = test::shared_model("panda");
  Data d(m);
  Eigen::VectorXd q = neutral(m);
  q[2] = 0.8;
  const std::vector<Spring> s{Spring::on_joint(3, 20.0, 0.5)};  // body 3 = third joint
  EXPECT_NEAR(spring_potential_energy(m, d, q, s), 0.5 * 20.0 * 0.09, 1e-14);
  EXPECT_NEAR(potential_energy(m, d, q, s), potential_energy(m, d, q) + 0.9, 1e-12);
  const Eigen::VectorXd tau = spring_generalized_force(m, d, q, s);
  EXPECT_NEAR(tau[2], -20.0 * 0.3, 1e-14);
  EXPECT_EQ(tau.norm(), std::abs(tau[2]));
}

TEST(SpringGeneralizedForce, CoincidentPointsWithPositiveRestLengthThrow) {
  const Model& m = test::shared_model("panda");
  Data d(m);
  const Eigen::VectorXd q = neutral(m);
  forward_kinematics(m, d, q);
  // both ends at the same world point
  const Vector3 p = d.T_IB[2].act(Vector3(0.1, 0, 0));
  const Vector3 B_r = d.T_IB[4].act_inv(p);
  EXPECT_THROW(spring_generalized_force(m, d, q,
                                        {Spring::linear(2, Vector3(0.1, 0, 0), 4, B_r, 10.0, 0.1)}),
               DomainError);
  // d0 = 0: smooth, zero force
  const Eigen::VectorXd tau =
      spring_generalized_force(m, d, q, {Spring::linear(2, Vector3(0.1, 0, 0), 4, B_r, 10.0, 0.0)});
  EXPECT_LT(tau.norm(), 1e-12);
}

TEST(Springs, RejectBadDescriptions) {
  const Model& m = test::shared_model("solo12");
  Data d(m);
  const Eigen::VectorXd q = neutral(m);
  EXPECT_THROW(spring_potential_energy(m, d, q, {Spring::on_joint(1, 1.0, 0.0)}),
               ModelError);  // free-flyer
  EXPECT_THROW(spring_potential_energy(
                   m, d, q, {Spring::linear(0, Vector3::Zero(), m.nbodies, Vector3::Zero(), 1, 0)}),
               NameError);
  EXPECT_THROW(spring_potential_energy(
                   m, d, q, {Spring::linear(0, Vector3::Zero(), 1, Vector3::Zero(), -1, 0)}),
               ModelError);
  EXPECT_THROW(Spring::between_frames(m, -1, Vector3::Zero(), 0, Vector3::Zero(), 1, 0), NameError);
}

TEST(Springs, DoNotAllocate) {
  std::mt19937_64 rng(72);
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    const std::vector<Spring> springs = random_springs(m, rng);
    const test::State x = test::random_state(m, rng);
    Eigen::VectorXd tau(m.nv);
    spring_generalized_force(m, d, x.q, springs, tau);
    const test::NoAllocGuard guard;
    spring_potential_energy(m, d, x.q, springs);
    potential_energy(m, d, x.q, springs);
    spring_generalized_force(m, d, x.q, springs, tau);
  }
}

}  // namespace
}  // namespace rodyn
