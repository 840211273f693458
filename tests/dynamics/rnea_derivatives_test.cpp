// Analytical derivatives of the dynamics (dynamics/rnea_derivatives.hpp): against Pinocchio
// 3.7's computeRNEADerivatives / computeABADerivatives (../shared/refs-ext, fixed-base models,
// where the tangent conventions agree), against 4-point finite differences of rodyn's own
// rnea/aba (floating base, random trees with prismatic and continuous joints and branches,
// external wrenches), the chain rule ∂u̇ = −M⁻¹ ∂τ, Euler's theorem on the velocity terms,
// and without allocation.
#include "rodyn/dynamics/rnea_derivatives.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/aba.hpp"
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/dynamics/nonlinear_effects.hpp"
#include "rodyn/dynamics/rnea.hpp"
#include "rodyn/model/configuration.hpp"
#include "support/no_alloc.hpp"
#include "support/pinocchio_refs.hpp"
#include "support/record.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::rel_err;

// Column i of d/dt f(integrate(q, t eᵢ)) (wrt = q) or of d/dt f(q, u + t eᵢ) (wrt = u) by the
// 4-point stencil [8(f(h) − f(−h)) − (f(2h) − f(−2h))] / (12h).
template <class F>
Eigen::MatrixXd fd(const Model& m, const Eigen::VectorXd& q, const Eigen::VectorXd& u, bool wrt_q,
                   F f, double h = 1e-3) {
  Eigen::MatrixXd D(m.nv, m.nv);
  for (int i = 0; i < m.nv; ++i) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(m.nv);
    e[i] = 1.0;
    auto at = [&](double t) -> Eigen::VectorXd {
      return wrt_q ? f(integrate(m, q, e, t), u) : f(q, u + t * e);
    };
    D.col(i) = (8.0 * (at(h) - at(-h)) - (at(2 * h) - at(-2 * h))) / (12.0 * h);
  }
  return D;
}

std::vector<test::NamedModel> models_with_random_trees() {
  std::vector<test::NamedModel> out = test::shared_models();
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    out.push_back({"random_fixed_" + std::to_string(seed), test::random_tree(9, seed, false)});
    out.push_back({"random_floating_" + std::to_string(seed), test::random_tree(9, seed, true)});
  }
  return out;
}

TEST(RneaDerivatives, MatchPinocchioOnTheFixedBaseModels) {
  double worst_rnea = 0, worst_aba = 0;
  int checked = 0;
  for (const char* stem : {"panda", "ur5_robot", "double_pendulum"}) {
    const Model& m = test::shared_model(stem);
    Data d(m);
    const test::RefModel ref = test::load_reference(stem, m);
    std::ifstream in(std::string(RODYN_SHARED_MODELS_DIR) + "/../refs-ext/" + stem + ".json");
    const nlohmann::json ext = nlohmann::json::parse(in);
    ASSERT_EQ(ext["samples"].size(), ref.samples.size()) << stem;
    for (std::size_t k = 0; k < ref.samples.size(); ++k) {
      const test::RefSample& s = ref.samples[k];
      const nlohmann::json& e = ext["samples"][k];
      const Eigen::MatrixXd& A = s.A_u;  // fixed base: a permutation, u_pin = A u
      auto conv = [&](const nlohmann::json& j) -> Eigen::MatrixXd {
        return A.transpose() * test::json_matrix(j) * A;
      };
      Eigen::MatrixXd dq, du, aq, au, at;
      compute_rnea_derivatives(m, d, s.q, s.u, s.du, dq, du);
      const double er = std::max(rel_err(dq, conv(e["rnea_derivatives"]["dtau_dq"])),
                                 rel_err(du, conv(e["rnea_derivatives"]["dtau_dv"])));
      compute_aba_derivatives(m, d, s.q, s.u, s.tau_in, aq, au, at);
      const double ea = std::max({rel_err(aq, conv(e["aba_derivatives"]["ddq_dq"])),
                                  rel_err(au, conv(e["aba_derivatives"]["ddq_dv"])),
                                  rel_err(at, conv(e["aba_derivatives"]["ddq_dtau"]))});
      EXPECT_LT(er, 1e-9) << stem << " sample " << k;
      EXPECT_LT(ea, 1e-9) << stem << " sample " << k;
      worst_rnea = std::max(worst_rnea, er);
      worst_aba = std::max(worst_aba, ea);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 60);
  test::record("rnea_derivatives_vs_pinocchio_rel_err", worst_rnea);
  test::record("aba_derivatives_vs_pinocchio_rel_err", worst_aba);
}

TEST(RneaDerivatives, MatchFiniteDifferencesOnEveryModel) {
  double worst_q = 0, worst_u = 0, worst_aq = 0, worst_au = 0;
  for (const test::NamedModel& nm : models_with_random_trees()) {
    const Model& m = nm.model;
    Data d(m), d2(m);
    std::mt19937_64 rng(7);
    for (int trial = 0; trial < 2; ++trial) {
      const test::State x = test::random_state(m, rng);
      Eigen::MatrixXd dq, du;
      compute_rnea_derivatives(m, d, x.q, x.u, x.du, dq, du);
      auto tau = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& u) -> Eigen::VectorXd {
        return rnea(m, d2, q, u, x.du);
      };
      const double eq = rel_err(dq, fd(m, x.q, x.u, true, tau));
      const double eu = rel_err(du, fd(m, x.q, x.u, false, tau));
      EXPECT_LT(eq, 1e-8) << nm.name;
      EXPECT_LT(eu, 1e-8) << nm.name;
      worst_q = std::max(worst_q, eq);
      worst_u = std::max(worst_u, eu);
      // forward dynamics at a torque near the one that holds u̇
      const Eigen::VectorXd tau0 = rnea(m, d2, x.q, x.u, x.du);
      Eigen::MatrixXd aq, au, at;
      compute_aba_derivatives(m, d, x.q, x.u, tau0, aq, au, at);
      auto ddu = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& u) -> Eigen::VectorXd {
        return aba(m, d2, q, u, tau0);
      };
      const double eaq = rel_err(aq, fd(m, x.q, x.u, true, ddu));
      const double eau = rel_err(au, fd(m, x.q, x.u, false, ddu));
      EXPECT_LT(eaq, 1e-7) << nm.name;
      EXPECT_LT(eau, 1e-7) << nm.name;
      worst_aq = std::max(worst_aq, eaq);
      worst_au = std::max(worst_au, eau);
    }
  }
  test::record("rnea_dtau_dq_vs_fd_rel_err", worst_q);
  test::record("rnea_dtau_du_vs_fd_rel_err", worst_u);
  test::record("aba_ddu_dq_vs_fd_rel_err", worst_aq);
  test::record("aba_ddu_du_vs_fd_rel_err", worst_au);
}

// The chain rule at u̇ = aba(q, u, τ): M ∂u̇/∂q = −∂τ/∂q, M ∂u̇/∂u = −∂τ/∂u, ∂u̇/∂τ M = I; and
// Euler's theorem: the velocity terms b are quadratic in u, so (∂τ/∂u) u = 2 b, with
// b = rnea(q, u, 0) − rnea(q, 0, 0).
TEST(RneaDerivatives, ChainRuleAndEulersTheorem) {
  double worst_chain = 0, worst_euler = 0;
  for (const test::NamedModel& nm : models_with_random_trees()) {
    const Model& m = nm.model;
    Data d(m), d2(m);
    std::mt19937_64 rng(8);
    const test::State x = test::random_state(m, rng);
    Eigen::MatrixXd aq, au, at, dq, du;
    compute_aba_derivatives(m, d, x.q, x.u, x.u, aq, au, at);  // τ = x.u (any torque)
    const Eigen::VectorXd ddu = d.du;
    compute_rnea_derivatives(m, d, x.q, x.u, ddu, dq, du);
    const Eigen::MatrixXd M = crba(m, d2, x.q);
    const double ec = std::max({rel_err(M * aq, -dq), rel_err(M * au, -du),
                                rel_err(at * M, Eigen::MatrixXd::Identity(m.nv, m.nv))});
    EXPECT_LT(ec, 1e-10) << nm.name;
    worst_chain = std::max(worst_chain, ec);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.nv);
    const Eigen::VectorXd with_u = rnea(m, d2, x.q, x.u, zero);  // (a copy: rnea returns d2.tau)
    const Eigen::VectorXd b = with_u - rnea(m, d2, x.q, zero, zero);
    const double ee = rel_err(du * x.u, 2.0 * b);
    EXPECT_LT(ee, 1e-12) << nm.name;
    worst_euler = std::max(worst_euler, ee);
  }
  test::record("derivatives_chain_rule_rel_err", worst_chain);
  test::record("derivatives_euler_theorem_rel_err", worst_euler);
}

TEST(RneaDerivatives, GravityAndExternalWrenches) {
  double worst_g = 0, worst_f = 0;
  for (const test::NamedModel& nm : models_with_random_trees()) {
    const Model& m = nm.model;
    Data d(m), d2(m);
    std::mt19937_64 rng(9);
    const test::State x = test::random_state(m, rng);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.nv);
    Eigen::MatrixXd dg, dq, du;
    compute_gravity_derivatives(m, d, x.q, dg);
    const double eg =
        rel_err(dg, fd(m, x.q, zero, true, [&](const Eigen::VectorXd& q, const Eigen::VectorXd&) {
                  return Eigen::VectorXd(rnea(m, d2, q, zero, zero));
                }));
    EXPECT_LT(eg, 1e-8) << nm.name;
    worst_g = std::max(worst_g, eg);
    // body wrenches held in body axes
    std::vector<Force> f(m.nbodies);
    std::normal_distribution<double> N(0.0, 5.0);
    for (Force& w : f) w = Force(Vector3(N(rng), N(rng), N(rng)), Vector3(N(rng), N(rng), N(rng)));
    compute_rnea_derivatives(m, d, x.q, x.u, x.du, f, dq, du);
    auto tau = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& u) -> Eigen::VectorXd {
      return rnea(m, d2, q, u, x.du, f);
    };
    const double ef =
        std::max(rel_err(dq, fd(m, x.q, x.u, true, tau)), rel_err(du, fd(m, x.q, x.u, false, tau)));
    EXPECT_LT(ef, 1e-8) << nm.name;
    worst_f = std::max(worst_f, ef);
  }
  test::record("gravity_derivatives_vs_fd_rel_err", worst_g);
  test::record("rnea_derivatives_with_wrenches_vs_fd_rel_err", worst_f);
}

TEST(RneaDerivatives, NoAllocationAndTypedErrors) {
  const Model& m = test::shared_model("anymal");
  Data d(m);
  std::mt19937_64 rng(10);
  const test::State x = test::random_state(m, rng);
  Eigen::MatrixXd dq(m.nv, m.nv), du(m.nv, m.nv), aq(m.nv, m.nv), au(m.nv, m.nv), at(m.nv, m.nv),
      dg(m.nv, m.nv);
  compute_aba_derivatives(m, d, x.q, x.u, x.du, aq, au, at);
  {
    test::NoAllocGuard guard;
    compute_rnea_derivatives(m, d, x.q, x.u, x.du, dq, du);
    compute_aba_derivatives(m, d, x.q, x.u, x.du, aq, au, at);
    compute_gravity_derivatives(m, d, x.q, dg);
  }
  EXPECT_THROW(compute_rnea_derivatives(m, d, x.q, x.u.head(3), x.du, dq, du), SizeError);
  Eigen::VectorXd bad = x.q;
  bad[3] = 2.0;  // quaternion off unit norm
  EXPECT_THROW(compute_aba_derivatives(m, d, bad, x.u, x.du, aq, au, at), DomainError);
  Eigen::VectorXd nan = x.u;
  nan[0] = std::nan("");
  EXPECT_THROW(compute_rnea_derivatives(m, d, x.q, nan, x.du, dq, du), DomainError);
}

}  // namespace
}  // namespace rodyn
