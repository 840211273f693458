// Forward kinematics and Jacobians against Pinocchio 3.7 reference values (../shared/refs).
#include <gtest/gtest.h>

#include "rodyn/kinematics/jacobian.hpp"
#include "rodyn/model/urdf.hpp"
#include "support/pinocchio_refs.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

TEST(PinocchioReference, BodyPlacementsAndJacobiansAgreeTo1e12) {
  for (const std::string& stem : test::reference_stems()) {
    const bool ff = stem == "solo12" || stem == "anymal" || stem == "talos_reduced" ||
                    stem == "iris_simple";
    const Model m =
        load_urdf(test::shared_model_path(stem), ff ? RootJoint::FreeFlyer : RootJoint::Fixed);
    const test::RefModel ref = test::load_reference(stem, m);
    Data d(m);
    Matrix6X J(6, m.nv);
    double worst_p = 0, worst_J = 0;
    for (const test::RefSample& s : ref.samples) {
      compute_joint_jacobians(m, d, s.q);
      update_frame_placements(m, d);
      for (const auto& kv : s.body_placements) {
        const Transform& T = d.T_IF[m.frame_id(kv.first)];
        worst_p =
            std::max({worst_p, test::rel_err(T.r, kv.second.r), test::rel_err(T.C, kv.second.C)});
      }
      ASSERT_FALSE(s.jacobian_link.empty());
      frame_jacobian(m, d, m.frame_id(s.jacobian_link), ReferenceFrame::World, J);
      worst_J = std::max(worst_J, test::rel_err(J, s.jacobian));
    }
    EXPECT_LT(worst_p, 1e-12) << stem;
    EXPECT_LT(worst_J, 1e-12) << stem;
  }
}

}  // namespace
}  // namespace rodyn
