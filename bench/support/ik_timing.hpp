#pragma once
// The numerical-IK benchmark loop shared by bench/ik_bench.cpp and the KDL side by side in
// bench/peers/ik_peers_bench.cpp: every target solved once, timed (success rate, median
// iterations and µs), then solve_ik cycled over the targets under Google Benchmark.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "rodyn/ik/inverse_kinematics.hpp"
#include "rodyn/model/configuration.hpp"

namespace rodyn {
namespace bench {

/// The median of v (0 for an empty v).
inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

/// Counters success (the fraction of the first `count` targets converged and accepted by
/// accept(q, target)), median_iter and median_us; the timed loop cycles over those targets.
/// Seeds: seeds[k] when random_seed, else the neutral configuration.
template <class Accept>
void time_ik(benchmark::State& state, const Model& model, int frame,
             const std::vector<Transform>& targets, const std::vector<Eigen::VectorXd>& seeds,
             std::size_t count, bool random_seed, const IkOptions& o, Accept accept) {
  Data d(model);
  const Eigen::VectorXd q_neutral = neutral(model);
  std::vector<double> iters, times;
  int ok = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const IkResult r = solve_ik(model, d, frame, IkTarget::pose(targets[k]),
                                random_seed ? seeds[k] : q_neutral, o);
    const auto t1 = std::chrono::steady_clock::now();
    times.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    iters.push_back(r.iterations);
    ok += r.status == IkStatus::Converged && accept(r.q, targets[k]);
  }
  std::size_t k = 0;
  for (auto _ : state) {
    const IkResult r = solve_ik(model, d, frame, IkTarget::pose(targets[k]),
                                random_seed ? seeds[k] : q_neutral, o);
    benchmark::DoNotOptimize(r.q.data());
    k = (k + 1) % count;
  }
  state.counters["success"] = static_cast<double>(ok) / static_cast<double>(count);
  state.counters["median_iter"] = median(iters);
  state.counters["median_us"] = median(times);
}

}  // namespace bench
}  // namespace rodyn
