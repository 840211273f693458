// Simulator: energy behaviour of the integrators, contacts, friction, saturation, limits,
// divergence reports, logs, and the allocation-free stepping loop.

#include "rodyn/sim/simulator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/nonlinear_effects.hpp"
#include "rodyn/model/builder.hpp"
#include "rodyn/model/configuration.hpp"
#include "rodyn/model/urdf.hpp"
#include "support/no_alloc.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

// ---- test-local controllers -----------------------------------------------------------------

class ZeroController : public Controller {
 public:
  explicit ZeroController(int nv) : tau_(Eigen::VectorXd::Zero(nv)) {}
  const Eigen::VectorXd& compute(const RobotState&) override { return tau_; }
  std::string name() const override { return "zero"; }

 private:
  Eigen::VectorXd tau_;
};

// Constant generalized force.
class ConstantController : public Controller {
 public:
  explicit ConstantController(Eigen::VectorXd tau) : tau_(std::move(tau)) {}
  const Eigen::VectorXd& compute(const RobotState&) override { return tau_; }
  std::string name() const override { return "constant"; }
  Eigen::VectorXd tau_;
};

// τ = Kp (q* − q) − Kd u on 1-dof joints (fixed base), reports "error" = ‖q* − q‖.
class JointPd : public Controller {
 public:
  JointPd(Eigen::VectorXd q_ref, double kp, double kd)
      : q_ref_(std::move(q_ref)), kp_(kp), kd_(kd), tau_(q_ref_.size()) {}
  const Eigen::VectorXd& compute(const RobotState& x) override {
    tau_ = kp_ * (q_ref_ - x.q) - kd_ * x.u;
    err_ = (q_ref_ - x.q).norm();
    return tau_;
  }
  std::string name() const override { return "test_pd"; }
  void diagnostic_specs(std::vector<DiagnosticSpec>& out) const override {
    out.push_back({"error", DiagnosticKind::TrackingError, "rad"});
  }
  void diagnostic_values(Eigen::Ref<Eigen::VectorXd> out) const override { out[0] = err_; }

 private:
  Eigen::VectorXd q_ref_;
  double kp_, kd_, err_ = 0.0;
  Eigen::VectorXd tau_;
};

// Returns a τ of the wrong size.
class BadSizeController : public Controller {
 public:
  const Eigen::VectorXd& compute(const RobotState&) override { return tau_; }
  std::string name() const override { return "bad_size"; }
  Eigen::VectorXd tau_ = Eigen::VectorXd::Zero(1);
};

// ---- models ---------------------------------------------------------------------------------

Model double_pendulum() { return load_urdf(test::shared_model_path("double_pendulum")); }

// A block of mass m on two prismatic joints (x then z); the contact point is its origin.
Model slider_xz(double m) {
  ModelBuilder b("slider_xz");
  const int bx = b.add_joint(0, JointType::Prismatic, "x", Transform::Identity(), Vector3::UnitX(),
                             "carriage", SpatialInertia());
  b.add_joint(bx, JointType::Prismatic, "z", Transform::Identity(), Vector3::UnitZ(), "block",
              SpatialInertia::from_com(m, Vector3::Zero(), 0.01 * Matrix3::Identity()));
  return b.build();
}

// A free-flying body of mass m (inertia diag(I)) — floating base.
Model free_body(double m, const Vector3& I) {
  ModelBuilder b("free_body");
  b.add_joint(0, JointType::FreeFlyer, "root_joint", Transform::Identity(), Vector3::UnitZ(),
              "body", SpatialInertia::from_com(m, Vector3::Zero(), I.asDiagonal()));
  return b.build();
}

Environment ground(double k, double d, double mu, FrictionModel fm, const std::string& link) {
  Environment env;
  ContactPlane p;
  p.name = "ground";
  p.stiffness = k;
  p.damping = d;
  p.mu = mu;
  p.friction = fm;
  env.planes.push_back(p);
  ContactPoint c;
  c.name = "foot";
  c.body = link;
  env.points.push_back(c);
  return env;
}

Eigen::VectorXd pendulum_q0() { return Eigen::Vector2d(1.2, -0.7); }

// Max |E − E₀| over t ∈ (t0, t1] of a passive run logged in memory.
double max_drift(const MemoryLogger& log, double E0, double t0, double t1) {
  const int it = log.column("t"), ie = log.column("energy");
  double d = 0.0;
  for (const auto& r : log.rows)
    if (r[it] > t0 && r[it] <= t1 + 1e-12) d = std::max(d, std::abs(r[ie] - E0));
  return d;
}

// ---- energy --------------------------------------------------------------------------------

TEST(Simulator, Rk4EnergyDriftOfFreeDoublePendulumOver10sIsTiny) {
  const Model model = double_pendulum();
  ZeroController ctrl(model.nv);
  SimulationOptions o;
  o.dt = 1e-3;
  o.duration = 10.0;
  o.integrator = IntegratorType::RK4;
  o.joint_damping = false;
  Simulator sim(model, ctrl, {}, o);
  // falls from near the upright position: chaotic, link speeds up to ~50 rad/s
  sim.reset(pendulum_q0(), Eigen::Vector2d(0.0, 3.0));
  const double E0 = sim.energy();
  const SimulationResult r = sim.run();
  ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
  EXPECT_EQ(r.steps, 10000);
  EXPECT_TRUE(r.passive);
  const double rel = r.energy_max_drift / std::abs(E0);
  EXPECT_LT(rel, 5e-6) << "max |E − E0| / |E0| = " << rel;
  RecordProperty("rk4_relative_energy_drift_chaotic", std::to_string(rel));
  // a regular swing below the pivot
  sim.reset(Eigen::Vector2d(2.9, 0.3), Eigen::Vector2d::Zero());
  const double E1 = sim.energy();
  const SimulationResult r1 = sim.run();
  ASSERT_EQ(r1.status, RunStatus::Completed) << r1.message;
  const double rel1 = r1.energy_max_drift / std::abs(E1);
  EXPECT_LT(rel1, 1e-9) << rel1;
  RecordProperty("rk4_relative_energy_drift_swing", std::to_string(rel1));
}

// A simple pendulum (constant M): the velocity form of symplectic Euler is then exactly the
// symplectic Euler of H(q, p), so its energy error stays bounded.
Model simple_pendulum() {
  ModelBuilder b("pendulum");
  b.add_joint(0, JointType::Revolute, "hinge", Transform::Identity(), Vector3::UnitX(), "rod",
              SpatialInertia::from_com(1.0, Vector3(0, 0, -0.5), 1e-3 * Matrix3::Identity()));
  return b.build();
}

// Max |E − E₀| over the first and the second half of a 10 s passive run.
std::pair<double, double> half_drifts(const Model& model, IntegratorType type,
                                      const Eigen::VectorXd& q0, double& E0) {
  ZeroController ctrl(model.nv);
  SimulationOptions o;
  o.dt = 1e-3;
  o.duration = 10.0;
  o.integrator = type;
  o.joint_damping = false;
  o.energy_check = false;
  Simulator sim(model, ctrl, {}, o);
  sim.reset(q0, Eigen::VectorXd::Zero(model.nv));
  E0 = sim.energy();
  MemoryLogger log;
  EXPECT_EQ(sim.run(log).status, RunStatus::Completed);
  return {max_drift(log, E0, 0.0, 5.0), max_drift(log, E0, 5.0, 10.0)};
}

TEST(Simulator, SymplecticEulerEnergyErrorBoundedNotGrowing) {
  const Model model = simple_pendulum();
  double E0 = 0.0;
  const Eigen::VectorXd q0 = Eigen::VectorXd::Constant(1, 2.0);  // large swing
  const auto se = half_drifts(model, IntegratorType::SemiImplicitEuler, q0, E0);
  EXPECT_LT(se.first / std::abs(E0), 1e-2);
  EXPECT_LT(se.second, 1.05 * se.first) << "[0,5] s " << se.first << " J, [5,10] s " << se.second;
  RecordProperty("symplectic_euler_relative_energy_error",
                 std::to_string(se.second / std::abs(E0)));
  // explicit Euler with the same step: the error grows steadily
  const auto ee = half_drifts(model, IntegratorType::ExplicitEuler, q0, E0);
  EXPECT_GT(ee.second, 1.5 * ee.first);
  EXPECT_GT(ee.second, 10.0 * se.second);
}

TEST(Simulator, SymplecticEulerOnDoublePendulumIsFirstOrder) {
  // configuration-dependent M: the velocity form is no longer symplectic; its energy error is
  // O(h) (documented in integrator.hpp): halving dt halves it
  const Model model = double_pendulum();
  ZeroController ctrl(model.nv);
  double drift[2];
  double E0 = 0.0;
  for (int i = 0; i < 2; ++i) {
    SimulationOptions o;
    o.dt = i == 0 ? 1e-3 : 5e-4;
    o.duration = 5.0;
    o.joint_damping = false;
    Simulator sim(model, ctrl, {}, o);
    sim.reset(Eigen::Vector2d(2.9, 0.3), Eigen::Vector2d::Zero());  // swinging below the pivot
    E0 = sim.energy();
    drift[i] = sim.run().energy_max_drift;
  }
  EXPECT_LT(drift[0] / std::abs(E0), 5e-3);
  EXPECT_NEAR(drift[0] / drift[1], 2.0, 0.3);
}

TEST(Simulator, DampingOnlyRemovesEnergy) {
  const Model model = double_pendulum();  // URDF damping 0.05 N·m·s/rad
  ZeroController ctrl(model.nv);
  SimulationOptions o;
  o.duration = 3.0;
  o.integrator = IntegratorType::RK4;
  Simulator sim(model, ctrl, {}, o);
  sim.reset(pendulum_q0(), Eigen::Vector2d::Zero());
  const double E0 = sim.energy();
  const SimulationResult r = sim.run();
  ASSERT_EQ(r.status, RunStatus::Completed);
  EXPECT_FALSE(r.passive);
  EXPECT_LT(r.energy_final, E0 - 1e-3);
  EXPECT_LT(r.energy_max_gain, 1e-9);
}

TEST(Simulator, Rk4OnFreeFlyerConservesEnergyAndStaysOnManifold) {
  // torque-free asymmetric body spinning near its intermediate axis (tumbling): exercises the
  // RKMK4 quaternion update; momentum in world axes must be conserved too
  Model model = free_body(2.0, Vector3(0.1, 0.2, 0.3));
  model.gravity.setZero();  // the model's gravity is the run's
  ZeroController ctrl(model.nv);
  SimulationOptions o;
  o.dt = 1e-3;
  o.duration = 5.0;
  o.integrator = IntegratorType::RK4;
  Simulator sim(model, ctrl, {}, o);
  Eigen::VectorXd u0(6);
  u0 << 0.3, -0.2, 0.1, 0.05, 4.0, 0.05;
  sim.reset(neutral(model), u0);
  const double E0 = sim.energy();
  const SimulationResult r = sim.run();
  ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
  EXPECT_LT(r.energy_max_drift / E0, 1e-8);
  EXPECT_NEAR(sim.q().segment<4>(3).norm(), 1.0, 1e-14);
  // linear motion: I_r = v t exactly
  EXPECT_NEAR(sim.q()[0], 0.3 * 5.0, 1e-9);
  EXPECT_NEAR(sim.q()[1], -0.2 * 5.0, 1e-9);
}

// ---- contacts ------------------------------------------------------------------------------

TEST(Simulator, MassOnPlaneSettlesToSpringEquilibrium) {
  const double m = 2.0, k = 1e4;
  const Model model = free_body(m, Vector3(0.01, 0.01, 0.01));
  ZeroController ctrl(model.nv);
  SimulationOptions o;
  o.dt = 1e-3;
  o.duration = 3.0;
  o.integrator = IntegratorType::SemiImplicitEuler;
  Simulator sim(model, ctrl,
                ground(k, 2.0 * std::sqrt(k * m), 0.5, FrictionModel::Regularized, "body"), o);
  Eigen::VectorXd q0 = neutral(model);
  q0[2] = 0.05;  // 5 cm above the ground
  sim.reset(q0, Eigen::VectorXd::Zero(6));
  const SimulationResult r = sim.run();
  ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
  const double pen = sim.contacts()[0].penetration;
  const double expected = m * 9.81 / k;
  EXPECT_NEAR(pen, expected, 1e-6 * expected + 1e-9) << "pen " << pen << " vs m g / k " << expected;
  EXPECT_NEAR(sim.contact_wrench()[2], m * 9.81, 1e-6);
  EXPECT_LT(r.energy_max_gain, 1e-9);  // the contact is passive
}

TEST(Simulator, ImplicitEulerStableOnStiffContactWhereExplicitEulerBlowsUp) {
  // k = 1e7 N/m on 1 kg: ω = 3162 rad/s, ω h = 3.2 with h = 1 ms
  // pressed on the ground by 100 N on top of its weight
  const double m = 1.0, k = 1e7, F = 100.0;
  const Model model = slider_xz(m);
  ConstantController ctrl(Eigen::Vector2d(0.0, -F));
  SimulationOptions o;
  o.dt = 1e-3;
  o.duration = 1.0;
  const Environment env = ground(k, 10.0, 0.5, FrictionModel::Regularized, "block");
  Eigen::VectorXd q0(2);
  q0 << 0.0, 0.01;

  o.integrator = IntegratorType::ExplicitEuler;
  Simulator ee(model, ctrl, env, o);
  ee.reset(q0, Eigen::Vector2d(0.2, 0.0));
  const SimulationResult re = ee.run();
  EXPECT_EQ(re.status, RunStatus::Diverged);
  EXPECT_NE(re.message.find("t = "), std::string::npos) << re.message;
  EXPECT_NE(re.message.find("explicit_euler"), std::string::npos) << re.message;
  RecordProperty("explicit_euler_stop", re.message);

  o.integrator = IntegratorType::ImplicitEuler;
  Simulator ie(model, ctrl, env, o);
  ie.reset(q0, Eigen::Vector2d(0.2, 0.0));
  const SimulationResult ri = ie.run();
  ASSERT_EQ(ri.status, RunStatus::Completed) << ri.message;
  EXPECT_NEAR(ie.contacts()[0].penetration, (m * 9.81 + F) / k, 1e-6 * (m * 9.81 + F) / k);
  EXPECT_LT(std::abs(ie.u()[0]), 1e-3);  // friction stopped the sliding
}

// Block pushed along x with F; returns the friction force in the log once sliding.
struct PushResult {
  double friction_x, normal, accel, x_end;
};
PushResult push_block(double F, FrictionModel fm, IntegratorType integ) {
  const double m = 1.0, k = 1e5, mu = 0.4;
  const Model model = slider_xz(m);
  ConstantController ctrl(Eigen::Vector2d(F, 0.0));
  SimulationOptions o;
  o.dt = 5e-4;
  o.duration = 1.0;
  o.integrator = integ;
  Environment env = ground(k, 2.0 * std::sqrt(k * m), mu, fm, "block");
  Simulator sim(model, ctrl, env, o);
  Eigen::VectorXd q0(2);
  q0 << 0.0, -m * 9.81 / k;  // at the spring equilibrium
  sim.reset(q0, Eigen::Vector2d::Zero());
  // let it settle 0.5 s, measure over the last 0.5 s
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(sim.step(), RunStatus::Running);
  const double x1 = sim.q()[0], v1 = sim.u()[0];
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(sim.step(), RunStatus::Running);
  PushResult r;
  r.friction_x = sim.contacts()[0].I_F.x();
  r.normal = sim.contacts()[0].normal_force;
  r.accel = (sim.u()[0] - v1) / 0.5;
  r.x_end = sim.q()[0] - x1 + 0.0 * x1;
  r.x_end = sim.q()[0];
  return r;
}

TEST(Simulator, PushedBlockSlidesWithCoulombForceMuFn) {
  const double mu = 0.4, m = 1.0, g = 9.81, F = 6.0;  // F > μ m g = 3.92 N
  for (FrictionModel fm : {FrictionModel::Regularized, FrictionModel::StickSlip}) {
    const PushResult r = push_block(F, fm, IntegratorType::SemiImplicitEuler);
    EXPECT_NEAR(r.normal, m * g, 1e-6 * m * g) << to_string(fm);
    EXPECT_NEAR(r.friction_x, -mu * r.normal, 1e-6 * mu * r.normal) << to_string(fm);
    EXPECT_NEAR(r.accel, (F - mu * m * g) / m, 1e-4) << to_string(fm);
  }
}

TEST(Simulator, BlockBelowFrictionConeSticks) {
  const double F = 2.0;  // < μ m g = 3.92 N
  const PushResult ss = push_block(F, FrictionModel::StickSlip, IntegratorType::SemiImplicitEuler);
  EXPECT_LT(std::abs(ss.x_end), 1e-3);  // anchor spring: F / k_t = 0.2 mm
  EXPECT_NEAR(ss.friction_x, -F, 1e-6);
  const PushResult rg = push_block(F, FrictionModel::Regularized, IntegratorType::ImplicitEuler);
  EXPECT_NEAR(rg.friction_x, -F, 1e-6);  // static balance
  EXPECT_LT(std::abs(rg.accel), 1e-6);   // creeping at constant small speed only
}

TEST(Simulator, ContactWrenchIsReportedToTheController) {
  const double m = 2.0, k = 1e4;
  const Model model = free_body(m, Vector3(0.01, 0.01, 0.01));
  struct Probe : Controller {
    Eigen::VectorXd tau = Eigen::VectorXd::Zero(6);
    Vector6 seen = Vector6::Zero();
    const Eigen::VectorXd& compute(const RobotState& x) override {
      seen = x.I_F_contact;
      return tau;
    }
    std::string name() const override { return "probe"; }
  } probe;
  SimulationOptions o;
  o.duration = 2.0;
  Simulator sim(model, probe,
                ground(k, 2.0 * std::sqrt(k * m), 0.5, FrictionModel::Regularized, "body"), o);
  Eigen::VectorXd q0 = neutral(model);
  q0[0] = 0.5;  // moment arm about the world origin: (0.5, 0, ·) × (0, 0, F)
  q0[2] = -m * 9.81 / k;
  sim.reset(q0, Eigen::VectorXd::Zero(6));
  sim.run();
  EXPECT_NEAR(probe.seen[2], m * 9.81, 1e-6);
  EXPECT_NEAR(probe.seen[4], -0.5 * m * 9.81, 1e-6);  // T_y = r_z F_x − r_x F_z
}

// ---- actuators and joints ------------------------------------------------------------------

TEST(Simulator, EffortSaturationRespectedAndLogged) {
  Model model = double_pendulum();
  model.effort_limit.setConstant(0.05);  // below the gravity torque at q0
  JointPd ctrl(Eigen::Vector2d(0.0, 0.0), 20.0, 1.0);
  SimulationOptions o;
  o.duration = 1.0;
  Simulator sim(model, ctrl, {}, o);
  sim.reset(pendulum_q0(), Eigen::Vector2d::Zero());
  MemoryLogger log;
  const SimulationResult r = sim.run(log);
  ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
  EXPECT_LE(r.max_abs_tau, 0.05);
  EXPECT_GT(r.saturation_time, 0.0);
  const int isat = log.column("sat:joint1"), itau = log.column("tau:joint1");
  ASSERT_GE(isat, 0);
  ASSERT_GE(itau, 0);
  int saturated_rows = 0;
  for (const auto& row : log.rows) {
    EXPECT_LE(std::abs(row[itau]), 0.05);
    if (row[isat] == 1.0) {
      ++saturated_rows;
      EXPECT_DOUBLE_EQ(std::abs(row[itau]), 0.05);
    }
  }
  EXPECT_GT(saturated_rows, 0);
  ASSERT_EQ(r.tracking.size(), 1u);
  EXPECT_EQ(r.tracking[0].name, "error");
  EXPECT_GT(r.tracking[0].max_abs, 0.0);
}

TEST(Simulator, JointLimitSpringsKeepQWithinLimitPlusSmallOvershoot) {
  Model model = double_pendulum();
  model.lower_position_limit << -0.5, -0.5;
  model.upper_position_limit << 0.5, 0.5;
  ZeroController ctrl(model.nv);
  SimulationOptions o;
  o.duration = 3.0;
  o.position_limits = true;
  o.integrator = IntegratorType::SemiImplicitEuler;
  Simulator sim(model, ctrl, {}, o);
  sim.reset(Eigen::Vector2d(0.45, 0.0), Eigen::Vector2d(3.0, 0.0));  // thrown into the limit
  MemoryLogger log;
  const SimulationResult r = sim.run(log);
  ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
  double overshoot = 0.0;
  const int i1 = log.column("q:joint1"), i2 = log.column("q:joint2");
  for (const auto& row : log.rows)
    for (int i : {i1, i2}) overshoot = std::max(overshoot, std::abs(row[i]) - 0.5);
  EXPECT_GT(overshoot, 0.0);  // it did hit the limit
  EXPECT_LT(overshoot, 0.05);  // auto k_l = m ω², ω = 0.3/dt: measured 0.030 rad at 3 rad/s impact
  EXPECT_LT(r.energy_max_gain, 1e-6);
  RecordProperty("limit_overshoot_rad", std::to_string(overshoot));
}

// ---- failures and logs ---------------------------------------------------------------------

TEST(Simulator, ControllerOfWrongSizeStopsWithMessage) {
  const Model model = double_pendulum();
  BadSizeController ctrl;
  Simulator sim(model, ctrl);
  MemoryLogger log;
  const SimulationResult r = sim.run(log);
  EXPECT_EQ(r.status, RunStatus::ControllerError);
  EXPECT_NE(r.message.find("bad_size"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("expected nv = 2"), std::string::npos) << r.message;
  EXPECT_EQ(log.rows.size(), 1u);
}

TEST(Simulator, InvalidOptionsAndNamesThrow) {
  const Model model = double_pendulum();
  ZeroController ctrl(model.nv);
  SimulationOptions o;
  o.dt = 0.0;
  EXPECT_THROW(Simulator(model, ctrl, {}, o), DomainError);
  Environment env = ground(1e4, 10, 0.5, FrictionModel::Regularized, "no_such_link");
  EXPECT_THROW(Simulator(model, ctrl, env, {}), NameError);
  Simulator sim(model, ctrl);
  EXPECT_THROW(sim.reset(Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(2)), SizeError);
}

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

TEST(Simulator, CsvLogHasEveryStep) {
  const Model model = double_pendulum();
  ZeroController ctrl(model.nv);
  SimulationOptions o;
  o.dt = 1e-3;
  o.duration = 0.25;
  Simulator sim(model, ctrl, {}, o);
  sim.reset(pendulum_q0(), Eigen::Vector2d::Zero());
  const std::string path = ::testing::TempDir() + "sim_every_step.csv";
  {
    CsvLogger log(path);
    const SimulationResult r = sim.run(log);
    ASSERT_EQ(r.status, RunStatus::Completed);
  }
  const std::vector<std::string> lines = read_lines(path);
  ASSERT_EQ(lines.size(), 1u + 251u);  // header + t = 0, 1 ms, ..., 250 ms
  EXPECT_EQ(lines[0].rfind("t,q:joint1,q:joint2,u:joint1,u:joint2,tau:joint1,tau:joint2", 0), 0u)
      << lines[0];
  EXPECT_EQ(lines[1].rfind("0,1.2,-0.7,", 0), 0u) << lines[1];
  EXPECT_EQ(lines.back().rfind("0.25,", 0), 0u) << lines.back();
  std::remove(path.c_str());
}

TEST(Simulator, CsvLogAfterDivergenceKeepsRowsUpToIt) {
  const Model model = slider_xz(1.0);
  ZeroController ctrl(model.nv);
  SimulationOptions o;
  o.dt = 1e-3;
  o.duration = 2.0;
  o.integrator = IntegratorType::ExplicitEuler;
  Simulator sim(model, ctrl, ground(1e7, 10.0, 0.0, FrictionModel::None, "block"), o);
  sim.reset(Eigen::Vector2d(0.0, 0.01), Eigen::Vector2d::Zero());
  const std::string path = ::testing::TempDir() + "sim_diverged.csv";
  SimulationResult r;
  {
    CsvLogger log(path, 10.0);  // rare periodic flushes: end() must flush
    r = sim.run(log);
    EXPECT_EQ(read_lines(path).size(), static_cast<std::size_t>(r.steps) + 2u);  // before closing
  }
  ASSERT_EQ(r.status, RunStatus::Diverged) << r.message;
  const std::vector<std::string> lines = read_lines(path);
  ASSERT_EQ(lines.size(), static_cast<std::size_t>(r.steps) + 2u);  // header + states 0..k
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.12g,", r.t_end);
  EXPECT_EQ(lines.back().rfind(buf, 0), 0u) << lines.back() << " vs t_end " << r.t_end;
  EXPECT_LT(r.t_end, 2.0);
  std::remove(path.c_str());
}

TEST(Simulator, StepDoesNotAllocate) {
  // fixed and floating base, every integrator, contacts (both friction models), limits,
  // damping and friction on
  Model pend = double_pendulum();
  pend.lower_position_limit << -0.5, -0.5;
  pend.upper_position_limit << 0.5, 0.5;
  pend.friction << 0.01, 0.01;
  pend.effort_limit << 0.1, 0.1;
  const Model body = free_body(1.0, Vector3(0.01, 0.02, 0.03));
  for (IntegratorType type : {IntegratorType::ExplicitEuler, IntegratorType::SemiImplicitEuler,
                              IntegratorType::RK4, IntegratorType::ImplicitEuler}) {
    for (FrictionModel fm : {FrictionModel::Regularized, FrictionModel::StickSlip}) {
      SCOPED_TRACE(std::string(to_string(type)) + " " + to_string(fm));
      {
        SCOPED_TRACE("double pendulum");
        JointPd ctrl(Eigen::Vector2d(0.3, 0.2), 5.0, 0.5);
        SimulationOptions o;
        o.integrator = type;
        o.position_limits = true;
        o.joint_friction = true;
        Environment env = ground(1e4, 50.0, 0.5, fm, "link2");
        env.planes[0].I_r_IO = Vector3(0, 0, 0.2);  // the link2 origin starts below it
        Simulator sim(pend, ctrl, env, o);
        sim.reset(Eigen::Vector2d(0.45, 0.1), Eigen::Vector2d(1.0, 0.0));
        sim.step();
        const test::NoAllocGuard guard;
        for (int i = 0; i < 5; ++i) sim.step();
      }
      {
        SCOPED_TRACE("free body");
        ZeroController ctrl(body.nv);
        SimulationOptions o;
        o.integrator = type;
        Simulator sim(body, ctrl, ground(1e4, 50.0, 0.5, fm, "body"), o);
        Eigen::VectorXd q0 = neutral(body);
        q0[2] = -1e-3;
        Eigen::VectorXd u0(6);
        u0 << 0.1, 0, 0, 0.5, 0.2, 0.1;
        sim.reset(q0, u0);
        sim.step();
        const test::NoAllocGuard guard;
        for (int i = 0; i < 5; ++i) EXPECT_EQ(sim.step(), RunStatus::Running);
      }
    }
  }
}

TEST(Simulator, NonFiniteInitialStateIsRejected) {
  const Model model = double_pendulum();
  ZeroController ctrl(model.nv);
  Simulator sim(model, ctrl);
  EXPECT_THROW(sim.reset(Eigen::Vector2d(NAN, 0.0), Eigen::Vector2d::Zero()), DomainError);
}

}  // namespace
}  // namespace rodyn
