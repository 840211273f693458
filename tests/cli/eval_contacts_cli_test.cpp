// `rodyn eval --contacts` contract (issue 13 §3): the support-consistent dynamics and the plastic
// impact of every sample against Pinocchio 3.7 (../shared/refs-ext), world-axes forces for point
// and surface contacts, and the errors (unknown frame, fixed base, singular operator) with a
// non-zero exit and no partial file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli/cli_runner.hpp"
#include "support/pinocchio_contact_refs.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

namespace fs = std::filesystem;
using test::rel_err;

Eigen::VectorXd vec(const nlohmann::json& a) { return test::json_vector(a); }

// [[3 or 6] per contact] → stacked
Eigen::VectorXd stacked(const nlohmann::json& rows) {
  std::vector<double> v;
  for (const auto& r : rows)
    for (const auto& x : r) v.push_back(x.get<double>());
  return Eigen::Map<Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

nlohmann::json to_json(const Eigen::VectorXd& x) {
  return nlohmann::json(std::vector<double>(x.data(), x.data() + x.size()));
}

class EvalContactsCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("rodyn_cli_contacts_" + std::to_string(::getpid()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string path(const std::string& name) const { return (dir / name).string(); }
  fs::path dir;
};

TEST_F(EvalContactsCli, MatchesPinocchioForPointAndSurfaceContacts) {
  for (const test::ContactRefCase& c : test::contact_reference_cases()) {
    const Model& m = test::shared_model(c.stem);
    const test::ContactRef ref = test::load_contact_reference(c.stem, m, c.surface);
    nlohmann::json samples = nlohmann::json::array();
    for (const auto& s : ref.samples)
      samples.push_back({{"q", to_json(s.q)}, {"v", to_json(s.u)}, {"tau", to_json(s.tau)}});
    std::ofstream(path("in.json")) << nlohmann::json{{"samples", samples}}.dump();
    std::string frames;
    for (const std::string& f : ref.frames) frames += (frames.empty() ? "" : ",") + f;
    const test::CliResult r =
        test::run_cli({"eval", test::shared_model_path(c.stem), "--floating-base", "--samples",
                       path("in.json"), "--out", path("out.json"), "--contacts", frames,
                       "--contact-dim", c.surface ? "6" : "3"});
    ASSERT_EQ(r.rc, 0) << r.err;
    const nlohmann::json out = nlohmann::json::parse(std::ifstream(path("out.json")));
    double e_du = 0, e_lambda = 0, e_res = 0, e_v = 0, e_p = 0;
    for (size_t i = 0; i < ref.samples.size(); ++i) {
      const auto& o = out["samples"][i];
      const auto& s = ref.samples[i];
      ASSERT_EQ(o["contact"]["lambda"].size(), ref.frames.size());
      ASSERT_EQ(o["contact"]["lambda"][0].size(), c.surface ? 6u : 3u);
      e_du = std::max(e_du, rel_err(vec(o["contact"]["ddq"]), s.du));
      e_lambda = std::max(e_lambda, rel_err(stacked(o["contact"]["lambda"]), s.lambda));
      e_res = std::max(e_res, vec(o["contact"]["residual"]).cwiseAbs().maxCoeff());
      e_v = std::max(e_v, rel_err(vec(o["impulse"]["v_plus"]), s.u_plus));
      e_p = std::max(e_p, rel_err(stacked(o["impulse"]["impulse"]), s.impulse));
    }
    const std::string key = c.stem + (c.surface ? "_6d" : "_3d");
    test::record("eval_contact_ddq_vs_pinocchio_" + key, e_du);
    test::record("eval_contact_lambda_vs_pinocchio_" + key, e_lambda);
    test::record("eval_impulse_v_plus_vs_pinocchio_" + key, e_v);
    EXPECT_LT(e_du, 1e-9) << key;
    EXPECT_LT(e_lambda, 1e-9) << key;
    EXPECT_LT(e_res, 1e-9) << key;
    EXPECT_LT(e_v, 1e-9) << key;
    EXPECT_LT(e_p, 1e-9) << key;
  }
}

TEST_F(EvalContactsCli, ErrorsExitNonZeroAndWriteNothing) {
  const Model& m = test::shared_model("talos_reduced");
  const test::ContactRef ref = test::load_contact_reference("talos_reduced", m, true);
  nlohmann::json samples = nlohmann::json::array();
  samples.push_back({{"q", to_json(ref.samples[0].q)}, {"v", to_json(ref.samples[0].u)}});
  std::ofstream(path("in.json")) << nlohmann::json{{"samples", samples}}.dump();
  const std::string urdf = test::shared_model_path("talos_reduced");
  const std::string out = path("out.json");
  struct Bad {
    std::vector<std::string> args;
    const char* says;
  };
  const Bad cases[] = {
      {{"--floating-base", "--contacts", "left_sole_link,no_such_sole"}, "no_such_sole"},
      {{"--contacts", "left_sole_link"}, "floating base"},
      // two 6-D contacts on one rigid body: 12 rows, 6 independent
      {{"--floating-base", "--contacts", "left_sole_link,leg_left_6_link", "--contact-dim", "6"},
       "singular"},
      {{"--floating-base", "--contacts", "left_sole_link", "--contact-dim", "4"}, "4"},
  };
  for (const Bad& b : cases) {
    std::vector<std::string> args = {"eval", urdf, "--samples", path("in.json"), "--out", out};
    args.insert(args.end(), b.args.begin(), b.args.end());
    const test::CliResult r = test::run_cli(args);
    EXPECT_NE(r.rc, 0) << b.says;
    EXPECT_NE(r.err.find(b.says), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << b.says;
  }
}

}  // namespace
}  // namespace rodyn
