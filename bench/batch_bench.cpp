// Batch evaluation on the thread pool (batch/batch_evaluator.hpp): 10,000 ANYmal ABA calls (and
// the RNEA derivatives) on 1 and 2 workers; the ratio of the two is the parallel speed-up
// (issue 17 §2 asks ≥ 1.9× on this 2-core machine). Random states, prepared once.
#include <benchmark/benchmark.h>

#include <random>
#include <string>

#include "rodyn/batch/batch_evaluator.hpp"
#include "rodyn/model/configuration.hpp"
#include "rodyn/model/urdf.hpp"

namespace {

using namespace rodyn;

struct Batch {
  Model model;
  RowMatrixXd Q, U, T;
  explicit Batch(int N)
      : model(load_urdf(std::string(RODYN_SHARED_MODELS_DIR) + "/anymal.urdf",
                        RootJoint::FreeFlyer)) {
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    Q.resize(N, model.nq);
    U.resize(N, model.nv);
    T.resize(N, model.nv);
    for (int i = 0; i < N; ++i) {
      Q.row(i) = random_configuration(model, rng).transpose();
      for (int k = 0; k < model.nv; ++k) U(i, k) = uni(rng), T(i, k) = 10.0 * uni(rng);
    }
  }
};

Batch& batch() {
  static Batch b(10000);
  return b;
}

void BM_BatchAbaAnymal10k(benchmark::State& state) {
  Batch& b = batch();
  BatchEvaluator e(b.model, static_cast<int>(state.range(0)));
  RowMatrixXd out;
  e.aba(b.Q, b.U, b.T, out);
  for (auto _ : state) {
    e.aba(b.Q, b.U, b.T, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * b.Q.rows());
}
BENCHMARK(BM_BatchAbaAnymal10k)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_BatchRneaDerivativesAnymal10k(benchmark::State& state) {
  Batch& b = batch();
  BatchEvaluator e(b.model, static_cast<int>(state.range(0)));
  RowMatrixXd dq, du;
  e.rnea_derivatives(b.Q, b.U, b.T, dq, du);
  for (auto _ : state) {
    e.rnea_derivatives(b.Q, b.U, b.T, dq, du);
    benchmark::DoNotOptimize(dq.data());
  }
  state.SetItemsProcessed(state.iterations() * b.Q.rows());
}
BENCHMARK(BM_BatchRneaDerivativesAnymal10k)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
