// Composite-rigid-body algorithm in body axes (Featherstone's CRBA, [RBDA Table 6.2]).
// Body i, parent λ(i), coordinate k of joint i with motion subspace S_k (body axes),
// T_λi = (C, r) the placement of body i in its parent:
//   T_λi = T_parent_joint[i] X_J(q_i)                                    (1) root to leaves
//   I^c_i = I_i + Σ_{c: λ(c)=i} X_icᵀ I^c_c X_ic                           (2) leaves to root
//   F = I^c_i S_k,   M_kk = S_kᵀ F                                         (3)
//   then up the ancestors j of i:  F ← X_λ(j)jᵀ F,  M_jk = M_kj = S_jᵀ F     (4)
// with the force transform X_λjᵀ [f; n] = [C f; C n + r × C f] and the inertia step (2) as
// SpatialInertia::add_transformed. Revolute joints: S_k = [0; a], F = [a × h; Θ a],
// M_jk = a_j · n; prismatic: S_k = [a; 0], F = [m a; h × a], M_jk = a_j · f; the free-flyer:
// S = [C_Jᵀ 0; 0 1] (u = [I_v_B; B_ω_IB]), so its rows of M are [C_J f; n] and its own block
//   Sᵀ I^c S = [m 1, C_J S(h)ᵀ; S(h) C_Jᵀ, Θ]                               (5)
// No world placements and no Jacobian columns are formed (the world-axes variant needs both:
// one 3×3 product per body and one 6-dot per entry of M); (4) costs one 6-vector transform
// per (coordinate, ancestor body) pair, which wins on the shallow trees of legged robots and
// humanoids and stays below the world-axes form on 7-dof arms (docs/benchmarks.md). The walk
// (4) needs only λ(i) < i, any body order.                Ref: [RBDA 6.2, Table 6.2]
#include "rodyn/dynamics/crba.hpp"

#include <cmath>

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
inline void rotate_about_axis(const Matrix3& C0, const Vector3& a, double s, double c, Matrix3& C) {
  int j = -1;
  if (a.y() == 0.0 && a.z() == 0.0) j = 0;
  else if (a.x() == 0.0 && a.z() == 0.0) j = 1;
  else if (a.x() == 0.0 && a.y() == 0.0) j = 2;
  if (j < 0) {
    C.noalias() = C0 * axis_rotation(a, s, c);
    return;
  }
  const double ss = a[j] > 0.0 ? s : -s;  // a = ±e_j (unit axis)
  const int j1 = j == 2 ? 0 : j + 1, j2 = j == 0 ? 2 : j - 1;
  C.col(j) = C0.col(j);
  C.col(j1) = c * C0.col(j1) + ss * C0.col(j2);
  C.col(j2) = c * C0.col(j2) - ss * C0.col(j1);
}

/// (1) for body i into T (data.crba.T_pB[i]). A free-flyer attaches to the world, whose
/// placement crba never uses: T holds its joint rotation C_J(ξ) instead, as (5) and (4) need.
inline void placement(const Model& model, int i, const double* q, Transform& T) {
  const Transform& T0 = model.T_parent_joint[i];
  const double* qi = q + model.idx_q[i];
  const Vector3& a = model.joint_axis[i];
  switch (model.joint_type[i]) {
    case JointType::Revolute:
    case JointType::Continuous:
      rotate_about_axis(T0.C, a, std::sin(qi[0]), std::cos(qi[0]), T.C);
      T.r = T0.r;
      break;
    case JointType::Prismatic:
      T.C = T0.C;
      T.r.noalias() = T0.C * a;
      T.r = T0.r + qi[0] * T.r;
      break;
    case JointType::FreeFlyer:
      T.C = free_flyer_rotation(qi);
      T.r.setZero();
      break;
  }
}

/// (5): the free-flyer's own 6×6 block (upper triangle; the lower one too when `both`).
inline void free_flyer_block(const Model& model, const Data& data, int i, Eigen::MatrixXd& M,
                             bool both) {
  const int k = model.idx_v[i];
  const SpatialInertia& Ic = data.Ic[i];
  const Matrix3& C_J = data.crba.T_pB[i].C;
  const double m = Ic.mass();
  const Vector3& h = Ic.first_moment();
  const Matrix3& Theta = Ic.inertia_origin();
  for (int r = 0; r < 3; ++r) {
    M(k + r, k + r) = m;
    for (int c = r + 1; c < 3; ++c) {
      M(k + r, k + c) = 0.0;
      if (both) M(k + c, k + r) = 0.0;
    }
  }
  for (int a = 0; a < 3; ++a) {
    const Vector3 x = C_J * Vector3::Unit(a).cross(h);  // column a of C_J S(h)ᵀ
    for (int l = 0; l < 3; ++l) {
      M(k + l, k + 3 + a) = x[l];
      if (both) M(k + 3 + a, k + l) = x[l];
    }
    for (int b = 0; b <= a; ++b) {
      M(k + 3 + b, k + 3 + a) = Theta(b, a);
      if (both) M(k + 3 + a, k + 3 + b) = Theta(b, a);
    }
  }
}

/// (3) and (4) for the coordinate k of 1-dof joint i.
inline void column(const Model& model, const Data& data, int i, Eigen::MatrixXd& M, bool both) {
  const int k = model.idx_v[i];
  const SpatialInertia& Ic = data.Ic[i];
  const Vector3& a = model.joint_axis[i];
  Vector3 f, n;  // F = I^c_i S_k
  if (model.joint_type[i] == JointType::Prismatic) {
    f = Ic.mass() * a;
    n = Ic.first_moment().cross(a);
    M(k, k) = a.dot(f);
  } else {
    f = a.cross(Ic.first_moment());
    n.noalias() = Ic.inertia_origin() * a;
    M(k, k) = a.dot(n);
  }
  for (int j = i; model.parent[j] > 0;) {
    const Transform& T = data.crba.T_pB[j];
    const Vector3 f_p = T.C * f;  // F ← X_λ(j)jᵀ F
    n = T.C * n + T.r.cross(f_p);
    f = f_p;
    j = model.parent[j];
    const int kj = model.idx_v[j];
    switch (model.joint_type[j]) {
      case JointType::Revolute:
      case JointType::Continuous:
      case JointType::Prismatic: {
        const double x =
            model.joint_axis[j].dot(model.joint_type[j] == JointType::Prismatic ? f : n);
        M(kj, k) = x;
        if (both) M(k, kj) = x;
        break;
      }
      case JointType::FreeFlyer: {
        const Vector3 top = data.crba.T_pB[j].C * f;  // C_J f
        M.block<3, 1>(kj, k) = top;
        M.block<3, 1>(kj + 3, k) = n;
        if (both) {
          M.block<1, 3>(k, kj) = top.transpose();
          M.block<1, 3>(k, kj + 3) = n.transpose();
        }
        break;
      }
    }
  }
}

}  // namespace

void crba_passes(const Model& model, Data& data, const double* q, Eigen::MatrixXd& M,
                 CrbaOutput output) {
  const int nb = model.nbodies;
  const bool both = output == CrbaOutput::Full;
  // (1), and the first term of (2)
  for (int i = 1; i < nb; ++i) {
    placement(model, i, q, data.crba.T_pB[i]);
    data.Ic[i] = model.inertia[i];
  }
  // zeros between branches (one memset: cheaper than zeroing the strided row tails)
  if (both) M.setZero();
  // (3)-(5) and the sum of (2); I^c_i is complete when body i is reached
  for (int i = nb - 1; i >= 1; --i) {
    if (model.joint_type[i] == JointType::FreeFlyer) {
      free_flyer_block(model, data, i, M, both);  // attached to the world: no ancestors
      continue;
    }
    column(model, data, i, M, both);
    const int p = model.parent[i];
    if (p > 0) data.Ic[p].add_transformed(data.Ic[i], data.crba.T_pB[i]);
  }
  M.diagonal() += model.armature;  // M + diag(a)
}

}  // namespace internal

const Eigen::MatrixXd& crba(const Model& model, Data& data,
                            const Eigen::Ref<const Eigen::VectorXd>& q) {
  internal::check_dynamics_data(model, data, "crba");
  check_configuration(model, q, "q");
  internal::crba_passes(model, data, q.data(), data.M, internal::CrbaOutput::Full);
  return data.M;
}

}  // namespace rodyn
