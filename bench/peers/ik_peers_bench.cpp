// Numerical IK side by side: rodyn solve_ik (damped least squares, joint limits) vs Orocos KDL
// ChainIkSolverPos_NR_JL (ChainFkSolverPos_recursive + ChainIkSolverVel_pinv), on the SAME 1000
// targets (FK of random in-limit configurations, seed 2024) and the same seeds (neutral, or one
// random in-limit configuration per target). Chains: panda panda_link0 → panda_hand (7 joints),
// ur5_robot base_link → tool0 (6 joints); targets are expressed in the chain root for KDL.
// Success = the returned configuration verified by rodyn FK: ‖Δr‖ ≤ 1e-6 m and ‖Δφ‖ ≤ 1e-6 rad
// (KDL's eps is a per-component bound on the twist error, set to 1e-6/√3 so that it implies
// the same norms); both at most 100 iterations per attempt, KDL without restarts.
// Counters: success, median_iter (Jacobian/velocity-solver evaluations per solve, all attempts),
// median_us (per-solve wall time of an untimed pre-pass). Names MODEL/ik_SEED/LIB.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>

#include "kdl_harness.hpp"
#include "peer_urdf.hpp"
#include "rodyn/ik/inverse_kinematics.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/math/so3.hpp"
#include "rodyn/model/configuration.hpp"
#include "rodyn/model/urdf.hpp"
#include "support/ik_timing.hpp"

namespace rodyn {
namespace {

constexpr int kTargets = 1000;
constexpr double kTol = 1e-6;

/// ChainIkSolverVel_pinv that counts its calls (= NR_JL iterations with a Jacobian).
class CountingPinv : public KDL::ChainIkSolverVel_pinv {
 public:
  explicit CountingPinv(const KDL::Chain& chain) : KDL::ChainIkSolverVel_pinv(chain) {}
  using KDL::ChainIkSolverVel_pinv::CartToJnt;
  int CartToJnt(const KDL::JntArray& q, const KDL::Twist& v, KDL::JntArray& qdot) override {
    ++calls;
    return KDL::ChainIkSolverVel_pinv::CartToJnt(q, v, qdot);
  }
  long calls = 0;
};

struct IkCase {
  Model model;
  int frame = 0, root = 0;
  std::unique_ptr<peers::KdlModel> kdl;
  std::vector<Transform> targets;      // world
  std::vector<Eigen::VectorXd> seeds;  // random in-limit seeds, one per target
};

std::string model_path(const std::string& stem) {
  return std::string(RODYN_SHARED_MODELS_DIR) + "/" + stem + ".urdf";
}

IkCase make_case(const std::string& stem, const std::string& root, const std::string& tip) {
  IkCase c{load_urdf(model_path(stem)), 0, 0, nullptr, {}, {}};
  c.frame = c.model.frame_id(tip);
  c.root = c.model.frame_id(root);
  c.kdl =
      std::make_unique<peers::KdlModel>(peers::make_kdl(c.model, peers::read_text(model_path(stem)),
                                                        root, tip));
  Data d(c.model);
  std::mt19937_64 rng(2024);
  for (int k = 0; k < kTargets; ++k) {
    forward_kinematics(c.model, d, random_configuration(c.model, rng));
    update_frame_placements(c.model, d);
    c.targets.push_back(frame_placement(c.model, d, c.frame));
    c.seeds.push_back(random_configuration(c.model, rng));
  }
  return c;
}

const IkCase& panda() {
  static const IkCase c = make_case("panda", "panda_link0", "panda_hand");
  return c;
}
const IkCase& ur5() {
  static const IkCase c = make_case("ur5_robot", "base_link", "tool0");
  return c;
}

bool verified(const IkCase& c, Data& d, const Eigen::VectorXd& q, const Transform& T_star) {
  forward_kinematics(c.model, d, q);
  const Transform T = frame_placement(c.model, d, c.frame);
  return (T_star.r - T.r).norm() <= kTol * (1 + 1e-9) &&
         boxminus(T_star.C, T.C).norm() <= kTol * (1 + 1e-9);
}

void run_rodyn(benchmark::State& state, const IkCase& c, bool random_seed, int restarts) {
  Data dv(c.model);
  IkOptions o;
  o.max_iterations = 100;
  o.position_tolerance = o.orientation_tolerance = kTol;
  o.max_restarts = restarts;
  o.seed = 7;
  bench::time_ik(state, c.model, c.frame, c.targets, c.seeds, kTargets, random_seed, o,
                 [&](const Eigen::VectorXd& q, const Transform& T) {
                   return verified(c, dv, q, T);
                 });
}

void run_kdl(benchmark::State& state, const IkCase& c, bool random_seed) {
  const peers::KdlModel& km = *c.kdl;
  const unsigned n = km.chain.getNrOfJoints();
  KDL::JntArray q_min(n), q_max(n), q_init(n), q_out(n);
  for (unsigned j = 0; j < n; ++j) {
    const int iv = km.chain_v[j];  // fixed base: velocity index = configuration index
    q_min(j) = c.model.lower_position_limit[iv];
    q_max(j) = c.model.upper_position_limit[iv];
  }
  KDL::ChainFkSolverPos_recursive fk(km.chain);
  CountingPinv vel(km.chain);
  KDL::ChainIkSolverPos_NR_JL ik(km.chain, q_min, q_max, fk, vel, 100, kTol / std::sqrt(3.0));
  Data d(c.model);
  forward_kinematics(c.model, d, neutral(c.model));
  const Transform T_I_root = frame_placement(c.model, d, c.root);  // constant (fixed base)
  std::vector<KDL::Frame> goals;
  for (const Transform& T : c.targets) {
    const Transform T_root_tip = T_I_root.inv_times(T);
    KDL::Frame F;
    for (int i = 0; i < 3; ++i) {
      F.p(i) = T_root_tip.r[i];
      for (int j = 0; j < 3; ++j) F.M(i, j) = T_root_tip.C(i, j);
    }
    goals.push_back(F);
  }
  const Eigen::VectorXd q_neutral = neutral(c.model);
  std::vector<double> iters, times;
  int ok = 0;
  Eigen::VectorXd q = q_neutral;
  for (int k = 0; k < kTargets; ++k) {
    peers::to_kdl(random_seed ? c.seeds[k] : q_neutral, km.chain_v, q_init);
    vel.calls = 0;
    const auto t0 = std::chrono::steady_clock::now();
    const int rc = ik.CartToJnt(q_init, goals[k], q_out);
    const auto t1 = std::chrono::steady_clock::now();
    times.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    iters.push_back(static_cast<double>(vel.calls));
    q = q_neutral;
    peers::from_kdl(q_out, km.chain_v, q);
    ok += rc >= 0 && verified(c, d, q, c.targets[k]);
  }
  int k = 0;
  for (auto _ : state) {
    peers::to_kdl(random_seed ? c.seeds[k] : q_neutral, km.chain_v, q_init);
    benchmark::DoNotOptimize(ik.CartToJnt(q_init, goals[k], q_out));
    k = (k + 1) % kTargets;
  }
  state.counters["success"] = static_cast<double>(ok) / kTargets;
  state.counters["median_iter"] = bench::median(iters);
  state.counters["median_us"] = bench::median(times);
}

void BM_PandaNeutralRodyn(benchmark::State& s) { run_rodyn(s, panda(), false, 0); }
void BM_PandaNeutralKdl(benchmark::State& s) { run_kdl(s, panda(), false); }
void BM_PandaRandomRodyn(benchmark::State& s) { run_rodyn(s, panda(), true, 0); }
void BM_PandaRandomKdl(benchmark::State& s) { run_kdl(s, panda(), true); }
void BM_PandaNeutralRodynR10(benchmark::State& s) { run_rodyn(s, panda(), false, 10); }
void BM_PandaRandomRodynR10(benchmark::State& s) { run_rodyn(s, panda(), true, 10); }
void BM_Ur5NeutralRodyn(benchmark::State& s) { run_rodyn(s, ur5(), false, 0); }
void BM_Ur5NeutralKdl(benchmark::State& s) { run_kdl(s, ur5(), false); }
void BM_Ur5RandomRodyn(benchmark::State& s) { run_rodyn(s, ur5(), true, 0); }
void BM_Ur5RandomKdl(benchmark::State& s) { run_kdl(s, ur5(), true); }
void BM_Ur5NeutralRodynR10(benchmark::State& s) { run_rodyn(s, ur5(), false, 10); }
void BM_Ur5RandomRodynR10(benchmark::State& s) { run_rodyn(s, ur5(), true, 10); }

BENCHMARK(BM_PandaNeutralRodyn)->Name("panda/ik_neutral/rodyn")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PandaNeutralKdl)->Name("panda/ik_neutral/kdl")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PandaRandomRodyn)->Name("panda/ik_random/rodyn")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PandaRandomKdl)->Name("panda/ik_random/kdl")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PandaNeutralRodynR10)
    ->Name("panda/ik_neutral_r10/rodyn")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PandaRandomRodynR10)->Name("panda/ik_random_r10/rodyn")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Ur5NeutralRodyn)->Name("ur5_robot/ik_neutral/rodyn")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Ur5NeutralKdl)->Name("ur5_robot/ik_neutral/kdl")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Ur5RandomRodyn)->Name("ur5_robot/ik_random/rodyn")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Ur5RandomKdl)->Name("ur5_robot/ik_random/kdl")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Ur5NeutralRodynR10)
    ->Name("ur5_robot/ik_neutral_r10/rodyn")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Ur5RandomRodynR10)
    ->Name("ur5_robot/ik_random_r10/rodyn")
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace rodyn
