// Simulation steps per second: panda (9 dof) with the operational space controller (model +
// controller + integrator per step), and the passive model alone for the cost of the
// integrator (no controller). The MuJoCo mj_step side (same URDF, same step) is in
// bench/peers/sim_peers_bench.cpp (built with RODYN_WITH_PEERS). Items/s = steps/s.

#include <benchmark/benchmark.h>

#include <string>

#include "support/panda_osc_scene.hpp"
#include "rodyn/model/urdf.hpp"
#include "rodyn/io/controller_registry.hpp"
#include "rodyn/sim/simulator.hpp"

namespace {

using namespace rodyn;

using bench::panda_home;

void run_steps(benchmark::State& state, Simulator& sim, const Eigen::VectorXd& q0) {
  const Eigen::VectorXd u0 = Eigen::VectorXd::Zero(q0.size());
  sim.reset(q0, u0);
  long n = 0;
  for (auto _ : state) {
    // back to the start every 2 s (as the MuJoCo side), or when a step stops
    if (sim.step() != RunStatus::Running || (n + 1) % 2000 == 0) {
      state.PauseTiming();
      sim.reset(q0, u0);
      state.ResumeTiming();
    }
    ++n;
  }
  state.SetItemsProcessed(n);
}

SimulationOptions options(IntegratorType integrator) {
  SimulationOptions o;
  o.dt = 1e-3;
  o.duration = 1e9;  // never ends inside the benchmark
  o.integrator = integrator;
  o.energy_check = false;
  return o;
}

void BM_SimPandaOsc(benchmark::State& state) {
  const Model model = load_urdf(std::string(RODYN_SHARED_MODELS_DIR) + "/panda.urdf");
  const std::unique_ptr<OperationalSpaceController> osc = bench::panda_osc(model);
  Simulator sim(model, *osc, Environment(),
                options(state.range(0) == 0 ? IntegratorType::SemiImplicitEuler
                                            : IntegratorType::RK4));
  run_steps(state, sim, panda_home());
  state.SetLabel(state.range(0) == 0 ? "semi_implicit_euler" : "rk4");
}
BENCHMARK(BM_SimPandaOsc)->Arg(0)->Arg(1);

void BM_SimPandaPassive(benchmark::State& state) {
  const Model model = load_urdf(std::string(RODYN_SHARED_MODELS_DIR) + "/panda.urdf");
  std::unique_ptr<Controller> none = make_controller("none", model);
  Simulator sim(model, *none, Environment(),
                options(state.range(0) == 0 ? IntegratorType::SemiImplicitEuler
                                            : IntegratorType::RK4));
  run_steps(state, sim, panda_home());
  state.SetLabel(state.range(0) == 0 ? "semi_implicit_euler" : "rk4");
}
BENCHMARK(BM_SimPandaPassive)->Arg(0)->Arg(1);

}  // namespace

BENCHMARK_MAIN();
