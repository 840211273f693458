// The lecture's independent formulations (projected Newton–Euler, Lagrange with automatic
// differentiation) against the recursive algorithms and the Pinocchio references.
#include <gtest/gtest.h>

#include <cstdio>

#include <cmath>

#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/coriolis.hpp"
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/dynamics/energy.hpp"
#include "rodyn/dynamics/nonlinear_effects.hpp"
#include "rodyn/dynamics/reference/dual.hpp"
#include "rodyn/dynamics/reference/lagrange.hpp"
#include "rodyn/dynamics/reference/projected_newton_euler.hpp"
#include "rodyn/dynamics/rnea.hpp"
#include "rodyn/model/configuration.hpp"
#include "support/pinocchio_refs.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::sci;

using test::rel_err;

TEST(Dual, DifferentiatesElementaryFunctionsExactly) {
  using D = Dual<double>;
  const D x(0.7, 1.0);
  const D f = sin(x) * cos(x) / sqrt(x) + x * x - 3.0;
  // d/dx [sin x cos x / √x + x² − 3] = cos 2x / √x − sin x cos x / (2 x^{3/2}) + 2x
  const double a = 0.7;
  const double df = std::cos(2 * a) / std::sqrt(a) -
                    std::sin(a) * std::cos(a) / (2 * std::pow(a, 1.5)) + 2 * a;
  EXPECT_NEAR(f.b, df, 1e-15);
  // nested: ∂²/∂x∂y (x² y sin y) = 2x (sin y + y cos y)
  using DD = Dual<D>;
  const double x0 = 0.3, y0 = 1.1;
  const DD X(D(x0, 1.0), D(0.0, 0.0)), Y(D(y0, 0.0), D(1.0, 0.0));
  const DD g = X * X * Y * sin(Y);
  EXPECT_NEAR(g.b.b, 2 * x0 * (std::sin(y0) + y0 * std::cos(y0)), 1e-15);
  EXPECT_NEAR(value_of(g), x0 * x0 * y0 * std::sin(y0), 1e-15);
}

TEST(ProjectedNewtonEuler, AgreesWithCrbaAndNonlinearEffects) {
  std::mt19937_64 rng(51);
  double worst = 0.0;
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m), dr(m);
    for (int s = 0; s < 3; ++s) {
      const test::State x = test::random_state(m, rng);
      const EquationsOfMotion eom = projected_newton_euler(m, d, x.q, x.u);
      const Eigen::MatrixXd M = crba(m, dr, x.q);
      const Eigen::VectorXd nle = nonlinear_effects(m, dr, x.q, x.u);
      const Eigen::VectorXd g = generalized_gravity(m, dr, x.q);
      const double e = std::max({rel_err(eom.M, M), rel_err(eom.b, nle - g), rel_err(eom.g, g)});
      worst = std::max(worst, e);
      EXPECT_LT(rel_err(eom.M, M), 1e-10) << nm.name;
      EXPECT_LT(rel_err(eom.b, nle - g), 1e-10) << nm.name;
      EXPECT_LT(rel_err(eom.g, g), 1e-10) << nm.name;
      // and the full equation against RNEA
      const Eigen::VectorXd tau = rnea(m, dr, x.q, x.u, x.du);
      EXPECT_LT(rel_err(eom.M * x.du + eom.b + eom.g, tau), 1e-10) << nm.name;
    }
  }
  RecordProperty("worst_rel_err", sci(worst));
}

TEST(ProjectedNewtonEuler, MatchesPinocchioReference) {
  for (const std::string& stem : test::reference_stems()) {
    const Model& m = test::shared_model(stem);
    Data d(m);
    const test::RefModel ref = test::load_reference(stem, m);
    for (const test::RefSample& s : ref.samples) {
      const EquationsOfMotion eom = projected_newton_euler(m, d, s.q, s.u);
      EXPECT_LT(rel_err(eom.M, s.M), 1e-10) << stem;
      // b + g in rodyn's u is τ_ref − M_ref u̇: RefSample::nle is Pinocchio's nle mapped with
      // Aᵀ only, which differs for a floating base (Pinocchio's base acceleration is the
      // body-axes derivative of the body-axes velocity)
      EXPECT_LT(rel_err(eom.b + eom.g, s.tau_rnea - s.M * s.du), 1e-10) << stem;
      EXPECT_LT(rel_err(eom.g, s.g), 1e-10) << stem;
      EXPECT_LT(rel_err(eom.M * s.du + eom.b + eom.g, s.tau_rnea), 1e-10) << stem;
    }
  }
}

std::vector<const test::NamedModel*> fixed_models() {
  std::vector<const test::NamedModel*> out;
  for (const auto& nm : test::test_models())
    if (!nm.model.floating_base) out.push_back(&nm);
  return out;
}

TEST(Lagrange, AgreesWithCrbaNonlinearEffectsAndGravity) {
  std::mt19937_64 rng(52);
  double worst = 0.0;
  for (const test::NamedModel* nm : fixed_models()) {
    const Model& m = nm->model;
    Data d(m);
    for (int s = 0; s < 2; ++s) {
      const test::State x = test::random_state(m, rng);
      const LagrangeTerms L = lagrange(m, x.q, x.u);
      const Eigen::MatrixXd M = crba(m, d, x.q);
      const Eigen::VectorXd nle = nonlinear_effects(m, d, x.q, x.u);
      const Eigen::VectorXd g = generalized_gravity(m, d, x.q);
      const double e = std::max({rel_err(L.M, M), rel_err(L.b, nle - g), rel_err(L.g, g)});
      worst = std::max(worst, e);
      EXPECT_LT(rel_err(L.M, M), 1e-10) << nm->name;
      EXPECT_LT(rel_err(L.b, nle - g), 1e-10) << nm->name;
      EXPECT_LT(rel_err(L.g, g), 1e-10) << nm->name;
      EXPECT_NEAR(L.T, kinetic_energy(m, d, x.q, x.u), 1e-12 * std::max(1.0, L.T)) << nm->name;
      EXPECT_NEAR(L.U, potential_energy(m, d, x.q), 1e-12 * std::max(1.0, std::abs(L.U)))
          << nm->name;
    }
  }
  RecordProperty("worst_rel_err", sci(worst));
}

TEST(Lagrange, MatchesPinocchioReferenceOnFixedBaseModels) {
  for (const char* stem : {"double_pendulum", "panda", "ur5_robot"}) {
    const Model& m = test::shared_model(stem);
    const test::RefModel ref = test::load_reference(stem, m);
    for (const test::RefSample& s : ref.samples) {
      const LagrangeTerms L = lagrange(m, s.q, s.u);
      EXPECT_LT(rel_err(L.M, s.M), 1e-10) << stem;
      EXPECT_LT(rel_err(L.b + L.g, s.nle), 1e-10) << stem;
      EXPECT_LT(rel_err(L.g, s.g), 1e-10) << stem;
    }
  }
}

// Ṁ = Σ_l ∂M/∂q_l q̇_l;  Ṁ − 2C is skew-symmetric, and C q̇ = Ṁ q̇ − ∂T/∂q
// (∂T/∂q_l = ½ q̇ᵀ ∂M/∂q_l q̇): Lagrange's equation in another grouping.
TEST(Lagrange, ChristoffelCoriolisMakesMdotMinus2CSkewAndSatisfiesLagrangeEquation) {
  std::mt19937_64 rng(53);
  for (const test::NamedModel* nm : fixed_models()) {
    const Model& m = nm->model;
    const test::State x = test::random_state(m, rng);
    const LagrangeTerms L = lagrange(m, x.q, x.u);
    Eigen::MatrixXd Mdot = Eigen::MatrixXd::Zero(m.nv, m.nv);
    Eigen::VectorXd dT_dq(m.nv);
    for (int l = 0; l < m.nv; ++l) {
      Mdot += L.dM[l] * x.u[l];
      dT_dq[l] = 0.5 * x.u.dot(L.dM[l] * x.u);
    }
    const Eigen::MatrixXd N = Mdot - 2 * L.C;
    EXPECT_LT(rel_err(N + N.transpose(), Eigen::MatrixXd::Zero(m.nv, m.nv)), 1e-12) << nm->name;
    EXPECT_LT(rel_err(L.C * x.u, Mdot * x.u - dT_dq), 1e-12) << nm->name;
  }
}

// The Christoffel-symbol C is the one C with Ṁ − 2C skew that coriolis_matrix also builds
// (fixed base, u = q̇).
TEST(Lagrange, ChristoffelCoriolisEqualsCoriolisMatrix) {
  std::mt19937_64 rng(55);
  for (const test::NamedModel* nm : fixed_models()) {
    const Model& m = nm->model;
    Data d(m);
    const test::State x = test::random_state(m, rng);
    const LagrangeTerms L = lagrange(m, x.q, x.u);
    EXPECT_LT(rel_err(L.C, coriolis_matrix(m, d, x.q, x.u)), 1e-10) << nm->name;
  }
}

// The AD derivative ∂M/∂q_l against central differences of CRBA (a sanity check of the AD,
// not the oracle: the tolerance is the finite differences').
TEST(Lagrange, MassMatrixDerivativeMatchesFiniteDifferencesOfCrba) {
  std::mt19937_64 rng(54);
  const Model& m = test::shared_model("panda");
  Data d(m);
  const test::State x = test::random_state(m, rng);
  const LagrangeTerms L = lagrange(m, x.q, x.u);
  const double h = 1e-6;
  for (int l = 0; l < m.nv; ++l) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(m.nv);
    e[l] = h;
    const Eigen::MatrixXd Mp = crba(m, d, x.q + e);
    const Eigen::MatrixXd Mm = crba(m, d, x.q - e);
    EXPECT_LT(rel_err(L.dM[l], (Mp - Mm) / (2 * h)), 1e-8);
  }
}

TEST(Lagrange, RejectsFloatingBase) {
  const Model& m = test::shared_model("solo12");
  EXPECT_THROW(lagrange(m, neutral(m), Eigen::VectorXd::Zero(m.nv)), ModelError);
  const Model& p = test::shared_model("panda");
  EXPECT_THROW(lagrange(p, Eigen::VectorXd::Zero(p.nq + 1), Eigen::VectorXd::Zero(p.nv)),
               SizeError);
}

}  // namespace
}  // namespace rodyn
