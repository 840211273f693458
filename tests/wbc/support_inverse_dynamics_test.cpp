// Floating-base inverse dynamics (wbc/support_inverse_dynamics.hpp) against the forward
// problem (constrained_forward_dynamics at a random τ gives a support-consistent u̇*, and at the
// returned τ it must give u̇* back), the dense N_c of the course (LU inverses), an independent
// dense least-squares solve over z = [τ; λ] of [Sᵀ J_cᵀ] z = M u̇* + b + g (complete orthogonal
// decompositions, nothing shared with the SVD path), RNEA on a fixed base, allocation and bad
// input.
#include "rodyn/wbc/support_inverse_dynamics.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <Eigen/QR>

#include "rodyn/contact/constrained_dynamics.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/dynamics/nonlinear_effects.hpp"
#include "rodyn/dynamics/rnea.hpp"
#include "support/no_alloc.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::rel_err;

struct Case {
  std::string name;
  const Model* model;
  std::vector<RigidContact> contacts;
};

std::vector<RigidContact> points(const std::vector<std::string>& frames) {
  std::vector<RigidContact> out;
  for (const std::string& f : frames) out.push_back({f, ContactType::Point});
  return out;
}

const Model& floating_tree(int seed) {
  static const Model m5 = test::random_tree(8, 5, true), m6 = test::random_tree(9, 6, true);
  return seed == 5 ? m5 : m6;
}

const Model& fixed_tree() {
  static const Model m = test::random_tree(9, 7, false);
  return m;
}

// The floating-base cases of the brief plus a fixed base with a contact.
std::vector<Case> cases() {
  return {
      {"anymal", &test::shared_model("anymal"),
       points({"LF_FOOT", "RF_FOOT", "LH_FOOT", "RH_FOOT"})},
      {"solo12", &test::shared_model("solo12"),
       points({"FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"})},
      {"talos_reduced",
       &test::shared_model("talos_reduced"),
       {{"left_sole_link", ContactType::Surface}, {"right_sole_link", ContactType::Surface}}},
      {"tree5_one_point", &floating_tree(5), points({"l7"})},
      {"tree5_two_points", &floating_tree(5), points({"l7", "l4"})},
      {"tree6_two_points", &floating_tree(6), points({"l8", "l5"})},
      {"fixed_tree_one_point", &fixed_tree(), points({"l8"})},
  };
}

// Whether the contacts of the case fix the base (rank J_c,b = 6): then any u̇* has an exact
// (τ, λ), not only a support-consistent one.
bool fixes_base(const std::string& name) {
  return name == "anymal" || name == "solo12" || name == "talos_reduced";
}

Eigen::VectorXd generalized(const Model& m, const Eigen::VectorXd& tau) {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(m.nv);
  out.tail(tau.size()) = tau;
  return out;
}

// Dense terms at (q, u, u̇*), computed apart from the algorithm: h = M u̇* + b + g (CRBA + RNEA
// with u̇ = 0), J_c, the course's N_c by LU inverses.
struct Dense {
  Eigen::VectorXd h;
  Eigen::MatrixXd J, N_c;
};

Dense dense_terms(const Model& m, const ContactSet& contacts, const test::State& x,
                  const Eigen::VectorXd& du) {
  Data d(m);
  ContactData cd(m, contacts);
  Dense out;
  const Eigen::MatrixXd M = crba(m, d, x.q);
  out.h = M * du + nonlinear_effects(m, d, x.q, x.u);
  constrained_forward_dynamics(m, d, contacts, cd, x.q, x.u, Eigen::VectorXd::Zero(m.nv));
  out.J = cd.J_c;
  const Eigen::MatrixXd Minv = M.fullPivLu().inverse();
  const int k = contacts.dim();
  if (k == 0) {
    out.N_c = Eigen::MatrixXd::Identity(m.nv, m.nv);
  } else {
    const Eigen::MatrixXd Lambda = (out.J * Minv * out.J.transpose()).fullPivLu().inverse();
    out.N_c = Eigen::MatrixXd::Identity(m.nv, m.nv) - Minv * out.J.transpose() * Lambda * out.J;
  }
  return out;
}

// min ‖D z‖ subject to [Sᵀ J_cᵀ] z = h, z = [τ; λ], by a particular solution and a null-space
// basis of the constraint (complete orthogonal decompositions): z = z_p + K y,
// y = argmin ‖D (z_p + K y)‖. D = diag(d).
Eigen::VectorXd dense_least_norm(const Model& m, const Dense& t, const Eigen::VectorXd& d) {
  const int nv = m.nv, k = static_cast<int>(t.J.rows());
  const int na = m.floating_base ? nv - 6 : nv;
  Eigen::MatrixXd A(nv, na + k);
  A.leftCols(na) = actuation_selection(m).transpose();
  A.rightCols(k) = t.J.transpose();
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(A);
  cod.setThreshold(1e-10);
  cod.compute(A);
  const Eigen::VectorXd z_p = cod.solve(t.h);
  // null-space basis from the full SVD of A (columns beyond its rank)
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
  svd.setThreshold(1e-10);
  const Eigen::MatrixXd K = svd.matrixV().rightCols(na + k - svd.rank());
  if (K.cols() == 0) return z_p;  // z is unique
  const Eigen::MatrixXd DK = d.asDiagonal() * K;
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod_y(DK);
  const Eigen::VectorXd y = cod_y.solve(-(d.asDiagonal() * z_p));
  return z_p + K * y;
}

Eigen::VectorXd uniform(std::mt19937_64& rng, int n, double lo, double hi) {
  std::uniform_real_distribution<double> U(lo, hi);
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) x(i) = U(rng);
  return x;
}

SupportInverseDynamicsOptions with(ForceDistribution d) {
  SupportInverseDynamicsOptions o;
  o.distribution = d;
  return o;
}

const ForceDistribution kAll[] = {ForceDistribution::MinimumTorque,
                                  ForceDistribution::MinimumContactForce,
                                  ForceDistribution::Weighted};

// 1. u̇* = constrained_forward_dynamics(q, u, Sᵀ τ_true): every distribution's (τ, λ) satisfies
// the EoM, gives u̇* back through the forward problem with the same λ, and τ_true − τ* lies in
// 𝒩(N_cᵀ Sᵀ); τ* + 𝒩 τ₀ likewise.
TEST(SupportInverseDynamics, EveryDistributionReproducesASupportConsistentAcceleration) {
  std::mt19937_64 rng(41);
  double e_eom = 0, e_du = 0, e_lambda = 0, e_null = 0, e_tau0 = 0, residual = 0;
  for (const Case& c : cases()) {
    const Model& m = *c.model;
    const ContactSet contacts(m, c.contacts);
    Data d(m), d_fwd(m);
    ContactData cd(m, contacts), cd_fwd(m, contacts);
    SupportInverseDynamicsData sid(m, contacts);
    for (int i = 0; i < 5; ++i) {
      const test::State x = test::random_state(m, rng);
      const Eigen::VectorXd tau_true = test::gaussian(rng, sid.na, 1);
      const Eigen::VectorXd du = constrained_forward_dynamics(m, d_fwd, contacts, cd_fwd, x.q, x.u,
                                                              generalized(m, tau_true));
      const Dense t = dense_terms(m, contacts, x, du);
      const Eigen::MatrixXd NtSt = t.N_c.transpose() * actuation_selection(m).transpose();
      std::vector<SupportInverseDynamicsOptions> runs;
      for (ForceDistribution dist : kAll) runs.push_back(with(dist));
      SupportInverseDynamicsOptions o0 = with(ForceDistribution::MinimumTorque);
      o0.tau0 = test::gaussian(rng, sid.na, 1);
      runs.push_back(o0);
      SupportInverseDynamicsOptions ow = with(ForceDistribution::Weighted);
      ow.torque_weights = uniform(rng, sid.na, 0.5, 2.0);
      ow.force_weights = uniform(rng, sid.m, 0.1, 10.0);
      runs.push_back(ow);
      for (const SupportInverseDynamicsOptions& o : runs) {
        const std::string what = c.name + " " + to_string(o.distribution);
        const Eigen::VectorXd tau =
            support_inverse_dynamics(m, d, contacts, cd, sid, x.q, x.u, du, o);
        const Eigen::VectorXd f = generalized(m, tau) + t.J.transpose() * sid.lambda;
        const double eom = rel_err(f, t.h);
        constrained_forward_dynamics(m, d_fwd, contacts, cd_fwd, x.q, x.u, generalized(m, tau));
        const double edu = rel_err(cd_fwd.du, du);
        const double elam = rel_err(cd_fwd.lambda, sid.lambda);
        const double enull = (NtSt * (tau_true - tau)).lpNorm<Eigen::Infinity>() /
                             std::max(1.0, tau_true.lpNorm<Eigen::Infinity>());
        EXPECT_LT(eom, 1e-9) << what;
        EXPECT_LT(edu, 1e-9) << what;
        EXPECT_LT(elam, 1e-9) << what;
        EXPECT_LT(enull, 1e-9) << what;
        EXPECT_LT(sid.consistency, 1e-9) << what;
        EXPECT_LT(sid.residual, 1e-9 * std::max(1.0, t.h.lpNorm<Eigen::Infinity>())) << what;
        EXPECT_LT(rel_err(sid.tau_generalized, generalized(m, tau)), 1e-15) << what;
        e_eom = std::max(e_eom, eom);
        e_du = std::max(e_du, edu);
        e_lambda = std::max(e_lambda, elam);
        e_null = std::max(e_null, enull);
        residual = std::max(residual, sid.residual);
        if (o.tau0.size() != 0) {
          // τ₀ only moves τ within 𝒩(N_cᵀ Sᵀ): the difference from τ₀ = 0 is annihilated
          SupportInverseDynamicsData sid0(m, contacts);
          ContactData cd0(m, contacts);
          support_inverse_dynamics(m, d, contacts, cd0, sid0, x.q, x.u, du);
          const Eigen::VectorXd dtau = tau - sid0.tau;
          e_tau0 = std::max(e_tau0, (NtSt * dtau).lpNorm<Eigen::Infinity>() /
                                        std::max(1.0, o.tau0.lpNorm<Eigen::Infinity>()));
          // 𝒩(N_cᵀ Sᵀ) has dimension m − rank J_c,b: none for one point on a floating base
          if (sid0.rank < sid.na)
            EXPECT_GT(dtau.norm(), 1e-3 * o.tau0.norm()) << what << ": τ₀ had no effect";
          else EXPECT_LT(dtau.norm(), 1e-9 * o.tau0.norm()) << what << ": 𝒩 should be {0}";
        }
      }
    }
  }
  test::record("sid_eom_rel_err", e_eom);
  test::record("sid_forward_du_rel_err", e_du);
  test::record("sid_forward_lambda_rel_err", e_lambda);
  test::record("sid_tau_true_minus_tau_in_null_space", e_null);
  test::record("sid_tau0_in_null_space", e_tau0);
  test::record("sid_residual_max", residual);
  EXPECT_LT(e_tau0, 1e-9);
}

// 2. Each distribution is the optimum of its problem: the dense least-norm solve over
// z = [τ; λ] (min ‖τ‖, min ‖λ‖, min ‖W^{½} z‖) agrees, and ‖τ*‖ ≤ ‖τ_true‖. The cases whose
// contacts fix the base are also run at an arbitrary u̇* (not support consistent).
TEST(SupportInverseDynamics, DistributionsAreTheLeastNormSolutionsOfADenseSolve) {
  std::mt19937_64 rng(43);
  double e_torque = 0, e_force = 0, e_weighted = 0;
  for (const Case& c : cases()) {
    const Model& m = *c.model;
    const ContactSet contacts(m, c.contacts);
    Data d(m), d_fwd(m);
    ContactData cd(m, contacts), cd_fwd(m, contacts);
    SupportInverseDynamicsData sid(m, contacts);
    const int na = sid.na, k = sid.m;
    for (int i = 0; i < 6; ++i) {
      const bool consistent = i < 3;
      if (!consistent && !fixes_base(c.name)) continue;
      const test::State x = test::random_state(m, rng);
      const Eigen::VectorXd tau_true = test::gaussian(rng, na, 1);
      const Eigen::VectorXd du =
          consistent ? Eigen::VectorXd(constrained_forward_dynamics(m, d_fwd, contacts, cd_fwd, x.q,
                                                                    x.u, generalized(m, tau_true)))
                     : x.du;
      const Dense t = dense_terms(m, contacts, x, du);
      const std::string what = c.name + (consistent ? " (consistent)" : " (arbitrary u̇*)");

      Eigen::VectorXd dt(na + k);
      dt << Eigen::VectorXd::Ones(na), Eigen::VectorXd::Zero(k);
      const Eigen::VectorXd z_t = dense_least_norm(m, t, dt);
      support_inverse_dynamics(m, d, contacts, cd, sid, x.q, x.u, du,
                               with(ForceDistribution::MinimumTorque));
      const double et = std::max(rel_err(sid.tau, z_t.head(na)), rel_err(sid.lambda, z_t.tail(k)));
      EXPECT_LT(et, 1e-9) << what;
      if (consistent) {
        EXPECT_LE(sid.tau.norm(), tau_true.norm() * (1 + 1e-12)) << what;
      }
      e_torque = std::max(e_torque, et);

      Eigen::VectorXd df(na + k);
      df << Eigen::VectorXd::Zero(na), Eigen::VectorXd::Ones(k);
      const Eigen::VectorXd z_f = dense_least_norm(m, t, df);
      support_inverse_dynamics(m, d, contacts, cd, sid, x.q, x.u, du,
                               with(ForceDistribution::MinimumContactForce));
      const double ef = std::max(rel_err(sid.tau, z_f.head(na)), rel_err(sid.lambda, z_f.tail(k)));
      EXPECT_LT(ef, 1e-9) << what;
      e_force = std::max(e_force, ef);

      SupportInverseDynamicsOptions ow = with(ForceDistribution::Weighted);
      ow.torque_weights = uniform(rng, na, 0.5, 2.0);
      ow.force_weights = uniform(rng, k, 0.1, 10.0);
      Eigen::VectorXd dw(na + k);
      dw << ow.torque_weights.cwiseSqrt(), ow.force_weights.cwiseSqrt();
      const Eigen::VectorXd z_w = dense_least_norm(m, t, dw);
      support_inverse_dynamics(m, d, contacts, cd, sid, x.q, x.u, du, ow);
      const double ew = std::max(rel_err(sid.tau, z_w.head(na)), rel_err(sid.lambda, z_w.tail(k)));
      EXPECT_LT(ew, 1e-9) << what;
      e_weighted = std::max(e_weighted, ew);
      // default weights: the least ‖z‖
      Eigen::VectorXd z_1 = dense_least_norm(m, t, Eigen::VectorXd::Ones(na + k));
      support_inverse_dynamics(m, d, contacts, cd, sid, x.q, x.u, du,
                               with(ForceDistribution::Weighted));
      const double e1 = std::max(rel_err(sid.tau, z_1.head(na)), rel_err(sid.lambda, z_1.tail(k)));
      EXPECT_LT(e1, 1e-9) << what;
      e_weighted = std::max(e_weighted, e1);
      // the three optima differ (each test can tell them apart)
      if (k > 0 && fixes_base(c.name)) {
        EXPECT_GT(rel_err(z_t.head(na), z_f.head(na)), 1e-6) << what;
        EXPECT_GT(rel_err(z_w.head(na), z_f.head(na)), 1e-6) << what;
      }
    }
  }
  test::record("sid_min_torque_vs_dense_rel_err", e_torque);
  test::record("sid_min_force_vs_dense_rel_err", e_force);
  test::record("sid_weighted_vs_dense_rel_err", e_weighted);
}

// 3. Fixed base, no contacts: every distribution is RNEA, τ = M u̇* + b + g.
TEST(SupportInverseDynamics, FixedBaseWithoutContactsIsRnea) {
  std::mt19937_64 rng(47);
  double e = 0;
  for (const Model* pm :
       {&test::shared_model("panda"), &test::shared_model("ur5_robot"), &fixed_tree()}) {
    const Model& m = *pm;
    const ContactSet none(m, std::vector<RigidContact>{});
    Data d(m), d_ref(m);
    ContactData cd(m, none);
    SupportInverseDynamicsData sid(m, none);
    EXPECT_EQ(sid.na, m.nv);
    for (int i = 0; i < 5; ++i) {
      const test::State x = test::random_state(m, rng);
      const Eigen::VectorXd ref = rnea(m, d_ref, x.q, x.u, x.du);
      for (ForceDistribution dist : kAll) {
        support_inverse_dynamics(m, d, none, cd, sid, x.q, x.u, x.du, with(dist));
        const double err = rel_err(sid.tau, ref);
        EXPECT_LT(err, 1e-12) << m.name << " " << to_string(dist);
        EXPECT_EQ(sid.lambda.size(), 0);
        e = std::max(e, err);
      }
    }
  }
  test::record("sid_fixed_base_vs_rnea_rel_err", e);
}

TEST(SupportInverseDynamics, DoesNotAllocateAfterTheFirstCall) {
  std::mt19937_64 rng(53);
  for (const Case& c : cases()) {
    const Model& m = *c.model;
    const ContactSet contacts(m, c.contacts);
    Data d(m);
    ContactData cd(m, contacts);
    SupportInverseDynamicsData sid(m, contacts);
    const test::State x = test::random_state(m, rng);
    std::vector<SupportInverseDynamicsOptions> runs;
    for (ForceDistribution dist : kAll) runs.push_back(with(dist));
    runs[0].tau0 = test::gaussian(rng, sid.na, 1);
    runs[2].torque_weights = uniform(rng, sid.na, 0.5, 2.0);
    runs[2].force_weights = uniform(rng, sid.m, 0.1, 10.0);
    for (const SupportInverseDynamicsOptions& o : runs) {
      support_inverse_dynamics(m, d, contacts, cd, sid, x.q, x.u, x.du, o);  // warm-up
      const Eigen::VectorXd first = sid.tau;
      {
        const test::NoAllocGuard guard;
        support_inverse_dynamics(m, d, contacts, cd, sid, x.q, x.u, x.du, o);
      }
      EXPECT_EQ(sid.tau, first) << c.name << " " << to_string(o.distribution)
                                << ": second call not bit-identical";
    }
  }
}

// Redundant contacts (two soles and a point on each sole's body): Λ_c does not exist, the
// course formula is refused by name; the two base-row distributions handle the redundancy.
TEST(SupportInverseDynamics, RedundantContacts) {
  const Model& m = test::shared_model("talos_reduced");
  const ContactSet soles(m, {"left_sole_link", "right_sole_link"}, ContactType::Surface);
  const ContactSet redundant(m, {{"left_sole_link", ContactType::Surface},
                                 {"right_sole_link", ContactType::Surface},
                                 {"leg_left_6_link", ContactType::Point}});
  std::mt19937_64 rng(59);
  const test::State x = test::random_state(m, rng);
  Data d(m);
  ContactData cd_s(m, soles), cd(m, redundant);
  SupportInverseDynamicsData sid(m, redundant);
  try {
    support_inverse_dynamics(m, d, redundant, cd, sid, x.q, x.u, x.du);
    ADD_FAILURE() << "no SingularContactError";
  } catch (const SingularContactError& e) {
    EXPECT_NE(std::string(e.what()).find("leg_left_6_link"), std::string::npos) << e.what();
  }
  for (ForceDistribution dist :
       {ForceDistribution::MinimumContactForce, ForceDistribution::Weighted}) {
    support_inverse_dynamics(m, d, redundant, cd, sid, x.q, x.u, x.du, with(dist));
    EXPECT_LT(sid.residual, 1e-9 * std::max(1.0, sid.h.lpNorm<Eigen::Infinity>()))
        << to_string(dist);
    const Dense t = dense_terms(m, soles, x, x.du);  // J_c of the soles alone: same h
    const Eigen::VectorXd f = generalized(m, sid.tau) + cd.J_c.transpose() * sid.lambda;
    EXPECT_LT(rel_err(f, t.h), 1e-9) << to_string(dist);
  }
}

TEST(SupportInverseDynamics, BadInputIsATypedError) {
  const Model& m = test::shared_model("anymal");
  const ContactSet feet(m, {"LF_FOOT", "RF_FOOT", "LH_FOOT", "RH_FOOT"}, ContactType::Point);
  const ContactSet two(m, {"LF_FOOT", "RF_FOOT"}, ContactType::Point);
  Data d(m);
  ContactData cd(m, feet), cd_two(m, two);
  SupportInverseDynamicsData sid(m, feet), sid_two(m, two);
  std::mt19937_64 rng(61);
  const test::State x = test::random_state(m, rng);
  EXPECT_THROW(support_inverse_dynamics(m, d, feet, cd, sid, x.q, x.u, x.du.head(m.nv - 1)),
               SizeError);
  Eigen::VectorXd bad = x.du;
  bad(3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(support_inverse_dynamics(m, d, feet, cd, sid, x.q, x.u, bad), DomainError);
  EXPECT_THROW(support_inverse_dynamics(m, d, feet, cd, sid, x.q, bad, x.du), DomainError);
  EXPECT_THROW(support_inverse_dynamics(m, d, feet, cd, sid_two, x.q, x.u, x.du), SizeError);
  EXPECT_THROW(support_inverse_dynamics(m, d, feet, cd_two, sid, x.q, x.u, x.du), SizeError);
  SupportInverseDynamicsOptions o;
  o.tau0 = Eigen::VectorXd::Zero(m.nv);
  EXPECT_THROW(support_inverse_dynamics(m, d, feet, cd, sid, x.q, x.u, x.du, o), SizeError);
  o = with(ForceDistribution::Weighted);
  o.force_weights = Eigen::VectorXd::Ones(12);
  o.force_weights(2) = 0.0;
  EXPECT_THROW(support_inverse_dynamics(m, d, feet, cd, sid, x.q, x.u, x.du, o), DomainError);
  o.force_weights = Eigen::VectorXd::Ones(6);
  EXPECT_THROW(support_inverse_dynamics(m, d, feet, cd, sid, x.q, x.u, x.du, o), SizeError);
  o = SupportInverseDynamicsOptions();
  o.rank_tolerance = -1.0;
  EXPECT_THROW(support_inverse_dynamics(m, d, feet, cd, sid, x.q, x.u, x.du, o), DomainError);
  const ContactSet panda_none(test::shared_model("panda"), std::vector<RigidContact>{});
  EXPECT_THROW(SupportInverseDynamicsData(m, panda_none), SizeError);
}

TEST(SupportInverseDynamics, DistributionNamesRoundTrip) {
  for (ForceDistribution dist : kAll) EXPECT_EQ(parse_force_distribution(to_string(dist)), dist);
  try {
    parse_force_distribution("least_squares");
    ADD_FAILURE() << "no NameError";
  } catch (const NameError& e) {
    const std::string w = e.what();
    for (const char* name : {"minimum_torque", "minimum_contact_force", "weighted"})
      EXPECT_NE(w.find(name), std::string::npos) << w;
  }
}

TEST(SupportInverseDynamics, ActuationSelection) {
  const Eigen::MatrixXd S = actuation_selection(test::shared_model("anymal"));
  ASSERT_EQ(S.rows(), 12);
  ASSERT_EQ(S.cols(), 18);
  EXPECT_EQ(S.leftCols(6).norm(), 0.0);
  EXPECT_EQ(S.rightCols(12), Eigen::MatrixXd::Identity(12, 12));
  const Model& p = test::shared_model("panda");
  EXPECT_EQ(actuation_selection(p), Eigen::MatrixXd::Identity(p.nv, p.nv));
}

}  // namespace
}  // namespace rodyn
