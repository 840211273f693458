// Articulated-body algorithm.
//
// Body i, parent λ(i); vectors [linear; angular] in body axes at the body origin.
// Pass 1, root to leaves:
//   v_i = X_iλ v_λ + S_i u_i,   c_i = Ṡ_i u_i + v_i ×ₘ S_i u_i                 (1)
//   IA_i = I_i,   pA_i = v_i ×f (I_i v_i) − f_ext,i                             (2)
// Pass 2, leaves to root:
//   U_i = IA_i S_i,   D_i = S_iᵀ U_i,   u_i = τ_i − S_iᵀ pA_i                   (3)
//   Ia = IA_i − U_i D_i⁻¹ U_iᵀ,   pa = pA_i + Ia c_i + U_i D_i⁻¹ u_i
//   IA_λ += X_iλᵀ Ia X_iλ,   pA_λ += X_iλᵀ pa                                  (4)
// Pass 3, root to leaves (a_0 = −I_g: gravity as base acceleration):
//   a'_i = X_iλ a_λ + c_i,   u̇_i = D_i⁻¹ (u_i − U_iᵀ a'_i),   a_i = a'_i + S_i u̇_i   (5)
//                                                          Ref: [RBDA Table 7.1]
// The free-flyer (6 coordinates, S = [Cᵀ 0; 0 1]) uses a 6×6 D_i, inverted by Cholesky.
#include "rodyn/dynamics/aba.hpp"

#include "dynamics/internal/recursive_kernels.hpp"
#include "rodyn/model/configuration.hpp"

namespace rodyn {
namespace {

void aba_passes(const Model& model, Data& data, const double* q, const double* u, const double* tau,
                const std::vector<Force>* f_ext) {
  const int n = model.nbodies;
  data.v[0] = Motion();
  // (1)-(2)
  for (int i = 1; i < n; ++i) {
    internal::update_joint_placement(model, data, i, q);
    const int p = model.parent[i];
    const SpatialInertia& I = model.inertia[i];
    const Motion v_J = internal::joint_velocity(model, i, data.S, u + model.idx_v[i]);
    const Motion v = act_inv(data.T_pB[i], data.v[p]) + v_J;
    data.v[i] = v;
    Motion c = cross(v, v_J);
    if (model.joint_type[i] == JointType::FreeFlyer) c += internal::joint_bias(model, i, v_J);
    data.aba.c[i] = c;
    data.aba.IA[i] = I.matrix();
    data.aba.pA[i] = cross(v, I * v);
    if (f_ext != nullptr) data.aba.pA[i] -= (*f_ext)[i];
  }
  // (3)-(4)
  for (int i = n - 1; i >= 1; --i) {
    const int iv = model.idx_v[i], p = model.parent[i];
    const Matrix6& IA = data.aba.IA[i];
    if (model.joint_type[i] != JointType::FreeFlyer) {
      const double Dinv = internal::articulated_pivot(model, data, i, "aba");
      const Vector6 s = data.S.col(iv);
      const Vector6 Ui = data.aba.U.col(iv);
      const double ui = tau[iv] - s.dot(data.aba.pA[i].vector());
      data.aba.u[iv] = ui;
      if (p > 0) {
        const Matrix6 Ia = IA - (Dinv * Ui) * Ui.transpose();
        const Vector6 pa = data.aba.pA[i].vector() + Ia * data.aba.c[i].vector() + (Dinv * ui) * Ui;
        internal::add_articulated_to_parent(data.T_pB[i], Ia, data.aba.IA[p]);
        data.aba.pA[p] += act(data.T_pB[i], Force(pa));
      }
    } else {
      const Matrix6 S6 = data.S.middleCols<6>(iv);
      const Matrix6 U6 = IA * S6;
      data.aba.U.middleCols<6>(iv) = U6;
      const Matrix6 D = S6.transpose() * U6;
      internal::invert_articulated_6(model, i, D, data.aba.D6_inv[i], "aba");
      const Vector6 ui = Eigen::Map<const Vector6>(tau + iv) -
                         S6.transpose() * data.aba.pA[i].vector();
      data.aba.u.segment<6>(iv) = ui;
      if (p > 0) {
        const Matrix6 UDinv = U6 * data.aba.D6_inv[i];
        const Matrix6 Ia = IA - UDinv * U6.transpose();
        const Vector6 pa = data.aba.pA[i].vector() + Ia * data.aba.c[i].vector() + UDinv * ui;
        internal::add_articulated_to_parent(data.T_pB[i], Ia, data.aba.IA[p]);
        data.aba.pA[p] += act(data.T_pB[i], Force(pa));
      }
    }
  }
  // (5)
  data.a_gf[0] = Motion(-model.gravity, Vector3::Zero());
  for (int i = 1; i < n; ++i) {
    const int iv = model.idx_v[i];
    const Motion a = act_inv(data.T_pB[i], data.a_gf[model.parent[i]]) + data.aba.c[i];
    const Vector6 a6 = a.vector();
    if (model.joint_type[i] != JointType::FreeFlyer) {
      const double dui = data.aba.D_inv[iv] * (data.aba.u[iv] - data.aba.U.col(iv).dot(a6));
      data.du[iv] = dui;
      data.a_gf[i] = Motion(a6 + dui * data.S.col(iv));
    } else {
      const Vector6 dui = data.aba.D6_inv[i] * (data.aba.u.segment<6>(iv) -
                                                data.aba.U.middleCols<6>(iv).transpose() * a6);
      data.du.segment<6>(iv) = dui;
      data.a_gf[i] = Motion(a6 + data.S.middleCols<6>(iv) * dui);
    }
  }
  data.stage = kStagePositions | kStageVelocities;
}

}  // namespace

const Eigen::VectorXd& aba(const Model& model, Data& data,
                           const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& u,
                           const Eigen::Ref<const Eigen::VectorXd>& tau) {
  internal::check_dynamics_data(model, data, "aba");
  check_configuration(model, q, "q");
  check_vector("u", u, model.nv);
  check_vector("tau", tau, model.nv);
  aba_passes(model, data, q.data(), u.data(), tau.data(), nullptr);
  return data.du;
}

const Eigen::VectorXd& aba(const Model& model, Data& data,
                           const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& u,
                           const Eigen::Ref<const Eigen::VectorXd>& tau,
                           const std::vector<Force>& f_ext) {
  internal::check_dynamics_data(model, data, "aba");
  check_configuration(model, q, "q");
  check_vector("u", u, model.nv);
  check_vector("tau", tau, model.nv);
  internal::check_external_forces(model, f_ext, "aba");
  aba_passes(model, data, q.data(), u.data(), tau.data(), &f_ext);
  return data.du;
}

}  // namespace rodyn
