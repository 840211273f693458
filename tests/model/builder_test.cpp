#include "rodyn/model/builder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "rodyn/core/error.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

Model planar_2r(double l1, double l2) {
  ModelBuilder b("2r");
  const SpatialInertia I =
      SpatialInertia::from_com(1.0, Vector3(0.5, 0, 0), Matrix3::Identity() * 0.01);
  const int b1 = b.add_joint(0, JointType::Revolute, "j1", Transform(), Vector3::UnitZ(), "l1", I);
  const int b2 = b.add_joint(b1, JointType::Revolute, "j2",
                             Transform(Matrix3::Identity(), Vector3(l1, 0, 0)), Vector3::UnitZ(),
                             "l2", I);
  b.add_frame("tip", b2, Transform(Matrix3::Identity(), Vector3(l2, 0, 0)));
  return b.build();
}

TEST(ModelBuilder, Planar2RTipMatchesClosedForm) {
  const Model m = planar_2r(1.0, 0.6);
  Data d(m);
  for (double q1 : {-1.0, 0.0, 0.4}) {
    for (double q2 : {-2.0, 0.0, 1.3}) {
      Eigen::VectorXd q(2);
      q << q1, q2;
      forward_kinematics(m, d, q);
      const Vector3 p = frame_placement(m, d, m.frame_id("tip")).r;
      EXPECT_NEAR(p.x(), std::cos(q1) + 0.6 * std::cos(q1 + q2), 1e-15);
      EXPECT_NEAR(p.y(), std::sin(q1) + 0.6 * std::sin(q1 + q2), 1e-15);
      EXPECT_NEAR(p.z(), 0.0, 1e-15);
    }
  }
}

TEST(ModelBuilder, PrismaticAlongAnyAxisAndFixedLinksMerge) {
  ModelBuilder b("p");
  const Vector3 axis = Vector3(1, 2, 2) / 3.0;
  const SpatialInertia I =
      SpatialInertia::from_com(2.0, Vector3::Zero(), Matrix3::Identity() * 0.1);
  const int s = b.add_joint(0, JointType::Prismatic, "slide", Transform(), axis, "carriage", I);
  b.add_fixed_link(s, "weld", "payload", Transform(Matrix3::Identity(), Vector3(0, 0, 1)), I);
  const Model m = b.build();
  EXPECT_DOUBLE_EQ(m.total_mass(), 4.0);
  EXPECT_NEAR((m.inertia[1].com() - Vector3(0, 0, 0.5)).norm(), 0.0, 1e-15);
  Data d(m);
  Eigen::VectorXd q(1);
  q << 0.3;
  forward_kinematics(m, d, q);
  EXPECT_LT(
      (frame_placement(m, d, m.frame_id("payload")).r - (0.3 * axis + Vector3(0, 0, 1))).norm(),
      1e-15);
}

TEST(ModelBuilder, RejectsBadDefinitions) {
  ModelBuilder b("bad");
  const SpatialInertia I = SpatialInertia::from_com(1.0, Vector3::Zero(), Matrix3::Identity());
  EXPECT_THROW(b.add_joint(5, JointType::Revolute, "j", Transform(), Vector3::UnitZ(), "l", I),
               ModelError);
  EXPECT_THROW(b.add_joint(0, JointType::Revolute, "j", Transform(), Vector3::Zero(), "l", I),
               ModelError);
  // a negative mass is a warning (docs/model.md), an error only for a strict builder
  ModelBuilder strict("strict");
  strict.set_strict(true);
  EXPECT_THROW(strict.add_joint(0, JointType::Revolute, "j", Transform(), Vector3::UnitZ(), "l",
                                SpatialInertia::from_com(-1.0, Vector3::Zero(),
                                                         Matrix3::Identity())),
               ModelError);
  EXPECT_THROW(b.add_joint(0, JointType::Revolute, "j", Transform(), Vector3::UnitZ(), "l",
                           SpatialInertia::from_com(std::nan(""), Vector3::Zero(),
                                                    Matrix3::Identity())),
               ModelError);
  JointLimits lim;
  lim.lower = 1.0;
  lim.upper = -1.0;
  EXPECT_THROW(b.add_joint(0, JointType::Revolute, "j", Transform(), Vector3::UnitZ(), "l", I, lim),
               ModelError);
  b.add_joint(0, JointType::Revolute, "j", Transform(), Vector3::UnitZ(), "l", I);
  b.add_joint(1, JointType::Revolute, "j", Transform(), Vector3::UnitZ(), "l2", I);
  EXPECT_THROW(b.build(), ModelError);  // duplicate joint name
}

TEST(ModelBuilder, UserFramesAtAnOffset) {
  Model m = planar_2r(1.0, 0.5);
  const int f =
      add_frame(m, "tool_point", "tip", Transform(Matrix3::Identity(), Vector3(0.1, 0, 0)));
  EXPECT_EQ(m.frames[f].type, FrameType::User);
  EXPECT_THROW(add_frame(m, "tool_point", "tip", Transform()), ModelError);
  EXPECT_THROW(add_frame(m, "x", "no_such_frame", Transform()), NameError);
  Data d(m);
  forward_kinematics(m, d, Eigen::VectorXd::Zero(2));
  EXPECT_NEAR(frame_placement(m, d, f).r.x(), 1.6, 1e-15);
}

TEST(ModelBuilder, SubtreeVelocityEndsBoundEverySubtree) {
  // a hand-made tree out of depth-first order: d (child of b) is added after c (child of the
  // world), so the subtree of a = {a, b, d} is not a consecutive range of indices
  ModelBuilder b("branches");
  const SpatialInertia I = SpatialInertia::from_com(1.0, Vector3::Zero(), Matrix3::Identity());
  const int ba = b.add_joint(0, JointType::Revolute, "ja", Transform(), Vector3::UnitZ(), "a", I);
  const int bb = b.add_joint(ba, JointType::Revolute, "jb", Transform(), Vector3::UnitY(), "b", I);
  b.add_joint(0, JointType::Prismatic, "jc", Transform(), Vector3::UnitX(), "c", I);
  b.add_joint(bb, JointType::Revolute, "jd", Transform(), Vector3::UnitX(), "d", I);
  const Model m = b.build();
  EXPECT_FALSE(m.subtrees_contiguous);
  EXPECT_EQ(m.subtree_v_end, (std::vector<int>{4, 4, 4, 3, 4}));

  // every test model: one past the last coordinate of the subtree, which lies in
  // [idx_v[i], subtree_v_end[i]) and fills it when subtrees are contiguous
  for (const auto& nm : test::test_models()) {
    const Model& mm = nm.model;
    ASSERT_EQ(static_cast<int>(mm.subtree_v_end.size()), mm.nbodies) << nm.name;
    for (int i = 0; i < mm.nbodies; ++i) {
      int end = mm.idx_v[i] + mm.nv_joint[i];
      for (int d = i; d < mm.nbodies; ++d)
        if (mm.supports(i, d)) {
          EXPECT_GE(mm.idx_v[d], mm.idx_v[i]) << nm.name << " body " << i;
          end = std::max(end, mm.idx_v[d] + mm.nv_joint[d]);
        }
      EXPECT_EQ(mm.subtree_v_end[i], end) << nm.name << " body " << i;
      if (mm.subtrees_contiguous) {
        EXPECT_EQ(mm.subtree_v_end[i] - mm.idx_v[i], mm.subtree_nv[i]) << nm.name << " body " << i;
      }
    }
    EXPECT_EQ(mm.subtree_v_end[0], mm.nv) << nm.name;
  }
}

}  // namespace
}  // namespace rodyn
