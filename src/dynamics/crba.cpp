// Composite-rigid-body algorithm, in world axes at the world origin (as Pinocchio's crba):
// there the Jacobian column J_k of coordinate k is the same for every body k moves, and
// composite inertias add without transforms.
//   J_k = Ad(T_I b(k)) S_k                                       (1)
//   I^c_i = Ad*(T_Ii) I_i Ad(T_Ii)⁻¹ + Σ_{c: λ(c)=i} I^c_c          (2)  leaves to root
//   M_jk = M_kj = J_jᵀ I^c_b(k) J_k   for j = k's own and ancestor coordinates   (3)
// which equals the body-frame form M_jk = S_jᵀ X_jᵀ I^c S_k of [RBDA Table 6.2].
// With F_k = I^c_b(k) J_k stored per coordinate, (3) for a depth-first-ordered tree is one
// contiguous block per joint: M(i, subtree(i)) = J_iᵀ F_subtree(i) (Pinocchio's layout).
#include "rodyn/dynamics/crba.hpp"

#include "dynamics/internal/recursive_kernels.hpp"
#include "rodyn/model/configuration.hpp"

namespace rodyn {

const Eigen::MatrixXd& crba(const Model& model, Data& data,
                            const Eigen::Ref<const Eigen::VectorXd>& q) {
  internal::check_dynamics_data(model, data, "crba");
  check_configuration(model, q, "q");
  const int n = model.nbodies;
  for (int i = 1; i < n; ++i) {
    internal::update_joint_placement(model, data, i, q.data());
    const Transform& T_IB = data.T_IB[i];
    // (1)
    for (int k = model.idx_v[i]; k < model.idx_v[i] + model.nv_joint[i]; ++k)
      data.J.col(k) = act(T_IB, internal::s_col(data, k)).vector();
    data.I_Ic[i] = model.inertia[i].transformed(T_IB);
  }
  data.M.setZero();
  for (int i = n - 1; i >= 1; --i) {
    const int iv = model.idx_v[i], ni = model.nv_joint[i];
    const SpatialInertia& Ic = data.I_Ic[i];
    // F_k = I^c_i J_k for the coordinates of joint i (I^c_i is complete: its subtree is done)
    for (int k = iv; k < iv + ni; ++k)
      data.F_crb.col(k) = (Ic * Motion(Vector6(data.J.col(k)))).vector();
    if (model.subtrees_contiguous) {
      // M(i, subtree(i)) = J_iᵀ F_subtree(i): one contiguous block per joint (upper triangle)
      const int ns = model.subtree_nv[i];
      data.M.block(iv, iv, ni, ns).noalias() =
          data.J.middleCols(iv, ni).transpose().lazyProduct(data.F_crb.middleCols(iv, ns));
    } else {
      // general tree order: walk the ancestors of each coordinate
      for (int k = iv; k < iv + ni; ++k) {
        for (int c2 = iv; c2 <= k; ++c2) data.M(c2, k) = data.J.col(c2).dot(data.F_crb.col(k));
        for (int j = model.dof_parent[iv]; j >= 0; j = model.dof_parent[j])
          data.M(j, k) = data.J.col(j).dot(data.F_crb.col(k));
      }
    }
    const int p = model.parent[i];
    if (p > 0) data.I_Ic[p] += Ic;
  }
  // both triangles (the upper one holds every non-zero entry)
  data.M.triangularView<Eigen::StrictlyLower>() = data.M.transpose();
  data.stage = kStagePositions | kStageJacobians;
  return data.M;
}

}  // namespace rodyn
