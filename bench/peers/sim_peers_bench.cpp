// MuJoCo's mj_step on the same panda URDF (tests/peers/mujoco_harness: inertias from rodyn,
// damping, limits and constraints off), beside bench/sim_bench.cpp's rodyn steps:
//   BM_MjStepPanda/0: Euler (MuJoCo's semi-implicit Euler), /1: RK4, dt = 1 ms, qfrc_applied = 0
//   BM_MjStepPandaOscTorque: mj_step with τ from rodyn's OSC computed every step (the controller
//   cost included, as in BM_SimPandaOsc)
// Items/s = steps/s. Ratio to report: rodyn BM_SimPandaPassive vs BM_MjStepPanda.

#include <benchmark/benchmark.h>

#include <string>

#include "mujoco_harness.hpp"
#include "support/panda_osc_scene.hpp"
#include "rodyn/model/urdf.hpp"

namespace {

using namespace rodyn;
using peers::MjPeer;
using peers::make_mujoco;
using peers::set_state;
using peers::to_dofs;

using bench::panda_home;

void BM_MjStepPanda(benchmark::State& state) {
  const std::string path = std::string(RODYN_SHARED_MODELS_DIR) + "/panda.urdf";
  const Model model = load_urdf(path);
  MjPeer p = make_mujoco(model, path);
  p.m->opt.timestep = 1e-3;
  p.m->opt.integrator = state.range(0) == 0 ? mjINT_EULER : mjINT_RK4;
  const Eigen::VectorXd q0 = panda_home(), u0 = Eigen::VectorXd::Zero(model.nv);
  set_state(model, p, q0, u0);
  mju_zero(p.d->qfrc_applied, p.m->nv);
  long n = 0;
  for (auto _ : state) {
    mj_step(p.m, p.d);
    if (++n % 2000 == 0) {  // back to the start every 2 s of free fall
      state.PauseTiming();
      set_state(model, p, q0, u0);
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(n);
  state.SetLabel(state.range(0) == 0 ? "euler" : "rk4");
}
BENCHMARK(BM_MjStepPanda)->Arg(0)->Arg(1);

void BM_MjStepPandaOscTorque(benchmark::State& state) {
  const std::string path = std::string(RODYN_SHARED_MODELS_DIR) + "/panda.urdf";
  const Model model = load_urdf(path);
  MjPeer p = make_mujoco(model, path);
  p.m->opt.timestep = 1e-3;
  p.m->opt.integrator = mjINT_EULER;
  const std::unique_ptr<OperationalSpaceController> osc = bench::panda_osc(model);
  const Eigen::VectorXd q0 = panda_home(), u0 = Eigen::VectorXd::Zero(model.nv);
  set_state(model, p, q0, u0);
  RobotState x;
  x.q = q0;
  x.u = u0;
  long n = 0;
  for (auto _ : state) {
    for (int i = 0; i < model.nq; ++i) x.q[i] = p.d->qpos[p.qpos_of_q[static_cast<std::size_t>(i)]];
    for (int i = 0; i < model.nv; ++i) x.u[i] = p.d->qvel[p.dof_of_v[static_cast<std::size_t>(i)]];
    x.t = p.d->time;
    const Eigen::VectorXd& tau = osc->compute(x);
    to_dofs(p, tau, p.d->qfrc_applied);
    mj_step(p.m, p.d);
    ++n;
  }
  state.SetItemsProcessed(n);
}
BENCHMARK(BM_MjStepPandaOscTorque);

}  // namespace
