// The rigid-contact time stepper (sim/time_stepping.hpp) on the validation scenes of issue 13:
// a box on an incline below and above atan μ, a cube on four corners pushed at 0.9 and 1.1 μmg,
// a sphere rolling down a 15° incline, a bouncing ball, ANYmal dropped on the ground, a stack
// of ten cubes with masses spanning 1e6.
#include "rodyn/sim/time_stepping.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "rodyn/core/error.hpp"
#include "rodyn/control/joint_impedance.hpp"
#include "rodyn/dynamics/energy.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/math/rotation_vector.hpp"
#include "rodyn/model/builder.hpp"
#include "rodyn/model/configuration.hpp"
#include "rodyn/sim/simulator.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

constexpr double kG = 9.81;

// A free rigid body: a box (side a) or a sphere (radius r), mass m, centre at the body origin.
Model box_body(double m, double a) {
  ModelBuilder b("box");
  b.add_joint(0, JointType::FreeFlyer, "root_joint", Transform(), Vector3::Zero(), "box",
              SpatialInertia::from_com(m, Vector3::Zero(), Matrix3::Identity() * m * a * a / 6));
  return b.build();
}
Model sphere_body(double m, double r) {
  ModelBuilder b("ball");
  b.add_joint(0, JointType::FreeFlyer, "root_joint", Transform(), Vector3::Zero(), "ball",
              SpatialInertia::from_com(m, Vector3::Zero(), Matrix3::Identity() * 0.4 * m * r * r));
  return b.build();
}

// q of a free body at I_r with rotation C
Eigen::VectorXd pose(const Vector3& r, const Matrix3& C) {
  Eigen::VectorXd q(7);
  const Eigen::Quaterniond x(C);
  q << r, x.w(), x.x(), x.y(), x.z();
  return q;
}

ContactPlane plane(double slope, double mu, double e = 0.0) {
  ContactPlane p;
  p.name = "ground";
  p.I_n = Vector3(-std::sin(slope), 0.0, std::cos(slope));  // rises along +x
  p.mu = mu;
  p.restitution = e;
  return p;
}

Environment box_on(const ContactPlane& p, double a) {
  Environment env;
  env.planes.push_back(p);
  ContactBox box;
  box.body = "box";
  box.half_extents = Vector3::Constant(a / 2);
  env.boxes.push_back(box);
  return env;
}

TimeSteppingOptions tight() {
  TimeSteppingOptions o;
  o.solver.tolerance = 1e-13;
  o.solver.max_iterations = 2000;
  return o;
}

// Below atan μ the box sticks: no slip over 10 s at dt = 1 ms.
TEST(TimeStepping, BoxOnAnInclineBelowTheFrictionAngleDoesNotMove) {
  const double a = 0.2, theta = 20.0 * M_PI / 180, mu = 0.5;  // tan θ = 0.364 < μ
  const Model m = box_body(2.0, a);
  const ContactPlane p = plane(theta, mu);
  RigidContactStepper stepper(m, box_on(p, a), tight());
  const Matrix3 C = exp_so3(Vector3(0, -theta, 0));  // bottom face on the incline
  Eigen::VectorXd q = pose(p.I_n * (a / 2), C), u = Eigen::VectorXd::Zero(6);
  const Eigen::VectorXd q0 = q, tau = Eigen::VectorXd::Zero(6);
  double worst_residual = 0;
  for (int k = 0; k < 10000; ++k) {
    ASSERT_TRUE(stepper.step(q, u, tau, 1e-3));
    ASSERT_TRUE(stepper.report().converged) << k;
    worst_residual = std::max(worst_residual, stepper.report().accuracy.residual);
  }
  const double slip = (q.head<3>() - q0.head<3>()).norm();
  test::record("incline_stick_slip_10s_m", slip);
  test::record("incline_stick_solver_residual", worst_residual);
  EXPECT_LT(slip, 1e-9);
  EXPECT_LT(u.norm(), 1e-9);
}

// Above atan μ it slides with a = g (sin θ − μ cos θ).
TEST(TimeStepping, BoxOnAnInclineAboveTheFrictionAngleSlidesAtTheCoulombAcceleration) {
  const double a = 0.2, theta = 30.0 * M_PI / 180, mu = 0.3;  // tan θ = 0.577 > μ
  const Model m = box_body(2.0, a);
  const ContactPlane p = plane(theta, mu);
  RigidContactStepper stepper(m, box_on(p, a), tight());
  Eigen::VectorXd q = pose(p.I_n * (a / 2), exp_so3(Vector3(0, -theta, 0)));
  Eigen::VectorXd u = Eigen::VectorXd::Zero(6);
  const Eigen::VectorXd tau = Eigen::VectorXd::Zero(6);
  const int n = 1000;
  for (int k = 0; k < n; ++k) ASSERT_TRUE(stepper.step(q, u, tau, 1e-3));
  const Vector3 down(-std::cos(theta), 0.0, -std::sin(theta));  // down the incline
  const double acc = kG * (std::sin(theta) - mu * std::cos(theta));
  const double v = u.head<3>().dot(down), t = n * 1e-3;
  test::record("incline_slide_acceleration_rel_err", std::abs(v / t - acc) / acc);
  EXPECT_LT(std::abs(v / t - acc) / acc, 1e-9);
  EXPECT_LT((u.head<3>() - v * down).norm(), 1e-9 * v);  // along the incline only
  EXPECT_LT(u.tail<3>().norm(), 1e-9);                   // no tipping
  // and the distance travelled is exact too (trapezoidal positions)
  const Vector3 q0 = p.I_n * (a / 2);
  EXPECT_NEAR((q.head<3>() - q0).dot(down), 0.5 * acc * t * t, 1e-9 * acc * t * t);
}

// A cube at rest on four corners, pushed at its centre for one step: 0.9 μmg sticks,
// 1.1 μmg slides with ‖v⁺‖ = 0.1 μ g dt.
TEST(TimeStepping, CubeOnFourCornersSticksBelowAndSlidesAboveTheCone) {
  const double a = 0.1, mass = 3.0, mu = 0.4, dt = 1e-3;
  const Model m = box_body(mass, a);
  for (double push : {0.9, 1.1}) {
    RigidContactStepper stepper(m, box_on(plane(0.0, mu), a), tight());
    Eigen::VectorXd q = pose(Vector3(0, 0, a / 2), Matrix3::Identity());
    Eigen::VectorXd u = Eigen::VectorXd::Zero(6), tau = Eigen::VectorXd::Zero(6);
    tau[0] = push * mu * mass * kG;  // world-axes force at the centre
    ASSERT_TRUE(stepper.step(q, u, tau, dt));
    ASSERT_TRUE(stepper.report().converged);
    EXPECT_EQ(stepper.report().active, 4);
    if (push < 1.0) {
      test::record("cube_stick_v_plus", u.norm());
      EXPECT_LT(u.norm(), 1e-9);
    } else {
      const double expected = 0.1 * mu * kG * dt;
      test::record("cube_slide_v_plus_rel_err", std::abs(u.head<3>().norm() - expected) / expected);
      EXPECT_NEAR(u.head<3>().norm(), expected, 1e-9 * expected);
      EXPECT_LT(u.tail<3>().norm(), 1e-9);
      double usage = 0;
      for (const RigidContactPair& c : stepper.pairs())
        if (c.normal_force > 0) usage = std::max(usage, c.cone_usage);
      EXPECT_NEAR(usage, 1.0, 1e-9);  // every pressed corner slides on its cone
    }
  }
}

// A sphere rolls down a 15° incline without slipping: v = √(2 g h / (1 + 2/5)), ω = v / r.
TEST(TimeStepping, SphereRollsDownAnInclineAtTheRollingSpeed) {
  const double r = 0.1, mass = 1.5, theta = 15.0 * M_PI / 180, mu = 0.5;
  const Model m = sphere_body(mass, r);
  Environment env;
  env.planes.push_back(plane(theta, mu));
  ContactSphere s;
  s.body = "ball";
  s.radius = r;
  env.spheres.push_back(s);
  RigidContactStepper stepper(m, env, tight());
  const Vector3 c0 = env.planes[0].I_n * r;
  Eigen::VectorXd q = pose(c0, Matrix3::Identity()), u = Eigen::VectorXd::Zero(6);
  const Eigen::VectorXd tau = Eigen::VectorXd::Zero(6);
  for (int k = 0; k < 1000; ++k) ASSERT_TRUE(stepper.step(q, u, tau, 1e-3));
  const double h = c0.z() - q[2];
  const double v = u.head<3>().norm(), v_rolling = std::sqrt(2 * kG * h / 1.4);
  // ω in body axes → world: C ω; rolling about −y ... its magnitude is v / r
  const double omega = u.tail<3>().norm();
  test::record("sphere_rolling_speed_rel_err", std::abs(v - v_rolling) / v_rolling);
  test::record("sphere_rolling_omega_rel_err", std::abs(omega * r - v) / v);
  EXPECT_GT(h, 0.2);  // a = 5/7 g sin θ: 0.23 m in 1 s
  EXPECT_LT(std::abs(v - v_rolling) / v_rolling, 1e-5);
  EXPECT_LT(std::abs(omega * r - v) / v, 1e-9);
}

// A ball dropped from h₀ with restitution e bounces to e² h₀ (apex of the first bounce).
TEST(TimeStepping, DroppedBallBouncesToTheHeightItsRestitutionPredicts) {
  const double r = 0.05, h0 = 1.0, e = 0.8, dt = 1e-3;
  const Model m = sphere_body(0.2, r);
  Environment env;
  env.planes.push_back(plane(0.0, 0.5, e));
  ContactSphere s;
  s.body = "ball";
  s.radius = r;
  env.spheres.push_back(s);
  RigidContactStepper stepper(m, env, tight());
  Eigen::VectorXd q = pose(Vector3(0, 0, r + h0), Matrix3::Identity());
  Eigen::VectorXd u = Eigen::VectorXd::Zero(6);
  const Eigen::VectorXd tau = Eigen::VectorXd::Zero(6);
  double apex = 0, bounced = false;
  int impacts = 0;
  for (int k = 0; k < 2500; ++k) {
    ASSERT_TRUE(stepper.step(q, u, tau, dt));
    impacts += stepper.report().impacts;
    if (impacts == 1) bounced = true;
    if (bounced && impacts == 1) apex = std::max(apex, q[2] - r);
    EXPECT_GE(stepper.pairs()[0].gap, -1e-9);
  }
  // the sampled apex: the top of the parabola falls between two steps, ≤ ½ g (dt/2)² lower
  test::record("bounce_apex_rel_err", std::abs(apex - e * e * h0) / (e * e * h0));
  EXPECT_GE(impacts, 2);
  EXPECT_NEAR(apex, e * e * h0, 1e-5 * h0);
}

// ANYmal dropped passively (τ = 0) onto the ground, touching with its feet, knees and a box
// around its base: it lands, folds and comes to rest lying on its base. Its energy T + U_g
// never exceeds the initial one, nothing sinks in by more than a millimetre and no impulse
// leaves its cone. (Per step, the trapezoidal update of a free multibody — M(q) varies —
// moves the energy by O(h²) either way: recorded, not asserted.)
TEST(TimeStepping, AnymalDroppedOnTheGroundComesToRest) {
  const Model& m = test::shared_model("anymal");
  Environment env;
  env.planes.push_back(plane(0.0, 0.8));
  for (const char* f : {"LF_FOOT", "LH_FOOT", "RF_FOOT", "RH_FOOT", "LF_SHANK", "LH_SHANK",
                        "RF_SHANK", "RH_SHANK"}) {
    ContactPoint c;
    c.frame = f;
    env.points.push_back(c);
  }
  ContactBox box;
  box.body = "base";
  box.half_extents = Vector3(0.3, 0.12, 0.1);
  env.boxes.push_back(box);
  RigidContactStepper stepper(m, env);
  Data d(m);
  Eigen::VectorXd q = neutral(m), u = Eigen::VectorXd::Zero(m.nv);
  const double posture[12] = {0, 0.4, -0.8, 0, -0.4, 0.8, 0, 0.4, -0.8, 0, -0.4, 0.8};
  for (int k = 0; k < 12; ++k) q[7 + k] = posture[k];
  stepper.observe(q);
  double lowest = 1e9;
  for (const RigidContactPair& c : stepper.pairs()) lowest = std::min(lowest, c.gap);
  q[2] += 0.2 - lowest;  // the feet 20 cm above the ground
  const Eigen::VectorXd tau = Eigen::VectorXd::Zero(m.nv);
  auto energy = [&] { return kinetic_energy(m, d, q, u) + potential_energy(m, d, q); };
  const double E0 = energy();
  double E = E0, max_rise = 0, max_step_gain = 0, max_pen = 0, max_cone = 0, max_res = 0;
  int impacts = 0, unconverged = 0;
  for (int k = 0; k < 2000; ++k) {
    ASSERT_TRUE(stepper.step(q, u, tau, 1e-3)) << "step " << k;
    const double E1 = energy();
    max_step_gain = std::max(max_step_gain, E1 - E);
    max_rise = std::max(max_rise, E1 - E0);
    E = E1;
    const TimeStepReport& r = stepper.report();
    max_pen = std::max(max_pen, r.penetration);
    max_cone = std::max(max_cone, r.accuracy.cone_violation);
    max_res = std::max(max_res, r.accuracy.residual);
    impacts += r.impacts;
    unconverged += !r.converged;
  }
  test::record("anymal_drop_energy_rise_above_E0_J", max_rise);
  test::record("anymal_drop_max_energy_gain_per_step_J", max_step_gain);
  test::record("anymal_drop_energy_lost_J", E0 - E);
  test::record("anymal_drop_max_penetration_m", max_pen);
  test::record("anymal_drop_max_cone_violation", max_cone);
  test::record("anymal_drop_max_solver_residual", max_res);
  test::record("anymal_drop_unconverged_steps", unconverged);
  test::record("anymal_drop_final_speed", u.norm());
  EXPECT_GT(impacts, 4);
  EXPECT_LT(max_rise, 1e-9 * E0);
  EXPECT_LT(max_pen, 1e-3);
  EXPECT_LT(max_cone, 1e-12);
  EXPECT_LT(u.norm(), 1e-6);    // at rest
  EXPECT_GT(E0 - E, 0.5 * E0);  // the fall's energy went into the impacts and friction
}

// A stack of ten 10 cm cubes, the masses spanning 1e6 (heavy at the bottom, then on top):
// each cube's corners touch the top face of the cube below (a plane on that body), the
// bottom one the ground. Released 1 mm apart, they land on each other and come to rest;
// the ground then carries the whole weight and nothing drifts.
TEST(TimeStepping, StackOfCubesWithMassesSpanningAMillionComesToRest) {
  for (const bool heavy_on_top : {false, true}) {
    const int n = 10;
    const double a = 0.1;
    ModelBuilder b("stack");
    std::vector<double> mass(n);
    for (int i = 0; i < n; ++i) {
      mass[i] = std::pow(10.0, 6.0 * (heavy_on_top ? i : n - 1 - i) / (n - 1));
      b.add_joint(0, JointType::FreeFlyer, "cube" + std::to_string(i) + "_joint", Transform(),
                  Vector3::Zero(), "cube" + std::to_string(i),
                  SpatialInertia::from_com(mass[i], Vector3::Zero(),
                                           Matrix3::Identity() * mass[i] * a * a / 6));
    }
    const Model m = b.build();
    Environment env;
    ContactPlane ground = plane(0.0, 0.5);
    ground.touches = {"cube0"};
    env.planes.push_back(ground);
    for (int i = 0; i < n; ++i) {
      ContactBox box;
      box.name = "cube" + std::to_string(i);
      box.body = box.name;
      box.half_extents = Vector3::Constant(a / 2);
      env.boxes.push_back(box);
      if (i + 1 < n) {
        ContactPlane top = plane(0.0, 0.5);
        top.name = "top" + std::to_string(i);
        top.body = box.name;
        top.I_r_IO = Vector3(0, 0, a / 2);
        top.touches = {"cube" + std::to_string(i + 1)};
        env.planes.push_back(top);
      }
    }
    TimeSteppingOptions o;
    o.solver.method = ContactSolverMethod::Admm;  // block Gauss–Seidel cannot carry 1e6 on 1
    o.solver.tolerance = 1e-10;
    o.solver.max_iterations = 5000;
    RigidContactStepper stepper(m, env, o);
    Eigen::VectorXd q(m.nq), u = Eigen::VectorXd::Zero(m.nv);
    // released with 1 mm between the cubes and above the ground: they fall onto each other
    for (int i = 0; i < n; ++i)
      q.segment<7>(7 * i) << 0, 0, a / 2 + (a + 1e-3) * i + 1e-3, 1, 0, 0, 0;
    const Eigen::VectorXd tau = Eigen::VectorXd::Zero(m.nv);
    Eigen::VectorXd q0;
    int unconverged = 0, impacts = 0;
    double worst_residual = 0;
    for (int k = 0; k < 300; ++k) {
      ASSERT_TRUE(stepper.step(q, u, tau, 1e-3)) << k;
      unconverged += !stepper.report().converged;
      impacts += stepper.report().impacts;
      worst_residual = std::max(worst_residual, stepper.report().accuracy.residual);
      if (k == 149) q0 = q;  // settled: the drift is measured from here
    }
    const std::string key = heavy_on_top ? "stack_heavy_on_top_" : "stack_heavy_at_bottom_";
    test::record(key + "impacts", impacts);
    test::record(key + "final_speed", u.norm());
    EXPECT_GT(impacts, 0);
    EXPECT_LT(u.norm(), 1e-6);
    test::record(key + "unconverged_steps", unconverged);
    test::record(key + "worst_residual_m_per_s", worst_residual);
    double drift = 0;
    for (int i = 0; i < n; ++i)
      drift = std::max(drift, (q.segment<3>(7 * i) - q0.segment<3>(7 * i)).norm());
    test::record(key + "drift_m", drift);
    // the ground carries the whole stack: Σ m g
    double total = 0, ground_force = 0;
    for (double x : mass) total += x;
    for (const RigidContactPair& c : stepper.pairs())
      if (c.plane == 0) ground_force += c.normal_force;
    test::record(key + "ground_force_rel_err", std::abs(ground_force - total * kG) / (total * kG));
    // the heavy-on-top stack may leave a solve above its tolerance (at an impact); the step
    // says so (report().converged) and the count is recorded; the light-on-top one may not
    if (!heavy_on_top) EXPECT_EQ(unconverged, 0);
    EXPECT_LE(unconverged, 5);
    EXPECT_LT(drift, 1e-6);
    EXPECT_NEAR(ground_force, total * kG, 1e-6 * total * kG);
  }
}

// Solo12 standing for 10 s under joint PD (the law on its 12 joints) on rigid feet: once it
// has settled (2 s) its feet do not move, without any Baumgarte stabilisation.
TEST(TimeStepping, Solo12StandsUnderJointPdWithoutFootDrift) {
  const Model& m = test::shared_model("solo12");
  Environment env;
  env.planes.push_back(plane(0.0, 0.8));
  const char* feet[] = {"FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"};
  for (const char* f : feet) {
    ContactPoint c;
    c.frame = f;
    env.points.push_back(c);
  }
  Eigen::VectorXd q0 = neutral(m);
  const double posture[12] = {0, 0.8, -1.6, 0, 0.8, -1.6, 0, -0.8, 1.6, 0, -0.8, 1.6};
  for (int k = 0; k < 12; ++k) q0[7 + k] = posture[k];
  {
    RigidContactStepper probe(m, env);
    probe.observe(q0);
    double lowest = 1e9;
    for (const RigidContactPair& c : probe.pairs()) lowest = std::min(lowest, c.gap);
    q0[2] -= lowest;  // feet on the ground
  }
  JointImpedanceGains g = JointImpedanceGains::uniform(m.nv, 5.0, 0.1);
  JointImpedanceController pd(m, g);
  pd.reference().set_point(q0);
  SimulationOptions o;
  o.contact_model = ContactModel::Rigid;
  o.dt = 1e-3;
  o.duration = 10.0;
  Simulator sim(m, pd, env, o);
  sim.reset(q0, Eigen::VectorXd::Zero(m.nv));
  Data d(m);
  std::vector<Vector3> at2(4);
  double drift = 0;
  while (sim.t() < 10.0 - 1e-9) {
    ASSERT_EQ(sim.step(), RunStatus::Running) << sim.result().message;
    if (sim.steps() < 2000) continue;
    forward_kinematics(m, d, sim.q());
    for (int k = 0; k < 4; ++k) {
      const Vector3 p = frame_placement(m, d, m.frame_id(feet[k])).r;
      if (sim.steps() == 2000) at2[k] = p;
      drift = std::max(drift, (p - at2[k]).norm());
    }
  }
  test::record("solo12_stand_foot_drift_2_to_10s_m", drift);
  test::record("solo12_stand_unconverged_steps", sim.result().contact_unconverged_steps);
  EXPECT_LT(drift, 1e-6);
  EXPECT_EQ(sim.result().contact_unconverged_steps, 0);
  EXPECT_LT(sim.result().contact_max_penetration, 1e-6);
  EXPECT_GT(sim.q()[2], 0.15);  // standing, not lying
}

TEST(TimeStepping, BadInputIsATypedError) {
  const Model m = box_body(1.0, 0.1);
  Environment env = box_on(plane(0.0, 0.5), 0.1);
  env.planes[0].restitution = 1.5;
  EXPECT_THROW(RigidContactStepper(m, env), DomainError);
  env.planes[0].restitution = 0.0;
  env.boxes[0].body = "no_such_body";
  EXPECT_THROW(RigidContactStepper(m, env), NameError);
  env.boxes[0].body = "box";
  RigidContactStepper stepper(m, env);
  Eigen::VectorXd q = pose(Vector3(0, 0, 1), Matrix3::Identity()), u = Eigen::VectorXd::Zero(6);
  EXPECT_THROW(stepper.step(q, u, Eigen::VectorXd::Zero(6), 0.0), DomainError);
  EXPECT_THROW(stepper.step(q, u, Eigen::VectorXd::Zero(3), 1e-3), SizeError);
}

}  // namespace
}  // namespace rodyn
