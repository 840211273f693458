// Rigid contacts: the support-consistent dynamics solve (kinematics, CRBA, b + g, Cholesky of M
// and of J_c M⁻¹ J_cᵀ, λ and u̇) and the impulse solve on the legged robots with their feet or
// soles, and one full rigid-contact simulation step (kinematics, CRBA, Delassus, the NCP with
// exact Coulomb friction, integration) of ANYmal standing on its four feet.
//   BM_ConstrainedDynamics/<model>, BM_ImpulseDynamics/<model>: one call per iteration
//   BM_RigidContactStepAnymalStanding: RigidContactStepper::step, dt = 1 ms, τ = g holding it
// Goals (issue 13): the anymal contact solve ≤ 3 µs, the full step ≤ 10 µs on this machine;
// MuJoCo's mj_step on this scene (sphere feet, soft contacts, a joint PD instead of τ = 0) goes
// beside it: bench/peers/contact_peers_bench.cpp.
#include <benchmark/benchmark.h>

#include <random>
#include <string>

#include "rodyn/contact/constrained_dynamics.hpp"
#include "rodyn/model/configuration.hpp"
#include "rodyn/model/urdf.hpp"
#include "rodyn/sim/time_stepping.hpp"

namespace {

using namespace rodyn;

struct Scene {
  const char* stem;
  std::vector<std::string> frames;
  ContactType type;
};

const Scene kScenes[] = {
    {"anymal", {"LF_FOOT", "RF_FOOT", "LH_FOOT", "RH_FOOT"}, ContactType::Point},
    {"solo12", {"FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"}, ContactType::Point},
    {"talos_reduced", {"left_sole_link", "right_sole_link"}, ContactType::Surface}};

struct Fixture {
  Model model;
  Data data;
  ContactSet contacts;
  ContactData cdata;
  Eigen::VectorXd q, u, tau;

  explicit Fixture(const Scene& s)
      : model(load_urdf(std::string(RODYN_SHARED_MODELS_DIR) + "/" + s.stem + ".urdf",
                        RootJoint::FreeFlyer)),
        data(model),
        contacts(model, s.frames, s.type),
        cdata(model, contacts) {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    q = random_configuration(model, rng);
    u = Eigen::VectorXd::NullaryExpr(model.nv, [&]() { return uni(rng); });
    tau = Eigen::VectorXd::NullaryExpr(model.nv, [&]() { return 10.0 * uni(rng); });
    tau.head(6).setZero();
  }
};

void BM_ConstrainedDynamics(benchmark::State& state) {
  Fixture f(kScenes[state.range(0)]);
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        constrained_forward_dynamics(f.model, f.data, f.contacts, f.cdata, f.q, f.u, f.tau).data());
  }
  state.SetLabel(kScenes[state.range(0)].stem);
}
BENCHMARK(BM_ConstrainedDynamics)->DenseRange(0, 2);

void BM_ImpulseDynamics(benchmark::State& state) {
  Fixture f(kScenes[state.range(0)]);
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        impulse_dynamics(f.model, f.data, f.contacts, f.cdata, f.q, f.u).data());
  }
  state.SetLabel(kScenes[state.range(0)].stem);
}
BENCHMARK(BM_ImpulseDynamics)->DenseRange(0, 2);

void BM_RigidContactStepAnymalStanding(benchmark::State& state) {
  const Model model =
      load_urdf(std::string(RODYN_SHARED_MODELS_DIR) + "/anymal.urdf", RootJoint::FreeFlyer);
  Environment env;
  ContactPlane ground;
  ground.mu = 0.8;
  env.planes.push_back(ground);
  for (const char* f : {"LF_FOOT", "LH_FOOT", "RF_FOOT", "RH_FOOT"}) {
    ContactPoint c;
    c.frame = f;
    env.points.push_back(c);
  }
  RigidContactStepper stepper(model, env);
  Eigen::VectorXd q0 = neutral(model);
  const double posture[12] = {0, 0.4, -0.8, 0, -0.4, 0.8, 0, 0.4, -0.8, 0, -0.4, 0.8};
  for (int k = 0; k < 12; ++k) q0[7 + k] = posture[k];
  stepper.observe(q0);
  double lowest = 1e9;
  for (const RigidContactPair& c : stepper.pairs()) lowest = std::min(lowest, c.gap);
  q0[2] -= lowest;  // feet on the ground
  // settle for 1 s with the joints locked by stiff PD-free torques: τ = 0 lets it sag, so run
  // the timed steps from the settled standing state of a first pass
  Eigen::VectorXd q = q0, u = Eigen::VectorXd::Zero(model.nv);
  const Eigen::VectorXd tau = Eigen::VectorXd::Zero(model.nv);
  for (int k = 0; k < 20; ++k) stepper.step(q, u, tau, 1e-3);
  const Eigen::VectorXd qs = q, us = u;
  long n = 0;
  for (auto _ : state) {
    stepper.step(q, u, tau, 1e-3);
    if (++n % 50 == 0) {  // back to the early stance before the legs fold far
      state.PauseTiming();
      q = qs;
      u = us;
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(n);
  state.counters["active"] = stepper.report().active;
}
BENCHMARK(BM_RigidContactStepAnymalStanding);

}  // namespace

BENCHMARK_MAIN();
