// The whole-body controller (wbc/whole_body_controller.hpp) driving ANYmal in rodyn's rigid
// contact simulator at 1 kHz (it sees only the simulated state): it stands, shifts its CoM
// inside the support polygon and back, and lifts a foot to step on three legs.
#include "rodyn/wbc/whole_body_controller.hpp"

#include <gtest/gtest.h>

#include <random>

#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/centroidal.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/model/configuration.hpp"
#include "rodyn/sim/simulator.hpp"
#include "support/no_alloc.hpp"
#include "support/record.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

const std::vector<std::string> kFeet = {"LF_FOOT", "LH_FOOT", "RF_FOOT", "RH_FOOT"};

// A quadruped of the shared models: its feet, a crouched posture, its base frame.
struct Quadruped {
  const char* model;
  std::vector<std::string> feet;
  std::vector<double> posture;
  const char* base;
};
const Quadruped kAnymal = {
    "anymal", kFeet, {0, 0.4, -0.8, 0, -0.4, 0.8, 0, 0.4, -0.8, 0, -0.4, 0.8}, "base"};
const Quadruped kSolo12 = {"solo12",
                           {"FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"},
                           {0, 0.8, -1.6, 0, 0.8, -1.6, 0, -0.8, 1.6, 0, -0.8, 1.6},
                           "base_link"};

struct Figures {
  double com_error_max = 0, swing_error_max = 0, cone_max = 0, qp_time_max = 0, foot_slip = 0;
  double qp_time_median = 0, base_height = 0, base_height0 = 0, final_com_error = 0;
  bool fell = false;
  int stance_end = 0;
  int failed = 0, unconverged = 0;
  // the gait's full-speed window [start + ramp, end − ramp]: mean and RMS of ‖(v_C − v_ref)_xy‖,
  // the CoM's mean velocity; steps × pairs the simulator found sliding; its worst cone usage
  double velocity_error_mean = 0, velocity_error_rms = 0;
  Vector3 mean_velocity = Vector3::Zero();
  int sliding = 0;
  // all steps; from a pair's 3rd step on, pressed by more than 0.1 % of the weight (a foot
  // lifting off carries a vanishing force whose direction is rounding)
  double contact_cone_max = 0, stance_cone_max = 0;
};

struct Push {
  double t = -1.0;  // none
  Vector3 impulse = Vector3::Zero();
};

// A quadruped standing on point feet (rigid contacts, μ = 0.8), controlled for `duration` s,
// pushed at its base by `push` (if any).
Figures simulate(const Quadruped& robot, const WholeBodyControllerSettings& s, double duration,
                 double settle = 0.3, const Push& push = {}) {
  const Model& m = test::shared_model(robot.model);
  const std::vector<std::string>& feet = robot.feet;
  Environment env;
  ContactPlane ground;
  ground.mu = 0.8;
  env.planes.push_back(ground);
  for (const std::string& f : feet) {
    ContactPoint c;
    c.frame = f;
    env.points.push_back(c);
  }
  Eigen::VectorXd q0 = neutral(m);
  for (int k = 0; k < 12; ++k) q0[7 + k] = robot.posture[k];
  Data d(m);
  forward_kinematics(m, d, q0);
  double lowest = 1e9;
  for (const std::string& f : feet)
    lowest = std::min(lowest, frame_placement(m, d, m.frame_id(f)).r.z());
  q0[2] -= lowest;
  WholeBodyControllerSettings cs = s;
  cs.feet = feet;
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
  bool pushed = false;
  const double w0 = cs.gait.start + cs.gait.ramp, w1 = cs.gait.end - cs.gait.ramp;
  Vector3 c_w0 = Vector3::Zero();
  double t_w0 = 0.0;
  int window_steps = 0;
  std::vector<int> active_for(feet.size(), 0);
  const double weight = m.total_mass() * m.gravity.norm();
  while (sim.t() < duration - 1e-9) {
    if (!pushed && push.t >= 0.0 && sim.t() >= push.t) {
      sim.apply_impulse(robot.base, push.impulse);
      pushed = true;
    }
    if (sim.step() != RunStatus::Running) {
      r.fell = true;
      break;
    }
    const auto diag = diagnostic_snapshot(wbc);
    auto value = [&](const char* n) {
      for (const auto& [k, v] : diag)
        if (k == n) return v;
      return 0.0;
    };
    r.failed += value("qp_failed") > 0;
    times.push_back(value("qp_time"));
    r.cone_max = std::max(r.cone_max, value("cone_usage"));
    for (std::size_t k = 0; k < sim.rigid_contacts()->pairs().size(); ++k) {
      const RigidContactPair& c = sim.rigid_contacts()->pairs()[k];
      r.sliding += c.sliding;
      r.contact_cone_max = std::max(r.contact_cone_max, c.cone_usage);
      active_for[k] = c.active ? active_for[k] + 1 : 0;
      if (active_for[k] > 2 && c.normal_force > 1e-3 * weight)
        r.stance_cone_max = std::max(r.stance_cone_max, c.cone_usage);
    }
    if (w1 > w0 && sim.t() > w0 && sim.t() <= w1) {
      const double e = value("velocity_error");
      r.velocity_error_mean += e;
      r.velocity_error_rms += e * e;
      const Vector3 c = center_of_mass(m, d, sim.q());
      if (window_steps++ == 0) c_w0 = c, t_w0 = sim.t();
      else r.mean_velocity = (c - c_w0) / (sim.t() - t_w0);
    }
    if (sim.t() > settle) {
      r.com_error_max = std::max(r.com_error_max, value("com_error"));
      r.swing_error_max = std::max(r.swing_error_max, value("swing_error"));
    }
    // a foot in stance does not slip: its position stays while it is in stance
    forward_kinematics(m, d, sim.q());
    for (int k = 0; k < 4; ++k) {
      bool stance = true;
      for (const SwingPhase& p : cs.swings)
        if (p.foot == feet[k] && sim.t() >= p.start - 1e-3 && sim.t() < p.end + 0.2) stance = false;
      const Vector3 p = frame_placement(m, d, m.frame_id(feet[k])).r;
      stance = stance && sim.t() > settle;
      if (stance && !was_stance[k]) stance_at[k] = p;
      if (stance) r.foot_slip = std::max(r.foot_slip, (p - stance_at[k]).norm());
      was_stance[k] = stance;
    }
  }
  if (window_steps > 0) {
    r.velocity_error_mean /= window_steps;
    r.velocity_error_rms = std::sqrt(r.velocity_error_rms / window_steps);
  }
  r.unconverged = static_cast<int>(sim.result().contact_unconverged_steps);
  for (const RigidContactPair& c : sim.rigid_contacts()->pairs()) r.stance_end += c.active;
  for (const auto& [k, v] : diagnostic_snapshot(wbc))
    if (k == "com_error") r.final_com_error = v;
  std::sort(times.begin(), times.end());
  r.qp_time_median = times[times.size() / 2];
  r.qp_time_max = times.back();
  r.base_height = sim.q()[2];
  r.base_height0 = q0[2];
  return r;
}

TEST(WholeBodyController, AnymalStandsAndShiftsItsComInsideTheSupportPolygon) {
  WholeBodyControllerSettings s;
  s.com = {
      {1.0, Vector3(0.04, 0.03, -0.02)}, {2.0, Vector3(-0.04, -0.03, 0.0)}, {3.0, Vector3::Zero()}};
  const Figures r = simulate(kAnymal, s, 3.5);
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

// The CoM over the triangle of the other three feet first, then `foot` steps by `step` on an
// arc of `height`, lands, and the CoM comes back; the swing tracked to < 5 mm.
void step_on_three_legs(const Quadruped& robot, const std::string& key, const std::string& foot,
                        const Vector3& com_offset, double height, const Vector3& step) {
  WholeBodyControllerSettings s;
  s.com = {{0.8, com_offset}, {2.6, com_offset}, {3.4, Vector3::Zero()}};
  SwingPhase swing;
  swing.foot = foot;
  swing.start = 1.2;
  swing.end = 1.8;
  swing.height = height;
  swing.step = step;
  s.swings = {swing};
  const Figures r = simulate(robot, s, 3.6);
  test::record(key + "swing_max_error_m", r.swing_error_max);
  test::record(key + "com_max_error_m", r.com_error_max);
  test::record(key + "stance_foot_slip_m", r.foot_slip);
  test::record(key + "qp_time_median_s", r.qp_time_median);
  test::record(key + "max_cone_usage", r.cone_max);
  EXPECT_EQ(r.failed, 0);
  EXPECT_LT(r.swing_error_max, 5e-3);
  EXPECT_LT(r.com_error_max, 5e-3);
  EXPECT_LT(r.foot_slip, 1e-4);
  EXPECT_LE(r.cone_max, 1.0);
  EXPECT_GT(r.base_height, 0.75 * r.base_height0);  // standing, not crouched or fallen
}

TEST(WholeBodyController, AnymalLiftsAFootAndStepsOnThreeLegs) {
  step_on_three_legs(kAnymal, "wbc_swing_", "LF_FOOT", Vector3(-0.05, -0.06, 0.0), 0.06,
                     Vector3(0.05, 0.0, 0.0));
}

// Solo12 with the same controller: its front left foot 2 cm forward on a 3 cm arc.
TEST(WholeBodyController, Solo12ShiftsItsComAndStepsOnThreeLegs) {
  step_on_three_legs(kSolo12, "wbc_solo12_", "FL_FOOT", Vector3(-0.03, -0.03, 0.0), 0.03,
                     Vector3(0.02, 0.0, 0.0));
}

// A trot for 20 s at full speed (plus 1 s ramps up and down), then a stop with the CoM back
// over the feet: the CoM's velocity tracks the command, no foot slips in the simulator (every
// contact force inside its cone, no sliding pair), the QP never fails.
void trot(const Quadruped& robot, double speed, double period, double height) {
  WholeBodyControllerSettings s;
  s.gait.start = 0.5;
  s.gait.end = 22.5;
  s.gait.period = period;
  s.gait.duty = 0.6;
  s.gait.phase = {0.0, 0.5, 0.5, 0.0};  // the diagonal pairs: feet 0 + 3, then 1 + 2
  s.gait.height = height;
  s.gait.velocity = Vector3(speed, 0.0, 0.0);
  const Figures r = simulate(robot, s, 24.5);
  const std::string key = std::string("wbc_trot_") + robot.model + "_";
  test::record(key + "speed_mps", speed);
  test::record(key + "mean_velocity_mps", r.mean_velocity.x());
  test::record(key + "velocity_error_mean_mps", r.velocity_error_mean);
  test::record(key + "velocity_error_rms_mps", r.velocity_error_rms);
  test::record(key + "swing_max_error_m", r.swing_error_max);
  test::record(key + "max_cone_usage", r.cone_max);
  test::record(key + "contact_max_cone_usage", r.contact_cone_max);
  test::record(key + "stance_max_cone_usage", r.stance_cone_max);
  test::record(key + "sliding_pair_steps", r.sliding);
  test::record(key + "qp_time_median_s", r.qp_time_median);
  test::record(key + "qp_time_max_s", r.qp_time_max);
  test::record(key + "final_com_error_m", r.final_com_error);
  EXPECT_FALSE(r.fell);
  EXPECT_EQ(r.failed, 0);
  EXPECT_EQ(r.unconverged, 0);
  EXPECT_NEAR(r.mean_velocity.x(), speed, 0.02 * speed);
  EXPECT_LT(std::abs(r.mean_velocity.y()), 0.02 * speed);
  EXPECT_LT(r.velocity_error_mean, 0.1 * speed);
  EXPECT_LT(r.swing_error_max, 1e-2);
  EXPECT_EQ(r.sliding, 0);  // no foot slips
  EXPECT_LE(r.cone_max, 1.0 + 1e-9);
  EXPECT_LE(r.contact_cone_max, 1.0 + 1e-9);  // a touchdown's impulse may reach the cone's edge
  EXPECT_LT(r.stance_cone_max, 1.0);          // a foot in stance never does
  EXPECT_EQ(r.stance_end, 4);                 // stopped on four feet, its CoM back over them
  EXPECT_LT(r.final_com_error, 5e-3);
  EXPECT_GT(r.base_height, 0.9 * r.base_height0);
}

TEST(WholeBodyController, AnymalTrotsTwentySecondsAtPointFourMetresPerSecond) {
  trot(kAnymal, 0.4, 0.5, 0.08);
}

TEST(WholeBodyController, Solo12TrotsTwentySecondsAtPointThreeMetresPerSecond) {
  trot(kSolo12, 0.3, 0.3, 0.04);
}

// Lateral and longitudinal pushes at the base (random horizontal directions, 15 N·s: 0.5 m/s
// on ANYmal's 30 kg), standing on four feet: recovered when it is still standing on all four
// feet 1.5 s later with its CoM back within 1 cm and no QP failure (20 pushes, as the issue
// asks).
void push_recovery(const Quadruped& robot, int pushes, double magnitude) {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  int recovered = 0;
  double worst_com = 0;
  for (int k = 0; k < pushes; ++k) {
    const double a = angle(rng);
    Push p;
    p.t = 0.5;
    p.impulse = magnitude * Vector3(std::cos(a), std::sin(a), 0.0);
    const Figures r = simulate(robot, WholeBodyControllerSettings(), 2.0, 0.3, p);
    const bool ok = !r.fell && r.failed == 0 && r.stance_end == 4 && r.final_com_error < 0.01 &&
                    r.base_height > 0.75 * r.base_height0;
    recovered += ok;
    if (!ok)
      ADD_FAILURE() << "push " << k << " (" << p.impulse.transpose() << "): fell " << r.fell
                    << ", QP failures " << r.failed << ", stance " << r.stance_end << ", CoM error "
                    << r.final_com_error << ", base height " << r.base_height;
    worst_com = std::max(worst_com, r.com_error_max);
  }
  const std::string key = std::string("wbc_push_") + robot.model + "_";
  test::record(key + "impulse_Ns", magnitude);
  test::record(key + "recovered", recovered);
  test::record(key + "trials", pushes);
  test::record(key + "max_com_excursion_m", worst_com);
  EXPECT_EQ(recovered, pushes);
}


// ANYmal 15 N·s, Solo12 the same scaled by mass (15 N·s × 2.5 / 30.5 kg = 1.23 N·s, 0.5 m/s).
TEST(WholeBodyController, AnymalAndSolo12RecoverFromTwentyPushes) {
  push_recovery(kAnymal, 20, 15.0);
  push_recovery(kSolo12, 20, 1.23);
  // the largest sideways push ANYmal takes standing (no stepping), in 5 N·s steps
  double largest = 0.0;
  for (double magnitude = 20.0; magnitude <= 60.0; magnitude += 5.0) {
    Push p;
    p.t = 0.5;
    p.impulse = Vector3(0.0, magnitude, 0.0);
    const Figures r = simulate(kAnymal, WholeBodyControllerSettings(), 2.0, 0.3, p);
    if (r.fell || r.failed > 0 || r.stance_end != 4 || r.final_com_error > 0.01) break;
    largest = magnitude;
  }
  test::record("wbc_push_anymal_largest_sideways_Ns", largest);
  EXPECT_GE(largest, 20.0);
}

// TALOS on its two soles (6-D contacts in the controller; in the simulator each sole a 20 × 10
// cm box whose bottom corners touch the ground): it balances, squats by `depth` and comes back
// up, then (if push > 0) takes a lateral push of `push` N·s at its base.
struct TalosFigures {
  double com_error = 0, depth = 0, cop = 0, final_offset = 0;
  int failed = 0;
};

TalosFigures talos_squat(double depth, double squat_time, double push) {
  const Model& m = test::shared_model("talos_reduced");
  const std::vector<std::string> soles = {"left_sole_link", "right_sole_link"};
  Environment env;
  ContactPlane ground;
  ground.mu = 0.8;
  env.planes.push_back(ground);
  for (const std::string& f : soles) {
    ContactBox b;
    b.name = f;
    b.frame = f;
    b.offset = Vector3(0, 0, 0.005);
    b.half_extents = Vector3(0.1, 0.05, 0.005);
    env.boxes.push_back(b);
  }
  Eigen::VectorXd q0 = neutral(m);
  for (const int k : {0, 6}) {  // knees bent: hip pitch, knee, ankle pitch of both legs
    q0[9 + k] = -0.25;
    q0[10 + k] = 0.5;
    q0[11 + k] = -0.25;
  }
  Data d(m);
  forward_kinematics(m, d, q0);
  q0[2] -= frame_placement(m, d, m.frame_id(soles[0])).r.z();
  WholeBodyControllerSettings s;
  s.feet = soles;
  s.contact_type = ContactType::Surface;
  s.qp.sole_half_length = 0.1;
  s.qp.sole_half_width = 0.05;
  s.posture = q0;
  const double T = squat_time;  // down in T, hold T/2, up in T
  s.com = {{0.3 + T, Vector3(0, 0, -depth)},
           {0.3 + 1.5 * T, Vector3(0, 0, -depth)},
           {0.3 + 2.5 * T, Vector3::Zero()}};
  WholeBodyController wbc(m, s);
  SimulationOptions o;
  o.contact_model = ContactModel::Rigid;
  o.dt = 1e-3;
  const double t_push = 0.3 + 2.5 * T + 0.2;
  o.duration = push > 0.0 ? t_push + 1.0 : t_push;
  Simulator sim(m, wbc, env, o);
  sim.reset(q0, Eigen::VectorXd::Zero(m.nv));
  TalosFigures r;
  const double c0 = center_of_mass(m, d, q0).z();
  double lowest = 1e9;
  while (sim.t() < o.duration - 1e-9) {
    if (push > 0.0 && std::abs(sim.t() - t_push) < 0.5e-3)
      sim.apply_impulse("base_link", Vector3(0, push, 0));
    EXPECT_EQ(sim.step(), RunStatus::Running) << sim.result().message;
    if (sim.result().status != RunStatus::Running) break;
    for (const auto& [k, v] : diagnostic_snapshot(wbc)) {
      if (k == "com_error" && sim.t() > 0.3 && sim.t() < t_push)
        r.com_error = std::max(r.com_error, v);
      if (k == "qp_failed") r.failed += v > 0;
    }
    const WholeBodyQp* qp = wbc.last_qp();
    for (int k = 0; k < 2; ++k) {
      const Eigen::VectorXd f = qp->lambda().segment<6>(6 * k);
      if (f[2] > 1.0)  // a loaded sole (the bound is |T| ≤ w F_z, exact to rounding)
        r.cop = std::max({r.cop, std::abs(f[3] / f[2]) / 0.05, std::abs(f[4] / f[2]) / 0.1});
    }
    const double z = center_of_mass(m, d, sim.q()).z() - c0;
    lowest = std::min(lowest, z);
    r.final_offset = z;
  }
  r.depth = -lowest;
  return r;
}

TEST(WholeBodyController, TalosBalancesAndSquats) {
  const TalosFigures r = talos_squat(0.03, 0.4, 0.0);
  test::record("talos_squat3cm_max_com_error_m", r.com_error);
  test::record("talos_squat3cm_depth_m", r.depth);
  test::record("talos_squat3cm_cop_usage", r.cop);
  EXPECT_EQ(r.failed, 0);
  EXPECT_LT(r.com_error, 5e-3);
  EXPECT_NEAR(r.depth, 0.03, 3e-3);
  EXPECT_LT(std::abs(r.final_offset), 5e-3);
  EXPECT_LE(r.cop, 1.0 + 1e-9);
}

// The scene: squat 10 cm and back, then a 20 N·s lateral push (0.22 m/s on 90 kg).
TEST(WholeBodyController, TalosSquatsTenCentimetresAndTakesAPush) {
  const TalosFigures r = talos_squat(0.10, 1.2, 20.0);
  test::record("talos_squat_max_com_error_m", r.com_error);
  test::record("talos_squat_depth_m", r.depth);
  test::record("talos_cop_usage", r.cop);
  test::record("talos_after_push_com_offset_m", r.final_offset);
  EXPECT_EQ(r.failed, 0);
  EXPECT_LT(r.com_error, 5e-3);
  EXPECT_NEAR(r.depth, 0.10, 5e-3);
  EXPECT_LT(std::abs(r.final_offset), 0.01);
  EXPECT_LE(r.cop, 1.0 + 1e-9);
}

// A steady stance: after the first calls (the QP set up) compute() allocates nothing.
TEST(WholeBodyController, ASteadyStanceRunsWithoutHeapAllocation) {
  const Model& m = test::shared_model("anymal");
  WholeBodyControllerSettings s;
  s.feet = kFeet;
  s.qp.tau_max = Eigen::VectorXd::Constant(12, 40.0);
  s.com = {{1.0, Vector3(0.03, 0.02, 0.0)}};
  WholeBodyController wbc(m, s);
  RobotState x;
  x.q = neutral(m);
  const double posture[12] = {0, 0.4, -0.8, 0, -0.4, 0.8, 0, 0.4, -0.8, 0, -0.4, 0.8};
  for (int k = 0; k < 12; ++k) x.q[7 + k] = posture[k];
  x.u = Eigen::VectorXd::Constant(m.nv, 0.01);
  wbc.compute(x);
  x.t = 1e-3;
  wbc.compute(x);
  Eigen::VectorXd values(9);
  {
    test::NoAllocGuard no_alloc;
    for (int k = 0; k < 100; ++k) {
      x.t += 1e-3;
      wbc.compute(x);
      wbc.diagnostic_values(values);
    }
  }
  EXPECT_EQ(values[2], 0.0);  // no QP failure
  // a trot: once each of its stance sets has been met (the first period), a period runs
  // without allocation
  s.gait.start = 0.1;
  s.gait.end = 3.0;
  s.gait.phase = {0.0, 0.5, 0.5, 0.0};
  s.gait.velocity = Vector3(0.3, 0.0, 0.0);
  WholeBodyController trot(m, s);
  x.t = 0.0;
  for (; x.t < 1.1; x.t += 1e-3) trot.compute(x);
  double stance_min = 4;
  {
    test::NoAllocGuard no_alloc;
    for (int k = 0; k < 500; ++k, x.t += 1e-3) {
      trot.compute(x);
      trot.diagnostic_values(values);
      stance_min = std::min(stance_min, values[6]);
    }
  }
  EXPECT_EQ(stance_min, 2.0);  // it did swing the diagonal pairs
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
