// The whole-body hierarchical QP (wbc/whole_body_qp.hpp) on ANYmal (four 3-D feet) and TALOS
// (two 6-D soles): the equations of motion and contacts held exactly, no lower level changing
// a higher one's optimum, the null-space solution of the multi-task formulation when no
// inequality is active, cones, centres of pressure and torque limits respected when they are.
#include "rodyn/wbc/whole_body_qp.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "rodyn/contact/contact_jacobian.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/centroidal.hpp"
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/dynamics/nonlinear_effects.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/model/configuration.hpp"
#include "rodyn/wbc/prioritized_control.hpp"
#include "rodyn/wbc/support_inverse_dynamics.hpp"
#include "support/record.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::rel_err;
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Robot {
  const Model& m;
  Data d;
  ContactSet contacts;
  ContactData cdata;
  Eigen::VectorXd q, u;
  MotionTask base, com, posture;

  Robot(const char* name, const std::vector<std::string>& feet, ContactType type,
        const std::vector<std::pair<int, double>>& joints, std::uint64_t seed)
      : m(test::shared_model(name)),
        d(m),
        contacts(m, feet, type),
        cdata(m, contacts),
        base("base", 6, m.nv),
        com("com", 3, m.nv),
        posture("posture", m.nv - 6, m.nv) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    q = neutral(m);
    for (const auto& [idx, value] : joints) q[idx] = value;
    for (int k = 7; k < m.nq; ++k) q[k] += 0.05 * uni(rng);
    u = 0.1 * Eigen::VectorXd::NullaryExpr(m.nv, [&] { return uni(rng); });
    compute_contact_kinematics(m, d, contacts, cdata, q, u);
    const int base_frame = m.frame_id(m.body_name[1]);
    Transform T = frame_placement(m, d, base_frame);
    T.r += Vector3(0.01, -0.01, 0.02);
    frame_task(m, d, base_frame, T, Vector6::Zero(), Vector6::Zero(),
               MotionTaskGains::uniform(6, 5.0), base);
    posture_task(m, q, u, neutral(m), MotionTaskGains::uniform(m.nv - 6, 3.0), posture);
    const Vector3 c = center_of_mass(m, d, q);
    com_task(m, d, q, u, c + Vector3(0.02, 0.0, -0.01), Vector3::Zero(), Vector3::Zero(),
             MotionTaskGains::uniform(3, 5.0), com);
    compute_contact_kinematics(m, d, contacts, cdata, q, u);  // data back at (q, u)
    crba(m, d, q);
    nonlinear_effects(m, d, q, u);
  }
  // ‖M u̇ + b + g − J_cᵀ λ − Sᵀ τ‖ and ‖J_c u̇ + J̇_c u‖ of a solution
  double eom_residual(const WholeBodyQp& w) const {
    Eigen::VectorXd r = d.M * w.du() + d.nle - cdata.J_c.transpose() * w.lambda();
    r.tail(m.nv - 6) -= w.tau();
    return std::max(r.lpNorm<Eigen::Infinity>(),
                    (cdata.J_c * w.du() + cdata.dJ_c_u).lpNorm<Eigen::Infinity>());
  }
};

Robot anymal(std::uint64_t seed) {
  return Robot(
      "anymal", {"LF_FOOT", "LH_FOOT", "RF_FOOT", "RH_FOOT"}, ContactType::Point,
      {{8, 0.4}, {9, -0.8}, {11, -0.4}, {12, 0.8}, {14, 0.4}, {15, -0.8}, {17, -0.4}, {18, 0.8}},
      seed);
}

WholeBodyQpSettings loose() {
  WholeBodyQpSettings s;
  s.mu = 10.0;
  s.tau_max = Eigen::VectorXd::Constant(12, kInf);
  return s;
}

// Without an active inequality the QP's u̇ is the strict-priority null-space solution.
TEST(WholeBodyQp, WithoutActiveInequalitiesItIsTheNullSpaceSolution) {
  double worst = 0, eom = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Robot r = anymal(seed);
    WholeBodyQp w(r.m, r.contacts, loose());
    const HqpResult& res = w.solve(r.d, r.cdata, {{&r.com}, {&r.posture}});
    ASSERT_EQ(res.status, QpStatus::Optimal) << res.message;
    EXPECT_LT(w.cone_usage(), 0.5);  // inside the cones with margin: none active
    MotionTask contact("contact", 12, 18);
    contact_task(r.cdata, contact);
    PrioritizedControlData pd;
    const Eigen::VectorXd du = prioritized_task_accelerations({contact, r.com, r.posture}, pd);
    worst = std::max(worst, rel_err(w.du(), du));
    eom = std::max(eom, r.eom_residual(w));
  }
  test::record("wbc_qp_vs_null_space_rel_err", worst);
  test::record("wbc_qp_eom_residual", eom);
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(eom, 1e-9);
}

// With contacts only and no active limits, the QP's τ is the support-consistent inverse
// dynamics of §1 at the QP's u̇: least torque ↔ MinimumTorque, least force ↔ MinimumContactForce.
TEST(WholeBodyQp, WithContactsOnlyTauIsTheSupportConsistentInverseDynamics) {
  double worst = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    for (const auto& [qp_dist, id_dist] :
         {std::pair{WbcDistribution::LeastTorque, ForceDistribution::MinimumTorque},
          std::pair{WbcDistribution::LeastContactForce, ForceDistribution::MinimumContactForce}}) {
      Robot r = anymal(seed);
      WholeBodyQpSettings s = loose();
      s.distribution = qp_dist;
      WholeBodyQp w(r.m, r.contacts, s);
      ASSERT_EQ(w.solve(r.d, r.cdata, {{&r.base}}).status, QpStatus::Optimal);
      ASSERT_LT(w.cone_usage(), 0.5);
      const Eigen::VectorXd du = w.du(), tau = w.tau();
      Data d(r.m);
      ContactData cdata(r.m, r.contacts);
      SupportInverseDynamicsData sid(r.m, r.contacts);
      SupportInverseDynamicsOptions o;
      o.distribution = id_dist;
      support_inverse_dynamics(r.m, d, r.contacts, cdata, sid, r.q, r.u, du, o);
      worst = std::max(worst, rel_err(tau, sid.tau));
    }
  }
  test::record("wbc_qp_tau_vs_support_inverse_dynamics_rel_err", worst);
  EXPECT_LT(worst, 1e-9);
}

// A lower level never changes a higher level's optimum, with the torque limits active too.
TEST(WholeBodyQp, LowerLevelsKeepTheHigherOptima) {
  double worst = 0;
  int active = 0;
  for (const bool limited : {false, true}) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      Robot r = anymal(seed);
      WholeBodyQpSettings s;
      s.tau_max = Eigen::VectorXd::Constant(12, kInf);
      double tau_max = kInf;
      if (limited) {  // 90 % of the largest torque the unlimited solve asks for: it binds
        WholeBodyQp free(r.m, r.contacts, s);
        ASSERT_EQ(free.solve(r.d, r.cdata, {{&r.com}, {&r.base, &r.posture}}).status,
                  QpStatus::Optimal);
        tau_max = 0.9 * free.tau().lpNorm<Eigen::Infinity>();
        s.tau_max.setConstant(tau_max);
      }
      WholeBodyQp alone(r.m, r.contacts, s), below(r.m, r.contacts, s);
      ASSERT_EQ(alone.solve(r.d, r.cdata, {{&r.com}}).status, QpStatus::Optimal);
      ASSERT_EQ(below.solve(r.d, r.cdata, {{&r.com}, {&r.base, &r.posture}}).status,
                QpStatus::Optimal);
      const double e1 = r.com.residual(alone.du()), e2 = r.com.residual(below.du());
      worst = std::max(worst, e2 - e1);
      EXPECT_LT(below.inequality_violation(), 1e-9);
      EXPECT_LT(r.eom_residual(below), 1e-9);
      for (Eigen::Index k = 0; k < 12; ++k)
        active += std::abs(std::abs(below.tau()[k]) - tau_max) < 1e-6;
    }
  }
  test::record("wbc_qp_higher_level_change", worst);
  test::record("wbc_qp_active_torque_limits", active);
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(active, 0);  // the limits did bind somewhere
}

// Friction cones (4 and 8 facets), the least-torque distribution and a binding torque limit:
// every force inside its linearized cone, every torque inside its limit, EoM exact.
TEST(WholeBodyQp, ForcesStayInTheirConesAndTorquesInTheirLimits) {
  double worst_violation = 0, worst_eom = 0;
  for (const int facets : {4, 8}) {
    for (const WbcDistribution dist :
         {WbcDistribution::LeastContactForce, WbcDistribution::LeastTorque}) {
      Robot r = anymal(11);
      WholeBodyQpSettings s;
      s.cone_facets = facets;
      s.mu = 0.3;
      s.min_normal_force = 5.0;
      s.distribution = dist;
      s.tau_max = Eigen::VectorXd::Constant(12, 30.0);
      WholeBodyQp w(r.m, r.contacts, s);
      ASSERT_EQ(w.solve(r.d, r.cdata, {{&r.base}, {&r.posture}}).status, QpStatus::Optimal);
      worst_violation = std::max(worst_violation, w.inequality_violation());
      worst_eom = std::max(worst_eom, r.eom_residual(w));
      EXPECT_LE(w.cone_usage(), 1.0 + 1e-9);
      EXPECT_LE(w.tau().lpNorm<Eigen::Infinity>(), 30.0 + 1e-9);
      for (int k = 0; k < 4; ++k) EXPECT_GE(w.lambda()[3 * k + 2], 5.0 - 1e-9);
    }
  }
  test::record("wbc_qp_inequality_violation", worst_violation);
  test::record("wbc_qp_eom_residual_constrained", worst_eom);
  EXPECT_LT(worst_violation, 1e-9);
  EXPECT_LT(worst_eom, 1e-9);
}

// TALOS on two soles: the centre of pressure stays in each sole.
TEST(WholeBodyQp, SoleWrenchesKeepTheirCentreOfPressureInTheSole) {
  const Model& m = test::shared_model("talos_reduced");
  Robot r("talos_reduced", {"left_sole_link", "right_sole_link"}, ContactType::Surface, {}, 3);
  WholeBodyQpSettings s;
  s.sole_half_length = 0.1;
  s.sole_half_width = 0.05;
  s.tau_max = Eigen::VectorXd::Constant(m.nv - 6, kInf);
  WholeBodyQp w(m, r.contacts, s);
  ASSERT_EQ(w.solve(r.d, r.cdata, {{&r.com}, {&r.base, &r.posture}}).status, QpStatus::Optimal);
  EXPECT_LT(w.inequality_violation(), 1e-9);
  EXPECT_LT(r.eom_residual(w), 1e-9);
  double cop = 0;
  for (int k = 0; k < 2; ++k) {
    const Vector6 f = w.lambda().segment<6>(6 * k);
    ASSERT_GT(f[2], 0.0);
    cop = std::max({cop, std::abs(f[3] / f[2]) / 0.05, std::abs(f[4] / f[2]) / 0.1});
  }
  test::record("wbc_qp_talos_cop_usage", cop);
  EXPECT_LE(cop, 1.0 + 1e-9);
}

TEST(WholeBodyQp, BadSettingsAreTypedErrors) {
  Robot r = anymal(1);
  WholeBodyQpSettings s;
  s.cone_facets = 2;
  EXPECT_THROW(WholeBodyQp(r.m, r.contacts, s), DomainError);
  s = WholeBodyQpSettings();
  s.tau_max = Eigen::VectorXd::Ones(3);
  EXPECT_THROW(WholeBodyQp(r.m, r.contacts, s), SizeError);
  s = WholeBodyQpSettings();
  s.mu = 0.0;
  EXPECT_THROW(WholeBodyQp(r.m, r.contacts, s), DomainError);
  const Model fixed = test::shared_model("panda");
  EXPECT_THROW(WholeBodyQp(fixed, r.contacts), ModelError);
}

}  // namespace
}  // namespace rodyn
