// Contact kinematics (contact/contact_jacobian.hpp): J_c and J̇_c u against Pinocchio 3.7
// (../shared/refs-ext) and finite differences on random trees, the rank analysis of the
// course's quadruped example, the null-space motions, bad input.
#include "rodyn/contact/contact_jacobian.hpp"

#include <gtest/gtest.h>

#include "rodyn/core/error.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/jacobian.hpp"
#include "rodyn/model/configuration.hpp"
#include "support/pinocchio_contact_refs.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::rel_err;

const auto& kRefCases = test::contact_reference_cases();

TEST(ContactJacobian, MatchesPinocchioOnTheLeggedModels) {
  for (const test::ContactRefCase& rc : kRefCases) {
    const Model& m = test::shared_model(rc.stem);
    const test::ContactRef ref = test::load_contact_reference(rc.stem, m, rc.surface);
    const ContactSet contacts(m, ref.frames,
                              rc.surface ? ContactType::Surface : ContactType::Point);
    Data d(m);
    ContactData cd(m, contacts);
    double e_J = 0, e_dJ = 0;
    for (const test::ContactRefSample& s : ref.samples) {
      compute_contact_kinematics(m, d, contacts, cd, s.q, s.u);
      e_J = std::max(e_J, rel_err(cd.J_c, s.J_c));
      e_dJ = std::max(e_dJ, rel_err(cd.dJ_c_u, s.dJ_c_u));
    }
    const std::string key = rc.stem + (rc.surface ? "_6d" : "_3d");
    test::record("contact_jacobian_vs_pinocchio_" + key, e_J);
    test::record("contact_jacobian_rate_vs_pinocchio_" + key, e_dJ);
    EXPECT_LT(e_J, 1e-12) << key;
    EXPECT_LT(e_dJ, 1e-11) << key;
  }
}

// J̇_c u = d/dt [J_c(q(t)) u] along q(t) = q ⊕ t u (u held): the 4-point central stencil.
TEST(ContactJacobian, RateIsTheTimeDerivativeOnRandomTrees) {
  std::mt19937_64 rng(7);
  double worst = 0;
  for (bool floating : {false, true})
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const Model m = test::random_tree(7, seed, floating);
      // two contacts on the last bodies' frames, one point and one surface
      const int n = static_cast<int>(m.frames.size());
      const ContactSet contacts(m, {{m.frames[n - 1].name, ContactType::Point},
                                    {m.frames[n - 2].name, ContactType::Surface}});
      Data d(m);
      ContactData cd(m, contacts);
      const test::State x = test::random_state(m, rng);
      compute_contact_kinematics(m, d, contacts, cd, x.q, x.u);
      const Eigen::VectorXd dJu = cd.dJ_c_u;
      auto Jc_u = [&](double t) {
        compute_contact_kinematics(m, d, contacts, cd, integrate(m, x.q, x.u, t), x.u);
        return Eigen::VectorXd(cd.J_c * x.u);
      };
      const double h = 1e-4;
      const Eigen::VectorXd fd = (8.0 * (Jc_u(h) - Jc_u(-h)) - (Jc_u(2 * h) - Jc_u(-2 * h))) /
                                 (12.0 * h);
      worst = std::max(worst, rel_err(dJu, fd));
    }
  test::record("contact_jacobian_rate_vs_fd_random_trees", worst);
  EXPECT_LT(worst, 1e-8);
}

// The course's quadruped: one foot fixes 3 base DoF, two 5, three or more 6; the rest of
// rank(J_c) constrains the joints.
TEST(ContactRank, QuadrupedFeetFixThreeFiveSixBaseDofs) {
  const Model& m = test::shared_model("anymal");
  const std::vector<std::string> feet = {"LF_FOOT", "RF_FOOT", "LH_FOOT", "RH_FOOT"};
  Data d(m);
  const Eigen::VectorXd q = random_configuration(m, 11);
  const int base[] = {3, 5, 6, 6}, joints[] = {0, 1, 3, 6};
  for (int n = 1; n <= 4; ++n) {
    const ContactSet contacts(m, std::vector<std::string>(feet.begin(), feet.begin() + n),
                              ContactType::Point);
    ContactData cd(m, contacts);
    compute_joint_jacobians(m, d, q);
    contact_jacobian(m, d, contacts, cd);
    const ContactRank r = contact_rank(m, cd.J_c);
    EXPECT_EQ(r.constraints, 3 * n) << n << " feet";
    EXPECT_EQ(r.base, base[n - 1]) << n << " feet";
    EXPECT_EQ(r.joints, joints[n - 1]) << n << " feet";
    EXPECT_EQ(r.redundant, 0);
    EXPECT_EQ(r.free, m.nv - 3 * n);
  }
  // two soles of a humanoid: 12 independent rows, all 6 base DoF fixed
  const Model& talos = test::shared_model("talos_reduced");
  const ContactSet soles(talos, {"left_sole_link", "right_sole_link"}, ContactType::Surface);
  Data dt(talos);
  ContactData ct(talos, soles);
  compute_joint_jacobians(talos, dt, neutral(talos));
  contact_jacobian(talos, dt, soles, ct);
  const ContactRank r = contact_rank(talos, ct.J_c);
  EXPECT_EQ(r.constraints, 12);
  EXPECT_EQ(r.base, 6);
  EXPECT_EQ(r.joints, 6);
}

// u = N u₀ keeps the feet still; N is the orthogonal projector onto ker J_c.
TEST(ContactNullSpace, MotionsKeepTheContactsStill) {
  const Model& m = test::shared_model("solo12");
  const ContactSet contacts(m, {"FL_FOOT", "FR_FOOT", "HL_FOOT"}, ContactType::Point);
  Data d(m);
  ContactData cd(m, contacts);
  compute_joint_jacobians(m, d, random_configuration(m, 5));
  contact_jacobian(m, d, contacts, cd);
  const Eigen::MatrixXd N = contact_null_space(cd.J_c);
  EXPECT_LT((cd.J_c * N).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LT((N * N - N).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LT((N - N.transpose()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_NEAR(N.trace(), m.nv - 9, 1e-12);  // dim ker J_c
}

TEST(ContactSet, BadInputIsATypedError) {
  const Model& m = test::shared_model("anymal");
  EXPECT_THROW(ContactSet(m, {"LF_FOOT", "NO_SUCH_FOOT"}, ContactType::Point), NameError);
  EXPECT_THROW(ContactSet(m, {"LF_FOOT", "LF_FOOT"}, ContactType::Point), DomainError);
  const ContactSet contacts(m, {"LF_FOOT"}, ContactType::Point);
  const Model& solo = test::shared_model("solo12");
  ContactData cd(solo, ContactSet(solo, {"FL_FOOT", "FR_FOOT"}, ContactType::Point));
  Data d(m);
  compute_joint_jacobians(m, d, neutral(m));
  EXPECT_THROW(contact_jacobian(m, d, contacts, cd), SizeError);
  EXPECT_EQ(contacts.dim(), 3);
  EXPECT_EQ(ContactSet(m, {"LF_FOOT", "RF_FOOT"}, ContactType::Surface).dim(), 12);
}

}  // namespace
}  // namespace rodyn
