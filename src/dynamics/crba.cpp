// Composite-rigid-body algorithm in world axes at the world origin (as Pinocchio's crba):
// there the Jacobian column J_k of coordinate k is the same for every body that k moves,
// composite inertias add without transforms, and every entry of M is one 6-vector dot.
// Body i, parent λ(i), coordinate k of joint i, unit axis a (joint frame):
//   T_Ii = T_Iλ T_λi(q_i),  T_λi = T_parent_joint[i] X_J(q_i)              (1) root to leaves
//   J_k = Ad(T_Ii) S_k:  revolute [r × ω; ω], ω = C_Ii a;  prismatic [C_Ii a; 0]   (2)
//   I^c_i = Ad*(T_Ii) I_i Ad(T_Ii)⁻¹ + Σ_{c: λ(c)=i} I^c_c                  (3) leaves to root
//   F_k = I^c_i J_k                                                       (4)
//   M_jk = M_kj = J_jᵀ F_k   for j = k's own and ancestor coordinates        (5)
// (5) is the body-frame M_jk = S_jᵀ X_jᵀ I^c_i S_k of [RBDA Table 6.2] without propagating
// F_k up the tree (in world axes every X is the identity). For a depth-first-ordered tree the
// non-zeros of row k to the right of the diagonal are the contiguous block subtree(i):
//   M(k, subtree(i)) = J_kᵀ F_subtree(i)                                  (5')
// Every kernel is fixed size: 1-dof joints a 6-vector J_k and F_k, the free-flyer a 6×6 J.
//                                  Ref: [RBDA 6.2, Table 6.2], [Carpentier 2019] (Pinocchio)
#include "rodyn/dynamics/crba.hpp"

#include <cmath>
#include <new>
#include <type_traits>

#include "dynamics/internal/crba_kernel.hpp"
#include "dynamics/internal/recursive_kernels.hpp"
#include "rodyn/model/configuration.hpp"

namespace rodyn {
namespace internal {
namespace {

/// C_λi = C_0 R(a, θ) for the unit axis a of a revolute joint (C_0 = C of T_parent_joint).
/// For a = σ e_j, σ = ±1 (most URDF joints), R keeps column j and turns the other two; with
/// (j1, j2) the cyclic successors of j:
///   C_0 R e_j1 = c C_0 e_j1 + σs C_0 e_j2,   C_0 R e_j2 = c C_0 e_j2 − σs C_0 e_j1
/// (12 products instead of Rodrigues' matrix and a 3×3 product); any other axis: C_0 R(a, θ).
/// Writes C; returns j, or −1 for an axis that is not ±e_j.
inline int rotate_about_axis(const Matrix3& C0, const Vector3& a, double s, double c, Matrix3& C) {
  int j = -1;
  if (a.y() == 0.0 && a.z() == 0.0)
    j = 0;
  else if (a.x() == 0.0 && a.z() == 0.0)
    j = 1;
  else if (a.x() == 0.0 && a.y() == 0.0)
    j = 2;
  if (j < 0) {
    C.noalias() = C0 * axis_rotation(a, s, c);
    return j;
  }
  const double ss = a[j] > 0.0 ? s : -s;  // a = ±e_j (unit axis)
  const int j1 = j == 2 ? 0 : j + 1, j2 = j == 0 ? 2 : j - 1;
  C.col(j) = C0.col(j);
  C.col(j1) = c * C0.col(j1) + ss * C0.col(j2);
  C.col(j2) = c * C0.col(j2) - ss * C0.col(j1);
  return j;
}

/// (3), first term: I_i in world axes at the world origin for T_Ii = (C, r), as
/// SpatialInertia::transformed (inline, one rank-2 update instead of three outer products):
///   m' = m,  h' = C h + m r,  Θ' = C Θ Cᵀ + (2 rᵀ(Ch) + m rᵀr) 1 − (Ch) rᵀ − r h'ᵀ
/// Written into I_world, which is constructed in place: from_parameters' result initializes it
/// directly (C++17 guaranteed copy elision) instead of being copied over it (measured: the
/// assignment form costs ~15 % of the CRBA's time).
inline void world_inertia(const SpatialInertia& I, const Transform& T, SpatialInertia& I_world) {
  const Matrix3& C = T.C;
  const Vector3& r = T.r;
  const double m = I.mass();
  const Vector3 Ch = C * I.first_moment();
  const Vector3 h = Ch + m * r;
  Matrix3 Theta;
  Theta.noalias() = C * I.inertia_origin() * C.transpose();
  Theta.noalias() -= Ch * r.transpose() + r * h.transpose();
  const double d = 2.0 * r.dot(Ch) + m * r.squaredNorm();
  Eigen::Matrix<double, 10, 1> p;  // [m, h, Θxx, Θxy, Θyy, Θxz, Θyz, Θzz]
  p << m, h, Theta(0, 0) + d, Theta(0, 1), Theta(1, 1) + d, Theta(0, 2), Theta(1, 2),
      Theta(2, 2) + d;
  static_assert(std::is_trivially_destructible<SpatialInertia>::value, "placement new below");
  ::new (&I_world) SpatialInertia(SpatialInertia::from_parameters(p));
}

/// (1), (2) and the first term of (3) for body i.
inline void forward_body(const Model& model, Data& data, int i, const double* q) {
  const int k = model.idx_v[i];
  const double qi = q[model.idx_q[i]];
  const Transform& T0 = model.T_parent_joint[i];
  const Transform& T_Ip = data.T_IB[model.parent[i]];
  Transform& T_pB = data.T_pB[i];
  Transform& T_IB = data.T_IB[i];
  const Vector3& a = model.joint_axis[i];
  switch (model.joint_type[i]) {
    case JointType::Revolute:
    case JointType::Continuous: {
      const int j = rotate_about_axis(T0.C, a, std::sin(qi), std::cos(qi), T_pB.C);
      T_pB.r = T0.r;
      T_IB.C.noalias() = T_Ip.C * T_pB.C;
      T_IB.r = T_Ip.r + T_Ip.C * T_pB.r;
      data.S.col(k).head<3>().setZero();
      data.S.col(k).tail<3>() = a;
      // ω = C_Ii a, for a = ±e_j the column ±C_Ii e_j
      Vector3 w;
      if (j < 0)
        w.noalias() = T_IB.C * a;
      else if (a[j] > 0.0)
        w = T_IB.C.col(j);
      else
        w = -T_IB.C.col(j);
      data.J.col(k).head<3>() = T_IB.r.cross(w);
      data.J.col(k).tail<3>() = w;
      break;
    }
    case JointType::Prismatic: {
      T_pB.C = T0.C;
      T_pB.r = T0.r + qi * (T0.C * a);
      T_IB.C.noalias() = T_Ip.C * T_pB.C;
      T_IB.r = T_Ip.r + T_Ip.C * T_pB.r;
      data.S.col(k).head<3>() = a;
      data.S.col(k).tail<3>().setZero();
      data.J.col(k).head<3>() = T_IB.C * a;
      data.J.col(k).tail<3>().setZero();
      break;
    }
    case JointType::FreeFlyer:
      update_joint_placement(model, data, i, q);
      for (int c = k; c < k + 6; ++c) data.J.col(c) = act(T_IB, s_col(data, c)).vector();
      break;
  }
  world_inertia(model.inertia[i], T_IB, data.I_Ic[i]);
}

/// (4) and (5) for a 1-dof joint i with coordinate k; the lower triangle too when `both`.
inline void backward_1dof(const Model& model, Data& data, int i, Eigen::MatrixXd& M, bool both) {
  const int k = model.idx_v[i];
  const Vector6 J_k = data.J.col(k);
  // (4)
  data.F_crb.col(k) = (data.I_Ic[i] * Motion(J_k)).vector();
  if (model.subtrees_contiguous) {
    // (5'): row k over subtree(i) = [k, k + subtree_nv), mirrored into column k
    const int end = k + model.subtree_nv[i];
    M(k, k) = J_k.dot(data.F_crb.col(k));
    for (int c = k + 1; c < end; ++c) {
      const double x = J_k.dot(data.F_crb.col(c));
      M(k, c) = x;
      if (both) M(c, k) = x;
    }
  } else {
    // (5): column k over the ancestors of k (any body order with λ(i) < i)
    const Vector6 F_k = data.F_crb.col(k);
    M(k, k) = J_k.dot(F_k);
    for (int j = model.dof_parent[k]; j >= 0; j = model.dof_parent[j]) {
      const double x = data.J.col(j).dot(F_k);
      M(j, k) = x;
      if (both) M(k, j) = x;
    }
  }
}

/// (4) and (5) for a free-flyer joint i with coordinates k0 … k0+5 (6×6 fixed-size blocks).
inline void backward_free_flyer(const Model& model, Data& data, int i, Eigen::MatrixXd& M,
                                bool both) {
  const int k0 = model.idx_v[i];
  const Matrix6 J6 = data.J.middleCols<6>(k0);
  // (4)
  for (int c = 0; c < 6; ++c)
    data.F_crb.col(k0 + c) = (data.I_Ic[i] * Motion(Vector6(J6.col(c)))).vector();
  // (5) own 6×6 block: upper triangle J_rᵀ F_c (r ≤ c), mirrored, so M is exactly symmetric
  for (int c = 0; c < 6; ++c)
    for (int r = 0; r <= c; ++r) {
      const double x = J6.col(r).dot(data.F_crb.col(k0 + c));
      M(k0 + r, k0 + c) = x;
      if (both) M(k0 + c, k0 + r) = x;
    }
  if (model.subtrees_contiguous) {
    // (5'): M(k0…k0+5, c) = J6ᵀ F_c for c in subtree(i) beyond the joint's own coordinates
    const int end = k0 + model.subtree_nv[i];
    for (int c = k0 + 6; c < end; ++c) {
      const Vector6 x = J6.transpose() * data.F_crb.col(c);
      M.block<6, 1>(k0, c) = x;
      if (both) M.block<1, 6>(c, k0) = x.transpose();
    }
  } else {
    // (5): the ancestors of k0 (a free-flyer that is not the root)
    for (int c = 0; c < 6; ++c) {
      const Vector6 F_k = data.F_crb.col(k0 + c);
      for (int j = model.dof_parent[k0]; j >= 0; j = model.dof_parent[j]) {
        const double x = data.J.col(j).dot(F_k);
        M(j, k0 + c) = x;
        if (both) M(k0 + c, j) = x;
      }
    }
  }
}

}  // namespace

void crba_passes(const Model& model, Data& data, const double* q, Eigen::MatrixXd& M,
                 CrbaOutput output) {
  const int n = model.nbodies;
  const bool both = output == CrbaOutput::Full;
  // (1)-(3) first term: forward pass
  for (int i = 1; i < n; ++i) forward_body(model, data, i, q);
  // (4), (5) and the sum of (3): backward pass; I^c_i is complete when body i is reached
  // zeros between branches (one memset: cheaper than zeroing the strided row tails)
  if (both) M.setZero();
  for (int i = n - 1; i >= 1; --i) {
    if (model.joint_type[i] == JointType::FreeFlyer)
      backward_free_flyer(model, data, i, M, both);
    else
      backward_1dof(model, data, i, M, both);
    const int p = model.parent[i];
    if (p > 0) data.I_Ic[p] += data.I_Ic[i];
  }
}

}  // namespace internal

const Eigen::MatrixXd& crba(const Model& model, Data& data,
                            const Eigen::Ref<const Eigen::VectorXd>& q) {
  internal::check_dynamics_data(model, data, "crba");
  check_configuration(model, q, "q");
  internal::crba_passes(model, data, q.data(), data.M, internal::CrbaOutput::Full);
  data.stage = kStagePositions | kStageJacobians;
  return data.M;
}

}  // namespace rodyn
