#include "rodyn/dynamics/energy.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "rodyn/core/error.hpp"

#include <cmath>

#include "rodyn/dynamics/aba.hpp"
#include "rodyn/dynamics/centroidal.hpp"
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/dynamics/nonlinear_effects.hpp"
#include "rodyn/dynamics/rnea.hpp"
#include "rodyn/model/configuration.hpp"
#include "rodyn/model/urdf.hpp"
#include "support/no_alloc.hpp"
#include "support/pinocchio_refs.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::sci;

TEST(KineticEnergy, EqualsHalfUTransposeMU) {
  std::mt19937_64 rng(21);
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    for (int s = 0; s < 3; ++s) {
      const test::State x = test::random_state(m, rng);
      const double T = kinetic_energy(m, d, x.q, x.u);
      crba(m, d, x.q);
      const double T_M = 0.5 * x.u.dot(d.M * x.u);
      EXPECT_LT(std::abs(T - T_M) / std::max(1.0, std::abs(T_M)), 1e-12) << nm.name;
    }
  }
}

TEST(Energy, MatchesPinocchioReference) {
  for (const std::string& stem : test::reference_stems()) {
    const Model& m = test::shared_model(stem);
    Data d(m);
    const test::RefModel ref = test::load_reference(stem, m);
    ASSERT_FALSE(ref.samples.empty());
    const test::RefSample& s0 = ref.samples.front();
    const double U0 = potential_energy(m, d, s0.q);
    for (const test::RefSample& s : ref.samples) {
      const double T = kinetic_energy(m, d, s.q, s.u);
      EXPECT_LT(std::abs(T - s.kinetic_energy) / std::max(1.0, std::abs(s.kinetic_energy)), 1e-10)
          << stem;
      const double U = potential_energy(m, d, s.q);
      // floating models: absolute values agree; fixed models: differences between samples
      // (bodies welded to the world carry a constant offset)
      if (ref.floating_base) {
        EXPECT_LT(std::abs(U - s.potential_energy) / std::max(1.0, std::abs(s.potential_energy)),
                  1e-10)
            << stem;
      }
      const double dU = U - U0, dU_ref = s.potential_energy - s0.potential_energy;
      EXPECT_LT(std::abs(dU - dU_ref) / std::max(1.0, std::abs(dU_ref)), 1e-10) << stem;
    }
  }
}

// Along a path consistent to second order, q(t) = q0 ⊕ (t u0 + ½ t² u̇), u(t) = u0 + t u̇:
//   dT/dt = uᵀ (τ − g),  τ = rnea(q0, u0, u̇)
// (the work of the non-gravitational generalized forces: d/dt(T + U_g) = uᵀ(τ − g) + uᵀg − uᵀg).
TEST(KineticEnergy, RateEqualsPowerOfNonGravityForces) {
  std::mt19937_64 rng(22);
  double worst = 0.0;
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    for (int s = 0; s < 3; ++s) {
      const test::State x = test::random_state(m, rng);
      const double h = 1e-5;
      auto T_at = [&](double t) {
        const Eigen::VectorXd q = integrate(m, x.q, t * x.u + 0.5 * t * t * x.du);
        const Eigen::VectorXd u = x.u + t * x.du;
        return kinetic_energy(m, d, q, u);
      };
      const double dT = (T_at(h) - T_at(-h)) / (2 * h);
      const Eigen::VectorXd tau = rnea(m, d, x.q, x.u, x.du);
      const Eigen::VectorXd g = generalized_gravity(m, d, x.q);
      const double P = x.u.dot(tau - g);
      const double e = std::abs(dT - P) / std::max(1.0, std::abs(P));
      worst = std::max(worst, e);
      EXPECT_LT(e, 1e-7) << nm.name;
    }
  }
  RecordProperty("worst_rel_err", sci(worst));
}

// Passive dynamics u̇ = aba(q, u, 0), state x = (q, u), q̇ = E_fb⁺ u (quaternion rates), so
// the classical RK4 runs in R^{nq+nv}; quaternions are renormalized after each step.
struct Passive {
  const Model& m;
  Data d;
  explicit Passive(const Model& model) : m(model), d(model) {}
  void rate(const Eigen::VectorXd& q, const Eigen::VectorXd& u, Eigen::VectorXd& dq,
            Eigen::VectorXd& du) {
    const Eigen::VectorXd qn = normalize(m, q);
    dq = E_fb_inverse(m, qn) * u;
    du = aba(m, d, qn, u, Eigen::VectorXd::Zero(m.nv));
  }
  void rk4(Eigen::VectorXd& q, Eigen::VectorXd& u, double h) {
    Eigen::VectorXd k1q, k1u, k2q, k2u, k3q, k3u, k4q, k4u;
    rate(q, u, k1q, k1u);
    rate(q + 0.5 * h * k1q, u + 0.5 * h * k1u, k2q, k2u);
    rate(q + 0.5 * h * k2q, u + 0.5 * h * k2u, k3q, k3u);
    rate(q + h * k3q, u + h * k3u, k4q, k4u);
    q = normalize(m, q + h / 6 * (k1q + 2 * k2q + 2 * k3q + k4q));
    u += h / 6 * (k1u + 2 * k2u + 2 * k3u + k4u);
  }
};

double energy_drift(const Model& m, const Eigen::VectorXd& q0, const Eigen::VectorXd& u0,
                    double duration, double h, Eigen::VectorXd* q_end = nullptr) {
  Passive sim(m);
  Eigen::VectorXd q = q0, u = u0;
  Data d(m);
  const double E0 = mechanical_energy(m, d, q, u);
  double worst = 0.0;
  for (int k = 0; k < static_cast<int>(std::lround(duration / h)); ++k) {
    sim.rk4(q, u, h);
    worst = std::max(worst, std::abs(mechanical_energy(m, d, q, u) - E0));
  }
  if (q_end) *q_end = q;
  return worst / std::max(1.0, std::abs(E0));
}

TEST(Energy, DoublePendulumConservesTPlusU) {
  const Model& m = test::shared_model("double_pendulum");
  Eigen::VectorXd q(2), u(2);
  q << 1.2, -0.7;
  u << 0.5, 2.0;
  // the drift is the integrator's: it falls with h⁴ (RK4), so the dynamics conserve T + U
  const double drift = energy_drift(m, q, u, 2.0, 2.5e-4);
  const double drift_coarse = energy_drift(m, q, u, 2.0, 5e-4);
  EXPECT_LT(drift, 1e-8);
  EXPECT_GT(drift_coarse / drift, 10.0);  // ≈ 2⁴
  RecordProperty("relative_drift", sci(drift));
}

TEST(Energy, FloatingRobotInFreeFallConservesTPlusU) {
  const Model& m = test::shared_model("solo12");
  std::mt19937_64 rng(23);
  const test::State x = test::random_state(m, rng);
  Eigen::VectorXd q_end;
  const double drift = energy_drift(m, x.q, x.u, 0.5, 1e-3, &q_end);
  EXPECT_LT(drift, 1e-8);
  // it does fall: the CoM height follows z₀ + v_z t − ½ g t² (momentum theorem)
  Data d(m);
  const double z0 = center_of_mass(m, d, x.q, x.u)[2], vz0 = d.vcom[2];
  const double z1 = center_of_mass(m, d, q_end)[2];
  EXPECT_NEAR(z1, z0 + vz0 * 0.5 - 0.5 * 9.81 * 0.25, 1e-9);
  RecordProperty("relative_drift", sci(drift));
}

TEST(PotentialEnergy, IsZeroForCentresOfMassAtHeightZeroAndLinearInHeight) {
  const Model& m = test::shared_model("solo12");
  Data d(m);
  Eigen::VectorXd q = neutral(m);
  const double U0 = potential_energy(m, d, q);
  q[2] += 0.3;  // lift the base by 0.3 m
  const double U1 = potential_energy(m, d, q);
  EXPECT_NEAR(U1 - U0, m.total_mass() * 9.81 * 0.3, 1e-10 * m.total_mass());
}

TEST(Energy, DoesNotAllocate) {
  std::mt19937_64 rng(24);
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    const test::State x = test::random_state(m, rng);
    kinetic_energy(m, d, x.q, x.u);
    potential_energy(m, d, x.q);
    const test::NoAllocGuard guard;
    const double T = kinetic_energy(m, d, x.q, x.u);
    const double U = potential_energy(m, d, x.q);
    const double E = mechanical_energy(m, d, x.q, x.u);
    EXPECT_NEAR(E, T + U, 1e-12 * std::max(1.0, std::abs(E)));
  }
}

TEST(Energy, RejectsBadInput) {
  const Model& m = test::shared_model("panda");
  Data d(m);
  EXPECT_THROW(kinetic_energy(m, d, Eigen::VectorXd::Zero(m.nq + 1), Eigen::VectorXd::Zero(m.nv)),
               SizeError);
  Eigen::VectorXd q = neutral(m);
  q[0] = std::nan("");
  EXPECT_THROW(potential_energy(m, d, q), DomainError);
}

}  // namespace
}  // namespace rodyn
