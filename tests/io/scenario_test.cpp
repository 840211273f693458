// Scenario files: parsing, the controller registry, and errors that name the field.

#include "rodyn/io/scenario.hpp"

#include <gtest/gtest.h>

#include <string>

#include "rodyn/core/error.hpp"
#include "rodyn/io/controller_registry.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

const std::string kModelsDir = RODYN_SHARED_MODELS_DIR;

std::string base_scenario(const std::string& extra) {
  return "model: double_pendulum.urdf\nduration: 0.1\ndt: 0.001\n" + extra;
}

// The message of the error `text` raises (empty when it loads).
std::string error_of(const std::string& text) {
  try {
    const Scenario sc = parse_scenario(text, "test.yaml", kModelsDir);
    (void)make_scenario_controller(sc);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// A test controller type whose gains must have nv entries.
class TestPd : public Controller {
 public:
  TestPd(const Model& model, const ConfigNode& c)
      : kp_(c.at("kp").as_vector(model.nv, "nv")), tau_(Eigen::VectorXd::Zero(model.nv)) {}
  const Eigen::VectorXd& compute(const RobotState& x) override {
    tau_ = -kp_.cwiseProduct(x.q);
    return tau_;
  }
  std::string name() const override { return "test_pd"; }
  Eigen::VectorXd kp_, tau_;
};

void register_test_pd() {
  register_controller_type(
      "test_pd",
      [](const SharedModel& m, const ConfigNode& c, const ConfigNode&) {
        c.check_keys({"type", "kp"});
        return std::unique_ptr<Controller>(new TestPd(*m, c));
      },
      "test-only PD");
}

TEST(Scenario, ExampleDoublePendulumSwingLoadsAndRuns) {
  Scenario sc =
      load_scenario(std::string(RODYN_SOURCE_DIR) + "/examples/sim/double_pendulum_swing.yaml");
  EXPECT_EQ(sc.name, "double_pendulum_swing");
  EXPECT_EQ(sc.model->nv, 2);
  EXPECT_EQ(sc.options.integrator, IntegratorType::RK4);
  EXPECT_DOUBLE_EQ(sc.options.duration, 10.0);
  EXPECT_FALSE(sc.options.joint_damping);
  EXPECT_DOUBLE_EQ(sc.q0[0], 1.2);
  EXPECT_DOUBLE_EQ(sc.u0[1], 3.0);
  sc.options.duration = 0.5;
  auto ctrl = make_scenario_controller(sc);
  EXPECT_EQ(ctrl->name(), "none");
  Simulator sim(sc.model, *ctrl, sc.environment, sc.options);
  sim.reset(sc.q0, sc.u0);
  const SimulationResult r = sim.run();
  EXPECT_EQ(r.status, RunStatus::Completed) << r.message;
  EXPECT_LT(r.energy_max_drift / std::abs(r.energy_initial), 1e-6);
}

// The rigid contact model: shapes, planes on bodies, restitution and solver settings reach
// the simulation options and the environment; misuse names the field.
TEST(Scenario, RigidContactEnvironmentIsParsedAndMisuseNamesTheField) {
  const Scenario sc = parse_scenario(base_scenario(R"(
environment:
  model: rigid
  planes:
    - {name: ground, normal: [0, 0, 1], mu: 0.7, restitution: 0.5}
    - {name: face, body: link2, point: [0, 0, 0.1], normal: [0, 0, 1], touches: [tip]}
  contacts: [{name: tip, body: link1}]
  spheres: [{body: link2, radius: 0.05}]
  boxes: [{name: block, body: link1, size: [0.1, 0.2, 0.3]}]
  obstacles:
    - {name: step, position: [1, 2, 3], rpy: [0, 0, 1.5707963267948966], size: [2, 4, 6], mu: 0.2}
  solver: {method: projected_gauss_seidel, cone: pyramid, tolerance: 1.0e-9, max_iterations: 50}
)"),
                                     "test.yaml", kModelsDir);
  EXPECT_EQ(sc.options.contact_model, ContactModel::Rigid);
  EXPECT_EQ(sc.options.rigid.solver.method, ContactSolverMethod::ProjectedGaussSeidel);
  EXPECT_EQ(sc.options.rigid.solver.cone, FrictionCone::Pyramid);
  EXPECT_DOUBLE_EQ(sc.options.rigid.solver.tolerance, 1e-9);
  EXPECT_EQ(sc.options.rigid.solver.max_iterations, 50);
  ASSERT_EQ(sc.environment.planes.size(), 2u);
  EXPECT_DOUBLE_EQ(sc.environment.planes[0].restitution, 0.5);
  EXPECT_EQ(sc.environment.planes[1].body, "link2");
  ASSERT_EQ(sc.environment.planes[1].touches.size(), 1u);
  EXPECT_EQ(sc.environment.planes[1].touches[0], "tip");
  ASSERT_EQ(sc.environment.spheres.size(), 1u);
  EXPECT_DOUBLE_EQ(sc.environment.spheres[0].radius, 0.05);
  ASSERT_EQ(sc.environment.boxes.size(), 1u);
  EXPECT_DOUBLE_EQ(sc.environment.boxes[0].half_extents.z(), 0.15);
  ASSERT_EQ(sc.environment.obstacles.size(), 1u);
  const ContactObstacle& o = sc.environment.obstacles[0];
  EXPECT_EQ(o.name, "step");
  EXPECT_TRUE(o.I_r_IO.isApprox(Vector3(1, 2, 3)));
  EXPECT_TRUE(o.half_extents.isApprox(Vector3(1, 2, 3)));
  EXPECT_DOUBLE_EQ(o.mu, 0.2);
  // yaw 90°: the box's x axis along the world's y (URDF rpy)
  EXPECT_LT((o.C_IO.col(0) - Vector3::UnitY()).norm(), 1e-15);

  EXPECT_TRUE(contains(
      error_of(base_scenario("environment: {spheres: [{body: link1, radius: 0.1}]}\n")), "rigid"));
  EXPECT_TRUE(contains(error_of(base_scenario("environment: {model: stiff}\n")), "penalty, rigid"));
  EXPECT_TRUE(contains(error_of(base_scenario("environment: {obstacles: [{position: [0, 0, 0], "
                                              "size: [1, 1, 1]}]}\n")),
                       "rigid"));
  EXPECT_TRUE(contains(error_of(base_scenario("environment: {model: rigid, obstacles: "
                                              "[{position: [0, 0, 0], size: [1, 0, 1]}]}\n")),
                       "size"));
  EXPECT_TRUE(contains(
      error_of(base_scenario("environment: {model: rigid, planes: [{body: nope}]}\n")), "nope"));
  EXPECT_TRUE(
      contains(error_of(base_scenario("environment: {model: rigid, planes: [{restitution: 2}]}\n")),
               "restitution"));
  EXPECT_TRUE(
      contains(error_of(base_scenario("environment: {model: rigid, solver: {method: newton}}\n")),
               "newton"));
}

TEST(Scenario, EnvironmentAndOptionsAreParsed) {
  const Scenario sc = parse_scenario(base_scenario(R"(
integrator: implicit_euler
controller: {type: gravity_compensation}
options: {position_limits: true, limit_stiffness: 50, effort_limits: false, gravity: [0, 0, -3]}
environment:
  mu: 0.3
  planes:
    - {name: wall, point: [0.2, 0, 0], normal: [-2, 0, 0], stiffness: 1e5, friction: stick_slip}
  contacts:
    - {frame: link2, offset: [0, 0, 0.1], name: tip}
  sensor_frame: link2
)"),
                                     "env.yaml", kModelsDir);
  ASSERT_EQ(sc.environment.planes.size(), 1u);
  const ContactPlane& p = sc.environment.planes[0];
  EXPECT_EQ(p.name, "wall");
  EXPECT_DOUBLE_EQ(p.I_n.x(), -1.0);  // normalized
  EXPECT_DOUBLE_EQ(p.stiffness, 1e5);
  EXPECT_DOUBLE_EQ(p.mu, 0.3);  // environment-wide default
  EXPECT_EQ(p.friction, FrictionModel::StickSlip);
  ASSERT_EQ(sc.environment.points.size(), 1u);
  EXPECT_EQ(sc.environment.points[0].name, "tip");
  EXPECT_EQ(sc.controller_type, "gravity_compensation");
  EXPECT_TRUE(sc.options.position_limits);
  EXPECT_DOUBLE_EQ(sc.options.limit_stiffness, 50.0);
  EXPECT_DOUBLE_EQ(sc.model->gravity.z(), -3.0);
  EXPECT_EQ(sc.options.integrator, IntegratorType::ImplicitEuler);
}

TEST(Scenario, GravityCompensationHoldsThePendulum) {
  Scenario sc = parse_scenario(base_scenario("controller: {type: gravity_compensation}\n"
                                             "initial: {q: [0.7, -0.4]}\n"
                                             "options: {joint_damping: false}\n"),
                               "gc.yaml", kModelsDir);
  auto ctrl = make_scenario_controller(sc);
  Simulator sim(sc.model, *ctrl, sc.environment, sc.options);
  sim.reset(sc.q0, sc.u0);
  ASSERT_EQ(sim.run().status, RunStatus::Completed);
  EXPECT_LT((sim.q() - sc.q0).norm(), 1e-9);
}

TEST(Scenario, ErrorsNameTheField) {
  register_test_pd();
  struct Case {
    std::string text, expect1, expect2;
  };
  const std::vector<Case> cases = {
      {"model: nowhere.urdf\nduration: 1\n", "test.yaml:1: model", "nowhere.urdf"},
      {"duration: 1\n", "'model' is missing", ""},
      {"model: double_pendulum.urdf\n", "'duration' is missing", ""},
      {base_scenario("controller: {type: pid9}\n"), "controller.type",
       "known: computed_torque, gravity_compensation"},
      {base_scenario("controller: {type: test_pd, kp: [1, 2, 3]}\n"), "controller.kp",
       "expected 2 values (nv), got 3"},
      {base_scenario("controller: {type: test_pd, kd: 1, kp: 1}\n"), "unknown field 'kd'", "kp"},
      {base_scenario("initial: {q: [1, 2, 3]}\n"), "initial.q", "expected 2 values (nq), got 3"},
      {base_scenario("initial: {q: {elbow: 1}}\n"), "unknown coordinate 'elbow'", "joint1, joint2"},
      {base_scenario("integrator: rk45\n"), "integrator", "rk4"},
      {"model: double_pendulum.urdf\nduration: 1\ndt: -0.01\n", "test.yaml:3: dt", "> 0"},
      {"model: double_pendulum.urdf\nduration: 0.01\ndt: 0.1\n", "dt", "longer than the duration"},
      {base_scenario("optoins: {}\n"), "unknown field 'optoins'", "options"},
      {base_scenario("environment: {contacts: [{frame: hand}]}\n"), "environment.contacts[0].frame",
       "hand"},
      {base_scenario("environment: {planes: [{normal: [0, 0, 0]}]}\n"),
       "environment.planes[0].normal", "non-zero"},
      {base_scenario("environment: {planes: [{friction: sticky}]}\n"), "friction", "stick_slip"},
      {base_scenario("options: {joint_damping: maybe}\n"), "options.joint_damping",
       "true or false"},
      {base_scenario("base: wobbly\n"), "base", "'fixed' or 'floating'"},
      {"model: [oops\n", "test.yaml", "malformed YAML"},
  };
  for (const Case& c : cases) {
    const std::string msg = error_of(c.text);
    EXPECT_TRUE(contains(msg, c.expect1)) << "input:\n" << c.text << "message: " << msg;
    EXPECT_TRUE(contains(msg, c.expect2)) << "input:\n" << c.text << "message: " << msg;
  }
}

TEST(Scenario, RegistryListsBuiltinsAndRejectsUnknownNames) {
  bool none = false, gc = false;
  for (const auto& t : controller_types()) {
    none = none || t.first == "none";
    gc = gc || t.first == "gravity_compensation";
  }
  EXPECT_TRUE(none);
  EXPECT_TRUE(gc);
  const Model model = load_urdf(test::shared_model_path("double_pendulum"));
  EXPECT_THROW(make_controller("no_such_type", model), NameError);
}

TEST(Scenario, FloatingBaseScenarioUsesSevenCoordinateBase) {
  const Scenario sc = parse_scenario(
      "model: solo12.urdf\nbase: floating\nduration: 0.01\n"
      "initial: {q: {root_joint.z: 0.5}}\n",
      "solo.yaml", kModelsDir);
  EXPECT_TRUE(sc.model->floating_base);
  EXPECT_EQ(sc.q0.size(), sc.model->nv + 1);
  EXPECT_DOUBLE_EQ(sc.q0[2], 0.5);
}


TEST(Scenario, VariationalIntegratorIsNamedAndRefusedForAFloatingBase) {
  Scenario sc = load_scenario(std::string(RODYN_SOURCE_DIR) +
                              "/examples/sim/double_pendulum_variational.yaml");
  EXPECT_EQ(sc.options.integrator, IntegratorType::Variational);
  sc.options.duration = 10.0;
  auto ctrl = make_scenario_controller(sc);
  Simulator sim(sc.model, *ctrl, sc.environment, sc.options);
  sim.reset(sc.q0, sc.u0);
  const SimulationResult r = sim.run();
  ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
  EXPECT_LT(r.energy_max_drift / std::abs(r.energy_initial), 0.1);
  EXPECT_EQ(parse_scenario(base_scenario("integrator: symplectic\n"), "test.yaml", kModelsDir)
                .options.integrator,
            IntegratorType::Variational);
  const std::string e =
      error_of("model: solo12.urdf\nbase: floating\nduration: 0.01\nintegrator: variational\n");
  EXPECT_TRUE(contains(e, "integrator")) << e;
  EXPECT_TRUE(contains(e, "fixed-base models only")) << e;
}

}  // namespace
}  // namespace rodyn

namespace rodyn {
namespace {

// A model with a massless finger chain (M singular): the run stops with the joint named,
// never with NaN; `options.armature` (a number or a per-joint map) makes it simulable.
TEST(Scenario, SingularMassMatrixStopsTheRunAndArmatureFixesIt) {
  const std::string dir = std::string(RODYN_TEST_DATA_DIR) + "/models";
  const std::string head =
      "model: massless_gripper.urdf\nduration: 0.2\ndt: 0.001\nintegrator: rk4\n"
      "initial: {q: [0.3, 0.2, 0.01]}\n";
  {
    Scenario sc = parse_scenario(head, "singular.yaml", dir);
    EXPECT_EQ(sc.model->warnings.size(), 2u);
    auto ctrl = make_scenario_controller(sc);
    Simulator sim(sc.model, *ctrl, sc.environment, sc.options);
    sim.reset(sc.q0, sc.u0);
    const SimulationResult r = sim.run();
    EXPECT_EQ(r.status, RunStatus::Failed);
    EXPECT_NE(r.message.find("singular articulated inertia at joint 'grip'"), std::string::npos)
        << r.message;
    EXPECT_NE(r.message.find("t = 0"), std::string::npos) << r.message;
  }
  for (const char* armature :
       {"options: {armature: 0.001}\n", "options: {armature: {wrist: 0.001, grip: 0.001}}\n"}) {
    Scenario sc = parse_scenario(head + armature, "armature.yaml", dir);
    EXPECT_DOUBLE_EQ(sc.model->armature[sc.model->idx_v[sc.model->joint_id("grip")]], 0.001);
    auto ctrl = make_scenario_controller(sc);
    Simulator sim(sc.model, *ctrl, sc.environment, sc.options);
    sim.reset(sc.q0, sc.u0);
    const SimulationResult r = sim.run();
    EXPECT_EQ(r.status, RunStatus::Completed) << r.message;
    EXPECT_TRUE(sim.q().allFinite());
    // passive: energy (with the armature's ½ a u²) is conserved by RK4 to high accuracy
    EXPECT_LT(r.energy_max_drift, 1e-6 * std::max(1.0, std::abs(r.energy_initial))) << armature;
  }
  EXPECT_NE(error_of("model: " + dir +
                     "/massless_gripper.urdf\nduration: 1\n"
                     "options: {armature: {nope: 0.1}}\n")
                .find("unknown joint 'nope'"),
            std::string::npos);
  EXPECT_NE(error_of("model: " + dir +
                     "/massless_gripper.urdf\nduration: 1\n"
                     "options: {armature: -1}\n")
                .find("armature"),
            std::string::npos);
}

}  // namespace
}  // namespace rodyn

namespace rodyn {
namespace {

// One Model per run: the simulator and the scenario's controller read the scenario's model
// (same object, one gravity), and a null model is a typed error.
TEST(Scenario, SimulatorAndControllerShareOneModel) {
  Scenario sc =
      load_scenario(std::string(RODYN_SOURCE_DIR) + "/examples/sim/panda_pd_gravity.yaml");
  const long before = sc.model.use_count();
  std::unique_ptr<Controller> ctrl = make_scenario_controller(sc);
  Simulator sim(sc.model, *ctrl, sc.environment, sc.options);
  EXPECT_EQ(&sim.model(), sc.model.get());
  EXPECT_EQ(sc.model.use_count(), before + 2);  // the plant and the controller hold it
  EXPECT_THROW(Simulator(SharedModel(), *ctrl), StateError);
}

}  // namespace
}  // namespace rodyn
