// Core recursive dynamics on the shared robots: RNEA, b + g, g, CRBA, ABA, M⁻¹, C.
// Per-model fixture, random inputs prepared outside the timed loop (seeded).
// Pinocchio 3.7 on this class of machine (-O3 -march=native), for comparison: panda RNEA
// 1020 ns, CRBA 590, ABA ~2300–3000; ur5 718 / 400 / 1550; solo12 1560 / 940 / 3800;
// talos 3910 / 2560 / 9300 (numbers in docs/benchmarks.md).
#include <benchmark/benchmark.h>

#include <random>
#include <string>

#include "rodyn/dynamics/aba.hpp"
#include "rodyn/dynamics/centroidal.hpp"
#include "rodyn/dynamics/coriolis.hpp"
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/dynamics/minverse.hpp"
#include "rodyn/dynamics/nonlinear_effects.hpp"
#include "rodyn/dynamics/rnea.hpp"
#include "rodyn/dynamics/rnea_derivatives.hpp"
#include "rodyn/model/configuration.hpp"
#include "rodyn/model/urdf.hpp"

namespace {

using namespace rodyn;

struct Fixture {
  Model model;
  Data data;
  Eigen::VectorXd q, u, du, tau;
  Eigen::MatrixXd d1, d2, d3;  // derivative outputs (sized once)

  Fixture(const std::string& stem, bool floating)
      : model(load_urdf(std::string(RODYN_SHARED_MODELS_DIR) + "/" + stem + ".urdf",
                        floating ? RootJoint::FreeFlyer : RootJoint::Fixed)),
        data(model) {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    q = random_configuration(model, rng);
    u = Eigen::VectorXd::NullaryExpr(model.nv, [&]() { return uni(rng); });
    du = Eigen::VectorXd::NullaryExpr(model.nv, [&]() { return uni(rng); });
    tau = Eigen::VectorXd::NullaryExpr(model.nv, [&]() { return 10.0 * uni(rng); });
    d1 = d2 = d3 = Eigen::MatrixXd::Zero(model.nv, model.nv);
  }
};

Fixture& fixture(int which) {
  static Fixture panda("panda", false), ur5("ur5_robot", false), solo("solo12", true),
      anymal("anymal", true), talos("talos_reduced", true);
  Fixture* all[] = {&panda, &ur5, &solo, &anymal, &talos};
  return *all[which];
}

const char* kNames[] = {"panda", "ur5_robot", "solo12(ff)", "anymal(ff)", "talos_reduced(ff)"};

void BM_rnea(benchmark::State& st) {
  Fixture& f = fixture(static_cast<int>(st.range(0)));
  st.SetLabel(kNames[st.range(0)]);
  for (auto _ : st) benchmark::DoNotOptimize(rnea(f.model, f.data, f.q, f.u, f.du).data());
}
void BM_nonlinear_effects(benchmark::State& st) {
  Fixture& f = fixture(static_cast<int>(st.range(0)));
  st.SetLabel(kNames[st.range(0)]);
  for (auto _ : st) benchmark::DoNotOptimize(nonlinear_effects(f.model, f.data, f.q, f.u).data());
}
void BM_generalized_gravity(benchmark::State& st) {
  Fixture& f = fixture(static_cast<int>(st.range(0)));
  st.SetLabel(kNames[st.range(0)]);
  for (auto _ : st) benchmark::DoNotOptimize(generalized_gravity(f.model, f.data, f.q).data());
}
void BM_crba(benchmark::State& st) {
  Fixture& f = fixture(static_cast<int>(st.range(0)));
  st.SetLabel(kNames[st.range(0)]);
  for (auto _ : st) benchmark::DoNotOptimize(crba(f.model, f.data, f.q).data());
}
void BM_aba(benchmark::State& st) {
  Fixture& f = fixture(static_cast<int>(st.range(0)));
  st.SetLabel(kNames[st.range(0)]);
  for (auto _ : st) benchmark::DoNotOptimize(aba(f.model, f.data, f.q, f.u, f.tau).data());
}
void BM_compute_minverse(benchmark::State& st) {
  Fixture& f = fixture(static_cast<int>(st.range(0)));
  st.SetLabel(kNames[st.range(0)]);
  for (auto _ : st) benchmark::DoNotOptimize(compute_minverse(f.model, f.data, f.q).data());
}
void BM_compute_minverse_articulated(benchmark::State& st) {
  Fixture& f = fixture(static_cast<int>(st.range(0)));
  st.SetLabel(kNames[st.range(0)]);
  for (auto _ : st)
    benchmark::DoNotOptimize(compute_minverse_articulated(f.model, f.data, f.q).data());
}
void BM_centroidal_momentum_matrix(benchmark::State& st) {
  Fixture& f = fixture(static_cast<int>(st.range(0)));
  st.SetLabel(kNames[st.range(0)]);
  for (auto _ : st)
    benchmark::DoNotOptimize(centroidal_momentum_matrix(f.model, f.data, f.q).data());
}
void BM_coriolis_matrix(benchmark::State& st) {
  Fixture& f = fixture(static_cast<int>(st.range(0)));
  st.SetLabel(kNames[st.range(0)]);
  for (auto _ : st) benchmark::DoNotOptimize(coriolis_matrix(f.model, f.data, f.q, f.u).data());
}

// ∂τ/∂q, ∂τ/∂u (Pinocchio's computeRNEADerivatives: talos_reduced ≈ 18 µs, solo12 6.5 µs on
// this machine, as the issue quotes them; not measured in this binary)
void BM_rnea_derivatives(benchmark::State& st) {
  Fixture& f = fixture(static_cast<int>(st.range(0)));
  st.SetLabel(kNames[st.range(0)]);
  for (auto _ : st) {
    compute_rnea_derivatives(f.model, f.data, f.q, f.u, f.du, f.d1, f.d2);
    benchmark::DoNotOptimize(f.d1.data());
  }
}

// ∂u̇/∂q, ∂u̇/∂u, M⁻¹ (Pinocchio's computeABADerivatives: talos_reduced ≈ 37 µs, solo12 10.6 µs)
void BM_aba_derivatives(benchmark::State& st) {
  Fixture& f = fixture(static_cast<int>(st.range(0)));
  st.SetLabel(kNames[st.range(0)]);
  for (auto _ : st) {
    compute_aba_derivatives(f.model, f.data, f.q, f.u, f.tau, f.d1, f.d2, f.d3);
    benchmark::DoNotOptimize(f.d1.data());
  }
}

#define RODYN_DYN_BENCH(fn) BENCHMARK(fn)->DenseRange(0, 4)->Unit(benchmark::kNanosecond)
RODYN_DYN_BENCH(BM_rnea);
RODYN_DYN_BENCH(BM_nonlinear_effects);
RODYN_DYN_BENCH(BM_generalized_gravity);
RODYN_DYN_BENCH(BM_crba);
RODYN_DYN_BENCH(BM_aba);
RODYN_DYN_BENCH(BM_compute_minverse);
RODYN_DYN_BENCH(BM_compute_minverse_articulated);
RODYN_DYN_BENCH(BM_coriolis_matrix);
RODYN_DYN_BENCH(BM_centroidal_momentum_matrix);
RODYN_DYN_BENCH(BM_rnea_derivatives);
RODYN_DYN_BENCH(BM_aba_derivatives);

}  // namespace

BENCHMARK_MAIN();
