// Integrators: manifold update, convergence orders, RKMK4 on a free-flyer, implicit stability.

#include "rodyn/sim/integrator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rodyn/core/error.hpp"
#include "support/no_alloc.hpp"
#include "rodyn/model/builder.hpp"
#include "rodyn/model/configuration.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

// One prismatic coordinate, for scalar test systems.
Model slider() {
  ModelBuilder b("slider");
  b.add_joint(0, JointType::Prismatic, "x", Transform::Identity(), Vector3::UnitX(), "body",
              SpatialInertia::from_com(1.0, Vector3::Zero(), Matrix3::Identity()));
  return b.build();
}

// ẍ = −ω² x − c ẋ (unit mass): exact A, r for the implicit scheme (K = −ω², D = −c).
class Oscillator : public SecondOrderSystem {
 public:
  Oscillator(double omega, double c) : w2_(omega * omega), c_(c) {}
  void acceleration(const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                    Eigen::VectorXd& du) override {
    du[0] = -w2_ * q[0] - c_ * u[0];
  }
  void implicit_system(const Eigen::VectorXd& q, const Eigen::VectorXd& u, double h,
                       Eigen::MatrixXd& A, Eigen::VectorXd& r) override {
    const double K = -w2_, D = -c_;
    A(0, 0) = 1.0 - h * D - h * h * K;
    r[0] = h * ((-w2_ * q[0] - c_ * u[0]) + h * K * u[0]);
  }
  void mass_matrix(const Eigen::VectorXd&, Eigen::MatrixXd& M) override { M(0, 0) = 1.0; }
  void variational_force(const Eigen::VectorXd& q, const Eigen::VectorXd& u, Eigen::VectorXd& f,
                         Eigen::MatrixXd* D) override {
    f[0] = -w2_ * q[0] - c_ * u[0];
    if (D) (*D)(0, 0) = -c_;
  }

 private:
  double w2_, c_;
};

// Error at t = 1 of the undamped oscillator x(0) = 1, ẋ(0) = 0 (exact x = cos ωt).
double oscillator_error(IntegratorType type, double h) {
  const Model m = slider();
  Oscillator sys(2.0, 0.0);
  IntegratorWorkspace ws(m);
  Eigen::VectorXd q = Eigen::VectorXd::Ones(1), u = Eigen::VectorXd::Zero(1);
  const int n = static_cast<int>(std::lround(1.0 / h));
  for (int i = 0; i < n; ++i) integrator_step(type, m, sys, ws, h, q, u);
  return std::abs(q[0] - std::cos(2.0)) + std::abs(u[0] + 2.0 * std::sin(2.0));
}

TEST(Integrator, IntegrateIntoEqualsConfigurationIntegrate) {
  std::mt19937_64 rng(7);
  for (const auto& nm : test::test_models()) {
    const Model& model = nm.model;
    const test::State x = test::random_state(model, rng);
    Eigen::VectorXd out(model.nq);
    integrate_into(model, x.q, x.u, 0.37, out);
    EXPECT_LT(test::rel_err(out, integrate(model, x.q, x.u, 0.37)), 1e-14) << nm.name;
  }
}

TEST(Integrator, IntegrateIntoRejectsBadArguments) {
  const Model model = test::random_tree(4, 11, true);  // free-flyer root
  const Eigen::VectorXd q = neutral(model), v = Eigen::VectorXd::Zero(model.nv);
  Eigen::VectorXd out(model.nq), short_out(model.nq - 1);
  EXPECT_THROW(integrate_into(model, q.head(model.nq - 1), v, 0.1, out), SizeError);
  EXPECT_THROW(integrate_into(model, q, v.head(model.nv - 1), 0.1, out), SizeError);
  EXPECT_THROW(integrate_into(model, q, v, 0.1, short_out), SizeError);
  Eigen::VectorXd bad = v;
  bad[0] = std::nan("");
  EXPECT_THROW(integrate_into(model, q, bad, 0.1, out), DomainError);
  EXPECT_THROW(integrate_into(model, q, v, std::nan(""), out), DomainError);
  Eigen::VectorXd off_unit = q;
  off_unit.segment<4>(model.idx_q[1] + 3) *= 1.1;
  EXPECT_THROW(integrate_into(model, off_unit, v, 0.1, out), DomainError);
}

TEST(Integrator, ConvergenceOrdersOnHarmonicOscillator) {
  // halving h divides the error by 2^p
  const double h = 1e-2;
  const double p_rk4 = std::log2(oscillator_error(IntegratorType::RK4, h) /
                                 oscillator_error(IntegratorType::RK4, h / 2));
  const double p_se = std::log2(oscillator_error(IntegratorType::SemiImplicitEuler, h) /
                                oscillator_error(IntegratorType::SemiImplicitEuler, h / 2));
  const double p_ee = std::log2(oscillator_error(IntegratorType::ExplicitEuler, h) /
                                oscillator_error(IntegratorType::ExplicitEuler, h / 2));
  const double p_ie = std::log2(oscillator_error(IntegratorType::ImplicitEuler, h) /
                                oscillator_error(IntegratorType::ImplicitEuler, h / 2));
  const double p_va = std::log2(oscillator_error(IntegratorType::Variational, h) /
                                oscillator_error(IntegratorType::Variational, h / 2));
  EXPECT_NEAR(p_rk4, 4.0, 0.1);
  EXPECT_NEAR(p_se, 1.0, 0.1);
  EXPECT_NEAR(p_ee, 1.0, 0.1);
  EXPECT_NEAR(p_ie, 1.0, 0.1);
  EXPECT_NEAR(p_va, 1.0, 0.1);
}

TEST(Integrator, ImplicitEulerStableWhereExplicitSchemesBlowUp) {
  // ω h = 10: far beyond the stability limits of explicit Euler (0), symplectic Euler (2)
  // and RK4 (2.83); backward Euler is A-stable.
  const Model m = slider();
  const double h = 1e-2;
  for (IntegratorType type : {IntegratorType::ExplicitEuler, IntegratorType::SemiImplicitEuler,
                              IntegratorType::RK4, IntegratorType::ImplicitEuler}) {
    Oscillator sys(1000.0, 0.0);
    IntegratorWorkspace ws(m);
    Eigen::VectorXd q = Eigen::VectorXd::Ones(1), u = Eigen::VectorXd::Zero(1);
    for (int i = 0; i < 100; ++i) integrator_step(type, m, sys, ws, h, q, u);
    if (type == IntegratorType::ImplicitEuler) EXPECT_LT(std::abs(q[0]), 1.0) << to_string(type);
    else EXPECT_GT(std::abs(q[0]), 1e10) << to_string(type);
  }
}

TEST(Integrator, StepsDoNotAllocate) {
  const Model m = slider();
  Oscillator sys(2.0, 0.1);
  IntegratorWorkspace ws(m);
  Eigen::VectorXd q = Eigen::VectorXd::Ones(1), u = Eigen::VectorXd::Zero(1);
  const test::NoAllocGuard guard;
  for (IntegratorType type :
       {IntegratorType::ExplicitEuler, IntegratorType::SemiImplicitEuler, IntegratorType::RK4,
        IntegratorType::ImplicitEuler, IntegratorType::Variational})
    integrator_step(type, m, sys, ws, 1e-3, q, u);
}

TEST(Integrator, NamesRoundTripAndUnknownNameListsKnownOnes) {
  for (IntegratorType type :
       {IntegratorType::ExplicitEuler, IntegratorType::SemiImplicitEuler, IntegratorType::RK4,
        IntegratorType::ImplicitEuler, IntegratorType::Variational})
    EXPECT_EQ(parse_integrator(to_string(type)), type);
  EXPECT_EQ(parse_integrator("symplectic"), IntegratorType::Variational);
  EXPECT_EQ(parse_integrator("symplectic_euler"), IntegratorType::Variational);
  EXPECT_EQ(parse_integrator("variational_euler"), IntegratorType::Variational);
  try {
    parse_integrator("rk45");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("rk4, implicit_euler, variational"), std::string::npos)
        << e.what();
  }
}

TEST(Integrator, VariationalOnConstantMassUndampedOscillatorIsSemiImplicitEuler) {
  // M = 1, f independent of u: M u⁺ = M u + h f(q) is u⁺ = u + h f(q), then q⁺ = q + h u⁺
  const Model m = slider();
  Oscillator sys(3.0, 0.0);
  IntegratorWorkspace ws(m);
  Eigen::VectorXd q1 = Eigen::VectorXd::Ones(1), u1 = Eigen::VectorXd::Zero(1);
  Eigen::VectorXd q2 = q1, u2 = u1;
  for (int i = 0; i < 1000; ++i) {
    ASSERT_TRUE(integrator_step(IntegratorType::Variational, m, sys, ws, 1e-2, q1, u1));
    integrator_step(IntegratorType::SemiImplicitEuler, m, sys, ws, 1e-2, q2, u2);
  }
  EXPECT_NEAR(q1[0], q2[0], 1e-13);
  EXPECT_NEAR(u1[0], u2[0], 1e-13);
}

TEST(Integrator, VariationalNeedsTheSystemsMassMatrixAndForce) {
  // a system without the variational hooks is refused with a StateError naming them
  class NoHooks : public SecondOrderSystem {
   public:
    void acceleration(const Eigen::VectorXd&, const Eigen::VectorXd&,
                      Eigen::VectorXd& du) override {
      du.setZero();
    }
    void implicit_system(const Eigen::VectorXd&, const Eigen::VectorXd&, double, Eigen::MatrixXd& A,
                         Eigen::VectorXd& r) override {
      A.setIdentity();
      r.setZero();
    }
  } sys;
  const Model m = slider();
  IntegratorWorkspace ws(m);
  Eigen::VectorXd q = Eigen::VectorXd::Ones(1), u = Eigen::VectorXd::Zero(1);
  try {
    integrator_step(IntegratorType::Variational, m, sys, ws, 1e-3, q, u);
    FAIL();
  } catch (const StateError& e) {
    EXPECT_NE(std::string(e.what()).find("mass_matrix"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rodyn
