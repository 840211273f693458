// Aerial simulation cost: the multirotor model evaluation (one right-hand side), one SO(3) RK4
// step, and one closed-loop step (position controller + allocation + RK4); the fixed-wing
// right-hand side (aero + propulsion + 6-DoF), one RK4 step, and one autopilot + RK4 step.
// Items/s = steps (or evaluations) per second.

#include <benchmark/benchmark.h>

#include "rodyn/aerial/fixed_wing/flight.hpp"
#include "rodyn/aerial/multirotor/flight.hpp"

namespace {

using namespace rodyn;

void BM_MultirotorDynamics(benchmark::State& state) {
  const Multirotor v = multirotor_preset("hummingbird");
  MultirotorState x(v, hover_rotor_speed(v));
  x.v = Vector3(0.3, -0.2, 0.1);
  x.w = Vector3(0.1, 0.2, -0.3);
  const RotorVector cmd = RotorVector::Constant(v.n, 1.02 * hover_rotor_speed(v));
  for (auto _ : state) benchmark::DoNotOptimize(multirotor_dynamics(v, x, cmd));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_MultirotorDynamics);

void BM_MultirotorRk4Step(benchmark::State& state) {
  const Multirotor v = multirotor_preset("hummingbird");
  MultirotorState x(v, hover_rotor_speed(v));
  const RotorVector cmd = RotorVector::Constant(v.n, hover_rotor_speed(v));
  for (auto _ : state) {
    multirotor_rk4_step(v, x, cmd, 1e-3);
    benchmark::DoNotOptimize(x.r);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_MultirotorRk4Step);

void BM_MultirotorClosedLoopStep(benchmark::State& state) {
  const Multirotor v = multirotor_preset("hummingbird");
  MultirotorFlightOptions o;
  o.duration = 1e9;
  MultirotorFlight sim(v, FlightReference::figure_eight(Vector3(0, 0, 1), 1.0, 8.0), {}, {}, o);
  for (auto _ : state) benchmark::DoNotOptimize(sim.step());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_MultirotorClosedLoopStep);

struct Aerosonde {
  FixedWing ac = fixed_wing_preset("aerosonde");
  FixedWingTrim trim = fixed_wing_trim(ac, 25.0);
};

void BM_FixedWingDynamics(benchmark::State& state) {
  const Aerosonde a;
  const FixedWingState x = trim_state(a.trim);
  for (auto _ : state) benchmark::DoNotOptimize(fixed_wing_dynamics(a.ac, x, a.trim.controls));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FixedWingDynamics);

void BM_FixedWingRk4Step(benchmark::State& state) {
  const Aerosonde a;
  FixedWingState x = trim_state(a.trim);
  for (auto _ : state) {
    fixed_wing_rk4_step(a.ac, x, a.trim.controls, 5e-3);
    benchmark::DoNotOptimize(x.N_p);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FixedWingRk4Step);

void BM_FixedWingAutopilotStep(benchmark::State& state) {
  const Aerosonde a;
  FixedWingFlightOptions o;
  o.duration = 1e9;
  o.min_altitude = -1e9;
  FixedWingFlight sim(a.ac, a.trim, 100.0, 0.0, FixedWingControlMode::Autopilot,
                      {{1.0, 30.0, 150.0, 1.0}}, {}, o);
  long n = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sim.step());
    ++n;
  }
  state.SetItemsProcessed(n);
}
BENCHMARK(BM_FixedWingAutopilotStep);

}  // namespace

BENCHMARK_MAIN();
