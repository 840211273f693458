// `rodyn trim` and fixed-wing `rodyn sim` contract: trim values equal the library's, modes are
// printed, errors name the input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/cli_runner.hpp"
#include "rodyn/aerial/fixed_wing/trim.hpp"

namespace rodyn {
namespace {

namespace fs = std::filesystem;

const std::string kSource = RODYN_SOURCE_DIR;

using test::CliResult;
using test::run_cli;

TEST(TrimCli, JsonTrimEqualsTheLibraryAndTheDataFileEqualsThePreset) {
  const CliResult a =
      run_cli({"trim", kSource + "/data/vehicles/aerosonde.yaml", "--airspeed", "25", "--json"});
  const CliResult b = run_cli({"trim", "aerosonde", "--airspeed", "25", "--json"});
  ASSERT_EQ(a.rc, 0) << a.err;
  ASSERT_EQ(b.rc, 0) << b.err;
  const nlohmann::json ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  const FixedWingTrim t = fixed_wing_trim(fixed_wing_preset("aerosonde"), 25.0);
  EXPECT_DOUBLE_EQ(ja["alpha_deg"].get<double>(), t.alpha * 180.0 / 3.14159265358979323846);
  EXPECT_DOUBLE_EQ(ja["delta_t"].get<double>(), t.controls.delta_t);
  EXPECT_DOUBLE_EQ(ja["delta_e_deg"].get<double>(), jb["delta_e_deg"].get<double>());
  EXPECT_LT(ja["residual"].get<double>(), 1e-10);
  for (const char* m : {"short_period", "phugoid", "roll", "spiral", "dutch_roll"})
    EXPECT_TRUE(ja["modes"][m]["found"].get<bool>()) << m;
  EXPECT_GT(ja["modes"]["short_period"]["im"].get<double>(), 0.0);
}

TEST(TrimCli, TurnAndClimbArePrintedWithTheModes) {
  const CliResult r =
      run_cli({"trim", "aerosonde", "--airspeed", "25", "--gamma", "3", "--radius", "250"});
  ASSERT_EQ(r.rc, 0) << r.err;
  for (const char* s :
       {"alpha", "delta_t", "short period", "phugoid", "dutch roll", "spiral", "residual"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
}

TEST(TrimCli, BadInputIsNamed) {
  CliResult r = run_cli({"trim", "nosuchplane"});
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("aerosonde"), std::string::npos) << r.err;  // lists the known presets
  r = run_cli({"trim", "aerosonde", "--airspeed", "8"});           // below stall
  EXPECT_EQ(r.rc, 1);
  EXPECT_FALSE(r.err.empty());
  r = run_cli({"trim", "aerosonde", "--airspeed", "-3"});
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("airspeed"), std::string::npos) << r.err;
}

TEST(SimCli, FixedWingScenarioRunsAndErrorsNameTheField) {
  const fs::path out = fs::temp_directory_path() / "rodyn_trim_cli_fw";
  fs::remove_all(out);
  const CliResult r = run_cli({"sim", kSource + "/examples/sim/aerosonde_trim.yaml", "--out",
                               out.string(), "--no-plots"});
  ASSERT_EQ(r.rc, 0) << r.out << r.err;
  std::ifstream in(out / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["vehicle"]["type"], "fixed_wing");
  EXPECT_LT(j["figures"]["max_trim_derivative_deviation"].get<double>(), 1e-6);
  EXPECT_GT(j["trim"]["delta_t"].get<double>(), 0.0);
  const fs::path bad = out / "bad.yaml";
  std::ofstream(bad)
      << "vehicle: {type: fixed_wing, preset: aerosonde}\ncontroller: {type: pid}\nduration: 1\n";
  const CliResult b = run_cli({"sim", bad.string(), "--out", (out / "b").string(), "--no-plots"});
  EXPECT_EQ(b.rc, 1);
  EXPECT_NE(b.err.find("controller.type"), std::string::npos) << b.err;
  std::ofstream(bad)
      << "vehicle: {type: fixed_wing, preset: aerosonde}\ntrim: {airspeed: 7}\nduration: 1\n";
  const CliResult c = run_cli({"sim", bad.string(), "--out", (out / "c").string(), "--no-plots"});
  EXPECT_EQ(c.rc, 1);
  EXPECT_NE(c.err.find("trim"), std::string::npos) << c.err;
}

}  // namespace
}  // namespace rodyn
