// The variational (symplectic Euler in (q, p = M u)) integrator: its force term against the
// Lagrangian by finite differences, bounded energy error on the free double pendulum (100 s)
// and panda (10 s) next to the drifts of semi-implicit Euler and RK4, its order, its exact
// reduction to semi-implicit Euler for constant M, damping, free-flyer rejection, no allocation.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/coriolis.hpp"
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/dynamics/energy.hpp"
#include "rodyn/model/builder.hpp"
#include "rodyn/model/urdf.hpp"
#include "rodyn/sim/plant.hpp"
#include "rodyn/sim/simulator.hpp"
#include "support/closed_loop.hpp"
#include "support/no_alloc.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::sci;

class ConstantController : public Controller {
 public:
  explicit ConstantController(Eigen::VectorXd tau) : tau_(std::move(tau)) {}
  const Eigen::VectorXd& compute(const RobotState&) override { return tau_; }
  std::string name() const override { return "constant"; }

 private:
  Eigen::VectorXd tau_;
};

Model double_pendulum() { return load_urdf(test::shared_model_path("double_pendulum")); }

SimulationOptions passive_options(IntegratorType type, double dt, double T) {
  SimulationOptions o;
  o.dt = dt;
  o.duration = T;
  o.integrator = type;
  o.joint_damping = false;
  o.energy_check = false;
  return o;
}

// E(t_k) at every step of a run with τ = 0 (E[0] = E₀).
std::vector<double> energy_trace(const Model& model, const SimulationOptions& o,
                                 const Eigen::VectorXd& q0, const Eigen::VectorXd& u0) {
  ConstantController ctrl(Eigen::VectorXd::Zero(model.nv));
  Simulator sim(model, ctrl, {}, o);
  sim.reset(q0, u0);
  const long n = std::lround(o.duration / o.dt);
  std::vector<double> E;
  E.reserve(n + 1);
  E.push_back(sim.energy());
  for (long k = 0; k < n; ++k) {
    EXPECT_EQ(sim.step(), RunStatus::Running) << sim.result().message;
    if (sim.result().status != RunStatus::Running) break;
    E.push_back(sim.energy());
  }
  return E;
}

// max |E − E₀| over the steps with t ∈ [t0, t1].
double window_drift(const std::vector<double>& E, double dt, double t0, double t1) {
  double d = 0.0;
  for (std::size_t k = 0; k < E.size(); ++k) {
    const double t = dt * static_cast<double>(k);
    if (t >= t0 - 1e-12 && t <= t1 + 1e-12) d = std::max(d, std::abs(E[k] - E[0]));
  }
  return d;
}

// ---- the force term ------------------------------------------------------------------------

TEST(Variational, HalfVelocityQuadraticOfDMDqEqualsCoriolisTransposeTimesU) {
  // ½ uᵀ (∂M/∂q_k) u = (C(q,u)ᵀ u)_k, ∂M/∂q_k by central differences of CRBA
  std::mt19937_64 rng(31);
  double worst = 0.0;
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    if (m.floating_base) continue;
    Data d(m);
    for (int trial = 0; trial < 3; ++trial) {
      const test::State x = test::random_state(m, rng);
      const Eigen::VectorXd Ctu = coriolis_matrix(m, d, x.q, x.u).transpose() * x.u;
      Eigen::VectorXd fd(m.nv);
      for (int k = 0; k < m.nv; ++k) {
        const Eigen::MatrixXd dM =
            test::mass_matrix_rate(m, x.q, Eigen::VectorXd::Unit(m.nv, k), 1e-3);
        fd[k] = 0.5 * x.u.dot(dM * x.u);
      }
      const double e = test::rel_err(Ctu, fd);
      worst = std::max(worst, e);
      EXPECT_LT(e, 1e-7) << nm.name;
    }
  }
  RecordProperty("worst_rel_err", sci(worst));
}

TEST(Variational, SimulatorForceEqualsLagrangianGradientPlusTorque) {
  // f = τ − g + Cᵀu = τ + ∂ℒ/∂q at fixed u, ℒ = T − U_g, by central differences
  std::mt19937_64 rng(32);
  double worst = 0.0;
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    if (m.floating_base) continue;
    Data d(m);
    const test::State x = test::random_state(m, rng);
    Eigen::VectorXd tau(m.nv);
    for (int k = 0; k < m.nv; ++k) tau[k] = 0.1 * (k + 1);
    const SimulationOptions o = passive_options(IntegratorType::Variational, 1e-3, 1.0);
    JointPassiveForces passive;
    passive.damping = o.joint_damping;
    passive.friction = o.joint_friction;
    RobotPlant plant(m, {}, passive);  // the plant a Simulator integrates
    plant.set_tau(tau);
    Eigen::VectorXd f(m.nv);
    plant.variational_force(x.q, x.u, f, nullptr);
    Eigen::VectorXd fd(m.nv);
    const double eps = 1e-6;
    const auto lagrangian = [&](const Eigen::VectorXd& q) {
      return kinetic_energy(m, d, q, x.u) - potential_energy(m, d, q);
    };
    for (int k = 0; k < m.nv; ++k) {
      Eigen::VectorXd qp = x.q, qm = x.q;
      qp[k] += eps;
      qm[k] -= eps;
      fd[k] = tau[k] + (lagrangian(qp) - lagrangian(qm)) / (2 * eps);
    }
    const double e = test::rel_err(f, fd);
    worst = std::max(worst, e);
    EXPECT_LT(e, 1e-6) << nm.name;
  }
  RecordProperty("worst_rel_err", sci(worst));
}

// ---- energy ----------------------------------------------------------------------------------

TEST(Variational, EnergyErrorOnFreeDoublePendulumStaysBoundedOver100s) {
  const Model model = double_pendulum();
  const Eigen::VectorXd q0 = Eigen::Vector2d(1.2, -0.7), u0 = Eigen::Vector2d(0.0, 3.0);
  const double dt = 1e-3;
  const std::vector<double> Ev =
      energy_trace(model, passive_options(IntegratorType::Variational, dt, 100.0), q0, u0);
  const std::vector<double> Es =
      energy_trace(model, passive_options(IntegratorType::SemiImplicitEuler, dt, 100.0), q0, u0);
  const std::vector<double> Er =
      energy_trace(model, passive_options(IntegratorType::RK4, dt, 100.0), q0, u0);
  ASSERT_EQ(Ev.size(), 100001u);
  const double E0 = std::abs(Ev[0]);
  const double v_early = window_drift(Ev, dt, 0, 10), v_late = window_drift(Ev, dt, 90, 100);
  const double s_early = window_drift(Es, dt, 0, 10), s_late = window_drift(Es, dt, 90, 100);
  const double r_early = window_drift(Er, dt, 0, 10), r_late = window_drift(Er, dt, 90, 100);
  RecordProperty("E0", sci(Ev[0]));
  RecordProperty("variational_drift_0_10", sci(v_early));
  RecordProperty("variational_drift_90_100", sci(v_late));
  RecordProperty("semi_implicit_drift_0_10", sci(s_early));
  RecordProperty("semi_implicit_drift_90_100", sci(s_late));
  RecordProperty("rk4_drift_0_10", sci(r_early));
  RecordProperty("rk4_drift_90_100", sci(r_late));
  EXPECT_LT(v_early / E0, 0.1);       // O(h) error band of a first-order scheme
  EXPECT_LT(v_early, 0.2 * s_early);  // semi-implicit Euler: ~15× larger at the same step
  EXPECT_GT(r_late, 3.0 * r_early);   // RK4: tiny, but secular
  EXPECT_LT(v_late, 1.5 * v_early) << "[0,10] s " << v_early << " J, [90,100] s " << v_late;
}


// Panda falling from home under gravity, no damping (a violent flail, E₀ ≈ 85 J). The URDF's
// joint limits are kept as soft undamped (conservative) springs, k = 100 N·m/rad (N/m), and E
// includes their energy: without them the unlimited finger joints slide off to tens of metres
// and the run stops being a robot; with the default stiff springs (h ω_l = 0.3) every scheme's
// error is dominated by the impacts.
SimulationOptions panda_options(IntegratorType type) {
  SimulationOptions o = passive_options(type, 1e-3, 10.0);
  o.position_limits = true;
  o.limit_stiffness = 100.0;
  o.limit_damping = 0.0;
  return o;
}

TEST(Variational, EnergyErrorOnPandaWithGravityStaysBoundedOver10s) {
  const Model& model = test::panda();
  const Eigen::VectorXd q0 = test::panda_home(), u0 = Eigen::VectorXd::Zero(model.nv);
  const double dt = 1e-3;
  const std::vector<double> Ev =
      energy_trace(model, panda_options(IntegratorType::Variational), q0, u0);
  const std::vector<double> Es =
      energy_trace(model, panda_options(IntegratorType::SemiImplicitEuler), q0, u0);
  const std::vector<double> Er = energy_trace(model, panda_options(IntegratorType::RK4), q0, u0);
  ASSERT_EQ(Ev.size(), 10001u);
  const double v_early = window_drift(Ev, dt, 0, 5), v_late = window_drift(Ev, dt, 5, 10);
  const double s_early = window_drift(Es, dt, 0, 5), s_late = window_drift(Es, dt, 5, 10);
  const double r_early = window_drift(Er, dt, 0, 5), r_late = window_drift(Er, dt, 5, 10);
  RecordProperty("E0", sci(Ev[0]));
  RecordProperty("variational_drift_0_5", sci(v_early));
  RecordProperty("variational_drift_5_10", sci(v_late));
  RecordProperty("semi_implicit_drift_0_5", sci(s_early));
  RecordProperty("semi_implicit_drift_5_10", sci(s_late));
  RecordProperty("rk4_drift_0_5", sci(r_early));
  RecordProperty("rk4_drift_5_10", sci(r_late));
  // The flail is chaotic: which violent configurations fall in [5,10] s depends on rounding
  // (generic and -march=native builds give 2.1 and 3.1 J there), so the bound is against E₀
  // and against the velocity-form Euler in both windows; the absence of secular growth is the
  // 100 s double pendulum's test above.
  EXPECT_LT(v_early / Ev[0], 0.05);
  EXPECT_LT(v_late / Ev[0], 0.05) << "[0,5] s " << v_early << " J, [5,10] s " << v_late;
  EXPECT_LT(v_early, 0.2 * s_early);  // semi-implicit Euler: ~10× larger, and growing
  EXPECT_LT(v_late, 0.2 * s_late);
}

// q, u after T of a passive run from (q0, u0).
std::pair<Eigen::VectorXd, Eigen::VectorXd> final_state(const Model& model, IntegratorType type,
                                                        double dt, double T,
                                                        const Eigen::VectorXd& q0,
                                                        const Eigen::VectorXd& u0) {
  ConstantController ctrl(Eigen::VectorXd::Zero(model.nv));
  Simulator sim(model, ctrl, {}, passive_options(type, dt, T));
  sim.reset(q0, u0);
  const SimulationResult r = sim.run();
  EXPECT_EQ(r.status, RunStatus::Completed) << r.message;
  return {sim.q(), sim.u()};
}

TEST(Variational, IsFirstOrderOnTheDoublePendulum) {
  // error at T = 1 s against RK4 with dt = 1e-4, for dt = 2, 1, 0.5 ms: ratio 2 per halving
  const Model model = double_pendulum();
  const Eigen::VectorXd q0 = Eigen::Vector2d(2.9, 0.3), u0 = Eigen::Vector2d(0.5, -1.0);
  const auto ref = final_state(model, IntegratorType::RK4, 1e-4, 1.0, q0, u0);
  double err[3];
  for (int i = 0; i < 3; ++i) {
    const auto x = final_state(model, IntegratorType::Variational, 2e-3 / (1 << i), 1.0, q0, u0);
    err[i] = (x.first - ref.first).lpNorm<Eigen::Infinity>() +
             (x.second - ref.second).lpNorm<Eigen::Infinity>();
  }
  RecordProperty("error_dt_2ms", sci(err[0]));
  RecordProperty("ratio_2_1", sci(err[0] / err[1]));
  RecordProperty("ratio_1_05", sci(err[1] / err[2]));
  EXPECT_NEAR(err[0] / err[1], 2.0, 0.2);
  EXPECT_NEAR(err[1] / err[2], 2.0, 0.2);
}

// Three prismatic joints along x, (x + y)/√2 and z: M is constant but not diagonal.
Model prismatic_chain() {
  ModelBuilder b("prismatic_chain");
  const int b1 =
      b.add_joint(0, JointType::Prismatic, "p1", Transform::Identity(), Vector3::UnitX(), "c1",
                  SpatialInertia::from_com(0.7, Vector3::Zero(), 0.01 * Matrix3::Identity()));
  const int b2 =
      b.add_joint(b1, JointType::Prismatic, "p2", Transform::Identity(),
                  Vector3(1, 1, 0).normalized(), "c2",
                  SpatialInertia::from_com(1.3, Vector3(0.1, 0, 0), 0.02 * Matrix3::Identity()));
  b.add_joint(b2, JointType::Prismatic, "p3", Transform::Identity(), Vector3::UnitZ(), "c3",
              SpatialInertia::from_com(0.4, Vector3(0, 0.2, 0), 0.01 * Matrix3::Identity()));
  return b.build();
}

TEST(Variational, ReducesToSemiImplicitEulerWhenTheMassMatrixIsConstant) {
  const Model model = prismatic_chain();
  const Eigen::VectorXd tau = Eigen::Vector3d(0.5, -0.2, 3.0);
  Eigen::VectorXd q[2], u[2];
  int k = 0;
  for (IntegratorType type : {IntegratorType::Variational, IntegratorType::SemiImplicitEuler}) {
    ConstantController ctrl(tau);
    SimulationOptions o = passive_options(type, 1e-3, 2.0);
    o.effort_limits = false;
    Simulator sim(model, ctrl, {}, o);
    sim.reset(Eigen::Vector3d(0.1, -0.2, 0.3), Eigen::Vector3d(1.0, 0.5, -2.0));
    ASSERT_EQ(sim.run().status, RunStatus::Completed);
    q[k] = sim.q();
    u[k] = sim.u();
    ++k;
  }
  const double e = std::max(test::rel_err(q[0], q[1]), test::rel_err(u[0], u[1]));
  RecordProperty("rel_err_after_2000_steps", sci(e));
  EXPECT_LT(e, 1e-12);
}

TEST(Variational, DampingOnlyRemovesEnergyWithinTheSchemesBoundedError) {
  // URDF damping 0.05 N·m·s/rad; "monotone within tolerance": E never rises above its running
  // minimum by more than the bounded error band of the undamped run with the same step
  const Model model = double_pendulum();
  const Eigen::VectorXd q0 = Eigen::Vector2d(1.2, -0.7), u0 = Eigen::Vector2d(0.0, 3.0);
  const double dt = 1e-3;
  SimulationOptions o = passive_options(IntegratorType::Variational, dt, 10.0);
  const std::vector<double> E_free = energy_trace(model, o, q0, u0);
  const double band = window_drift(E_free, dt, 0, 10);
  o.joint_damping = true;
  const std::vector<double> E = energy_trace(model, o, q0, u0);
  double running_min = E[0], worst_rise = 0.0;
  for (double e : E) {
    worst_rise = std::max(worst_rise, e - running_min);
    running_min = std::min(running_min, e);
  }
  RecordProperty("worst_rise", sci(worst_rise));
  RecordProperty("band", sci(band));
  RecordProperty("energy_loss", sci(E[0] - E.back()));
  EXPECT_LE(worst_rise, band);
  EXPECT_GT(E[0] - E.back(), 10.0 * band);
}

TEST(Variational, StiffDampingIsStableWhereSemiImplicitEulerDiverges) {
  // a 1 kg slider with d = 5000 N·s/m and h = 1 ms: h d/m = 5; the explicit damping of
  // semi-implicit Euler amplifies u by |1 − h d/m| = 4 per step, the variational step damps it
  ModelBuilder b("slider");
  b.add_joint(0, JointType::Prismatic, "x", Transform::Identity(), Vector3::UnitX(), "body",
              SpatialInertia::from_com(1.0, Vector3::Zero(), 0.01 * Matrix3::Identity()));
  Model model = b.build();
  model.damping.setConstant(5000.0);
  for (IntegratorType type : {IntegratorType::Variational, IntegratorType::SemiImplicitEuler}) {
    ConstantController ctrl(Eigen::VectorXd::Zero(1));
    SimulationOptions o = passive_options(type, 1e-3, 0.1);
    o.joint_damping = true;
    Simulator sim(model, ctrl, {}, o);
    sim.reset(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, 1.0));
    const SimulationResult r = sim.run();
    if (type == IntegratorType::Variational) {
      ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
      EXPECT_LT(std::abs(sim.u()[0]), 1e-10);
      EXPECT_LT(r.energy_max_gain, 1e-12);
    } else {
      EXPECT_GT(std::abs(sim.u()[0]), 1e10);
    }
  }
}

TEST(Variational, FloatingBaseModelsAreRejectedNamingTheLimitation) {
  ModelBuilder b("free_body");
  b.add_joint(0, JointType::FreeFlyer, "root_joint", Transform::Identity(), Vector3::UnitZ(),
              "body", SpatialInertia::from_com(1.0, Vector3::Zero(), Matrix3::Identity()));
  const Model model = b.build();
  ConstantController ctrl(Eigen::VectorXd::Zero(model.nv));
  try {
    Simulator sim(model, ctrl, {}, passive_options(IntegratorType::Variational, 1e-3, 1.0));
    FAIL();
  } catch (const DomainError& e) {
    EXPECT_NE(std::string(e.what()).find("fixed-base models only"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("integrator"), std::string::npos) << e.what();
  }
}

TEST(Variational, SimulatorStepDoesNotAllocate) {
  for (const Model* m : {&test::panda(), &test::shared_model("ur5_robot")}) {
    ConstantController ctrl(Eigen::VectorXd::Zero(m->nv));
    SimulationOptions o = passive_options(IntegratorType::Variational, 1e-3, 1.0);
    o.joint_damping = true;
    Simulator sim(*m, ctrl, {}, o);
    sim.step();
    {
      const test::NoAllocGuard guard;
      for (int k = 0; k < 5; ++k) sim.step();
    }
    EXPECT_EQ(sim.result().status, RunStatus::Running) << sim.result().message;
  }
}


TEST(Variational, MomentumEquationConvergesInAFewIterations) {
  // the simulator as the SecondOrderSystem of integrator_step, chaotic double pendulum and
  // panda flail: iterations of the quasi-Newton solve per step
  struct Case {
    Model model;
    Eigen::VectorXd q0, u0;
    SimulationOptions o;
  };
  const Model& panda = test::panda();
  std::vector<Case> cases = {
      {double_pendulum(), Eigen::Vector2d(1.2, -0.7), Eigen::Vector2d(0.0, 3.0),
       passive_options(IntegratorType::Variational, 1e-3, 10.0)},
      {panda, test::panda_home(), Eigen::VectorXd::Zero(panda.nv),
       panda_options(IntegratorType::Variational)}};
  for (Case& c : cases) {
    ConstantController ctrl(Eigen::VectorXd::Zero(c.model.nv));
    const Simulator simulator(c.model, ctrl, {}, c.o);
    RobotPlant sim = simulator.plant();  // with the simulator's limit springs
    IntegratorWorkspace ws(c.model);
    Eigen::VectorXd q = c.q0, u = c.u0;
    int worst = 0;
    long total = 0;
    const int n = 10000;
    for (int k = 0; k < n; ++k) {
      ASSERT_TRUE(integrator_step(IntegratorType::Variational, c.model, sim, ws, c.o.dt, q, u));
      worst = std::max(worst, ws.iterations);
      total += ws.iterations;
    }
    RecordProperty(c.model.name + "_max_iterations", std::to_string(worst));
    RecordProperty(c.model.name + "_mean_iterations", sci(static_cast<double>(total) / n));
    // linear convergence at rate ≈ h‖M⁻¹ ∂(Cᵀu)/∂u‖ (the term left out of the matrix):
    // measured mean 6.9 (pendulum) and 8.1 (panda), max 11 and 14 to the 1e-13 tolerance
    EXPECT_LE(worst, 20) << c.model.name;
    EXPECT_LE(static_cast<double>(total) / n, 10.0) << c.model.name;
  }
}

}  // namespace
}  // namespace rodyn
