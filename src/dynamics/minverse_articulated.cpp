// M⁻¹ by the articulated-body recursion, all unit-τ right-hand sides at once: the direct
// algorithm (M is never formed), kept beside the faster LᵀDL one of minverse.cpp as an
// independent second algorithm.
//
// ABA at u = 0, a_0 = 0 is linear in τ; carried for the unit columns e_k it gives M⁻¹.
// Body i, parent λ(i); F_i (6×nv) = articulated bias forces pA_i of every unit τ (backward),
// then the body accelerations of every unit τ (forward). Coordinates of joint i: rows R_i.
// Backward, leaves to root:
//   U_i = IA_i S_i,  D_i = S_iᵀ U_i                                             (1)
//   M⁻¹[R_i, R_i] = D_i⁻¹,  M⁻¹[R_i, subtree(i) \ R_i] = −D_i⁻¹ S_iᵀ F_i         (2)
//   F_λ += X_iλᵀ (F_i + U_i M⁻¹[R_i, subtree(i)]),  IA_λ += X_iλᵀ (IA_i − U_i D_i⁻¹ U_iᵀ) X_iλ (3)
// Forward, root to leaves, columns k ≥ idx_v(i) only (the upper triangle):
//   A = X_iλ F_λ,  M⁻¹[R_i, k] −= D_i⁻¹ U_iᵀ A,  F_i = A + S_i M⁻¹[R_i, k]         (4)
// Bodies are numbered with λ(i) < i, so subtree(i) ⊂ [idx_v(i), model.subtree_v_end[i]).
//                                              Ref: [Carpentier 2018], [RBDA Table 7.1]
#include "rodyn/dynamics/minverse.hpp"

#include "dynamics/internal/recursive_kernels.hpp"
#include "rodyn/model/configuration.hpp"

namespace rodyn {

const Eigen::MatrixXd& compute_minverse_articulated(const Model& model, Data& data,
                                                    const Eigen::Ref<const Eigen::VectorXd>& q) {
  internal::check_dynamics_data(model, data, "compute_minverse_articulated");
  check_configuration(model, q, "q");
  const int n = model.nbodies, nv = model.nv;
  for (int i = 1; i < n; ++i) {
    internal::update_joint_placement(model, data, i, q.data());
    data.aba.IA[i] = model.inertia[i].matrix();
    data.minverse.F[i].rightCols(nv - model.idx_v[i]).setZero();
  }
  data.Minv.setZero();

  // (1)-(3): backward pass
  for (int i = n - 1; i >= 1; --i) {
    const int iv = model.idx_v[i], p = model.parent[i];
    const int end = model.subtree_v_end[i];
    const Matrix6& IA = data.aba.IA[i];
    Matrix6X& F = data.minverse.F[i];
    if (model.joint_type[i] != JointType::FreeFlyer) {
      const double Dinv =
          internal::articulated_pivot(model, data, i, "compute_minverse_articulated");
      const Vector6 s = data.S.col(iv);
      const Vector6 Ui = data.aba.U.col(iv);
      // (2)
      data.Minv(iv, iv) = Dinv;
      for (int k = iv + 1; k < end; ++k) data.Minv(iv, k) = -Dinv * s.dot(F.col(k));
      // (3)
      if (p > 0) {
        Matrix6X& Fp = data.minverse.F[p];
        for (int k = iv; k < end; ++k) {
          const Vector6 pa = F.col(k) + data.Minv(iv, k) * Ui;
          Fp.col(k) += act(data.T_pB[i], Force(pa)).vector();
        }
        const Matrix6 Ia = IA - (Dinv * Ui) * Ui.transpose();
        internal::add_articulated_to_parent(data.T_pB[i], Ia, data.aba.IA[p]);
      }
    } else {
      const Matrix6 S6 = data.S.middleCols<6>(iv);
      const Matrix6 U6 = IA * S6;
      data.aba.U.middleCols<6>(iv) = U6;
      const Matrix6 D = S6.transpose() * U6;
      Matrix6& Dinv = data.aba.D6_inv[i];
      internal::invert_articulated_6(model, i, D, Dinv, "compute_minverse_articulated");
      // (2)
      data.Minv.block<6, 6>(iv, iv) = Dinv;
      const Matrix6 DinvSt = Dinv * S6.transpose();
      for (int k = iv + 6; k < end; ++k)
        data.Minv.block<6, 1>(iv, k).noalias() = -DinvSt * F.col(k);
      // (3)
      if (p > 0) {
        Matrix6X& Fp = data.minverse.F[p];
        for (int k = iv; k < end; ++k) {
          const Vector6 pa = F.col(k) + U6 * data.Minv.block<6, 1>(iv, k);
          Fp.col(k) += act(data.T_pB[i], Force(pa)).vector();
        }
        const Matrix6 Ia = IA - U6 * Dinv * U6.transpose();
        internal::add_articulated_to_parent(data.T_pB[i], Ia, data.aba.IA[p]);
      }
    }
  }

  // (4): forward pass over the upper triangle
  for (int i = 1; i < n; ++i) {
    const int iv = model.idx_v[i], p = model.parent[i];
    Matrix6X& F = data.minverse.F[i];
    const Transform& T = data.T_pB[i];
    if (model.joint_type[i] != JointType::FreeFlyer) {
      const Vector6 s = data.S.col(iv);
      const Vector6 UDinv = data.aba.D_inv[iv] * data.aba.U.col(iv);
      for (int k = iv; k < nv; ++k) {
        Vector6 A = Vector6::Zero();
        if (p > 0) {
          A = act_inv(T, Motion(data.minverse.F[p].col(k))).vector();
          data.Minv(iv, k) -= UDinv.dot(A);
        }
        F.col(k) = A + data.Minv(iv, k) * s;
      }
    } else {
      const Matrix6 S6 = data.S.middleCols<6>(iv);
      const Matrix6 UDinvT = data.aba.D6_inv[i] * data.aba.U.middleCols<6>(iv).transpose();
      for (int k = iv; k < nv; ++k) {
        Vector6 A = Vector6::Zero();
        if (p > 0) {
          A = act_inv(T, Motion(data.minverse.F[p].col(k))).vector();
          data.Minv.block<6, 1>(iv, k).noalias() -= UDinvT * A;
        }
        F.col(k).noalias() = A + S6 * data.Minv.block<6, 1>(iv, k);
      }
    }
  }
  data.Minv.triangularView<Eigen::StrictlyLower>() = data.Minv.transpose();
  data.stage = kStagePositions;
  return data.Minv;
}

}  // namespace rodyn
