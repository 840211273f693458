// RNEA, CRBA, b + g, g and ABA against Pinocchio 3.7 reference values (../shared/refs),
// converted to rodyn's conventions by tests/support/pinocchio_refs.
#include <gtest/gtest.h>

#include <cstdio>

#include "rodyn/dynamics/aba.hpp"
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/dynamics/minverse.hpp"
#include "rodyn/dynamics/nonlinear_effects.hpp"
#include "rodyn/dynamics/rnea.hpp"
#include "rodyn/model/urdf.hpp"
#include "support/pinocchio_refs.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::sci;

bool floating(const std::string& stem) {
  return stem == "solo12" || stem == "anymal" || stem == "talos_reduced" || stem == "iris_simple";
}

TEST(PinocchioDynamics, RneaCrbaNleGravityAbaAndMinverseAgreeTo1e10) {
  for (const std::string& stem : test::reference_stems()) {
    const Model m = load_urdf(test::shared_model_path(stem),
                              floating(stem) ? RootJoint::FreeFlyer : RootJoint::Fixed);
    const test::RefModel ref = test::load_reference(stem, m);
    ASSERT_FALSE(ref.samples.empty()) << stem;
    Data d(m);
    double e_tau = 0, e_M = 0, e_nle = 0, e_g = 0, e_ddq = 0, e_Minv = 0;
    for (const test::RefSample& s : ref.samples) {
      e_tau = std::max(e_tau, test::rel_err(rnea(m, d, s.q, s.u, s.du), s.tau_rnea));
      e_M = std::max(e_M, test::rel_err(crba(m, d, s.q), s.M));
      // b + g in rodyn's u: τ_ref − M_ref u̇. (RefSample::nle is Pinocchio's nle converted with
      // Aᵀ only; for a free-flyer it is rnea at Pinocchio's a = 0, i.e. at a non-zero rodyn
      // u̇_b = [C_IB (B_ω × B_v); 0], so it is not b + g in rodyn's coordinates.)
      const Eigen::VectorXd nle_ref = s.tau_rnea - s.M * s.du;
      e_nle = std::max(e_nle, test::rel_err(nonlinear_effects(m, d, s.q, s.u), nle_ref));
      if (!ref.floating_base) {
        EXPECT_LT(test::rel_err(d.nle, s.nle), 1e-10) << stem;
      }
      e_g = std::max(e_g, test::rel_err(generalized_gravity(m, d, s.q), s.g));
      e_ddq = std::max(e_ddq, test::rel_err(aba(m, d, s.q, s.u, s.tau_in), s.ddq));
      const Eigen::MatrixXd Minv_ref = s.M.inverse();
      e_Minv = std::max(e_Minv, test::rel_err(compute_minverse(m, d, s.q), Minv_ref));
    }
    EXPECT_LT(e_tau, 1e-10) << stem;
    EXPECT_LT(e_M, 1e-10) << stem;
    EXPECT_LT(e_nle, 1e-10) << stem;
    EXPECT_LT(e_g, 1e-10) << stem;
    EXPECT_LT(e_ddq, 1e-10) << stem;
    EXPECT_LT(e_Minv, 1e-8) << stem;  // against an LU inverse of the reference M
    RecordProperty(stem + "_worst", sci(std::max({e_tau, e_M, e_nle, e_g, e_ddq})));
  }
}

}  // namespace
}  // namespace rodyn
