#pragma once
/// Multi-task control of a floating-base robot at the acceleration level, with equal and with
/// strict priorities (the course's multi-task operational-space control):
///   equal:   u̇ = argmin Σᵢ ‖Wᵢ^½ (Jᵢ u̇ + J̇ᵢ u − ẇᵢ*)‖²  (least norm: stacked, weighted)
///   strict:  u̇ = Σᵢ u̇ᵢ,  u̇ᵢ = (Jᵢ Nᵢ)⁺ (ẇᵢ* − J̇ᵢ u − Jᵢ Σ_{k<i} u̇ₖ),
///            N₁ = I,  N_{i+1} = Nᵢ − (Jᵢ Nᵢ)⁺ Jᵢ Nᵢ
/// (Nᵢ the projector onto the null space of the tasks above i). The torques follow from the
/// support-consistent inverse dynamics (wbc/support_inverse_dynamics.hpp). Pseudo-inverses
/// truncate singular values below rank_tolerance · max(1, σ_max).
/// Ref: [RD: multi-task control, null-space projection], [Siciliano & Slotine 1991].

#include <vector>

#include <Eigen/SVD>

#include "rodyn/wbc/motion_task.hpp"

namespace rodyn {

/// Results and workspace of the two solves (sized by the first call for the tasks' shapes).
struct PrioritizedControlData {
  Eigen::VectorXd du;            ///< (nv) u̇
  std::vector<double> residual;  ///< per task ‖Jᵢ u̇ + J̇ᵢ u − ẇᵢ*‖
  std::vector<int> rank;         ///< per task (strict): rank of Jᵢ Nᵢ, the directions it fixes
  double rank_tolerance = 1e-9;  ///< σ ≤ tol · max(1, σ_max) counts as zero
  // workspace
  Eigen::MatrixXd N, JN, A;
  Eigen::VectorXd b, r;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd;
};

/// Equal priority: the tasks stacked with their row weights, the least-norm least-squares u̇.
/// @throws SizeError (no task, or tasks of different nv)
const Eigen::VectorXd& stacked_task_accelerations(const std::vector<MotionTask>& tasks,
                                                  PrioritizedControlData& data);

/// Strict priority, first task highest, by the recursive null-space formulation above.
/// @throws SizeError (no task, or tasks of different nv)
const Eigen::VectorXd& prioritized_task_accelerations(const std::vector<MotionTask>& tasks,
                                                      PrioritizedControlData& data);

}  // namespace rodyn
