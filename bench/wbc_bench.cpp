// The whole-body controller's solve per control step (issue 14 §5): ANYmal standing on its
// four feet (18 DoF, 3 levels above the hard one: CoM + base orientation, posture, the force
// distribution; 4-facet cones; torque limits 40 N·m), from a standing state with a small
// velocity, warm (the hierarchy set up by an earlier call). BM_WholeBodyControllerAnymal: one
// WholeBodyController::compute (kinematics, tasks, CRBA, b + g, the hierarchical QP).
#include <benchmark/benchmark.h>

#include <random>
#include <string>

#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/model/configuration.hpp"
#include "rodyn/model/urdf.hpp"
#include "rodyn/wbc/whole_body_controller.hpp"

namespace {

using namespace rodyn;

void BM_WholeBodyControllerAnymal(benchmark::State& state) {
  const Model model =
      load_urdf(std::string(RODYN_SHARED_MODELS_DIR) + "/anymal.urdf", RootJoint::FreeFlyer);
  WholeBodyControllerSettings s;
  s.feet = {"LF_FOOT", "LH_FOOT", "RF_FOOT", "RH_FOOT"};
  s.qp.tau_max = Eigen::VectorXd::Constant(12, 40.0);
  s.com = {{1.0, Vector3(0.03, 0.02, 0.0)}};
  WholeBodyController wbc(model, s);
  RobotState x;
  x.q = neutral(model);
  const double posture[12] = {0, 0.4, -0.8, 0, -0.4, 0.8, 0, 0.4, -0.8, 0, -0.4, 0.8};
  for (int k = 0; k < 12; ++k) x.q[7 + k] = posture[k];
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uni(-0.05, 0.05);
  x.u = Eigen::VectorXd::NullaryExpr(model.nv, [&] { return uni(rng); });
  x.t = 0.2;
  wbc.compute(x);  // sets the hierarchy up
  for (auto _ : state) {
    x.t += 1e-3;
    benchmark::DoNotOptimize(wbc.compute(x).data());
  }
  state.counters["qp_time_us"] = 1e6 * wbc.last_qp()->solve_time();
  state.counters["qp_solves"] = wbc.last_qp()->hierarchy().result().qp_solves;
}
BENCHMARK(BM_WholeBodyControllerAnymal);

}  // namespace

BENCHMARK_MAIN();
