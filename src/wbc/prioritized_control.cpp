// Multi-task control (include/rodyn/wbc/prioritized_control.hpp).
//   equal:   A = [W₁^½ J₁; …],  b = [W₁^½ (ẇ₁ − J̇₁u); …],  u̇ = A⁺ b                  (1)
//   strict:  u̇ ← u̇ + (Jᵢ Nᵢ)⁺ (ẇᵢ − J̇ᵢ u − Jᵢ u̇),  N ← N − (Jᵢ Nᵢ)⁺ Jᵢ Nᵢ           (2)
// A⁺ by a truncated SVD.
#include "rodyn/wbc/prioritized_control.hpp"

#include <algorithm>

#include "rodyn/core/error.hpp"

namespace rodyn {

namespace {

int check_tasks(const std::vector<MotionTask>& tasks) {
  if (tasks.empty()) throw SizeError("multi-task control: no task");
  const auto nv = tasks.front().J.cols();
  for (const MotionTask& t : tasks)
    if (t.J.cols() != nv || t.dJ_u.size() != t.rows() || t.dw.size() != t.rows() ||
        t.weight.size() != t.rows())
      throw SizeError("multi-task control: task '" + t.name + "' is sized for another problem");
  return static_cast<int>(nv);
}

// x = A⁺ b with the singular values below tol · max(1, σ_max) dropped; returns the rank.
int truncated_solve(Eigen::JacobiSVD<Eigen::MatrixXd>& svd, const Eigen::MatrixXd& A,
                    const Eigen::VectorXd& b, double tol, Eigen::VectorXd& x) {
  svd.compute(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();
  const double cut = tol * std::max(1.0, s.size() ? s[0] : 0.0);
  int rank = 0;
  while (rank < s.size() && s[rank] > cut) ++rank;
  x = svd.matrixV().leftCols(rank) *
      (svd.matrixU().leftCols(rank).transpose() * b).cwiseQuotient(s.head(rank));
  return rank;
}

}  // namespace

// (1)
const Eigen::VectorXd& stacked_task_accelerations(const std::vector<MotionTask>& tasks,
                                                  PrioritizedControlData& d) {
  const int nv = check_tasks(tasks);
  int rows = 0;
  for (const MotionTask& t : tasks) rows += t.rows();
  d.A.resize(rows, nv);
  d.b.resize(rows);
  int r = 0;
  for (const MotionTask& t : tasks) {
    const Eigen::VectorXd w = t.weight.cwiseMax(0.0).cwiseSqrt();
    d.A.middleRows(r, t.rows()) = w.asDiagonal() * t.J;
    d.b.segment(r, t.rows()) = w.cwiseProduct(t.dw - t.dJ_u);
    r += t.rows();
  }
  truncated_solve(d.svd, d.A, d.b, d.rank_tolerance, d.du);
  d.residual.assign(tasks.size(), 0.0);
  d.rank.assign(tasks.size(), 0);
  for (std::size_t i = 0; i < tasks.size(); ++i) d.residual[i] = tasks[i].residual(d.du);
  return d.du;
}

// (2)
const Eigen::VectorXd& prioritized_task_accelerations(const std::vector<MotionTask>& tasks,
                                                      PrioritizedControlData& d) {
  const int nv = check_tasks(tasks);
  d.N = Eigen::MatrixXd::Identity(nv, nv);
  d.du = Eigen::VectorXd::Zero(nv);
  d.residual.assign(tasks.size(), 0.0);
  d.rank.assign(tasks.size(), 0);
  Eigen::VectorXd step;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const MotionTask& t = tasks[i];
    d.JN = t.J * d.N;
    d.r = t.dw - t.dJ_u - t.J * d.du;
    d.rank[i] = truncated_solve(d.svd, d.JN, d.r, d.rank_tolerance, step);
    d.du += step;
    // N ← N − (J N)⁺ (J N) = N − V_r V_rᵀ (V_r: the right singular vectors kept)
    const auto V = d.svd.matrixV().leftCols(d.rank[i]);
    d.N -= V * V.transpose();
  }
  for (std::size_t i = 0; i < tasks.size(); ++i) d.residual[i] = tasks[i].residual(d.du);
  return d.du;
}

}  // namespace rodyn
