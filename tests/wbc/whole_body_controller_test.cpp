// The whole-body controller (wbc/whole_body_controller.hpp) driving ANYmal in rodyn's rigid
// contact simulator at 1 kHz (it sees only the simulated state): it stands, shifts its CoM
// inside the support polygon and back, and lifts a foot to step on three legs.
#include "rodyn/wbc/whole_body_controller.hpp"

#include <gtest/gtest.h>

#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/centroidal.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/model/configuration.hpp"
#include "rodyn/sim/simulator.hpp"
#include "support/record.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

const std::vector<std::string> kFeet = {"LF_FOOT", "LH_FOOT", "RF_FOOT", "RH_FOOT"};

struct Figures {
  double com_error_max = 0, swing_error_max = 0, cone_max = 0, qp_time_max = 0, foot_slip = 0;
  double qp_time_median = 0, base_height = 0;
  int failed = 0, unconverged = 0;
};

// ANYmal standing on point feet (rigid contacts, μ = 0.8), controlled for `duration` s.
Figures simulate(const WholeBodyControllerSettings& s, double duration, double settle = 0.3) {
  const Model& m = test::shared_model("anymal");
  Environment env;
  ContactPlane ground;
  ground.mu = 0.8;
  env.planes.push_back(ground);
  for (const std::string& f : kFeet) {
    ContactPoint c;
    c.frame = f;
    env.points.push_back(c);
  }
  Eigen::VectorXd q0 = neutral(m);
  const double posture[12] = {0, 0.4, -0.8, 0, -0.4, 0.8, 0, 0.4, -0.8, 0, -0.4, 0.8};
  for (int k = 0; k < 12; ++k) q0[7 + k] = posture[k];
  Data d(m);
  forward_kinematics(m, d, q0);
  double lowest = 1e9;
  for (const std::string& f : kFeet)
    lowest = std::min(lowest, frame_placement(m, d, m.frame_id(f)).r.z());
  q0[2] -= lowest;
  WholeBodyControllerSettings cs = s;
  cs.feet = kFeet;
  cs.posture = q0;
  WholeBodyController wbc(m, cs);
  SimulationOptions o;
  o.contact_model = ContactModel::Rigid;
  o.dt = 1e-3;
  o.duration = duration;
  Simulator sim(m, wbc, env, o);
  sim.reset(q0, Eigen::VectorXd::Zero(m.nv));
  Figures r;
  std::vector<double> times;
  std::vector<Vector3> stance_at(4);
  std::vector<bool> was_stance(4, false);
  while (sim.t() < duration - 1e-9) {
    EXPECT_EQ(sim.step(), RunStatus::Running) << sim.result().message;
    const auto diag = diagnostic_snapshot(wbc);
    auto value = [&](const char* n) {
      for (const auto& [k, v] : diag)
        if (k == n) return v;
      return 0.0;
    };
    r.failed += value("qp_failed") > 0;
    times.push_back(value("qp_time"));
    r.cone_max = std::max(r.cone_max, value("cone_usage"));
    if (sim.t() > settle) {
      r.com_error_max = std::max(r.com_error_max, value("com_error"));
      r.swing_error_max = std::max(r.swing_error_max, value("swing_error"));
    }
    // a foot in stance does not slip: its position stays while it is in stance
    forward_kinematics(m, d, sim.q());
    for (int k = 0; k < 4; ++k) {
      bool stance = true;
      for (const SwingPhase& p : cs.swings)
        if (p.foot == kFeet[k] && sim.t() >= p.start - 1e-3 && sim.t() < p.end + 0.2)
          stance = false;
      const Vector3 p = frame_placement(m, d, m.frame_id(kFeet[k])).r;
      stance = stance && sim.t() > settle;
      if (stance && !was_stance[k]) stance_at[k] = p;
      if (stance) r.foot_slip = std::max(r.foot_slip, (p - stance_at[k]).norm());
      was_stance[k] = stance;
    }
  }
  r.unconverged = static_cast<int>(sim.result().contact_unconverged_steps);
  std::sort(times.begin(), times.end());
  r.qp_time_median = times[times.size() / 2];
  r.qp_time_max = times.back();
  r.base_height = sim.q()[2];
  return r;
}

TEST(WholeBodyController, AnymalStandsAndShiftsItsComInsideTheSupportPolygon) {
  WholeBodyControllerSettings s;
  s.com = {
      {1.0, Vector3(0.04, 0.03, -0.02)}, {2.0, Vector3(-0.04, -0.03, 0.0)}, {3.0, Vector3::Zero()}};
  const Figures r = simulate(s, 3.5);
  test::record("wbc_com_shift_max_error_m", r.com_error_max);
  test::record("wbc_com_shift_foot_slip_m", r.foot_slip);
  test::record("wbc_com_shift_max_cone_usage", r.cone_max);
  test::record("wbc_com_shift_qp_time_median_s", r.qp_time_median);
  test::record("wbc_com_shift_qp_time_max_s", r.qp_time_max);
  EXPECT_EQ(r.failed, 0);
  EXPECT_LT(r.com_error_max, 5e-3);
  // stance feet stick (every force inside its cone); their frames still move by the
  // velocity-level stepper's O(h²) drift of a sticking contact under motion (J(q⁺) u⁺ ≠ 0)
  EXPECT_LT(r.foot_slip, 1e-4);
  EXPECT_LE(r.cone_max, 1.0);
}

TEST(WholeBodyController, AnymalLiftsAFootAndStepsOnThreeLegs) {
  WholeBodyControllerSettings s;
  // the CoM over the triangle of the other three feet first, then the LF foot steps 5 cm
  s.com = {
      {0.8, Vector3(-0.05, -0.06, 0.0)}, {2.6, Vector3(-0.05, -0.06, 0.0)}, {3.4, Vector3::Zero()}};
  SwingPhase swing;
  swing.foot = "LF_FOOT";
  swing.start = 1.2;
  swing.end = 1.8;
  swing.height = 0.06;
  swing.step = Vector3(0.05, 0.0, 0.0);
  s.swings = {swing};
  const Figures r = simulate(s, 3.6);
  test::record("wbc_swing_max_error_m", r.swing_error_max);
  test::record("wbc_swing_com_max_error_m", r.com_error_max);
  test::record("wbc_swing_stance_foot_slip_m", r.foot_slip);
  test::record("wbc_swing_qp_time_median_s", r.qp_time_median);
  test::record("wbc_swing_max_cone_usage", r.cone_max);
  EXPECT_EQ(r.failed, 0);
  EXPECT_LT(r.swing_error_max, 5e-3);
  EXPECT_LT(r.foot_slip, 1e-4);
  EXPECT_LE(r.cone_max, 1.0);
  EXPECT_GT(r.base_height, 0.3);
}

TEST(WholeBodyController, BadSettingsAreTypedErrors) {
  const Model& m = test::shared_model("anymal");
  WholeBodyControllerSettings s;
  EXPECT_THROW(WholeBodyController(m, s), DomainError);  // no feet
  s.feet = {"NO_FOOT"};
  EXPECT_THROW(WholeBodyController(m, s), NameError);
  s.feet = kFeet;
  s.swings = {SwingPhase{"RF_FOOT", 1.0, 0.5}};
  EXPECT_THROW(WholeBodyController(m, s), DomainError);
  s.swings.clear();
  s.com = {{-1.0, Vector3::Zero()}};
  EXPECT_THROW(WholeBodyController(m, s), DomainError);
}

}  // namespace
}  // namespace rodyn
