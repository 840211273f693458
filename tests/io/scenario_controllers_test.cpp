// Every controller type registered for scenarios (src/sim/standard_controllers.cpp): built
// from a minimal YAML, run in closed loop by the Simulator, with its expected property.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "rodyn/core/error.hpp"
#include "rodyn/io/controller_registry.hpp"
#include "rodyn/sim/logger.hpp"
#include "rodyn/io/scenario.hpp"
#include "rodyn/sim/simulator.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

const std::string kModelsDir = RODYN_SHARED_MODELS_DIR;
const std::string kExamplesDir = std::string(RODYN_SOURCE_DIR) + "/examples/sim";
const char* kPandaQ0 = "[0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02, 0.02]";

struct Outcome {
  SimulationResult result;
  std::vector<std::pair<std::string, double>> diag;  // controller diagnostics after the run
  MemoryLogger log;
  double value(const std::string& name) const {
    for (const auto& d : diag)
      if (d.first == name) return d.second;
    ADD_FAILURE() << "no diagnostic " << name;
    return std::nan("");
  }
  // the run loop's statistics of a TrackingError diagnostic
  const TrackingStatistic& tracking(const std::string& name) const {
    for (const TrackingStatistic& t : result.tracking)
      if (t.name == name) return t;
    ADD_FAILURE() << "no tracking statistic " << name;
    static const TrackingStatistic none;
    return none;
  }
  double flag_time(const std::string& name) const {
    for (const FlagStatistic& f : result.flags)
      if (f.name == name) return f.active_time;
    ADD_FAILURE() << "no flag " << name;
    return std::nan("");
  }
  // column `name` of the log at row k (−1: last)
  double at(const std::string& name, long k) const {
    const int c = log.column(name);
    EXPECT_GE(c, 0) << name;
    const std::size_t r = k < 0 ? log.rows.size() - 1 : static_cast<std::size_t>(k);
    return c < 0 ? std::nan("") : log.rows[r][static_cast<std::size_t>(c)];
  }
};

Outcome run(const Scenario& sc) {
  Outcome r;
  std::unique_ptr<Controller> c = make_scenario_controller(sc);
  Simulator sim(sc.model, *c, sc.environment, sc.options);
  sim.reset(sc.q0, sc.u0);
  r.result = sim.run(r.log);
  r.diag = diagnostic_snapshot(*c);
  EXPECT_EQ(r.result.status, RunStatus::Completed) << r.result.message;
  return r;
}

Outcome run_text(const std::string& text) {
  return run(parse_scenario(text, "test.yaml", kModelsDir));
}

std::string panda(const std::string& body, double duration = 0.5) {
  return std::string("model: panda.urdf\ninitial: {q: &q0 ") + kPandaQ0 +
         "}\nduration: " + std::to_string(duration) + "\ndt: 0.001\nintegrator: rk4\n" + body;
}

std::string error_of(const std::string& text) {
  try {
    const Scenario sc = parse_scenario(text, "test.yaml", kModelsDir);
    (void)make_scenario_controller(sc);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioControllers, AllControlModuleTypesAreRegistered) {
  for (const char* n :
       {"none", "gravity_compensation", "pd", "pid", "pd_gravity", "computed_torque", "osc",
        "hybrid_force", "qp_inverse_dynamics", "hierarchical_inverse_dynamics"})
    EXPECT_TRUE(has_controller_type(n)) << n;
}

TEST(ScenarioControllers, PdSettlesWithGravityOffsetAndPidRemovesIt) {
  const std::string ref = "reference: {q: [0.1, -0.7, 0.1, -2.2, 0.1, 1.6, 0.7, 0.03, 0.03]}\n";
  const std::string gains =
      "kp: [400, 400, 400, 400, 40, 40, 40, 20, 20], kd: [40, 40, 40, 40, 4, 4, 4, 1, 1]";
  const Outcome pd = run_text(panda("controller: {type: pd, " + gains + "}\n" + ref, 4.0));
  const Outcome pid =
      run_text(panda("controller: {type: pid, ki: 400, " + gains + "}\n" + ref, 4.0));
  const double e0 = pd.at("ctrl:joint_error_norm", 0);
  const double e_pd = pd.value("joint_error_norm"), e_pid = pid.value("joint_error_norm");
  RecordProperty("pd_final_error", std::to_string(e_pd));
  RecordProperty("pid_final_error", std::to_string(e_pid));
  EXPECT_LT(e_pd, e0);  // decreased, but PD settles where K_p e = g(q)
  EXPECT_GT(e_pd, 1e-3);
  EXPECT_LT(e_pid, 0.1 * e_pd);  // the integral removes the gravity offset
}

TEST(ScenarioControllers, PdGravityErrorDecreasesToTheSetPoint) {
  const Outcome r = run_text(
      panda("controller: {type: pd_gravity, kp: [400, 400, 400, 400, 40, 40, 40, 20, 20],\n"
            "             kd: [40, 40, 40, 40, 4, 4, 4, 1, 1]}\n"
            "reference: {q: [0.1, -0.7, 0.1, -2.2, 0.1, 1.6, 0.7, 0.03, 0.03]}\n",
            3.0));
  const double e0 = r.at("ctrl:joint_error_norm", 0), e1 = r.at("ctrl:joint_error_norm", -1);
  RecordProperty("error_ratio", std::to_string(e1 / e0));
  EXPECT_LT(e1, 1e-3 * e0);
  // V decreases monotonically (up to integration noise)
  const int c = r.log.column("ctrl:lyapunov_V");
  ASSERT_GE(c, 0);
  double rise = 0.0;
  for (std::size_t k = 1; k < r.log.rows.size(); ++k)
    rise = std::max(rise, r.log.rows[k][c] - r.log.rows[k - 1][c]);
  EXPECT_LT(rise, 1e-6 * r.log.rows[0][c]);
}

TEST(ScenarioControllers, ComputedTorqueTracksAQuinticExactlyWithoutUnmodelledDamping) {
  const Outcome r =
      run_text(panda("controller: {type: computed_torque, omega: 20}\n"
                     "reference: {trajectory: {type: quintic, start: *q0, duration: 1.0,\n"
                     "            goal: [0.5, -0.5, 0.3, -2.0, 0.3, 1.8, 0.5, 0.03, 0.03]}}\n"
                     "options: {joint_damping: false}\n",
                     1.2));
  const double e = r.result.tracking.empty() ? 1.0 : r.result.tracking[0].max_abs;
  RecordProperty("max_joint_error", std::to_string(e));
  // the simulator holds tau over each step (zero-order hold): O(h) tracking error
  EXPECT_LT(e, 5e-4);
}

TEST(ScenarioControllers, JointViaPointsReferenceIsFollowed) {
  const Outcome r = run_text(panda(
      "controller: {type: computed_torque, omega: 20}\n"
      "reference: {trajectory: {type: via_points, times: [0, 0.3, 0.6], continuity: acceleration,\n"
      "            points: [*q0, [0.2, -0.6, 0.1, -2.2, 0.1, 1.6, 0.7, 0.03, 0.03],\n"
      "                     [0.4, -0.5, 0.2, -2.0, 0.2, 1.7, 0.6, 0.03, 0.03]]}}\n"
      "options: {joint_damping: false}\n",
      0.6));  // to the trajectory's end: sampling past it with `acceleration` continuity
              // currently extrapolates the last segment (see the report of this file's author)
  // the clamped spline starts with an acceleration jump: a short transient, then converges
  EXPECT_LT(r.result.tracking.at(0).max_abs, 0.05);
  EXPECT_LT(r.value("joint_error_norm"), 1e-3);
}

TEST(ScenarioControllers, OscCircleExampleTracksBelowOneMillimetreAfterTheTransient) {
  const Outcome r = run(load_scenario(kExamplesDir + "/panda_osc_circle.yaml"));
  const double rms = r.tracking("position_error_norm").settled_rms,
               mx = r.tracking("position_error_norm").settled_max_abs;
  RecordProperty("settled_rms_m", std::to_string(rms));
  RecordProperty("settled_max_m", std::to_string(mx));
  EXPECT_LT(rms, 1e-3);
  EXPECT_LT(mx, 2e-3);
}

TEST(ScenarioControllers, HybridTableExampleHoldsTheNormalForceWithinFivePercent) {
  const Scenario sc = load_scenario(kExamplesDir + "/panda_hybrid_table.yaml");
  Outcome r = run(sc);
  // the simulator's normal force on the table after the transient (t >= 1 s)
  const int fz = r.log.column("F:tcp@table.z");
  ASSERT_GE(fz, 0);
  double worst = 0.0;
  for (const auto& row : r.log.rows)
    if (row[0] >= 1.0) worst = std::max(worst, std::abs(row[static_cast<std::size_t>(fz)] - 10.0));
  RecordProperty("max_normal_force_error_N", std::to_string(worst));
  EXPECT_LT(worst, 0.5);
  EXPECT_LT(r.tracking("force_error_norm").settled_max_abs, 0.5);
  EXPECT_GT(r.result.max_abs_tau, 0.0);
}

TEST(ScenarioControllers, QpExampleRespectsBindingTorqueLimits) {
  const Scenario sc = load_scenario(kExamplesDir + "/ur5_qp_torque_limits.yaml");
  const Outcome r = run(sc);
  const double tau_max = 0.4 * sc.model->effort_limit.maxCoeff();
  EXPECT_LE(r.result.max_abs_tau, tau_max * (1 + 1e-9));
  const double t_lim = r.flag_time("active_torque_limits");
  RecordProperty("limit_active_time_s", std::to_string(t_lim));
  EXPECT_GT(t_lim, 0.01);
  EXPECT_LT(r.tracking("position_error_norm").settled_max_abs, 1e-3);
}

TEST(ScenarioControllers, HierarchicalInverseDynamicsReachesTheLineTarget) {
  const Outcome r = run_text(
      "model: ur5_robot.urdf\ninitial: {q: &q0 [0.0, -1.2, 1.5, -1.9, -1.57, 0.0]}\n"
      "duration: 1.0\ndt: 0.001\n"
      "controller: {type: hierarchical_inverse_dynamics, frame: tool0, omega: 20, settle_time: 0.7,\n"
      "             posture: {q0: *q0}, tau_max_scale: 0.5}\n"
      "reference: {start_q: *q0, path: {type: line, target: {offset: [0.1, 0, 0.05]}, duration: 0.5}}\n");
  EXPECT_LT(r.tracking("position_error_norm").settled_max_abs, 1e-3);
  EXPECT_EQ(r.value("fallback"), 0.0);
}

TEST(ScenarioControllers, TaskSetPointPoseHolds) {
  const Outcome r =
      run_text(panda("controller: {type: osc, frame: panda_hand_tcp, settle_time: 1.0}\n"
                     "reference: {start_q: *q0, pose: {offset: [0.02, 0, -0.02]}}\n",
                     1.5));
  EXPECT_LT(r.tracking("position_error_norm").settled_max_abs, 1e-3);
}

TEST(ScenarioControllers, ErrorsNameTheFieldAndListKnownTypes) {
  const std::string e1 = error_of(panda("controller: {type: pd_gravity, kp: [1, 2, 3]}\n"));
  EXPECT_NE(e1.find("controller.kp: expected 9 values"), std::string::npos) << e1;
  EXPECT_NE(e1.find("got 3"), std::string::npos) << e1;
  const std::string e2 = error_of(panda("controller: {type: osc_typo}\n"));
  EXPECT_NE(e2.find("unknown controller type 'osc_typo'"), std::string::npos) << e2;
  for (const char* n :
       {"pd_gravity", "computed_torque", "osc", "hybrid_force", "qp_inverse_dynamics"})
    EXPECT_NE(e2.find(n), std::string::npos) << e2;
  const std::string e3 = error_of(panda("controller: {type: osc, frame: no_such_link}\n"));
  EXPECT_NE(e3.find("controller.frame: unknown frame 'no_such_link'"), std::string::npos) << e3;
  const std::string e4 = error_of(panda("controller: {type: osc}\n"));
  EXPECT_NE(e4.find("controller.frame"), std::string::npos) << e4;
  const std::string e5 =
      error_of(panda("controller: {type: osc, frame: panda_hand_tcp, kp: [1, 2]}\n"));
  EXPECT_NE(e5.find("controller.kp: expected 6 values"), std::string::npos) << e5;
  const std::string e6 = error_of(panda(
      "controller: {type: computed_torque}\nreference: {trajectory: {type: quintic, goal: [1, 2]}}\n"));
  EXPECT_NE(e6.find("reference.trajectory.goal: expected 9 values"), std::string::npos) << e6;
  const std::string e7 = error_of(
      panda("controller: {type: osc, frame: panda_hand_tcp}\nreference: {path: {type: spiral}}\n"));
  EXPECT_NE(e7.find("reference.path.type: unknown path 'spiral'"), std::string::npos) << e7;
  const std::string e8 = error_of(panda("controller: {type: pd, kp: 1, kpp: 2}\n"));
  EXPECT_NE(e8.find("kpp"), std::string::npos) << e8;
}

}  // namespace
}  // namespace rodyn
