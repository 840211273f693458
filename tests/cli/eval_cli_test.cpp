// `rodyn eval` / `rodyn info` contract: outputs and error handling (no partial files).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli/cli.hpp"
#include "support/pinocchio_refs.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

namespace fs = std::filesystem;

int run_cli(std::vector<std::string> args) {
  args.insert(args.begin(), "rodyn");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return cli::run(static_cast<int>(argv.size()), argv.data());
}

class EvalCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("rodyn_cli_" + std::to_string(::getpid()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) {
    const std::string p = (dir / name).string();
    std::ofstream(p) << text;
    return p;
  }
  std::string out() const { return (dir / "out.json").string(); }
  fs::path dir;
};

TEST_F(EvalCli, WritesFramesAndJacobiansForEverySample) {
  const std::string in = write(
      "in.json",
      R"({"samples": [{"q": [0,0,0,0,0,0]}, {"q": [0.1,0.2,0.3,0.4,0.5,0.6], "v": [1,0,0,0,0,0]}]})");
  ASSERT_EQ(run_cli({"eval", test::shared_model_path("ur5_robot"), "--samples", in, "--out", out(),
                     "--frame", "tool0"}),
            0);
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(out()));
  EXPECT_EQ(j["model"]["nq"], 6);
  EXPECT_EQ(j["model"]["joints"][0]["name"], "shoulder_pan_joint");
  ASSERT_EQ(j["samples"].size(), 2u);
  EXPECT_EQ(j["samples"][1]["jacobians"]["tool0"].size(), 6u);
  EXPECT_EQ(j["samples"][1]["jacobians"]["tool0"][0].size(), 6u);
  EXPECT_EQ(j["samples"][0]["frames"]["tool0"]["R"].size(), 3u);
}

TEST_F(EvalCli, FloatingBaseUsesRootJointFreeFlyer) {
  const std::string in =
      write("in.json", R"({"samples": [{"q": [0,0,0.5,1,0,0,0, 0,0,0,0,0,0,0,0,0,0,0,0]}]})");
  ASSERT_EQ(run_cli({"eval", test::shared_model_path("solo12"), "--floating-base", "--samples", in,
                     "--out", out()}),
            0);
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(out()));
  EXPECT_EQ(j["model"]["joints"][0]["name"], "root_joint");
  EXPECT_EQ(j["model"]["joints"][0]["type"], "free_flyer");
  EXPECT_EQ(j["model"]["nq"], 19);
  EXPECT_EQ(j["model"]["nv"], 18);
}

struct BadEval {
  const char* name;
  const char* json;
};

TEST_F(EvalCli, BadInputFailsWithoutWritingAnOutputFile) {
  const BadEval cases[] = {
      {"bad_json", R"({"samples": [{"q": [0,0,0,)"},
      {"wrong_length", R"({"samples": [{"q": [0,0,0,0,0,0]}, {"q": [0,0,0]}]})"},
      {"wrong_v_length", R"({"samples": [{"q": [0,0,0,0,0,0], "v": [1]}]})"},
      {"not_a_number", R"({"samples": [{"q": [0,0,"x",0,0,0]}]})"},
      {"null_nan", R"({"samples": [{"q": [0,0,null,0,0,0]}]})"},
      {"no_samples", R"({"foo": 1})"},
  };
  for (const BadEval& c : cases) {
    const std::string in = write(std::string(c.name) + ".json", c.json);
    testing::internal::CaptureStderr();
    const int rc =
        run_cli({"eval", test::shared_model_path("ur5_robot"), "--samples", in, "--out", out()});
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_NE(rc, 0) << c.name;
    EXPECT_FALSE(fs::exists(out())) << c.name << ": partial output written";
    EXPECT_NE(err.find("error"), std::string::npos) << c.name << ": " << err;
    if (std::string(c.name) == "wrong_length") {
      EXPECT_NE(err.find("sample 1, field 'q'"), std::string::npos) << err;
    }
    if (std::string(c.name) == "bad_json") {
      EXPECT_NE(err.find("line"), std::string::npos) << err;
    }
  }
}

TEST_F(EvalCli, MissingModelFileAndUnknownFrameAreErrors) {
  const std::string in = write("in.json", R"({"samples": [{"q": [0,0,0,0,0,0]}]})");
  testing::internal::CaptureStderr();
  EXPECT_EQ(run_cli({"eval", "/no/such.urdf", "--samples", in, "--out", out()}), 1);
  EXPECT_EQ(run_cli({"eval", test::shared_model_path("ur5_robot"), "--samples", in, "--out", out(),
                     "--frame", "tool9"}),
            1);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("/no/such.urdf: cannot open"), std::string::npos) << err;
  EXPECT_NE(err.find("unknown frame 'tool9'"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out()));
}

TEST(InfoCli, JsonListsJointsWithIndicesAndMimics) {
  testing::internal::CaptureStdout();
  ASSERT_EQ(run_cli({"info", test::shared_model_path("panda"), "--json"}), 0);
  const nlohmann::json j = nlohmann::json::parse(testing::internal::GetCapturedStdout());
  EXPECT_EQ(j["nq"], 9);
  EXPECT_NEAR(j["total_mass"].get<double>(), 16.822132, 1e-9);  // Pinocchio refs: 16.822132
  bool mimic = false;
  for (const auto& jj : j["joints"]) mimic |= jj.contains("mimic");
  EXPECT_TRUE(mimic);
}

}  // namespace
}  // namespace rodyn

namespace rodyn {
namespace {

// A singular M (massless finger chain): every quantity but ddq is computed; ddq is null with
// the joint named, the exit code is 0 and the file complete. --strict refuses the model.
// --derivatives: the RNEA and ABA derivatives of every sample, against Pinocchio 3.7's values
// (../shared/refs-ext) on panda, rows and columns in the u layout.
TEST(EvalCliDerivatives, MatchPinocchio) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "rodyn_eval_derivatives";
  fs::create_directories(dir);
  const Model& m = test::shared_model("panda");
  const test::RefModel ref = test::load_reference("panda", m);
  nlohmann::json samples = nlohmann::json::array();
  for (int k = 0; k < 3; ++k) {
    const test::RefSample& s = ref.samples[k];
    auto arr = [](const Eigen::VectorXd& x) {
      return std::vector<double>(x.data(), x.data() + x.size());
    };
    samples.push_back({{"q", arr(s.q)}, {"v", arr(s.u)}, {"a", arr(s.du)}, {"tau", arr(s.tau_in)}});
  }
  const std::string in = (dir / "in.json").string(), out = (dir / "out.json").string();
  std::ofstream(in) << nlohmann::json({{"samples", samples}}).dump();
  const std::string urdf = std::string(RODYN_SHARED_MODELS_DIR) + "/panda.urdf";
  ASSERT_EQ(run_cli({"eval", urdf, "--samples", in, "--out", out, "--derivatives"}), 0);
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(out));
  std::ifstream ext_in(std::string(RODYN_SHARED_MODELS_DIR) + "/../refs-ext/panda.json");
  const nlohmann::json ext = nlohmann::json::parse(ext_in);
  double worst = 0.0;
  for (int k = 0; k < 3; ++k) {
    const Eigen::MatrixXd& A = ref.samples[k].A_u;
    const nlohmann::json& d = j["samples"][k]["derivatives"];
    const nlohmann::json& e = ext["samples"][k];
    for (const auto& [ours, theirs] : {std::pair{"dtau_dq", e["rnea_derivatives"]["dtau_dq"]},
                                       std::pair{"dtau_dv", e["rnea_derivatives"]["dtau_dv"]},
                                       std::pair{"ddq_dq", e["aba_derivatives"]["ddq_dq"]},
                                       std::pair{"ddq_dv", e["aba_derivatives"]["ddq_dv"]},
                                       std::pair{"ddq_dtau", e["aba_derivatives"]["ddq_dtau"]}}) {
      const Eigen::MatrixXd got = test::json_matrix(d[ours]);
      const Eigen::MatrixXd want = A.transpose() * test::json_matrix(theirs) * A;
      worst = std::max(worst, test::rel_err(got, want));
    }
  }
  EXPECT_LT(worst, 1e-9);
  fs::remove_all(dir);
}

TEST(EvalCliSingular, DdqIsNullWithTheReasonAndTheRestIsComputed) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "rodyn_eval_singular";
  fs::create_directories(dir);
  const std::string in = (dir / "in.json").string(), out = (dir / "out.json").string();
  std::ofstream(in) << R"({"samples": [{"q": [0.1, 0.2, 0.01], "v": [1, 0, 0], "a": [1, 2, 3]}]})";
  const std::string urdf = std::string(RODYN_TEST_DATA_DIR) + "/models/massless_gripper.urdf";
  ASSERT_EQ(run_cli({"eval", urdf, "--samples", in, "--out", out}), 0);
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(out));
  const nlohmann::json& s = j["samples"][0];
  EXPECT_TRUE(s["ddq"].is_null());
  EXPECT_NE(s["ddq_error"].get<std::string>().find("singular articulated inertia at joint 'grip'"),
            std::string::npos);
  EXPECT_EQ(s["tau"].size(), 3u);
  EXPECT_EQ(s["M"].size(), 3u);
  EXPECT_DOUBLE_EQ(s["M"][2][2].get<double>(), 0.0);
  EXPECT_NE(run_cli({"eval", urdf, "--strict", "--samples", in, "--out",
                     (dir / "s.json").string()}),
            0);
  EXPECT_FALSE(fs::exists(dir / "s.json"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rodyn
