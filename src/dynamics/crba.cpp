// Composite-rigid-body algorithm, in world axes at the world origin (as Pinocchio's crba):
// there the Jacobian column J_k of coordinate k is the same for every body k moves, and
// composite inertias add without transforms.
//   J_k = Ad(T_I b(k)) S_k                                       (1)
//   I^c_i = Ad*(T_Ii) I_i Ad(T_Ii)⁻¹ + Σ_{c: λ(c)=i} I^c_c          (2)  leaves to root
//   M_jk = M_kj = J_jᵀ I^c_b(k) J_k   for j = k's own and ancestor coordinates   (3)
// which equals the body-frame form M_jk = S_jᵀ X_jᵀ I^c S_k of [RBDA Table 6.2].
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
    for (int c = 0; c < ni; ++c) {
      const int k = iv + c;
      // (3)
      const Vector6 F = (Ic * Motion(data.J.col(k))).vector();
      for (int c2 = 0; c2 <= c; ++c2) {
        const double m = data.J.col(iv + c2).dot(F);
        data.M(iv + c2, k) = m;
        data.M(k, iv + c2) = m;
      }
      for (int j = model.dof_parent[iv]; j >= 0; j = model.dof_parent[j]) {
        const double m = data.J.col(j).dot(F);
        data.M(j, k) = m;
        data.M(k, j) = m;
      }
    }
    // (2)
    const int p = model.parent[i];
    if (p > 0) data.I_Ic[p] += Ic;
  }
  data.stage = kStagePositions | kStageJacobians;
  return data.M;
}

}  // namespace rodyn
