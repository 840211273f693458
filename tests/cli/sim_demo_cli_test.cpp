// `rodyn sim` and `rodyn demo` contract: outputs, duration override, errors naming the field,
// partial logs of a stopped run, the demo's summary table.
#include <gtest/gtest.h>

#include <filesystem>
#include <cmath>
#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/cli_runner.hpp"

namespace rodyn {
namespace {

namespace fs = std::filesystem;

const std::string kExamples = std::string(RODYN_SOURCE_DIR) + "/examples/sim";
const std::string kModels = RODYN_SHARED_MODELS_DIR;

using test::CliResult;
using test::run_cli;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("rodyn_sim_demo_cli_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string write(const fs::path& dir, const std::string& file, const std::string& text) {
  const fs::path p = dir / file;
  std::ofstream(p) << text;
  return p.string();
}

nlohmann::json summary(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  return nlohmann::json::parse(in);
}

std::string pendulum(const std::string& controller, const std::string& model = "") {
  return "model: " + (model.empty() ? kModels + "/double_pendulum.urdf" : model) +
         "\ninitial: {q: [0.5, 0.0]}\n" + controller + "duration: 1.0\ndt: 0.001\n";
}

TEST(SimCli, RunsTheDoublePendulumExampleWithADurationOverride) {
  const fs::path out = temp_dir("swing");
  const CliResult r = run_cli({"sim", kExamples + "/double_pendulum_swing.yaml", "--out",
                               out.string(), "--duration", "0.5", "--no-plots"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const nlohmann::json j = summary(out);
  EXPECT_EQ(j["status"], "completed");
  EXPECT_EQ(j["steps"], 500);
  EXPECT_NEAR(j["t_end_s"].get<double>(), 0.5, 1e-12);
  EXPECT_TRUE(j["energy"]["passive"].get<bool>());
  EXPECT_LT(j["energy"]["relative_drift"].get<double>(), 1e-5);
  EXPECT_TRUE(fs::exists(out / "log.csv"));
  EXPECT_NE(r.out.find("energy drift (passive)"), std::string::npos) << r.out;
}

TEST(SimCli, SettledTrackingIsInTheSummary) {
  const fs::path out = temp_dir("osc");
  const CliResult r = run_cli({"sim", kExamples + "/panda_osc_circle.yaml", "--out", out.string(),
                               "--duration", "2.0", "--no-plots", "--quiet"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const nlohmann::json j = summary(out);
  ASSERT_TRUE(j.contains("tracking_settled"));
  EXPECT_EQ(j["summary_version"], 2);
  EXPECT_EQ(j["tracking_settled"][0]["name"], "position_error_norm");
  EXPECT_EQ(j["tracking_settled"][0]["unit"], "m");
  EXPECT_LT(j["tracking_settled"][0]["rms"].get<double>(), 1e-3);
  // the settled statistics are within those of the whole run (the transient included)
  EXPECT_LE(j["tracking_settled"][0]["max_abs"].get<double>(),
            j["tracking"][0]["max_abs"].get<double>());
  EXPECT_TRUE(j["flags"].is_array());
}

TEST(SimCli, BadModelPathIsNamed) {
  const fs::path d = temp_dir("bad_model");
  const std::string f = write(d, "s.yaml", pendulum("", "no/such/robot.urdf"));
  const CliResult r = run_cli({"sim", f, "--out", (d / "out").string(), "--quiet"});
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("model"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no/such/robot.urdf"), std::string::npos) << r.err;
}

TEST(SimCli, UnknownControllerIsNamedWithTheKnownOnes) {
  const fs::path d = temp_dir("bad_ctrl");
  const std::string f = write(d, "s.yaml", pendulum("controller: {type: pdd}\n"));
  const CliResult r = run_cli({"sim", f, "--out", (d / "out").string(), "--quiet"});
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("controller.type"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("unknown controller type 'pdd'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("pd_gravity"), std::string::npos) << r.err;
}

TEST(SimCli, GainOfTheWrongSizeIsNamed) {
  const fs::path d = temp_dir("bad_gain");
  const std::string f =
      write(d, "s.yaml", pendulum("controller: {type: pd_gravity, kp: [1, 2, 3]}\n"));
  const CliResult r = run_cli({"sim", f, "--out", (d / "out").string(), "--quiet"});
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("s.yaml"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("controller.kp: expected 2 values (nv), got 3"), std::string::npos) << r.err;
}

// The whole-body QP scenario: ANYmal steps on three legs; the summary has the controller's
// tracking figures; a foot that is not a frame of the model is named.
TEST(SimCli, WholeBodyScenarioTracksItsSwingAndNamesABadFoot) {
  const fs::path out = temp_dir("anymal_wbc");
  const CliResult r = run_cli({"sim", kExamples + "/anymal_wbc.yaml", "--out", out.string(),
                               "--no-plots", "--quiet", "--duration", "2.0"});
  ASSERT_EQ(r.rc, 0) << r.out << r.err;
  const nlohmann::json j = summary(out);
  EXPECT_EQ(j["status"], "completed");
  std::ifstream log(out / "log.csv");
  std::string header;
  std::getline(log, header);
  for (const char* c : {"ctrl:qp_time", "ctrl:swing_error", "ctrl:cone_usage", "ctrl:qp_status"})
    EXPECT_NE(header.find(c), std::string::npos) << c;
  const fs::path d = temp_dir("bad_foot");
  std::ifstream in(kExamples + "/anymal_wbc.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("feet: [LF_FOOT"), 14, "feet: [LF_TOE");
  text.replace(text.find("../../../shared"), 15, std::string(RODYN_SOURCE_DIR) + "/../shared");
  const std::string f = write(d, "s.yaml", text);
  const CliResult bad = run_cli({"sim", f, "--out", (d / "out").string(), "--quiet"});
  EXPECT_EQ(bad.rc, 1);
  EXPECT_NE(bad.err.find("LF_TOE"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("controller.feet"), std::string::npos) << bad.err;
}

// The trot scenario: ANYmal trots (3 s of it), the log has the velocity tracking error; a gait
// phase list that does not match the feet is named.
TEST(SimCli, TrotScenarioTracksItsVelocityAndNamesABadPhaseList) {
  const fs::path out = temp_dir("anymal_trot");
  const CliResult r = run_cli({"sim", kExamples + "/anymal_trot.yaml", "--out", out.string(),
                               "--no-plots", "--quiet", "--duration", "3.0"});
  ASSERT_EQ(r.rc, 0) << r.out << r.err;
  EXPECT_EQ(summary(out)["status"], "completed");
  std::ifstream log(out / "log.csv");
  std::string header, row, last;
  std::getline(log, header);
  while (std::getline(log, row)) last = row;
  EXPECT_NE(header.find("ctrl:velocity_error"), std::string::npos);
  // the base has moved forward by about the commanded displacement (0.4 m/s, 1 s ramp from
  // 0.5 s: D(3) = 0.4 (0.5 + 1.5) = 0.8 m)
  const double x = std::stod(last.substr(last.find(',') + 1));
  EXPECT_NEAR(x, 0.8, 0.05) << last.substr(0, 60);
  const fs::path d = temp_dir("bad_phase");
  std::ifstream in(kExamples + "/anymal_trot.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("phase: [0, 0.5, 0.5, 0]"), 23, "phase: [0, 0.5]");
  text.replace(text.find("../../../shared"), 15, std::string(RODYN_SOURCE_DIR) + "/../shared");
  const std::string f = write(d, "s.yaml", text);
  const CliResult bad = run_cli({"sim", f, "--out", (d / "out").string(), "--quiet"});
  EXPECT_EQ(bad.rc, 1);
  EXPECT_NE(bad.err.find("controller.gait.phase"), std::string::npos) << bad.err;
}

TEST(SimCli, AStoppedRunKeepsItsPartialLog) {
  const fs::path d = temp_dir("diverge");
  // far too stiff for explicit Euler at this step: the energy check stops it
  const std::string f = write(d, "s.yaml",
                              pendulum("controller: {type: pd, kp: 1.0e5, kd: 0}\n"
                                       "reference: {q: [0, 0]}\nintegrator: explicit_euler\n"));
  const fs::path out = d / "out";
  const CliResult r = run_cli({"sim", f, "--out", out.string(), "--quiet"});
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("simulation stopped"), std::string::npos) << r.err;
  const nlohmann::json j = summary(out);
  EXPECT_NE(j["status"], "completed");
  EXPECT_TRUE(j.contains("hint"));
  std::ifstream log(out / "log.csv");
  int lines = 0;
  for (std::string s; std::getline(log, s);) ++lines;
  EXPECT_GE(lines, 2);  // header + the rows up to the offending state
}

TEST(DemoCli, QuickDemoRunsEveryScenarioAndPrintsTheTable) {
  const fs::path out = temp_dir("demo");
  const CliResult r = run_cli({"demo", "--quick", "--out", out.string(), "--scenarios", kExamples});
  EXPECT_EQ(r.rc, 0) << r.out << r.err;
  for (const char* s :
       {"double_pendulum_swing", "panda_osc_circle", "panda_hybrid_table", "ur5_qp_torque_limits",
        "panda_pd_gravity", "panda_computed_torque", "quadrotor_figure8", "hexa_motor_failure",
        "aerosonde_autopilot", "box_incline", "anymal_drop", "solo12_stand_pd", "box_off_a_step",
        "anymal_wbc", "talos_wbc_squat", "anymal_trot", "solo12_trot"}) {
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
    EXPECT_TRUE(fs::exists(out / s / "summary.json")) << s;
  }
  for (const char* h : {"scenario", "controller", "status", "steps", "RMS err", "max err",
                        "max|tau|", "sat [s]", "energy", "RTF"})
    EXPECT_NE(r.out.find(h), std::string::npos) << h;
}

// The rigid-contact scenario: the cube slides down its incline at g (sin θ − μ cos θ), the log
// has the contact columns and the summary the contact audit.
TEST(SimCli, RigidContactScenarioSlidesAtTheCoulombAcceleration) {
  const fs::path out = temp_dir("box_incline");
  const CliResult r =
      run_cli({"sim", kExamples + "/box_incline.yaml", "--out", out.string(), "--no-plots"});
  ASSERT_EQ(r.rc, 0) << r.out << r.err;
  const nlohmann::json j = summary(out);
  EXPECT_EQ(j["status"], "completed");
  EXPECT_LT(j["figures"]["contact_max_residual"].get<double>(), 1e-11);
  EXPECT_EQ(j["figures"]["contact_unconverged_steps"].get<double>(), 0.0);
  std::ifstream log(out / "log.csv");
  std::string header, line, last;
  std::getline(log, header);
  for (const char* c : {"F:cube_corner0@incline.z", "gap:cube_corner0@incline",
                        "cone:cube_corner0@incline", "contact:signorini", "contact:complementarity",
                        "contact:residual", "contact:energy_removed"})
    EXPECT_NE(header.find(c), std::string::npos) << c;
  while (std::getline(log, line)) last = line;
  // t, then q (7), then u: the speed along the incline after 1 s
  std::vector<double> row;
  std::stringstream ss(last);
  for (std::string x; std::getline(ss, x, ',');) row.push_back(std::stod(x));
  const double theta = 25.0 * M_PI / 180, a = 9.81 * (std::sin(theta) - 0.3 * std::cos(theta));
  const double v = std::hypot(row[8], row[10]);
  EXPECT_NEAR(row[0], 1.0, 1e-12);
  EXPECT_NEAR(v, a * row[0], 1e-5 * a);  // the yaml's normal and pose have 6 digits
}

TEST(SimCli, RunsAFlightScenarioWithLogSummaryAndTracking) {
  const fs::path out = temp_dir("flight");
  const CliResult r = run_cli({"sim", kExamples + "/quadrotor_hover.yaml", "--out", out.string(),
                               "--no-plots", "--duration", "5"});
  ASSERT_EQ(r.rc, 0) << r.out << r.err;
  const nlohmann::json j = summary(out);
  EXPECT_EQ(j["status"], "completed");
  EXPECT_EQ(j["vehicle"]["type"], "multirotor");
  EXPECT_EQ(j["steps"], 5000);
  ASSERT_EQ(j["tracking_settled"][0]["name"], "position_error");
  EXPECT_EQ(j["tracking_settled"][0]["unit"], "m");
  EXPECT_EQ(j["summary_version"], 2);
  EXPECT_LT(j["tracking_settled"][0]["max_abs"].get<double>(), 1e-3);  // hover after the climb
  std::ifstream log(out / "log.csv");
  std::string header;
  std::getline(log, header);
  EXPECT_EQ(header.rfind("t,r:x,r:y,r:z,", 0), 0u) << header;
  int lines = 0;
  for (std::string l; std::getline(log, l);) ++lines;
  EXPECT_EQ(lines, 5001);
}

TEST(SimCli, FlightScenarioErrorsNameTheField) {
  const fs::path dir = temp_dir("flight_bad");
  struct Case {
    std::string yaml, expect;
  };
  const std::vector<Case> cases{
      {"vehicle: {type: multirotor, preset: nosuch}\nreference: {type: hover, position: [0, 0, 1]}\nduration: 1\n",
       "vehicle.preset"},
      {"vehicle: {type: blimp}\nduration: 1\n", "vehicle.type"},
      {"vehicle: {type: multirotor, preset: firefly}\nreference: {type: hover, position: [0, 0, 1]}\n"
       "faults: [{t: 1, rotor: 6}]\nduration: 1\n",
       "faults[0].rotor"},
      {"vehicle: {type: multirotor, preset: hummingbird}\nreference: {type: circle}\nduration: 1\n",
       "reference.type"},
      {"vehicle: {type: multirotor, preset: hummingbird}\nreference: {type: hover, position: [0, 1]}\n"
       "duration: 1\n",
       "reference.position"},
      {"vehicle: {type: multirotor, preset: hummingbird}\nreference: {type: hover, position: [0, 0, 1]}\n"
       "controller: {type: position, k_p: [1, 2, 3], kp: 3}\nduration: 1\n",
       "kp"}};
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string f = write(dir, "bad" + std::to_string(i) + ".yaml", cases[i].yaml);
    const CliResult r = run_cli({"sim", f, "--out", (dir / "out").string(), "--no-plots"});
    EXPECT_EQ(r.rc, 1) << cases[i].yaml;
    EXPECT_NE(r.err.find(cases[i].expect), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("bad" + std::to_string(i) + ".yaml"), std::string::npos) << r.err;
  }
}

TEST(DemoCli, MissingScenarioFolderIsAnError) {
  const CliResult r =
      run_cli({"demo", "--scenarios", "/no/such/dir", "--out", temp_dir("demo_bad").string()});
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("--scenarios"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace rodyn
