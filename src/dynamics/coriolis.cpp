// Coriolis matrix by composite (subtree) sums of the body-level factorization.
//
// World axes at the world origin: J_k (column of coordinate k, the same in every body that k
// moves), J̇_k, body velocity v_i, inertia I_i. Newton–Euler f_i = I_i a_i + v_i ×f I_i v_i with
// a_i = J_i u̇ + J̇_i u gives b = Σ_i J_iᵀ (I_i J̇_i u + v_i ×f I_i v_i). Choosing
//   B_i = ½ [(v_i ×f) I_i − I_i (v_i ×ₘ) + F̄(I_i v_i)],   F̄(f) m := m ×f f           (1)
// gives B_i v_i = v_i ×f I_i v_i, and with İ_i = (v_i ×f) I_i − I_i (v_i ×ₘ):
//   Ṁ − 2C = Σ_i [J̇_iᵀ I_i J_i − (J̇_iᵀ I_i J_i)ᵀ] − Σ_i J_iᵀ F̄(I_i v_i) J_i,
// skew since F̄(f) = [0 −S(F); −S(F) −S(T)] is skew.
// Coordinates j, k share the bodies of the subtree of the deeper one, s, so with composite
//   Ic_s = Σ_{i ∈ subtree(s)} I_i,   Bc_s = Σ_{i ∈ subtree(s)} B_i                    (2)
//   C_jk = J_jᵀ (Ic_s J̇_k + Bc_s J_k)   (k on s, j an ancestor-or-self coordinate)     (3)
//   C_kj = J_kᵀ (Ic_s J̇_j + Bc_s J_j) = (Ic_s J_k)ᵀ J̇_j + (Bc_sᵀ J_k)ᵀ J_j              (4)
// and C_jk = 0 when neither body supports the other.
//                          Ref: [Echeandia & Wensing 2021], [Garofalo et al. 2013]
#include "rodyn/dynamics/coriolis.hpp"

#include "dynamics/internal/recursive_kernels.hpp"
#include "rodyn/kinematics/jacobian.hpp"
#include "rodyn/model/configuration.hpp"

namespace rodyn {
namespace {

// F̄(f) with F̄(f) m = m ×f f.
Matrix6 force_bar(const Force& f) {
  Matrix6 X;
  X.topLeftCorner<3, 3>().setZero();
  X.topRightCorner<3, 3>() = -skew(f.f);
  X.bottomLeftCorner<3, 3>() = -skew(f.f);
  X.bottomRightCorner<3, 3>() = -skew(f.n);
  return X;
}

}  // namespace

const Eigen::MatrixXd& coriolis_matrix(const Model& model, Data& data,
                                       const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& u) {
  internal::check_dynamics_data(model, data, "coriolis_matrix");
  check_configuration(model, q, "q");
  check_vector("u", u, model.nv);
  compute_joint_jacobian_rates(model, data, q, u);
  const int n = model.nbodies;
  // (1)
  for (int i = 1; i < n; ++i) {
    const Transform& T = data.T_IB[i];
    const SpatialInertia I = model.inertia[i].transformed(T);
    const Motion v = act(T, data.v[i]);
    const Matrix6 I6 = I.matrix();
    const Matrix6 vxf_I = force_cross_matrix(v) * I6;
    const Matrix6 I_vxm = I6 * motion_cross_matrix(v);
    data.coriolis.I_Ic[i] = I;
    data.coriolis.I_Bc[i] = 0.5 * (vxf_I - I_vxm + force_bar(I * v));
  }
  // (2)
  for (int i = n - 1; i >= 1; --i) {
    const int p = model.parent[i];
    if (p > 0) {
      data.coriolis.I_Ic[p] += data.coriolis.I_Ic[i];
      data.coriolis.I_Bc[p] += data.coriolis.I_Bc[i];
    }
  }
  data.C.setZero();
  for (int i = 1; i < n; ++i) {
    const SpatialInertia& Ic = data.coriolis.I_Ic[i];
    const Matrix6& Bc = data.coriolis.I_Bc[i];
    const int iv = model.idx_v[i], ni = model.nv_joint[i];
    for (int c = 0; c < ni; ++c) {
      const int k = iv + c;
      const Vector6 J_k = data.J.col(k);
      const Vector6 F = (Ic * Motion(data.dJ.col(k))).vector() + Bc * J_k;  // (3)
      const Vector6 G = (Ic * Motion(J_k)).vector();                        // (4)
      const Vector6 H = Bc.transpose() * J_k;
      for (int c2 = 0; c2 < ni; ++c2) data.C(iv + c2, k) = data.J.col(iv + c2).dot(F);
      for (int j = model.dof_parent[iv]; j >= 0; j = model.dof_parent[j]) {
        data.C(j, k) = data.J.col(j).dot(F);
        data.C(k, j) = G.dot(data.dJ.col(j)) + H.dot(data.J.col(j));
      }
    }
  }
  return data.C;
}

}  // namespace rodyn
