#include "rodyn/ik/analytic_ik.hpp"

#include "rodyn/ik/inverse_kinematics.hpp"

#include <gtest/gtest.h>

#include <random>

#include "rodyn/core/error.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/math/angle.hpp"
#include "rodyn/math/rotation_vector.hpp"
#include "rodyn/model/builder.hpp"
#include "rodyn/model/configuration.hpp"
#include "rodyn/model/urdf.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {


// Planar chain of revolute z-joints with the given link lengths; frame "ee" at the tip.
Model planar_chain(const std::vector<double>& l) {
  ModelBuilder b("planar");
  const SpatialInertia I =
      SpatialInertia::from_com(1.0, Vector3::Zero(), Matrix3::Identity() * 0.01);
  int body = 0;
  double offset = 0.0;
  for (std::size_t i = 0; i < l.size(); ++i) {
    body = b.add_joint(body, JointType::Revolute, "j" + std::to_string(i),
                       Transform(Matrix3::Identity(), Vector3(offset, 0, 0)), Vector3::UnitZ(),
                       "l" + std::to_string(i), I);
    offset = l[i];
  }
  b.add_frame("ee", body, Transform(Matrix3::Identity(), Vector3(offset, 0, 0)));
  return b.build();
}

Transform fk(const Model& m, const Eigen::VectorXd& q, const std::string& frame) {
  Data d(m);
  forward_kinematics(m, d, q);
  return frame_placement(m, d, m.frame_id(frame));
}

double pose_error(const Transform& a, const Transform& b) {
  return std::max((a.r - b.r).norm(), log_so3(a.C * b.C.transpose()).norm());
}

TEST(Planar2rIk, BothElbowSolutionsReproduceTheTargetByForwardKinematics) {
  const Model m = planar_chain({1.0, 0.7});
  std::mt19937_64 rng(51);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector2d q(u(rng), u(rng));
    const Vector3 p = fk(m, q, "ee").r;
    const AnalyticIkResult r = planar_2r_ik(1.0, 0.7, p.x(), p.y());
    ASSERT_EQ(r.status, AnalyticIkStatus::Solved);
    ASSERT_EQ(r.solutions.size(), 2u);
    EXPECT_NEAR(r.solutions[0][1], -r.solutions[1][1], 1e-12);  // elbow up / down
    bool found = false;
    for (const auto& s : r.solutions) {
      worst = std::max(worst, (fk(m, s, "ee").r - p).norm());
      Eigen::Vector2d dq = s - q;
      for (int i = 0; i < 2; ++i) dq[i] = std::remainder(dq[i], 2 * kPi);
      found = found || dq.norm() < 1e-9;
    }
    EXPECT_TRUE(found);  // the generating configuration is among them
  }
  EXPECT_LT(worst, 1e-10);
}

TEST(Planar2rIk, WorkspaceBoundaryIsSingularAndOutsideIsUnreachable) {
  const AnalyticIkResult edge = planar_2r_ik(1.0, 0.7, 1.7, 0.0);
  EXPECT_EQ(edge.status, AnalyticIkStatus::Singular);
  ASSERT_EQ(edge.solutions.size(), 1u);
  EXPECT_NEAR(edge.solutions[0][1], 0.0, 1e-7);
  for (const auto& p :
       {Eigen::Vector2d(1.8, 0.0), Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(-5, 3)}) {
    const AnalyticIkResult r = planar_2r_ik(1.0, 0.7, p.x(), p.y());
    EXPECT_EQ(r.status, AnalyticIkStatus::Unreachable);
    EXPECT_TRUE(r.solutions.empty());
  }
  EXPECT_THROW(planar_2r_ik(-1.0, 0.7, 1.0, 0.0), DomainError);
  EXPECT_THROW(planar_2r_ik(1.0, 0.7, std::nan(""), 0.0), DomainError);
}

TEST(Planar3rIk, EverySolutionReproducesPositionAndOrientation) {
  const Model m = planar_chain({1.0, 0.8, 0.3});
  std::mt19937_64 rng(52);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d q(u(rng), u(rng), u(rng));
    const Transform T = fk(m, q, "ee");
    const double phi = q.sum();
    const AnalyticIkResult r = planar_3r_ik(1.0, 0.8, 0.3, T.r.x(), T.r.y(), phi);
    ASSERT_EQ(r.status, AnalyticIkStatus::Solved);
    EXPECT_EQ(r.solutions.size(), 2u);
    for (const auto& s : r.solutions) worst = std::max(worst, pose_error(fk(m, s, "ee"), T));
  }
  EXPECT_LT(worst, 1e-10);
  EXPECT_EQ(planar_3r_ik(1.0, 0.8, 0.3, 3.0, 0.0, 0.0).status, AnalyticIkStatus::Unreachable);
}

// PUMA 560, standard DH (Corke, Robotics Toolbox puma560).
std::vector<DHRow> puma560() {
  const double a[6] = {0, 0.4318, 0.0203, 0, 0, 0};
  const double d[6] = {0, 0, 0.15005, 0.4318, 0, 0};
  const double alpha[6] = {kPi / 2, 0, -kPi / 2, kPi / 2, -kPi / 2, 0};
  std::vector<DHRow> rows(6);
  for (int i = 0; i < 6; ++i) {
    rows[i].a = a[i];
    rows[i].d = d[i];
    rows[i].alpha = alpha[i];
  }
  return rows;
}

TEST(SphericalWrist6rIk, Puma560HasEightSolutionsThatAllReproduceThePose) {
  const std::vector<DHRow> rows = puma560();
  const Model m = dh_model(rows, DHConvention::Standard, "puma560");
  std::mt19937_64 rng(53);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    Eigen::VectorXd q(6);
    for (int i = 0; i < 6; ++i) q[i] = u(rng);
    const Transform T = fk(m, q, "tool");
    const AnalyticIkResult r = spherical_wrist_6r_ik(rows, T);
    ASSERT_EQ(r.status, AnalyticIkStatus::Solved);
    EXPECT_EQ(r.solutions.size(), 8u);
    for (const auto& s : r.solutions) worst = std::max(worst, pose_error(fk(m, s, "tool"), T));
  }
  EXPECT_LT(worst, 1e-10);
}

TEST(SphericalWrist6rIk, WithJointOffsetsAndToolLengthStillReproducesThePose) {
  std::vector<DHRow> rows = puma560();
  rows[1].theta = 0.3;
  rows[4].theta = -0.2;
  rows[5].d = 0.1;  // flange beyond the wrist centre
  const Model m = dh_model(rows, DHConvention::Standard, "puma_offsets");
  std::mt19937_64 rng(54);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  double worst = 0.0;
  for (int k = 0; k < 50; ++k) {
    Eigen::VectorXd q(6);
    for (int i = 0; i < 6; ++i) q[i] = u(rng);
    const Transform T = fk(m, q, "tool");
    const AnalyticIkResult r = spherical_wrist_6r_ik(rows, T);
    ASSERT_EQ(r.status, AnalyticIkStatus::Solved);
    EXPECT_EQ(r.solutions.size(), 8u);
    for (const auto& s : r.solutions) worst = std::max(worst, pose_error(fk(m, s, "tool"), T));
  }
  EXPECT_LT(worst, 1e-10);
}

TEST(SphericalWrist6rIk, WristSingularityAndOutOfReachAreReported) {
  const std::vector<DHRow> rows = puma560();
  const Model m = dh_model(rows, DHConvention::Standard, "puma560");
  Eigen::VectorXd q(6);
  q << 0.3, -0.5, 0.4, 0.2, 0.0, 0.7;  // θ5 = 0: axes 4 and 6 aligned
  const Transform T = fk(m, q, "tool");
  const AnalyticIkResult r = spherical_wrist_6r_ik(rows, T);
  EXPECT_EQ(r.status, AnalyticIkStatus::Singular);
  // the aligned wrist (θ5 = 0) belongs to one shoulder/elbow branch only: that branch gives one
  // representative, the three others keep their two wrist flips
  EXPECT_EQ(r.solutions.size(), 7u);
  for (const auto& s : r.solutions) EXPECT_LT(pose_error(fk(m, s, "tool"), T), 1e-10);
  const AnalyticIkResult far =
      spherical_wrist_6r_ik(rows, Transform(Matrix3::Identity(), Vector3(2, 0, 0)));
  EXPECT_EQ(far.status, AnalyticIkStatus::Unreachable);
  EXPECT_TRUE(far.solutions.empty());
  std::vector<DHRow> bad = rows;
  bad[1].alpha = 0.3;
  EXPECT_THROW(spherical_wrist_6r_ik(bad, T), ModelError);
}

TEST(UrIk, GeometryFromTheUr5UrdfMatchesThePublishedDhParameters) {
  const Model m = load_urdf(test::shared_model_path("ur5_robot"));
  const UrGeometry g = ur_geometry(m);
  EXPECT_NEAR(g.d1, 0.089159, 1e-12);
  EXPECT_NEAR(g.a2, -0.425, 1e-12);
  EXPECT_NEAR(g.a3, -0.39225, 1e-12);
  EXPECT_NEAR(g.d4, 0.10915, 1e-12);
  EXPECT_NEAR(g.d5, 0.09465, 1e-12);
  EXPECT_NEAR(g.d6, 0.0823, 1e-12);
}

TEST(UrIk, DhModelOfTheGeometryGivesSolutionsInPairsThatReproduceThePose) {
  const UrGeometry g = ur_geometry(load_urdf(test::shared_model_path("ur5_robot")));
  const Model m = dh_model(g.dh_rows(), DHConvention::Standard, "ur5_dh");
  std::mt19937_64 rng(55);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    Eigen::VectorXd q(6);
    for (int i = 0; i < 6; ++i) q[i] = u(rng);
    const Transform T = fk(m, q, "tool");
    const AnalyticIkResult r = ur_ik(g, T);
    ASSERT_EQ(r.status, AnalyticIkStatus::Solved);
    // unlike the spherical wrist, a branch (shoulder, wrist flip) can leave the elbow's reach:
    // 2, 4, 6 or 8 solutions, two elbows per feasible branch
    EXPECT_EQ(r.solutions.size() % 2, 0u);
    EXPECT_GE(r.solutions.size(), 2u);
    for (const auto& s : r.solutions) worst = std::max(worst, pose_error(fk(m, s, "tool"), T));
  }
  EXPECT_LT(worst, 1e-10);
}

TEST(UrIk, Ur5UrdfTool0PosesAreReproducedByEverySolution) {
  const Model m = load_urdf(test::shared_model_path("ur5_robot"));
  std::mt19937_64 rng(56);
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    const Eigen::VectorXd q = random_configuration(m, rng);
    const Transform T = fk(m, q, "tool0");
    const AnalyticIkResult r = ur_ik(m, T);
    ASSERT_EQ(r.status, AnalyticIkStatus::Solved);
    EXPECT_EQ(r.solutions.size() % 2, 0u);
    bool found = false;
    for (const auto& s : r.solutions) {
      worst = std::max(worst, pose_error(fk(m, s, "tool0"), T));
      Eigen::VectorXd dq = s - q;
      for (int i = 0; i < 6; ++i) dq[i] = std::remainder(dq[i], 2 * kPi);
      found = found || dq.norm() < 1e-8;
    }
    EXPECT_TRUE(found);
  }
  EXPECT_LT(worst, 1e-10);
}

// Distinct solutions (angles mod 2π) found by numerical IK from many random seeds: an
// independent count of the closed form's solutions.
int numerical_solution_count(const Model& m, const Transform& T, int seeds) {
  const int frame = m.frame_id("tool0");
  Data d(m);
  std::mt19937_64 rng(57);
  std::vector<Eigen::VectorXd> found;
  IkOptions o;
  o.position_tolerance = o.orientation_tolerance = 1e-10;
  for (int k = 0; k < seeds; ++k) {
    const IkResult r = solve_ik(m, d, frame, IkTarget::pose(T), random_configuration(m, rng), o);
    if (r.status != IkStatus::Converged) continue;
    Eigen::VectorXd q = r.q;
    for (int i = 0; i < 6; ++i) q[i] = std::remainder(q[i], 2 * kPi);
    bool dup = false;
    for (const auto& f : found) {
      Eigen::VectorXd dq = q - f;
      for (int i = 0; i < 6; ++i) dq[i] = std::remainder(dq[i], 2 * kPi);
      dup = dup || dq.norm() < 1e-6;
    }
    if (!dup) found.push_back(q);
  }
  return static_cast<int>(found.size());
}

TEST(UrIk, SolutionCountMatchesAMultiStartNumericalSearch) {
  const Model m = load_urdf(test::shared_model_path("ur5_robot"));
  std::mt19937_64 rng(58);
  std::vector<Eigen::VectorXd> qs;
  Eigen::VectorXd q(6);
  q << 0.3, -1.2, 1.0, -0.5, 1.1, 0.4;  // a compact pose
  qs.push_back(q);
  for (int k = 0; k < 4; ++k) qs.push_back(random_configuration(m, rng));
  for (const auto& qk : qs) {
    const Transform T = fk(m, qk, "tool0");
    const AnalyticIkResult r = ur_ik(m, T);
    EXPECT_EQ(static_cast<int>(r.solutions.size()), numerical_solution_count(m, T, 300));
  }
  EXPECT_EQ(ur_ik(m, fk(m, q, "tool0")).solutions.size(), 8u);
}

TEST(UrIk, OutOfReachIsUnreachableAndWristSingularityIsFlagged) {
  const Model m = load_urdf(test::shared_model_path("ur5_robot"));
  EXPECT_EQ(ur_ik(m, Transform(Matrix3::Identity(), Vector3(2.0, 0.0, 0.3))).status,
            AnalyticIkStatus::Unreachable);
  Eigen::VectorXd q(6);
  q << 0.4, -1.0, 1.2, -0.5, 0.0, 0.3;  // θ5 = 0
  const Transform T = fk(m, q, "tool0");
  const AnalyticIkResult r = ur_ik(m, T);
  EXPECT_EQ(r.status, AnalyticIkStatus::Singular);
  ASSERT_FALSE(r.solutions.empty());
  for (const auto& s : r.solutions) {
    EXPECT_TRUE(s.allFinite());
    EXPECT_LT(pose_error(fk(m, s, "tool0"), T), 1e-10);
  }
}

}  // namespace
}  // namespace rodyn
