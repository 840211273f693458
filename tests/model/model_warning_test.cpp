// The loading policy (docs/model.md): implausible inertias are ModelWarnings, one per link,
// with their numbers; a strict load throws them; rounding noise is not reported.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "rodyn/core/error.hpp"
#include "rodyn/model/builder.hpp"
#include "rodyn/model/urdf.hpp"

namespace rodyn {
namespace {

// base --j (revolute z)--> l, with the <inertial> given; optional extra links after l.
std::string one_link(const std::string& inertial, const std::string& extra = "") {
  return R"(<robot name="r"><link name="base"/><link name="l">)" + inertial +
         R"(</link><joint name="j" type="revolute"><parent link="base"/><child link="l"/>)"
         R"(<axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>)" +
         extra + "</robot>";
}

std::string inertial(double m, double ixx, double iyy, double izz, double ixy = 0, double ixz = 0,
                     double iyz = 0) {
  auto s = [](double x) {
    std::ostringstream o;
    o.precision(17);
    o << x;
    return o.str();
  };
  return "<inertial><mass value=\"" + s(m) + "\"/><inertia ixx=\"" + s(ixx) + "\" ixy=\"" + s(ixy) +
         "\" ixz=\"" + s(ixz) + "\" iyy=\"" + s(iyy) + "\" iyz=\"" + s(iyz) + "\" izz=\"" + s(izz) +
         "\"/></inertial>";
}

Model strict_load(const std::string& xml) {
  UrdfOptions o;
  o.strict = true;
  return load_urdf_string(xml, o, "t.urdf");
}

void expect_one(const Model& m, ModelWarningKind kind, const std::string& part) {
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_EQ(m.warnings[0].kind, kind) << m.warnings[0].message;
  EXPECT_EQ(m.warnings[0].link, "l");
  EXPECT_NE(m.warnings[0].message.find("link 'l'"), std::string::npos) << m.warnings[0].message;
  EXPECT_NE(m.warnings[0].message.find(part), std::string::npos) << m.warnings[0].message;
}

TEST(ModelWarning, PhysicalInertiaGivesNoWarning) {
  EXPECT_TRUE(load_urdf_string(one_link(inertial(1.0, 0.1, 0.2, 0.25))).warnings.empty());
  // a thin disk A + B = C printed with 7 digits is rounding, not a violation
  EXPECT_TRUE(
      load_urdf_string(one_link(inertial(1.0, 0.1234568, 0.1234568, 0.2469136))).warnings.empty());
  EXPECT_NO_THROW(strict_load(one_link(inertial(1.0, 0.1, 0.2, 0.25))));
}

TEST(ModelWarning, TriangleInequalityIsReportedWithItsPercentage) {
  // (0.1, 0.1, 0.25): C exceeds A + B by 0.05, 20 % of C
  const Model m = load_urdf_string(one_link(inertial(1.0, 0.1, 0.1, 0.25)));
  expect_one(m, ModelWarningKind::TriangleInequality, "by 20 %");
  EXPECT_DOUBLE_EQ(m.inertia[1].inertia_com()(2, 2), 0.25);  // kept as written
  EXPECT_THROW(strict_load(one_link(inertial(1.0, 0.1, 0.1, 0.25))), ModelError);
}

TEST(ModelWarning, NegativeAndZeroPrincipalMoments) {
  expect_one(load_urdf_string(one_link(inertial(1.0, -0.01, 0.2, 0.2))),
             ModelWarningKind::NonPositiveMoment, "negative principal moment");
  expect_one(load_urdf_string(one_link(inertial(1.0, 0.0, 0.2, 0.2))),
             ModelWarningKind::NonPositiveMoment, "zero principal moment");
  expect_one(load_urdf_string(one_link(inertial(2.0, 0, 0, 0))),
             ModelWarningKind::NonPositiveMoment, "point mass");
  // icub's l_ankle_2: zero but for ixz = 1.35525e-20 (rounding noise): a point mass, not an
  // asymmetric or non-physical tensor
  expect_one(load_urdf_string(one_link(inertial(0.2675, 0, 0, 0, 0, 1.35525e-20))),
             ModelWarningKind::NonPositiveMoment, "point mass");
}

TEST(ModelWarning, PlaceholderInertias) {
  // ANYmal's massless connector link: 1e-6 in all six entries (rank one) and 1e-6 kg
  expect_one(load_urdf_string(one_link(inertial(1e-6, 1e-6, 1e-6, 1e-6, 1e-6, 1e-6, 1e-6))),
             ModelWarningKind::PlaceholderInertia, "below 1e-05 kg");
  expect_one(load_urdf_string(one_link(inertial(1.0, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3))),
             ModelWarningKind::PlaceholderInertia, "rank-one");
  expect_one(load_urdf_string(one_link(inertial(0.0, 1e-3, 1e-3, 1e-3))),
             ModelWarningKind::PlaceholderInertia, "zero mass");
}

TEST(ModelWarning, NegativeMassIsLoadedAndReported) {
  const Model m = load_urdf(std::string(RODYN_TEST_DATA_DIR) + "/suspicious/negative_mass.urdf");
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_EQ(m.warnings[0].kind, ModelWarningKind::NegativeMass);
  EXPECT_NE(m.warnings[0].message.find("link 'heavy': negative mass -2 kg"), std::string::npos);
  EXPECT_EQ(m.inertia[1].mass(), -2.0);
}

TEST(ModelWarning, MasslessMovingBodies) {
  // l is massless and carries a massive child through a second joint: a massless connector link
  const std::string child =
      R"(<link name="c">)" + inertial(1.0, 0.1, 0.1, 0.1) +
      R"(</link><joint name="j2" type="revolute"><parent link="l"/><child link="c"/>)"
      R"(<axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>)";
  expect_one(load_urdf_string(one_link("", child)), ModelWarningKind::MasslessBody,
             "with 1 child body");
  // a massless leaf: M is singular at its joint
  expect_one(load_urdf_string(one_link("")), ModelWarningKind::MasslessBody, "M is singular");
  EXPECT_THROW(strict_load(one_link("")), ModelError);
  // a massless link welded to a massive moving body is not a massless body
  const std::string welded =
      R"(<link name="tool"/><joint name="f" type="fixed"><parent link="l"/><child link="tool"/></joint>)";
  EXPECT_TRUE(load_urdf_string(one_link(inertial(1.0, 0.1, 0.1, 0.1), welded)).warnings.empty());
}

TEST(ModelWarning, StrictRefusesWithTheClassicMessages) {
  const std::string dir = std::string(RODYN_TEST_DATA_DIR) + "/suspicious/";
  UrdfOptions o;
  o.strict = true;
  for (const auto& [file, part] : std::vector<std::pair<std::string, std::string>>{
           {"negative_mass.urdf", "link 'heavy': negative mass"},
           {"nonphysical_inertia.urdf", "link 'rod': non-physical inertia"}}) {
    EXPECT_EQ(load_urdf(dir + file).warnings.size(), 1u) << file;
    try {
      load_urdf(dir + file, o);
      ADD_FAILURE() << file << " loaded in strict mode";
    } catch (const ModelError& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    }
  }
}

TEST(ModelWarning, BuilderFollowsTheSamePolicy) {
  const SpatialInertia bad =
      SpatialInertia::from_com(1.0, Vector3::Zero(), Vector3(0.1, 0.1, 0.3).asDiagonal());
  ModelBuilder b("m");
  b.add_joint(0, JointType::Revolute, "j", Transform(), Vector3::UnitZ(), "l", bad);
  const Model m = b.build();
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_EQ(m.warnings[0].kind, ModelWarningKind::TriangleInequality);
  ModelBuilder s("m");
  s.set_strict(true);
  EXPECT_THROW(s.add_joint(0, JointType::Revolute, "j", Transform(), Vector3::UnitZ(), "l", bad),
               ModelError);
  EXPECT_STREQ(to_string(ModelWarningKind::MasslessBody), "massless_body");
}

TEST(ModelShapes, MeshNamesAreKeptAndResolved) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "rodyn_shapes_test";
  fs::create_directories(dir / "pkgroot" / "mypkg" / "meshes");
  std::ofstream(dir / "pkgroot" / "mypkg" / "meshes" / "a.stl") << "solid a\nendsolid a\n";
  std::ofstream(dir / "local.obj") << "v 0 0 0\n";
  const std::string xml = R"(<robot name="r"><link name="base">
      <visual><origin xyz="0 0 0.5"/><geometry><mesh filename="package://mypkg/meshes/a.stl" scale="2 2 2"/></geometry></visual>
      <visual><geometry><mesh filename="package:///mypkg/meshes/a.stl"/></geometry></visual>
      <visual><geometry><mesh filename="local.obj"/></geometry></visual>
      <visual><geometry><mesh filename="package://mypkg/meshes/missing.dae"/></geometry></visual>
      <collision><geometry><box size="1 2 3"/></geometry></collision></link></robot>)";
  const fs::path urdf = dir / "r.urdf";
  std::ofstream(urdf) << xml;
  UrdfOptions o;
  o.package_paths = {(dir / "pkgroot").string()};
  const Model m = load_urdf(urdf.string(), o);
  ASSERT_EQ(m.shapes.size(), 5u);
  EXPECT_EQ(m.shapes[0].type, ShapeType::Mesh);
  EXPECT_EQ(m.shapes[0].filename, "package://mypkg/meshes/a.stl");
  EXPECT_EQ(fs::path(m.shapes[0].path), (dir / "pkgroot/mypkg/meshes/a.stl").lexically_normal());
  EXPECT_DOUBLE_EQ(m.shapes[0].scale.x(), 2.0);
  EXPECT_DOUBLE_EQ(m.shapes[0].T_LS.r.z(), 0.5);
  EXPECT_FALSE(m.shapes[1].path.empty());  // "package:///" as some files write it
  EXPECT_EQ(fs::path(m.shapes[2].path), (dir / "local.obj").lexically_normal());
  EXPECT_TRUE(m.shapes[3].path.empty());  // missing: kept by name, no error
  EXPECT_TRUE(m.shapes[4].collision);
  EXPECT_EQ(m.shapes[4].type, ShapeType::Box);
  EXPECT_DOUBLE_EQ(m.shapes[4].size.z(), 3.0);
  // a search path named after the package itself
  EXPECT_FALSE(resolve_resource("package://mypkg/meshes/a.stl", "",
                                {(dir / "pkgroot/mypkg").string()})
                   .empty());
  EXPECT_TRUE(resolve_resource("package://mypkg/meshes/a.stl", "", {}).empty());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rodyn
