// Rigid contacts: the support-consistent dynamics (kinematics, CRBA, b + g, Cholesky of M and
// of J_c M⁻¹ J_cᵀ, λ and u̇), its solve stage alone (from M, b + g, J_c, J̇_c u already at the
// state) and the impulse solve on the legged robots with their feet or soles, and one full
// rigid-contact simulation step (kinematics, CRBA, Delassus, the NCP with exact Coulomb
// friction, integration, the energy bound) of ANYmal standing on its four feet.
//   BM_ConstrainedDynamics/<model>, BM_ContactSolve/<model>, BM_ImpulseDynamics/<model>
//   BM_RigidContactStepAnymalStanding: RigidContactStepper::step with the PD (included) of
//   bench/support/anymal_standing_scene.hpp, back to the settled state every 50 steps; the same
//   step runs beside MuJoCo's mj_step on the same scene in peers_bench
//   (bench/peers/contact_peers_bench.cpp).
// Goals (issue 13): the anymal contact solve ≤ 3 µs, the full step ≤ 10 µs on this machine and
// faster than mj_step.
#include <benchmark/benchmark.h>

#include <random>
#include <string>

#include "rodyn/contact/constrained_dynamics.hpp"
#include "rodyn/model/configuration.hpp"
#include "rodyn/model/urdf.hpp"
#include "rodyn/sim/time_stepping.hpp"
#include "support/anymal_standing_scene.hpp"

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

void BM_ContactSolve(benchmark::State& state) {
  Fixture f(kScenes[state.range(0)]);
  constrained_forward_dynamics(f.model, f.data, f.contacts, f.cdata, f.q, f.u, f.tau);
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        solve_constrained_dynamics(f.model, f.data, f.contacts, f.cdata, f.tau).data());
  }
  state.SetLabel(kScenes[state.range(0)].stem);
}
BENCHMARK(BM_ContactSolve)->DenseRange(0, 2);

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
  bench::AnymalStanding s(RODYN_SHARED_MODELS_DIR);
  long n = 0;
  for (auto _ : state) {
    s.step();
    if (++n % 50 == 0) {  // back to the settled stance
      state.PauseTiming();
      s.reset();
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(n);
  state.counters["active"] = s.stepper.report().active;
  state.counters["substeps"] = s.stepper.report().substeps;
}
BENCHMARK(BM_RigidContactStepAnymalStanding);

}  // namespace

BENCHMARK_MAIN();
