// rodyn kinematics benchmarks: forward_kinematics(q), forward_kinematics(q,u,u̇) and
// compute_joint_jacobians(q) on the shared URDFs (free-flyer root for the legged robots).
// Inputs are a pool of seeded random states prepared outside the timed loop; each iteration
// takes the next one. Reproduce: docs/benchmarks.md.

#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/jacobian.hpp"
#include "rodyn/model/configuration.hpp"
#include "rodyn/model/urdf.hpp"

namespace rodyn {
namespace {

constexpr int kPool = 64;

struct Fixture {
  Model model;
  Data data;
  std::vector<Eigen::VectorXd> q, u, du;

  Fixture(const std::string& stem, RootJoint root)
      : model(load_urdf(std::string(RODYN_SHARED_MODELS_DIR) + "/" + stem + ".urdf", root)),
        data(model) {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> unif(-1.0, 1.0);
    for (int s = 0; s < kPool; ++s) {
      q.push_back(random_configuration(model, rng));
      Eigen::VectorXd a(model.nv), b(model.nv);
      for (int k = 0; k < model.nv; ++k) {
        a[k] = unif(rng);
        b[k] = unif(rng);
      }
      u.push_back(a);
      du.push_back(b);
    }
  }
};

Fixture& fixture(const std::string& stem) {
  static Fixture panda("panda", RootJoint::Fixed), ur5("ur5_robot", RootJoint::Fixed),
      solo("solo12", RootJoint::FreeFlyer), anymal("anymal", RootJoint::FreeFlyer),
      talos("talos_reduced", RootJoint::FreeFlyer);
  if (stem == "panda") return panda;
  if (stem == "ur5_robot") return ur5;
  if (stem == "solo12") return solo;
  if (stem == "anymal") return anymal;
  return talos;
}

void BM_ForwardKinematicsQ(benchmark::State& st, const std::string& stem) {
  Fixture& f = fixture(stem);
  int s = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(forward_kinematics(f.model, f.data, f.q[s]).data());
    benchmark::ClobberMemory();
    s = (s + 1) % kPool;
  }
}

void BM_ForwardKinematicsQUdU(benchmark::State& st, const std::string& stem) {
  Fixture& f = fixture(stem);
  int s = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(forward_kinematics(f.model, f.data, f.q[s], f.u[s], f.du[s]).data());
    benchmark::ClobberMemory();
    s = (s + 1) % kPool;
  }
}

void BM_ComputeJointJacobians(benchmark::State& st, const std::string& stem) {
  Fixture& f = fixture(stem);
  int s = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(compute_joint_jacobians(f.model, f.data, f.q[s]).data());
    benchmark::ClobberMemory();
    s = (s + 1) % kPool;
  }
}

}  // namespace
}  // namespace rodyn

int main(int argc, char** argv) {
  for (const char* stem : {"panda", "ur5_robot", "solo12", "anymal", "talos_reduced"}) {
    const std::string s = stem;
    benchmark::RegisterBenchmark(("fk_q/" + s).c_str(), rodyn::BM_ForwardKinematicsQ, s);
    benchmark::RegisterBenchmark(("fk_q_u_du/" + s).c_str(), rodyn::BM_ForwardKinematicsQUdU, s);
    benchmark::RegisterBenchmark(("joint_jacobians/" + s).c_str(), rodyn::BM_ComputeJointJacobians,
                                 s);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
