#pragma once
// Kernels shared by the recursive dynamics algorithms (rnea, crba, aba, minverse, coriolis).
// Not public API.
//
// Body i, parent λ(i); T_λi = (C, r) = data.T_pB[i]; motion/force vectors [linear; angular]
// in body axes at the body origin (Featherstone's body-frame algebra, linear first):
//   X_iλ m  = Ad(T_λi)⁻¹ m = [Cᵀ(v − r × ω); Cᵀ ω]        (act_inv, motions parent → child)
//   X_iλᵀ f = Ad*(T_λi) f  = [C F; C T + r × C F]          (act, forces child → parent)
//   IA_λ += X_iλᵀ Ia X_iλ                                   (add_articulated_to_parent)
#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "model/internal/joint_motion.hpp"
#include "rodyn/core/check.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/core/format.hpp"
#include "rodyn/math/skew.hpp"
#include "rodyn/model/data.hpp"

namespace rodyn {
namespace internal {

/// Throws SizeError when `data` was made for another model.
inline void check_dynamics_data(const Model& model, const Data& data, const char* caller) {
  if (data.nv != model.nv || data.nbodies != model.nbodies || data.nq != model.nq)
    throw SizeError(std::string(caller) + ": Data was made for another model (nv " +
                    std::to_string(data.nv) + " vs " + std::to_string(model.nv) + ")");
}

/// Validates a per-body external wrench list: size nbodies, finite entries.
inline void check_external_forces(const Model& model, const std::vector<Force>& f_ext,
                                  const char* caller) {
  if (static_cast<int>(f_ext.size()) != model.nbodies)
    throw SizeError(std::string(caller) + ": f_ext: expected " + std::to_string(model.nbodies) +
                    " wrenches (one per body, world body 0 included), got " +
                    std::to_string(f_ext.size()));
  for (int i = 0; i < model.nbodies; ++i)
    if (!f_ext[i].f.allFinite() || !f_ext[i].n.allFinite())
      throw DomainError(std::string(caller) + ": f_ext[" + std::to_string(i) + "] (body '" +
                        model.body_name[i] + "'): non-finite value");
}

/// Placement of joint i: writes data.T_pB[i], data.T_IB[i] and the subspace columns of S.
inline void update_joint_placement(const Model& model, Data& data, int i, const double* q) {
  const Transform T = joint_placement(model, i, q + model.idx_q[i]);
  data.T_pB[i] = T;
  data.T_IB[i] = data.T_IB[model.parent[i]] * T;
  if (model.joint_type[i] == JointType::FreeFlyer) {
    const Matrix3 C_J = model.T_parent_joint[i].C.transpose() * T.C;
    joint_subspace(model, i, C_J, data.S);
  } else {
    joint_subspace(model, i, Matrix3::Identity(), data.S);
  }
}

/// Motion of column k of S.
inline Motion s_col(const Data& data, int k) {
  return {data.S.col(k).head<3>(), data.S.col(k).tail<3>()};
}
/// S_kᵀ f (power of a unit rate of coordinate k against wrench f).
inline double s_dot(const Data& data, int k, const Force& f) {
  return data.S.col(k).head<3>().dot(f.f) + data.S.col(k).tail<3>().dot(f.n);
}

/// IA_λ += X_iλᵀ Ia X_iλ for T_λi = (C, r):  with Ia = [A B; Bᵀ D] rotated to parent axes
/// (A₁ = C A Cᵀ, B₁ = C B Cᵀ, D₁ = C D Cᵀ) and the shift L = [1 0; S(r) 1]:
///   L [A₁ B₁; B₁ᵀ D₁] Lᵀ = [A₁,  B₁ − A₁S;  SA₁ + B₁ᵀ,  D₁ + SB₁ − (SA₁ + B₁ᵀ)S],  S = S(r)
inline void add_articulated_to_parent(const Transform& T, const Matrix6& Ia, Matrix6& IA_parent) {
  const Matrix3& C = T.C;
  const Matrix3 A1 = C * Ia.topLeftCorner<3, 3>() * C.transpose();
  const Matrix3 B1 = C * Ia.topRightCorner<3, 3>() * C.transpose();
  const Matrix3 D1 = C * Ia.bottomRightCorner<3, 3>() * C.transpose();
  const Matrix3 S = skew(T.r);
  const Matrix3 L = S * A1 + B1.transpose();  // bottom-left block
  IA_parent.topLeftCorner<3, 3>() += A1;
  IA_parent.bottomLeftCorner<3, 3>() += L;
  IA_parent.topRightCorner<3, 3>() += L.transpose();
  IA_parent.bottomRightCorner<3, 3>() += D1 + S * B1 - L * S;
}

/// Momentum-like product I m for a 6×6 inertia matrix stored as Matrix6.
inline Force mul6(const Matrix6& I, const Motion& m) {
  Vector6 x;
  x << m.v, m.w;
  const Vector6 y = I * x;
  return Force(y);
}

/// Relative threshold below which D_i = S_iᵀ IA_i S_i counts as singular (D ≤ tol · max|diag IA|).
constexpr double kSingularArticulatedTolerance = 1e-14;

/// The message of a failed pivot: "CALLER: singular articulated inertia at joint 'X'
/// (DETAIL): M(q) is not positive definite; ...".
inline std::string singular_message(const Model& model, int i, const char* caller,
                                    const std::string& detail) {
  return std::string(caller) + ": singular articulated inertia at joint '" + model.joint_name[i] +
         "' (" + detail +
         "): M(q) is not positive definite; the subtree of that joint has no inertia along its motion (a massless chain) or a "
         "negative principal moment — fix the <inertial> values, make the joint fixed, or give "
         "it armature (set_armature)";
}

/// Throws SingularInertiaError unless the scalar pivot D (armature included) is positive and
/// not negligible against IA.
inline void check_articulated_scalar(const Model& model, int i, double D, const Matrix6& IA,
                                     const char* caller) {
  const double scale =
      std::max(IA.diagonal().cwiseAbs().maxCoeff(), model.armature[model.idx_v[i]]);
  if (!(D > kSingularArticulatedTolerance * scale))
    throw SingularInertiaError(singular_message(model, i, caller,
                                                "D = " + format_number(D) + " <= 0"),
                               model.joint_name[i]);
}

/// U_i = IA_i S_i and D_i⁻¹ = (S_iᵀ U_i + a_i)⁻¹ of the 1-dof joint i (a_i its armature),
/// written into data.aba.U and data.aba.D_inv at idx_v[i]; throws as check_articulated_scalar.
/// Returns D_i⁻¹.
inline double articulated_pivot(const Model& model, Data& data, int i, const char* caller) {
  const int iv = model.idx_v[i];
  const Matrix6& IA = data.aba.IA[i];
  data.aba.U.col(iv).noalias() = IA * data.S.col(iv);
  const double D = data.S.col(iv).dot(data.aba.U.col(iv)) + model.armature[iv];
  check_articulated_scalar(model, i, D, IA, caller);
  return data.aba.D_inv[iv] = 1.0 / D;
}

/// 6×6 D⁻¹ of a free-flyer by Cholesky of D + diag(a); throws SingularInertiaError when it is
/// not positive definite.
inline void invert_articulated_6(const Model& model, int i, const Matrix6& D_links, Matrix6& D_inv,
                                 const char* caller) {
  Matrix6 D = D_links;
  D.diagonal() += model.armature.segment<6>(model.idx_v[i]);
  const Eigen::LLT<Matrix6> llt(D);
  const double scale = D.diagonal().cwiseAbs().maxCoeff();
  if (llt.info() != Eigen::Success ||
      !(llt.matrixLLT().diagonal().minCoeff() > std::sqrt(kSingularArticulatedTolerance * scale)))
    throw SingularInertiaError(
        singular_message(model, i, caller, "the 6x6 D of the free-flyer is not positive definite"),
        model.joint_name[i]);
  D_inv.setIdentity();
  llt.solveInPlace(D_inv);
}

/// The RNEA passes (src/dynamics/rnea.cpp) on validated inputs. u == nullptr means u = 0,
/// du == nullptr means u̇ = 0, f_ext == nullptr means no external wrenches; gravity selects
/// a_0 = −I_g or a_0 = 0. Writes τ into `tau` (nv) and sets data.stage.
void rnea_passes(const Model& model, Data& data, const double* q, const double* u, const double* du,
                 bool gravity, const std::vector<Force>* f_ext, Eigen::VectorXd& tau);

}  // namespace internal
}  // namespace rodyn
