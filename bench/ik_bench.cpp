// Numerical and analytic IK on panda (panda_hand) and ur5_robot (tool0): 1000 targets from FK
// of random in-limit configurations, tolerance 1e-6 m / 1e-6 rad, seeds neutral or random.
// Counters: success (fraction converged), median_iter, median_us (per-solve wall time of an
// untimed pre-pass over all targets); Google Benchmark's time is the mean per solve.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <string>
#include <vector>

#include "rodyn/ik/analytic_ik.hpp"
#include "rodyn/ik/inverse_kinematics.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/model/configuration.hpp"
#include "rodyn/model/urdf.hpp"
#include "support/ik_timing.hpp"

namespace {

using namespace rodyn;

struct Case {
  Model model;
  int frame;
  std::vector<Transform> targets;
  std::vector<Eigen::VectorXd> seeds;  // random seeds (one per target)
};

Case make_case(const std::string& stem, const std::string& frame, int n) {
  Case c{load_urdf(std::string(RODYN_SHARED_MODELS_DIR) + "/" + stem + ".urdf"), 0, {}, {}};
  c.frame = c.model.frame_id(frame);
  Data d(c.model);
  std::mt19937_64 rng(2024);
  for (int k = 0; k < n; ++k) {
    forward_kinematics(c.model, d, random_configuration(c.model, rng));
    c.targets.push_back(frame_placement(c.model, d, c.frame));
    c.seeds.push_back(random_configuration(c.model, rng));
  }
  return c;
}

const Case& panda() {
  static const Case c = make_case("panda", "panda_hand", 1000);
  return c;
}
const Case& ur5() {
  static const Case c = make_case("ur5_robot", "tool0", 1000);
  return c;
}

void run_numerical(benchmark::State& state, const Case& c, IkMethod method, bool random_seed,
                   int restarts) {
  IkOptions o;
  o.method = method;
  o.max_restarts = restarts;
  o.seed = 7;
  bench::time_ik(state, c.model, c.frame, c.targets, c.seeds, c.targets.size(), random_seed, o,
                 [](const Eigen::VectorXd&, const Transform&) { return true; });
}

void BM_Panda_DLS_Neutral(benchmark::State& s) {
  run_numerical(s, panda(), IkMethod::DampedLeastSquares, false, 30);
}
void BM_Panda_DLS_Random(benchmark::State& s) {
  run_numerical(s, panda(), IkMethod::DampedLeastSquares, true, 30);
}
void BM_Panda_DLS_Neutral_NoRestart(benchmark::State& s) {
  run_numerical(s, panda(), IkMethod::DampedLeastSquares, false, 0);
}
void BM_Panda_NR_Neutral(benchmark::State& s) {
  run_numerical(s, panda(), IkMethod::NewtonRaphson, false, 30);
}
void BM_Ur5_DLS_Neutral(benchmark::State& s) {
  run_numerical(s, ur5(), IkMethod::DampedLeastSquares, false, 30);
}
void BM_Ur5_DLS_Random(benchmark::State& s) {
  run_numerical(s, ur5(), IkMethod::DampedLeastSquares, true, 30);
}
void BM_Ur5_DLS_Neutral_NoRestart(benchmark::State& s) {
  run_numerical(s, ur5(), IkMethod::DampedLeastSquares, false, 0);
}
void BM_Ur5_NR_Neutral(benchmark::State& s) {
  run_numerical(s, ur5(), IkMethod::NewtonRaphson, false, 30);
}

void BM_Ur5_Analytic(benchmark::State& state) {
  const Case& c = ur5();
  std::size_t k = 0;
  for (auto _ : state) {
    const AnalyticIkResult r = ur_ik(c.model, c.targets[k]);
    benchmark::DoNotOptimize(r.solutions.data());
    k = (k + 1) % c.targets.size();
  }
}

BENCHMARK(BM_Panda_DLS_Neutral)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Panda_DLS_Random)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Panda_DLS_Neutral_NoRestart)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Panda_NR_Neutral)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Ur5_DLS_Neutral)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Ur5_DLS_Random)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Ur5_DLS_Neutral_NoRestart)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Ur5_NR_Neutral)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Ur5_Analytic)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
