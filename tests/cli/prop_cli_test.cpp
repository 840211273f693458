// `rodyn prop` contract: BEMT table and JSON, momentum theory alongside, errors naming input.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/cli_runner.hpp"
#include "rodyn/aerial/rotor/bemt.hpp"
#include "rodyn/io/propeller_description.hpp"
#include "rodyn/core/error.hpp"

namespace rodyn {
namespace {

const std::string kProp = std::string(RODYN_SOURCE_DIR) + "/data/propellers/ten_inch.yaml";

using test::CliResult;
using test::run_cli;

TEST(PropCli, JsonEqualsTheLibrarySolveAndScalesAsOmegaSquared) {
  const CliResult r = run_cli({"prop", kProp, "--rpm", "4000,8000", "--airspeed", "0,6", "--json"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["results"].size(), 4u);
  const PropellerDescription d = load_propeller(kProp);
  const double w = 4000 * 2 * 3.14159265358979323846 / 60;
  const BemtResult b = bemt_solve(d.geometry, d.airfoil, w, 6.0, d.options, d.air_density);
  const nlohmann::json& e = j["results"][1];  // rpm 4000, V 6
  EXPECT_DOUBLE_EQ(e["T_N"].get<double>(), b.T);
  EXPECT_DOUBLE_EQ(e["Q_Nm"].get<double>(), b.Q);
  // hover: same coefficients at both speeds (Reynolds-independent airfoil), T ∝ ω²
  const double T4 = j["results"][0]["T_N"], T8 = j["results"][2]["T_N"];
  EXPECT_NEAR(T8 / T4, 4.0, 1e-9);
  EXPECT_NEAR(j["results"][0]["C_T"].get<double>(), j["results"][2]["C_T"].get<double>(), 1e-12);
  // BEMT power exceeds the momentum-theory ideal for the same thrust (profile drag, tip loss)
  for (const auto& x : j["results"])
    EXPECT_GT(x["P_W"].get<double>(), x["P_momentum_W"].get<double>());
}

TEST(PropCli, TablePrintsEveryOperatingPoint) {
  const CliResult r = run_cli({"prop", kProp, "--rpm", "5000", "--airspeed", "0,5,10"});
  ASSERT_EQ(r.rc, 0) << r.err;
  for (const char* h : {"rpm", "C_T", "C_Q", "FM", "P_mom[W]", "ten_inch"})
    EXPECT_NE(r.out.find(h), std::string::npos) << h;
}

TEST(PropCli, BadInputIsNamed) {
  CliResult r = run_cli({"prop", kProp, "--rpm", "-100"});
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("--rpm"), std::string::npos) << r.err;
  r = run_cli({"prop", "/no/such/prop.yaml", "--rpm", "1000"});
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("/no/such/prop.yaml"), std::string::npos) << r.err;
  r = run_cli({"prop", kProp, "--rpm", "1000", "--airspeed", "-3"});
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("--airspeed"), std::string::npos) << r.err;
}

TEST(PropellerDescription, FieldErrorsNameTheField) {
  const auto fails_with = [](const std::string& yaml, const std::string& field) {
    try {
      parse_propeller(parse_yaml(yaml, "p.yaml"), "p.yaml");
    } catch (const ParseError& e) {
      return std::string(e.what()).find(field) != std::string::npos;
    }
    return false;
  };
  const std::string ok_blade = "blade: {chord: [0.02, 0.01], twist_deg: [20, 8]}\n";
  EXPECT_TRUE(fails_with("radius: -1\nblades: 2\n" + ok_blade, "radius"));
  EXPECT_TRUE(fails_with("radius: 0.1\nblades: 0\n" + ok_blade, "blades"));
  EXPECT_TRUE(fails_with(
      "radius: 0.1\nblades: 2\nblade: {chord: [0.02, -0.01], twist_deg: [20, 8]}\n", "blade"));
  EXPECT_TRUE(fails_with("radius: 0.1\nblades: 2\n" + ok_blade + "airfoil: {stall: weird}\n",
                         "airfoil.stall"));
  EXPECT_TRUE(fails_with("radius: 0.1\nblades: 2\n" + ok_blade + "colour: red\n", "colour"));
}

}  // namespace
}  // namespace rodyn
