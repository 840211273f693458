// The rigid-contact time stepper (sim/time_stepping.hpp) on the validation scenes of issue 13:
// a box on an incline below and above atan μ, a cube on four corners pushed at 0.9 and 1.1 μmg,
// a sphere rolling down a 15° incline, a bouncing ball, world boxes (a tilted block, a
// platform's edge), ANYmal and Solo12 dropped on the ground, a stack of ten cubes with masses
// spanning 1e6.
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

// The signed distance to a box and its normal: outside a face, beyond an edge (the nearest
// point on the edge), inside (the nearest face).
TEST(TimeStepping, BoxSignedDistanceAndNormal) {
  const Vector3 h(1.0, 2.0, 3.0);
  Vector3 n;
  EXPECT_DOUBLE_EQ(box_signed_distance(Vector3(0.5, 0.5, 3.5), h, n), 0.5);
  EXPECT_TRUE(n.isApprox(Vector3::UnitZ()));
  EXPECT_DOUBLE_EQ(box_signed_distance(Vector3(4.0, 6.0, 0.0), h, n), 5.0);  // edge: (3, 4)
  EXPECT_TRUE(n.isApprox(Vector3(0.6, 0.8, 0.0)));
  EXPECT_DOUBLE_EQ(box_signed_distance(Vector3(-0.8, 0.0, 0.0), h, n), -0.2);  // inside
  EXPECT_TRUE(n.isApprox(-Vector3::UnitX()));
}

// A cube resting on a tilted world box (an obstacle, rotated by θ < atan μ about y) sticks to
// its top face as it would to the incline: no slip over 2 s.
TEST(TimeStepping, CubeOnATiltedObstacleDoesNotMove) {
  const double a = 0.2, theta = 20.0 * M_PI / 180, mu = 0.5;
  const Model m = box_body(2.0, a);
  Environment env;
  ContactObstacle block;
  block.name = "block";
  block.C_IO = exp_so3(Vector3(0, -theta, 0));
  block.I_r_IO = Vector3(0.3, -0.2, 0.5);
  block.half_extents = Vector3(1.0, 0.5, 0.25);
  block.mu = mu;
  env.obstacles.push_back(block);
  ContactBox box;
  box.body = "box";
  box.half_extents = Vector3::Constant(a / 2);
  env.boxes.push_back(box);
  RigidContactStepper stepper(m, env, tight());
  const Vector3 n = block.C_IO.col(2);  // the top face's normal
  Eigen::VectorXd q = pose(block.I_r_IO + n * (0.25 + a / 2), block.C_IO);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(6);
  const Eigen::VectorXd q0 = q, tau = Eigen::VectorXd::Zero(6);
  for (int k = 0; k < 2000; ++k) {
    ASSERT_TRUE(stepper.step(q, u, tau, 1e-3));
    ASSERT_TRUE(stepper.report().converged) << k;
  }
  EXPECT_EQ(stepper.report().active, 4);  // the four bottom corners
  const double slip = (q.head<3>() - q0.head<3>()).norm();
  test::record("obstacle_stick_slip_2s_m", slip);
  EXPECT_LT(slip, 1e-9);
  // and the ground's force is the weight
  Vector3 F = Vector3::Zero();
  for (const RigidContactPair& c : stepper.pairs()) F += c.I_F;
  EXPECT_LT((F - Vector3(0, 0, 2.0 * kG)).norm(), 1e-9 * 2.0 * kG);
}

// A frictionless ball slides off the edge of a platform (a world box) at v0: its centre turns
// about the edge until the normal force vanishes, at cos θ = (2 + v0²/(g r))/3 from the
// vertical (energy: v² = v0² + 2 g r (1 − cos θ); separation: g cos θ = v²/r). The contact
// normal is the edge's nearest-point normal, turning every step; the velocity-level scheme
// freezes it within a step (the centre hops off the circle by (v h)²/(2 r) and falls back), so
// the angle of the last contact force converges with h (recorded at 1 and 0.1 ms).
double edge_separation_angle(double h) {
  const double r = 0.1, v0 = 0.3;
  const Model m = sphere_body(1.0, r);
  Environment env;
  ContactObstacle platform;
  platform.name = "platform";
  platform.half_extents = Vector3(0.5, 0.5, 0.5);  // top face z = 0, edge at x = 0.5
  platform.I_r_IO = Vector3(0.0, 0.0, -0.5);
  platform.mu = 0.0;
  env.obstacles.push_back(platform);
  ContactSphere ball;
  ball.body = "ball";
  ball.radius = r;
  env.spheres.push_back(ball);
  RigidContactStepper stepper(m, env, tight());
  Eigen::VectorXd q = pose(Vector3(0.4, 0.0, r), Matrix3::Identity());
  Eigen::VectorXd u = Eigen::VectorXd::Zero(6);
  u[0] = v0;
  const Eigen::VectorXd tau = Eigen::VectorXd::Zero(6);
  // the angle of the last step with a contact force, once the ball has fallen below the edge
  double theta = -1.0;
  for (int k = 0; k < static_cast<int>(1.0 / h); ++k) {
    EXPECT_TRUE(stepper.step(q, u, tau, h));
    const Vector3 d = q.head<3>() - Vector3(0.5, 0.0, 0.0);  // centre from the edge
    if (d.z() < 0.0) break;
    if (stepper.pairs()[0].normal_force > 0.0) theta = std::atan2(d.x(), d.z());
  }
  const double expected = std::acos((2.0 + v0 * v0 / (kG * r)) / 3.0);
  return std::abs(theta - expected);
}

TEST(TimeStepping, FrictionlessBallLeavesAnEdgeAtTheAngleEnergyPredicts) {
  const double coarse = edge_separation_angle(1e-3), fine = edge_separation_angle(1e-4);
  test::record("edge_separation_angle_err_rad_dt_1ms", coarse);
  test::record("edge_separation_angle_err_rad_dt_0.1ms", fine);
  EXPECT_LT(fine, 0.02);
  EXPECT_LT(fine, 0.5 * coarse);  // converging
}

// A legged robot dropped passively (τ = 0) onto the ground, touching with its feet, knees and
// a box around its base: it lands, folds and comes to rest lying on its base. Its energy
// T + U_g never rises above the initial one nor at any step whose solves converged (the
// energy bound of TimeSteppingOptions; a step that stops short of its tolerance says so and
// is counted; a split-impulse correction whose lift would exceed it is withheld, counted),
// nothing sinks in by more than a millimetre and no impulse leaves its cone.
struct DropScene {
  std::string model, key;
  std::vector<std::string> sites;  // feet and knees
  std::string base;
  Vector3 base_half_extents;
  std::vector<double> posture;
};

void drop_robot(const DropScene& scene) {
  const Model& m = test::shared_model(scene.model);
  Environment env;
  env.planes.push_back(plane(0.0, 0.8));
  for (const std::string& f : scene.sites) {
    ContactPoint c;
    c.frame = f;
    env.points.push_back(c);
  }
  ContactBox box;
  box.body = scene.base;
  box.half_extents = scene.base_half_extents;
  env.boxes.push_back(box);
  RigidContactStepper stepper(m, env);
  Data d(m);
  Eigen::VectorXd q = neutral(m), u = Eigen::VectorXd::Zero(m.nv);
  for (int k = 0; k < 12; ++k) q[7 + k] = scene.posture[k];
  stepper.observe(q);
  double lowest = 1e9;
  for (const RigidContactPair& c : stepper.pairs()) lowest = std::min(lowest, c.gap);
  q[2] += 0.2 - lowest;  // the feet 20 cm above the ground
  const Eigen::VectorXd tau = Eigen::VectorXd::Zero(m.nv);
  auto energy = [&] { return kinetic_energy(m, d, q, u) + potential_energy(m, d, q); };
  const double E0 = energy();
  double E = E0, max_rise = 0, max_step_gain = 0, max_gain_unconverged = 0, max_pen = 0;
  double max_cone = 0, max_res = 0, removed = 0;
  int withheld = 0;
  int impacts = 0, unconverged = 0;
  for (int k = 0; k < 2000; ++k) {
    ASSERT_TRUE(stepper.step(q, u, tau, 1e-3)) << "step " << k;
    const double E1 = energy();
    const TimeStepReport& r = stepper.report();
    if (!r.converged) {
      max_gain_unconverged = std::max(max_gain_unconverged, E1 - E);
    } else {
      max_step_gain = std::max(max_step_gain, E1 - E);
    }
    withheld += r.correction_withheld;
    max_rise = std::max(max_rise, E1 - E0);
    EXPECT_NEAR(r.energy, E1, 1e-12 * E0) << "step " << k;  // the report's E⁺ is T + U_g
    E = E1;
    max_pen = std::max(max_pen, r.penetration);
    max_cone = std::max(max_cone, r.accuracy.cone_violation);
    max_res = std::max(max_res, r.accuracy.residual);
    removed += r.energy_removed;
    impacts += r.impacts;
    unconverged += !r.converged;
  }
  const std::string& key = scene.key;
  test::record(key + "_energy_rise_above_E0_J", max_rise);
  test::record(key + "_max_energy_gain_per_step_J", max_step_gain);
  test::record(key + "_max_energy_gain_unconverged_step_J", max_gain_unconverged);
  test::record(key + "_corrections_withheld_by_the_bound", withheld);
  test::record(key + "_energy_removed_by_the_bound_J", removed);
  test::record(key + "_energy_lost_J", E0 - E);
  test::record(key + "_max_penetration_m", max_pen);
  test::record(key + "_max_cone_violation", max_cone);
  test::record(key + "_max_solver_residual", max_res);
  test::record(key + "_unconverged_steps", unconverged);
  test::record(key + "_final_speed", u.norm());
  EXPECT_GT(impacts, 4);
  EXPECT_LT(max_rise, 1e-9 * E0);
  EXPECT_LT(max_step_gain, 1e-11 * E0);
  EXPECT_LE(unconverged, 5);
  EXPECT_LT(max_pen, 1e-3);
  EXPECT_LT(max_cone, 1e-12);
  EXPECT_LT(u.norm(), 1e-6);    // at rest
  EXPECT_GT(E0 - E, 0.5 * E0);  // the fall's energy went into the impacts and friction
}

TEST(TimeStepping, AnymalDroppedOnTheGroundComesToRest) {
  drop_robot({"anymal",
              "anymal_drop",
              {"LF_FOOT", "LH_FOOT", "RF_FOOT", "RH_FOOT", "LF_SHANK", "LH_SHANK", "RF_SHANK",
               "RH_SHANK"},
              "base",
              Vector3(0.3, 0.12, 0.1),
              {0, 0.4, -0.8, 0, -0.4, 0.8, 0, 0.4, -0.8, 0, -0.4, 0.8}});
}

TEST(TimeStepping, Solo12DroppedOnTheGroundComesToRest) {
  drop_robot({"solo12",
              "solo12_drop",
              {"FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT", "FL_LOWER_LEG", "FR_LOWER_LEG",
               "HL_LOWER_LEG", "HR_LOWER_LEG"},
              "base_link",
              Vector3(0.2, 0.1, 0.03),
              {0, 0.8, -1.6, 0, 0.8, -1.6, 0, -0.8, 1.6, 0, -0.8, 1.6}});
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
    if (!heavy_on_top) {
      EXPECT_EQ(unconverged, 0);
    }
    EXPECT_LE(unconverged, 5);
    EXPECT_LT(drift, 1e-6);
    EXPECT_NEAR(ground_force, total * kG, 1e-6 * total * kG);
  }
}

// A quadruped standing for 10 s under joint PD (the law on its 12 joints) on rigid feet: once
// it has settled (2 s) its feet do not move, without any Baumgarte stabilisation.
void stand_under_pd(const std::string& robot, const std::vector<std::string>& feet,
                    const std::vector<double>& posture, double kp, double kd) {
  const Model& m = test::shared_model(robot);
  Environment env;
  env.planes.push_back(plane(0.0, 0.8));
  for (const std::string& f : feet) {
    ContactPoint c;
    c.frame = f;
    env.points.push_back(c);
  }
  Eigen::VectorXd q0 = neutral(m);
  for (int k = 0; k < 12; ++k) q0[7 + k] = posture[k];
  {
    RigidContactStepper probe(m, env);
    probe.observe(q0);
    double lowest = 1e9;
    for (const RigidContactPair& c : probe.pairs()) lowest = std::min(lowest, c.gap);
    q0[2] -= lowest;  // feet on the ground
  }
  JointImpedanceGains g = JointImpedanceGains::uniform(m.nv, kp, kd);
  JointImpedanceController pd(m, g);
  pd.reference().set_point(q0);
  SimulationOptions o;
  o.contact_model = ContactModel::Rigid;
  o.dt = 1e-3;
  o.duration = 10.0;
  Simulator sim(m, pd, env, o);
  sim.reset(q0, Eigen::VectorXd::Zero(m.nv));
  Data d(m);
  std::vector<Vector3> at2(feet.size());
  double drift = 0;
  while (sim.t() < 10.0 - 1e-9) {
    ASSERT_EQ(sim.step(), RunStatus::Running) << sim.result().message;
    if (sim.steps() < 2000) continue;
    forward_kinematics(m, d, sim.q());
    for (std::size_t k = 0; k < feet.size(); ++k) {
      const Vector3 p = frame_placement(m, d, m.frame_id(feet[k])).r;
      if (sim.steps() == 2000) at2[k] = p;
      drift = std::max(drift, (p - at2[k]).norm());
    }
  }
  test::record(robot + "_stand_foot_drift_2_to_10s_m", drift);
  test::record(robot + "_stand_unconverged_steps", sim.result().contact_unconverged_steps);
  test::record(robot + "_stand_max_penetration_m", sim.result().contact_max_penetration);
  EXPECT_LT(drift, 1e-6);
  EXPECT_EQ(sim.result().contact_unconverged_steps, 0);
  EXPECT_LT(sim.result().contact_max_penetration, 1e-5);
  EXPECT_GT(sim.q()[2], 0.75 * q0[2]);  // standing, not lying
}

TEST(TimeStepping, Solo12StandsUnderJointPdWithoutFootDrift) {
  stand_under_pd("solo12", {"FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"},
                 {0, 0.8, -1.6, 0, 0.8, -1.6, 0, -0.8, 1.6, 0, -0.8, 1.6}, 5.0, 0.1);
}

TEST(TimeStepping, AnymalStandsUnderJointPdWithoutFootDrift) {
  stand_under_pd("anymal", {"LF_FOOT", "LH_FOOT", "RF_FOOT", "RH_FOOT"},
                 {0, 0.4, -0.8, 0, -0.4, 0.8, 0, 0.4, -0.8, 0, -0.4, 0.8}, 80.0, 2.0);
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
  ContactObstacle o;
  o.half_extents = Vector3(1, 1, 0);  // flat
  env.obstacles.push_back(o);
  EXPECT_THROW(RigidContactStepper(m, env), DomainError);
  env.obstacles[0].half_extents = Vector3(1, 1, 1);
  env.obstacles[0].C_IO = 2.0 * Matrix3::Identity();  // not a rotation
  EXPECT_THROW(RigidContactStepper(m, env), DomainError);
  env.obstacles[0].C_IO = Matrix3::Identity();
  env.obstacles[0].restitution = -0.1;
  EXPECT_THROW(RigidContactStepper(m, env), DomainError);
  env.obstacles.clear();
  RigidContactStepper stepper(m, env);
  Eigen::VectorXd q = pose(Vector3(0, 0, 1), Matrix3::Identity()), u = Eigen::VectorXd::Zero(6);
  EXPECT_THROW(stepper.step(q, u, Eigen::VectorXd::Zero(6), 0.0), DomainError);
  EXPECT_THROW(stepper.step(q, u, Eigen::VectorXd::Zero(3), 1e-3), SizeError);
}

}  // namespace
}  // namespace rodyn
