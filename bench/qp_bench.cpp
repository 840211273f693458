// Dense QP solve times for the problem sizes of rodyn's controllers (docs/qp.md):
//   Id7:  7-DoF fixed-base inverse dynamics, x = [u̇ (7); τ (7)], 7 equalities
//         M u̇ − τ = −b, 7 two-sided torque-limit rows (14 bounds), task cost ‖J u̇ − ẍ_d‖².
//   Wbc30: 30-DoF floating-base whole-body control, x = [u̇ (30); τ (24); f (12)] = 66,
//         42 equalities (M u̇ + b = Sᵀτ + J_cᵀ f, J_c u̇ = −J̇_c u for 4 point contacts),
//         24 two-sided torque rows + 4 × 5 friction-pyramid rows (68 bounds).
// The data is random but seeded and built with a known feasible point, outside the timed loop.
// Run with --benchmark_repetitions=20 --benchmark_report_aggregates_only=true for medians.

#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/QR>

#include "rodyn/qp/dense_qp.hpp"
#include "rodyn/qp/hierarchical_qp.hpp"

namespace {

using rodyn::DenseQpSolver;
using rodyn::QpProblem;
constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::MatrixXd gaussian(std::mt19937_64& rng, int rows, int cols) {
  std::normal_distribution<double> N(0.0, 1.0);
  Eigen::MatrixXd M(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) M(i, j) = N(rng);
  return M;
}

Eigen::MatrixXd random_mass_matrix(std::mt19937_64& rng, int n) {
  const Eigen::MatrixXd B = gaussian(rng, n, n) / std::sqrt(static_cast<double>(n));
  return B.transpose() * B + 0.5 * Eigen::MatrixXd::Identity(n, n);
}

QpProblem id7_problem() {
  std::mt19937_64 rng(7);
  const int n = 7;
  const Eigen::MatrixXd M = random_mass_matrix(rng, n);
  const Eigen::VectorXd b = 10.0 * gaussian(rng, n, 1);
  const Eigen::MatrixXd J = gaussian(rng, 6, n);
  const Eigen::VectorXd a_d = 20.0 * gaussian(rng, 6, 1);  // demanding: torque limits bind
  const double lambda = 1e-4;
  QpProblem p;
  p.H = Eigen::MatrixXd::Identity(2 * n, 2 * n) * lambda;
  p.H.topLeftCorner(n, n) += J.transpose() * J;
  p.g = Eigen::VectorXd::Zero(2 * n);
  p.g.head(n) = -J.transpose() * a_d;
  p.A.resize(n, 2 * n);
  p.A << M, -Eigen::MatrixXd::Identity(n, n);
  p.b = -b;
  p.C = Eigen::MatrixXd::Zero(n, 2 * n);
  p.C.rightCols(n).setIdentity();
  p.l = Eigen::VectorXd::Constant(n, -15.0);
  p.u = Eigen::VectorXd::Constant(n, 15.0);
  return p;
}

QpProblem wbc30_problem() {
  std::mt19937_64 rng(30);
  const int nv = 30, na = 24, nc = 4, nf = 3 * nc, n = nv + na + nf;
  const double mu = 0.6;
  const Eigen::MatrixXd M = random_mass_matrix(rng, nv);
  const Eigen::MatrixXd J_c = gaussian(rng, nf, nv);
  const Eigen::VectorXd Jdot_u = gaussian(rng, nf, 1);
  Eigen::MatrixXd S_T = Eigen::MatrixXd::Zero(nv, na);  // Sᵀ: actuated joints after the base
  S_T.bottomRows(na).setIdentity();
  // a feasible point: f₀ inside the cones, u̇₀ on the contact constraint, τ₀ within limits;
  // b is chosen so that it satisfies the dynamics
  Eigen::VectorXd f0(nf);
  for (int c = 0; c < nc; ++c) f0.segment<3>(3 * c) << 2.0, -3.0, 50.0;
  const Eigen::VectorXd du0 = J_c.completeOrthogonalDecomposition().solve(-Jdot_u);
  const Eigen::VectorXd tau0 = 5.0 * gaussian(rng, na, 1);
  const Eigen::VectorXd b = S_T * tau0 + J_c.transpose() * f0 - M * du0;
  // cost: 18 task rows (CoM, base orientation, swing-like) + λ ‖x‖²
  const Eigen::MatrixXd J_t = gaussian(rng, 18, nv);
  const Eigen::VectorXd a_d = 30.0 * gaussian(rng, 18, 1);
  const double lambda = 1e-3;
  QpProblem p;
  p.H = Eigen::MatrixXd::Identity(n, n) * lambda;
  p.H.topLeftCorner(nv, nv) += J_t.transpose() * J_t;
  p.g = Eigen::VectorXd::Zero(n);
  p.g.head(nv) = -J_t.transpose() * a_d;
  // M u̇ − Sᵀτ − J_cᵀ f = −b ;  J_c u̇ = −J̇_c u
  p.A = Eigen::MatrixXd::Zero(nv + nf, n);
  p.A.block(0, 0, nv, nv) = M;
  p.A.block(0, nv, nv, na) = -S_T;
  p.A.block(0, nv + na, nv, nf) = -J_c.transpose();
  p.A.block(nv, 0, nf, nv) = J_c;
  p.b.resize(nv + nf);
  p.b << -b, -Jdot_u;
  // torque limits and friction pyramids |f_x|, |f_y| ≤ μ f_z, f_z ≥ 0
  const int m_i = na + 5 * nc;
  p.C = Eigen::MatrixXd::Zero(m_i, n);
  p.l = Eigen::VectorXd::Constant(m_i, -kInf);
  p.u = Eigen::VectorXd::Zero(m_i);
  p.C.block(0, nv, na, na).setIdentity();
  p.l.head(na) = -(tau0.cwiseAbs().array() + 3.0);
  p.u.head(na) = tau0.cwiseAbs().array() + 3.0;
  for (int c = 0; c < nc; ++c) {
    const int row = na + 5 * c, col = nv + na + 3 * c;
    p.C(row + 0, col) = 1.0;
    p.C(row + 0, col + 2) = -mu;  // f_x − μ f_z ≤ 0
    p.C(row + 1, col) = -1.0;
    p.C(row + 1, col + 2) = -mu;  // −f_x − μ f_z ≤ 0
    p.C(row + 2, col + 1) = 1.0;
    p.C(row + 2, col + 2) = -mu;
    p.C(row + 3, col + 1) = -1.0;
    p.C(row + 3, col + 2) = -mu;
    p.C(row + 4, col + 2) = -1.0;  // −f_z ≤ 0
  }
  return p;
}

void solve_cold(benchmark::State& state, const QpProblem& p) {
  DenseQpSolver solver(p);
  const rodyn::QpResult& r = solver.solve();
  if (r.status != rodyn::QpStatus::Optimal) state.SkipWithError(r.message.c_str());
  for (auto _ : state) benchmark::DoNotOptimize(solver.solve().x.data());
  state.counters["iterations"] = r.iterations;
  state.counters["active"] = static_cast<double>((r.active_set.array() != 0).count());
}

void solve_warm(benchmark::State& state, const QpProblem& p) {
  DenseQpSolver solver(p);
  const Eigen::VectorXi warm = solver.solve().active_set;
  for (auto _ : state) benchmark::DoNotOptimize(solver.solve(warm).x.data());
  state.counters["iterations"] = solver.result().iterations;
}

void setup_and_solve(benchmark::State& state, const QpProblem& p) {
  DenseQpSolver solver;
  for (auto _ : state) {
    solver.setup(p);
    benchmark::DoNotOptimize(solver.solve().x.data());
  }
}

// The control-loop pattern when H, A, C change every tick (inverse dynamics: M(q) in A):
// update(problem) refactorizes into the storage of setup() (no allocation), then a cold solve.
// Two problems of the same shape alternate so that every iteration really refactorizes.
void update_and_solve(benchmark::State& state, const QpProblem& p) {
  QpProblem p2 = p;
  p2.H *= 1.01;
  p2.g *= 0.99;
  if (p2.A.rows() > 0) p2.A.leftCols(p2.A.cols() / 2) *= 1.01;
  DenseQpSolver solver(p);
  solver.solve();
  bool flip = false;
  for (auto _ : state) {
    solver.update(flip ? p : p2);
    benchmark::DoNotOptimize(solver.solve().x.data());
    flip = !flip;
  }
  if (solver.result().status != rodyn::QpStatus::Optimal)
    state.SkipWithError(solver.result().message.c_str());
}

void BM_DenseQp_Id7_Cold(benchmark::State& s) { solve_cold(s, id7_problem()); }
void BM_DenseQp_Id7_Warm(benchmark::State& s) { solve_warm(s, id7_problem()); }
void BM_DenseQp_Id7_SetupSolve(benchmark::State& s) { setup_and_solve(s, id7_problem()); }
void BM_DenseQp_Id7_UpdateSolve(benchmark::State& s) { update_and_solve(s, id7_problem()); }
void BM_DenseQp_Wbc30_Cold(benchmark::State& s) { solve_cold(s, wbc30_problem()); }
void BM_DenseQp_Wbc30_Warm(benchmark::State& s) { solve_warm(s, wbc30_problem()); }
void BM_DenseQp_Wbc30_SetupSolve(benchmark::State& s) { setup_and_solve(s, wbc30_problem()); }
void BM_DenseQp_Wbc30_UpdateSolve(benchmark::State& s) { update_and_solve(s, wbc30_problem()); }

// Two-level hierarchy of the 7-DoF arm: level 1 = 6-D task, level 2 = posture, torque bounds
// as an inequality task at level 1, dynamics hard (level 0).
void BM_HierarchicalQp_Id7_TwoLevels(benchmark::State& state) {
  const QpProblem p = id7_problem();
  std::mt19937_64 rng(77);
  const int n = 14;
  rodyn::HqpLevel hard;
  hard.A = p.A;
  hard.b = p.b;
  rodyn::HqpLevel task;
  task.A = Eigen::MatrixXd::Zero(6, n);
  task.A.leftCols(7) = gaussian(rng, 6, 7);
  task.b = 20.0 * gaussian(rng, 6, 1);
  task.C = p.C;
  task.l = p.l;
  task.u = p.u;
  rodyn::HqpLevel posture;
  posture.A = Eigen::MatrixXd::Identity(n, n);
  posture.b = Eigen::VectorXd::Zero(n);
  rodyn::HierarchicalQp hqp;
  const std::vector<rodyn::HqpLevel> levels = {task, posture};
  hqp.setup(n, hard, levels);
  if (hqp.solve().status != rodyn::QpStatus::Optimal) state.SkipWithError("not optimal");
  // per tick: new data of the same shape (update, no allocation) and the lexicographic solve
  for (auto _ : state) {
    hqp.update(hard, levels);
    benchmark::DoNotOptimize(hqp.solve().x.data());
  }
  state.counters["qp_solves"] = hqp.result().qp_solves;
}

}  // namespace

BENCHMARK(BM_DenseQp_Id7_Cold)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DenseQp_Id7_Warm)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DenseQp_Id7_SetupSolve)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DenseQp_Id7_UpdateSolve)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DenseQp_Wbc30_Cold)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DenseQp_Wbc30_Warm)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DenseQp_Wbc30_SetupSolve)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DenseQp_Wbc30_UpdateSolve)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HierarchicalQp_Id7_TwoLevels)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
