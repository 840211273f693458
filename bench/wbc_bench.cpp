// The whole-body controller's solve per control step (issue 14 §5): ANYmal standing on its
// four feet (18 DoF, 3 levels above the hard one: CoM + base orientation, posture, the force
// distribution; 4-facet cones; torque limits 40 N·m), from a standing state with a small
// velocity, warm (the hierarchy set up by an earlier call). BM_WholeBodyControllerAnymal: one
// WholeBodyController::compute (kinematics, tasks, CRBA, b + g, the hierarchical QP).
//
// Over a trot (issue 14 §5): the states of a 10 s ANYmal trot at 0.4 m/s in rodyn's rigid
// contact simulator (1 kHz, recorded once), replayed through a fresh controller; per control
// step the time of compute() and of its QP (median, 99th percentile, max) and the active-set
// iterations. BM_WholeBodyTrot/1 warm-starts every level's QP from the previous step's active
// set, /0 solves cold. BM_WholeBodyTrotDenseQp solves, at each step, the same problem as one
// weighted dense QP (the hard level as constraints, the levels as costs weighted 1, 1e-3,
// 1e-6), the alternative the hierarchy replaces, timed the same way.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/model/configuration.hpp"
#include "rodyn/model/urdf.hpp"
#include "rodyn/qp/dense_qp.hpp"
#include "rodyn/sim/simulator.hpp"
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
  s.qp.hqp.warm_start = state.range(0) != 0;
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
  double iterations = 0.0, steps = 0.0;
  for (auto _ : state) {
    x.t += 1e-3;
    benchmark::DoNotOptimize(wbc.compute(x).data());
    iterations += wbc.last_qp()->hierarchy().result().iterations;
    steps += 1.0;
  }
  state.counters["qp_time_us"] = 1e6 * wbc.last_qp()->solve_time();
  state.counters["qp_solves"] = wbc.last_qp()->hierarchy().result().qp_solves;
  state.counters["iterations_per_step"] = iterations / steps;
}
// /1 warm-started across steps, /0 cold (after 1 s of the benchmark's clock the fixed state
// and the moved CoM reference make torque limits bind: the QP path with its active sets)
BENCHMARK(BM_WholeBodyControllerAnymal)->Arg(1)->Arg(0);

const Model& anymal() {
  static const Model model =
      load_urdf(std::string(RODYN_SHARED_MODELS_DIR) + "/anymal.urdf", RootJoint::FreeFlyer);
  return model;
}

WholeBodyControllerSettings trot_settings(bool warm) {
  WholeBodyControllerSettings s;
  s.feet = {"LF_FOOT", "LH_FOOT", "RF_FOOT", "RH_FOOT"};
  s.qp.tau_max = Eigen::VectorXd::Constant(12, 40.0);
  s.qp.hqp.warm_start = warm;
  s.gait.start = 0.5;
  s.gait.end = 10.5;
  s.gait.period = 0.5;
  s.gait.duty = 0.6;
  s.gait.phase = {0.0, 0.5, 0.5, 0.0};
  s.gait.velocity = Vector3(0.4, 0.0, 0.0);
  return s;
}

// The states the controller saw in a 10.5 s trot (simulated once).
const std::vector<RobotState>& trot_states() {
  static const std::vector<RobotState> states = [] {
    const Model& m = anymal();
    WholeBodyControllerSettings s = trot_settings(true);
    Eigen::VectorXd q0 = neutral(m);
    const double posture[12] = {0, 0.4, -0.8, 0, -0.4, 0.8, 0, 0.4, -0.8, 0, -0.4, 0.8};
    for (int k = 0; k < 12; ++k) q0[7 + k] = posture[k];
    Data d(m);
    forward_kinematics(m, d, q0);
    double lowest = 1e9;
    for (const std::string& f : s.feet)
      lowest = std::min(lowest, frame_placement(m, d, m.frame_id(f)).r.z());
    q0[2] -= lowest;
    s.posture = q0;
    WholeBodyController wbc(m, s);
    // record what compute() is handed
    struct Recorder final : Controller {
      WholeBodyController& inner;
      std::vector<RobotState> seen;
      explicit Recorder(WholeBodyController& c) : inner(c) {}
      const Eigen::VectorXd& compute(const RobotState& x) override {
        seen.push_back(x);
        return inner.compute(x);
      }
      std::string name() const override { return "recorder"; }
    } recorder(wbc);
    Environment env;
    env.planes.emplace_back();
    env.planes.back().mu = 0.8;
    for (const std::string& f : s.feet) {
      ContactPoint c;
      c.frame = f;
      env.points.push_back(c);
    }
    SimulationOptions o;
    o.contact_model = ContactModel::Rigid;
    o.dt = 1e-3;
    o.duration = 10.5;
    Simulator sim(m, recorder, env, o);
    sim.reset(q0, Eigen::VectorXd::Zero(m.nv));
    sim.run();
    return recorder.seen;
  }();
  return states;
}

struct StepTimes {
  std::vector<double> step, qp, iterations;
  void add_counters(benchmark::State& state, const char* prefix) const {
    auto stats = [&](std::vector<double> v, const std::string& name) {
      std::sort(v.begin(), v.end());
      state.counters[prefix + name + "_median_us"] = 1e6 * v[v.size() / 2];
      state.counters[prefix + name + "_p99_us"] = 1e6 * v[v.size() * 99 / 100];
      state.counters[prefix + name + "_max_us"] = 1e6 * v.back();
    };
    if (!step.empty()) stats(step, "step");
    if (!qp.empty()) stats(qp, "qp");
    double it = 0;
    for (double i : iterations) it += i;
    if (!iterations.empty())
      state.counters[std::string(prefix) + "iterations_per_step"] =
          it / static_cast<double>(iterations.size());
  }
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void BM_WholeBodyTrot(benchmark::State& state) {
  const std::vector<RobotState>& states = trot_states();
  const Model& m = anymal();
  WholeBodyControllerSettings s = trot_settings(state.range(0) != 0);
  s.posture = states.front().q;
  StepTimes times;
  for (auto _ : state) {
    state.PauseTiming();
    WholeBodyController wbc(m, s);
    times = StepTimes();
    state.ResumeTiming();
    for (const RobotState& x : states) {
      const auto t0 = std::chrono::steady_clock::now();
      benchmark::DoNotOptimize(wbc.compute(x).data());
      times.step.push_back(seconds_since(t0));
      times.qp.push_back(wbc.last_qp()->solve_time());
      times.iterations.push_back(wbc.last_qp()->hierarchy().result().iterations);
    }
  }
  times.add_counters(state, "");
  state.counters["steps"] = static_cast<double>(states.size());
}
BENCHMARK(BM_WholeBodyTrot)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->Iterations(3);

// The same problems as one weighted dense QP per step.
void BM_WholeBodyTrotDenseQp(benchmark::State& state) {
  const std::vector<RobotState>& states = trot_states();
  const Model& m = anymal();
  WholeBodyControllerSettings s = trot_settings(true);
  s.posture = states.front().q;
  StepTimes dense;
  const double weights[] = {1.0, 1e-3, 1e-6};
  for (auto _ : state) {
    state.PauseTiming();
    WholeBodyController wbc(m, s);
    dense = StepTimes();
    std::map<std::tuple<Eigen::Index, Eigen::Index, Eigen::Index>, DenseQpSolver> solvers;
    QpProblem p;
    for (const RobotState& x : states) {
      wbc.compute(x);
      const HierarchicalQp& h = wbc.last_qp()->hierarchy();
      const Eigen::Index n = h.hard().A.cols();
      state.ResumeTiming();
      const auto t0 = std::chrono::steady_clock::now();
      p.H = 1e-9 * Eigen::MatrixXd::Identity(n, n);
      p.g = Eigen::VectorXd::Zero(n);
      for (std::size_t k = 0; k < h.levels().size() && k < 3; ++k) {
        const HqpLevel& L = h.levels()[k];
        p.H.noalias() += weights[k] * L.A.transpose() * L.A;
        p.g.noalias() -= weights[k] * L.A.transpose() * L.b;
      }
      p.A = h.hard().A;
      p.b = h.hard().b;
      p.C = h.hard().C;
      p.l = h.hard().l;
      p.u = h.hard().u;
      DenseQpSolver& solver = solvers[{n, p.b.size(), p.l.size()}];
      if (solver.workspace().n == n) solver.update(p);
      else solver.setup(p);
      const QpResult& r = solver.solve();
      benchmark::DoNotOptimize(r.x.data());
      dense.qp.push_back(seconds_since(t0));
      dense.iterations.push_back(r.iterations);
      state.PauseTiming();
    }
    state.ResumeTiming();
  }
  dense.add_counters(state, "dense_");
}
BENCHMARK(BM_WholeBodyTrotDenseQp)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
