#include "rodyn/model/urdf.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "rodyn/core/error.hpp"
#include "support/pinocchio_refs.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

TEST(Urdf, JointOrderAndLayoutMatchPinocchio) {
  for (const std::string& stem : test::reference_stems()) {
    const bool ff = stem == "solo12" || stem == "anymal" || stem == "talos_reduced" ||
                    stem == "iris_simple";
    const Model m =
        load_urdf(test::shared_model_path(stem), ff ? RootJoint::FreeFlyer : RootJoint::Fixed);
    const test::RefModel ref = test::load_reference(stem, m);
    ASSERT_EQ(static_cast<int>(ref.joint_order.size()), m.nbodies - 1) << stem;
    for (size_t k = 0; k < ref.joint_order.size(); ++k)
      EXPECT_EQ(m.joint_name[k + 1], ref.joint_order[k]) << stem << " joint " << k;
    EXPECT_NEAR(m.total_mass(), ref.total_mass, 1e-12 * ref.total_mass) << stem;
    EXPECT_EQ(m.floating_base, ff);
  }
}

TEST(Urdf, EveryLinkIsAFrame) {
  const Model m = load_urdf(test::shared_model_path("panda"));
  for (const char* link : {"panda_link0", "panda_link8", "panda_hand", "panda_leftfinger"})
    EXPECT_EQ(m.frames[m.frame_id(link)].type, FrameType::Body) << link;
  EXPECT_EQ(m.frames[m.frame_id("panda_joint8")].type, FrameType::FixedJoint);
  EXPECT_EQ(m.nq, 9);
  EXPECT_EQ(m.nv, 9);
}

TEST(Urdf, MimicJointsAreReportedAndIndependent) {
  const Model m = load_urdf(test::shared_model_path("panda"));
  ASSERT_EQ(m.mimics.size(), 1u);
  EXPECT_EQ(m.joint_name[m.mimics[0].joint], "panda_finger_joint2");
  EXPECT_EQ(m.mimics[0].mimicked, "panda_finger_joint1");
  EXPECT_EQ(m.nv, 9);  // still its own coordinate
}

TEST(Urdf, LimitsAndDynamicsAreKept) {
  const Model m = load_urdf(test::shared_model_path("panda"));
  const int j = m.joint_id("panda_joint1");
  EXPECT_DOUBLE_EQ(m.lower_position_limit[m.idx_q[j]], -2.8973);
  EXPECT_DOUBLE_EQ(m.upper_position_limit[m.idx_q[j]], 2.8973);
  EXPECT_DOUBLE_EQ(m.velocity_limit[m.idx_v[j]], 2.175);
  EXPECT_DOUBLE_EQ(m.effort_limit[m.idx_v[j]], 87.0);
}

TEST(Urdf, UnknownNameListsClosestNames) {
  const Model m = load_urdf(test::shared_model_path("panda"));
  try {
    m.frame_id("panda_lnk7");
    FAIL() << "expected NameError";
  } catch (const NameError& e) {
    EXPECT_NE(std::string(e.what()).find("panda_link7"), std::string::npos) << e.what();
  }
}

TEST(Urdf, MissingInertialMeansMasslessAndMissingMeshesAreIgnored) {
  const std::string xml = R"(<robot name="r"><link name="base"/>
    <link name="tip"><visual><geometry><mesh filename="package://nowhere/missing.dae"/></geometry></visual></link>
    <joint name="j" type="continuous"><parent link="base"/><child link="tip"/><axis xyz="1 0 0"/></joint></robot>)";
  const Model m = load_urdf_string(xml);
  EXPECT_EQ(m.nv, 1);
  EXPECT_EQ(m.inertia[1].mass(), 0.0);
  EXPECT_EQ(m.joint_type[1], JointType::Continuous);
  EXPECT_TRUE(std::isinf(m.upper_position_limit[0]));
}

// Table-driven bad input: every file in tests/data/bad has an entry (error type, message part).
struct BadCase {
  const char* kind;     // "parse" or "model"
  const char* message;  // substring of what()
};

TEST(Urdf, BadInputsGiveTypedErrorsNamingTheProblem) {
  const std::map<std::string, BadCase> table = {
      {"malformed_xml.urdf", {"parse", "malformed_xml.urdf"}},
      {"cyclic_tree.urdf", {"parse", "cyclic_tree.urdf"}},
      {"two_roots.urdf", {"parse", "root"}},
      {"unknown_joint_type.urdf", {"parse", "helical"}},
      {"missing_joint_type.urdf", {"parse", "j"}},
      // negative_mass.urdf and nonphysical_inertia.urdf load with a warning now
      // (tests/data/suspicious/, model_warning_test.cpp; refused by a strict load)
      {"nan_origin.urdf", {"parse", "nan_origin.urdf"}},
      {"zero_axis.urdf", {"model", "joint 'spin': axis"}},
  };
  const std::string dir = std::string(RODYN_TEST_DATA_DIR) + "/bad";
  int seen = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    const auto it = table.find(name);
    ASSERT_NE(it, table.end()) << "no expectation for " << name;
    ++seen;
    try {
      load_urdf(entry.path().string());
      ADD_FAILURE() << name << ": loaded without error";
    } catch (const ParseError& e) {
      EXPECT_STREQ(it->second.kind, "parse") << name << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find(it->second.message), std::string::npos)
          << name << ": " << e.what();
    } catch (const ModelError& e) {
      EXPECT_STREQ(it->second.kind, "model") << name << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find(it->second.message), std::string::npos)
          << name << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos)
          << "file not named: " << e.what();
    }
  }
  EXPECT_EQ(seen, static_cast<int>(table.size()));
}

TEST(Urdf, MissingFileIsAParseErrorNamingThePath) {
  try {
    load_urdf("/no/such/robot.urdf");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/robot.urdf: cannot open"), std::string::npos);
  }
}

}  // namespace
}  // namespace rodyn
