// Multi-task inverse differential kinematics.
//   stacked:      u = (L J̄)⁺ L w̄,  L = diag(√wᵢ)                          (1)
//   prioritized:  N̄₁ = I;  for i = 1..nt:
//                   Ĵᵢ = Lᵢ Jᵢ N̄ᵢ,  uᵢ = Ĵᵢ⁺ Lᵢ (wᵢ* − Jᵢ u)               (2)
//                   u ← u + N̄ᵢ uᵢ                                          (3)
//                   N̄ᵢ₊₁ = I − J̄ᵢ₊₁⁺ J̄ᵢ₊₁,  J̄ᵢ₊₁ = [J₁; …; Jᵢ]             (4)
// (2) with Lᵢ = I is the notes' uᵢ = (JᵢN̄ᵢ)⁺(wᵢ* − Jᵢ Σ_{k<i} N̄ₖuₖ); the damped inverse
// replaces Ĵᵢ⁺ for the lower levels. Ref: [RD: 2.6], [Siciliano & Slotine 1991].

#include "rodyn/ik/differential_ik.hpp"

#include <string>

#include "rodyn/core/check.hpp"
#include "rodyn/core/error.hpp"

namespace rodyn {
namespace {

// Validates task i and returns its row scaling √w (ones when no weights are given).
Eigen::VectorXd row_scale(const TaskEquation& t, int nv, std::size_t i) {
  const std::string name = "tasks[" + std::to_string(i) + "]";
  check_size((name + ".J cols").c_str(), t.J.cols(), nv);
  check_size((name + ".w_star").c_str(), t.w_star.size(), t.J.rows());
  check_finite((name + ".J").c_str(), t.J);
  check_finite((name + ".w_star").c_str(), t.w_star);
  if (t.weight.size() == 0) return Eigen::VectorXd::Ones(t.J.rows());
  check_vector((name + ".weight").c_str(), t.weight, t.J.rows());
  if ((t.weight.array() <= 0.0).any())
    throw DomainError(name + ".weight: expected every weight > 0");
  return t.weight.cwiseSqrt();
}

}  // namespace

Eigen::VectorXd redundancy_resolution(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                      const Eigen::Ref<const Eigen::VectorXd>& w_star,
                                      const Eigen::Ref<const Eigen::VectorXd>& u_0, double rank_tol,
                                      PinvInfo* info) {
  check_vector("w_star", w_star, J.rows());
  const Eigen::MatrixXd Jp = pseudo_inverse(J, rank_tol, info);
  Eigen::VectorXd u = Jp * w_star;
  if (u_0.size() != 0) {
    check_vector("u_0", u_0, J.cols());
    // N u₀ = u₀ − J⁺ (J u₀)
    u += u_0 - Jp * (J * u_0);
  }
  return u;
}

Eigen::VectorXd stacked_differential_ik(const std::vector<TaskEquation>& tasks, int nv,
                                        double rank_tol, PinvInfo* info) {
  Eigen::Index m = 0;
  std::vector<Eigen::VectorXd> scales;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    scales.push_back(row_scale(tasks[i], nv, i));
    m += tasks[i].J.rows();
  }
  // (1)
  Eigen::MatrixXd LJ(m, nv);
  Eigen::VectorXd Lw(m);
  Eigen::Index row = 0;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const Eigen::Index mi = tasks[i].J.rows();
    LJ.middleRows(row, mi) = scales[i].asDiagonal() * tasks[i].J;
    Lw.segment(row, mi) = scales[i].cwiseProduct(tasks[i].w_star);
    row += mi;
  }
  return pseudo_inverse(LJ, rank_tol, info) * Lw;
}

Eigen::VectorXd prioritized_differential_ik(const std::vector<TaskEquation>& tasks, int nv,
                                            const PrioritizedOptions& options,
                                            std::vector<PinvInfo>* info) {
  std::vector<Eigen::VectorXd> scales;
  Eigen::Index m = 0;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    scales.push_back(row_scale(tasks[i], nv, i));
    m += tasks[i].J.rows();
  }
  if (info) info->assign(tasks.size(), PinvInfo{});
  Eigen::VectorXd u = Eigen::VectorXd::Zero(nv);
  Eigen::MatrixXd N = Eigen::MatrixXd::Identity(nv, nv);  // N̄ᵢ
  Eigen::MatrixXd J_bar(m, nv);                           // J̄ᵢ₊₁ (first `row` rows used)
  Eigen::Index row = 0;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const TaskEquation& t = tasks[i];
    const Eigen::Index mi = t.J.rows();
    // (2)
    const Eigen::MatrixXd J_hat = scales[i].asDiagonal() * (t.J * N);
    const Eigen::VectorXd r = scales[i].cwiseProduct(t.w_star - t.J * u);
    const Damping& damping = i == 0 ? options.first_damping : options.lower_damping;
    PinvInfo level;
    const Eigen::MatrixXd J_hat_inv =
        damped_pseudo_inverse(J_hat, damping, options.rank_tol, &level);
    if (info) (*info)[i] = level;
    // (3)
    u += N * (J_hat_inv * r);
    // (4)
    if (i + 1 < tasks.size()) {
      J_bar.middleRows(row, mi) = t.J;
      row += mi;
      N = null_space_projector(J_bar.topRows(row), options.rank_tol);
    }
  }
  return u;
}

}  // namespace rodyn
