// `rodyn ik` contract: solver choice, printed solutions, JSON, errors and exit codes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/cli_runner.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/math/quaternion.hpp"
#include "rodyn/model/urdf.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::CliResult;
using test::run_cli;

// "x y z qw qx qy qz" of frame `frame` at q.
std::string target_string(const std::string& stem, const std::string& frame,
                          const Eigen::VectorXd& q, bool with_orientation = true) {
  const Model m = load_urdf(test::shared_model_path(stem));
  Data d(m);
  forward_kinematics(m, d, q);
  const Transform T = frame_placement(m, d, m.frame_id(frame));
  const Quaternion xi = Quaternion::from_rotation_matrix(T.C);
  char buf[256];
  if (with_orientation)
    std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g %.17g %.17g %.17g %.17g", T.r.x(), T.r.y(),
                  T.r.z(), xi.w(), xi.x(), xi.y(), xi.z());
  else std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g", T.r.x(), T.r.y(), T.r.z());
  return buf;
}

Eigen::VectorXd ur5_q() {
  Eigen::VectorXd q(6);
  q << 0.3, -1.1, 1.4, -0.9, 1.2, 0.4;
  return q;
}

Eigen::VectorXd panda_q() {
  Eigen::VectorXd q(9);
  q << 0.2, -0.4, 0.1, -2.0, 0.3, 1.8, 0.5, 0.02, 0.02;  // arm + two fingers
  return q;
}

double wrapped_distance(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  double m = 0.0;
  for (int i = 0; i < a.size(); ++i)
    m = std::max(m, std::abs(std::remainder(a[i] - b[i], 2 * M_PI)));
  return m;
}

TEST(IkCli, UrArmUsesTheClosedFormAndReturnsEverySolution) {
  const CliResult r = run_cli({"ik", test::shared_model_path("ur5_robot"), "--frame", "tool0",
                               "--target", target_string("ur5_robot", "tool0", ur5_q()), "--json"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["solver"], "analytic");
  EXPECT_EQ(j["status"], "Solved");
  EXPECT_TRUE(j["success"].get<bool>());
  ASSERT_GE(j["solutions"].size(), 2u);
  bool found = false;
  for (const auto& s : j["solutions"]) {
    EXPECT_LT(s["position_error"].get<double>(), 1e-9);
    EXPECT_LT(s["orientation_error"].get<double>(), 1e-9);
    Eigen::VectorXd q(6);
    for (int i = 0; i < 6; ++i) q[i] = s["q"][i].get<double>();
    found = found || wrapped_distance(q, ur5_q()) < 1e-8;
    EXPECT_DOUBLE_EQ(s["joints"]["shoulder_pan_joint"].get<double>(), q[0]);
  }
  EXPECT_TRUE(found) << "the generating configuration is among the solutions";
}

TEST(IkCli, NumericalFlagAndNonUrModelsUseSolveIk) {
  const CliResult ur =
      run_cli({"ik", test::shared_model_path("ur5_robot"), "--frame", "tool0", "--target",
               target_string("ur5_robot", "tool0", ur5_q()), "--numerical", "--json"});
  ASSERT_EQ(ur.rc, 0) << ur.err;
  const nlohmann::json j = nlohmann::json::parse(ur.out);
  EXPECT_EQ(j["solver"], "numerical");
  EXPECT_EQ(j["status"], "Converged");
  EXPECT_EQ(j["solutions"].size(), 1u);
  EXPECT_LE(j["solutions"][0]["position_error"].get<double>(), 1e-6);

  const CliResult p = run_cli({"ik", test::shared_model_path("panda"), "--frame", "panda_hand",
                               "--target", target_string("panda", "panda_hand", panda_q())});
  ASSERT_EQ(p.rc, 0) << p.err;
  EXPECT_NE(p.out.find("solver: numerical"), std::string::npos) << p.out;
  EXPECT_NE(p.out.find("status: Converged"), std::string::npos) << p.out;
  EXPECT_NE(p.out.find("panda_joint1 = "), std::string::npos) << p.out;
  EXPECT_NE(p.out.find("panda_joint7 = "), std::string::npos) << p.out;
  EXPECT_NE(p.out.find("orientation error"), std::string::npos) << p.out;
  EXPECT_NE(p.out.find("iterations: "), std::string::npos) << p.out;
}

TEST(IkCli, PositionOnlyTargetsAndSeeds) {
  const std::string target = target_string("panda", "panda_hand", panda_q(), false);
  const CliResult r =
      run_cli({"ik", test::shared_model_path("panda"), "--frame", "panda_hand", "--target", target,
               "--seed", "0.1,-0.3,0,-1.9,0,1.7,0.6,0.01,0.01", "--json", "--restarts", "0"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["target"]["mode"], "position");
  EXPECT_EQ(j["attempts"], 1);
  EXPECT_LE(j["solutions"][0]["position_error"].get<double>(), 1e-6);
  // --position-only drops the quaternion of a 7-number target; UR then solves numerically.
  const CliResult u =
      run_cli({"ik", test::shared_model_path("ur5_robot"), "--frame", "tool0", "--target",
               target_string("ur5_robot", "tool0", ur5_q()), "--position-only", "--json"});
  ASSERT_EQ(u.rc, 0) << u.err;
  const nlohmann::json ju = nlohmann::json::parse(u.out);
  EXPECT_EQ(ju["solver"], "numerical");
  EXPECT_EQ(ju["target"]["mode"], "position");
}

TEST(IkCli, UnreachableTargetReportsStatusAndExitsThree) {
  const CliResult r = run_cli({"ik", test::shared_model_path("panda"), "--frame", "panda_hand",
                               "--target", "3 0 0.5", "--restarts", "2"});
  EXPECT_EQ(r.rc, 3);
  EXPECT_NE(r.out.find("no solution"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("best attempt"), std::string::npos) << r.out;
  // UR closed form: unreachable pose, empty solution list.
  const CliResult u = run_cli({"ik", test::shared_model_path("ur5_robot"), "--frame", "tool0",
                               "--target", "3 0 0.5 1 0 0 0", "--json"});
  EXPECT_EQ(u.rc, 3);
  const nlohmann::json j = nlohmann::json::parse(u.out);
  EXPECT_EQ(j["status"], "Unreachable");
  EXPECT_EQ(j["solutions"].size(), 0u);
}

TEST(IkCli, BadTargetsSeedsAndFramesAreClearErrors) {
  const std::string panda = test::shared_model_path("panda");
  struct Case {
    std::vector<std::string> args;
    std::string expect;
  };
  const std::vector<Case> cases = {
      {{"--frame", "panda_hand", "--target", "0.3 0.2"}, "--target: expected"},
      {{"--frame", "panda_hand", "--target", "0.3 0.2 abc"}, "'abc' is not a finite number"},
      {{"--frame", "panda_hand", "--target", "0.3 0.2 0.5 2 0 0 0"}, "--target quaternion"},
      {{"--frame", "panda_hand", "--target", "0.3 0.2 0.5 nan"}, "not a finite number"},
      {{"--frame", "panda_hnd", "--target", "0.3 0.2 0.5"}, "panda_hand"},
      {{"--frame", "panda_hand", "--target", "0.3 0.2 0.5", "--seed", "0 0"},
       "--seed: expected nq = 9"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"ik", panda};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const CliResult r = run_cli(args);
    EXPECT_EQ(r.rc, 1) << c.expect;
    EXPECT_NE(r.err.find("rodyn: error:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  // Missing --target is a usage error from the parser (non-zero).
  EXPECT_NE(run_cli({"ik", panda, "--frame", "panda_hand"}).rc, 0);
}

}  // namespace
}  // namespace rodyn
