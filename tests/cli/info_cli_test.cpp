// `rodyn info` on real robot descriptions: every parseable file of ../shared/models/wild/
// prints its JSON with the warnings the library reports; --strict refuses; meshes resolve.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "rodyn/model/urdf.hpp"

namespace rodyn {
namespace {

namespace fs = std::filesystem;
using test::run_cli;

const std::string kWild = std::string(RODYN_SHARED_MODELS_DIR) + "/wild";
const std::string kPackages = std::string(RODYN_SHARED_MODELS_DIR) + "/../packages";

TEST(InfoCli, JsonForEveryWildFileWithItsWarnings) {
  ASSERT_TRUE(fs::is_directory(kWild)) << "the corpus is missing: " << kWild;
  int files = 0;
  for (const auto& e : fs::directory_iterator(kWild)) {
    if (e.path().extension() != ".urdf") continue;
    const std::string name = e.path().filename().string();
    const test::CliResult r = run_cli({"info", e.path().string(), "--json", "--floating-base"});
    if (name == "falcon--falcon.urdf" || name == "ur--ur3.urdf") {
      EXPECT_NE(r.rc, 0) << name;
      EXPECT_TRUE(r.out.empty()) << name;
      EXPECT_NE(r.err.find(name), std::string::npos) << r.err;
      continue;
    }
    ASSERT_EQ(r.rc, 0) << name << ": " << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    UrdfOptions o;
    o.root = RootJoint::FreeFlyer;
    const Model m = load_urdf(e.path().string(), o);
    EXPECT_EQ(j.at("nv").get<int>(), m.nv) << name;
    ASSERT_EQ(j.at("warnings").size(), m.warnings.size()) << name;
    for (size_t k = 0; k < m.warnings.size(); ++k) {
      EXPECT_EQ(j["warnings"][k]["kind"], to_string(m.warnings[k].kind));
      EXPECT_EQ(j["warnings"][k]["link"], m.warnings[k].link);
    }
    EXPECT_EQ(j.at("shapes").size(), m.shapes.size()) << name;
    ++files;
  }
  EXPECT_EQ(files, 44);
}

TEST(InfoCli, StrictRefusesAndTextListsWarnings) {
  ASSERT_TRUE(fs::is_directory(kWild)) << "the corpus is missing: " << kWild;
  const std::string tiago = kWild + "/tiago--tiago_no_hand.urdf";
  const test::CliResult text = run_cli({"info", tiago});
  ASSERT_EQ(text.rc, 0) << text.err;
  EXPECT_NE(text.out.find("warning: link '"), std::string::npos);
  EXPECT_NE(text.out.find("triangle inequality"), std::string::npos);
  const test::CliResult strict = run_cli({"info", tiago, "--strict"});
  EXPECT_NE(strict.rc, 0);
  EXPECT_TRUE(strict.out.empty());
  EXPECT_NE(strict.err.find("strict"), std::string::npos) << strict.err;
}

TEST(InfoCli, PackagePathResolvesMeshes) {
  const std::string solo = std::string(RODYN_SHARED_MODELS_DIR) + "/solo12.urdf";
  const test::CliResult bare = run_cli({"info", solo, "--json"});
  const test::CliResult found = run_cli({"info", solo, "--json", "--package-path", kPackages});
  ASSERT_EQ(found.rc, 0) << found.err;
  int meshes = 0, resolved_bare = 0, resolved = 0;
  const nlohmann::json j_bare = nlohmann::json::parse(bare.out),
                       j = nlohmann::json::parse(found.out);
  for (const auto& s : j_bare["shapes"])
    if (s["type"] == "mesh" && !s["path"].is_null()) ++resolved_bare;
  for (const auto& s : j["shapes"])
    if (s["type"] == "mesh") {
      ++meshes;
      if (!s["path"].is_null()) {
        ++resolved;
        EXPECT_TRUE(fs::exists(s["path"].get<std::string>()));
      }
    }
  EXPECT_GT(meshes, 0);
  EXPECT_EQ(resolved_bare, 0);
  EXPECT_EQ(resolved, meshes);
}

}  // namespace
}  // namespace rodyn
