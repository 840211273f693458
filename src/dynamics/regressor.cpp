// Joint-torque regressor, built like RNEA with 10 force columns per body instead of one.
//   aᵢ = (forward kinematics with a_0 = −I_g):  aᵢ = a_fk,i + [−C_IBᵢᵀ I_g; 0]        (1)
//   Φᵢ = [ I(e_p) aᵢ + vᵢ ×f (I(e_p) vᵢ) ]_{p=1..10}   (6×10; I(θ) is linear in θ)     (2)
//   walking up from i: Y(k, block i) = S_kᵀ F,  F ← X*_{λ(j)←j} F                         (3)
// Ref: [Atkeson, An, Hollerbach 1986], [RBDA 5.3], [RD: 3.5].
#include "rodyn/dynamics/regressor.hpp"

#include "rodyn/core/check.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"

namespace rodyn {

Eigen::VectorXd inertial_parameters(const Model& model) {
  Eigen::VectorXd theta(num_inertial_parameters(model));
  for (int i = 1; i < model.nbodies; ++i)
    theta.segment<10>(10 * (i - 1)) = model.inertia[i].parameters();
  return theta;
}

void joint_torque_regressor(const Model& model, Data& data,
                            const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& u,
                            const Eigen::Ref<const Eigen::VectorXd>& du,
                            Eigen::Ref<Eigen::MatrixXd> Y) {
  check_size("Y (rows)", Y.rows(), model.nv);
  check_size("Y (columns)", Y.cols(), num_inertial_parameters(model));
  forward_kinematics(model, data, q, u, du);
  Y.setZero();
  using Block = Eigen::Matrix<double, 6, 10>;
  for (int i = 1; i < model.nbodies; ++i) {
    const Motion& v = data.v[i];
    // (1)
    Motion a = data.a[i];
    a.v -= data.T_IB[i].C.transpose() * model.gravity;
    // (2)
    Block F;
    for (int p = 0; p < 10; ++p) {
      Eigen::Matrix<double, 10, 1> e = Eigen::Matrix<double, 10, 1>::Zero();
      e[p] = 1.0;
      const SpatialInertia I = SpatialInertia::from_parameters(e);
      F.col(p) = (I * a + cross(v, I * v)).vector();
    }
    // (3)
    for (int j = i; j > 0; j = model.parent[j]) {
      for (int k = model.idx_v[j]; k < model.idx_v[j] + model.nv_joint[j]; ++k)
        Y.row(k).segment<10>(10 * (i - 1)) = data.S.col(k).transpose() * F;
      const Transform& T = data.T_pB[j];  // X*_{λ(j)←j}: [C F; C T + r × (C F)]
      F.topRows<3>() = T.C * F.topRows<3>();
      F.bottomRows<3>() = T.C * F.bottomRows<3>();
      for (int p = 0; p < 10; ++p) F.col(p).tail<3>() += T.r.cross(Vector3(F.col(p).head<3>()));
    }
  }
}

Eigen::MatrixXd joint_torque_regressor(const Model& model, Data& data,
                                       const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& u,
                                       const Eigen::Ref<const Eigen::VectorXd>& du) {
  Eigen::MatrixXd Y(model.nv, num_inertial_parameters(model));
  joint_torque_regressor(model, data, q, u, du, Y);
  return Y;
}

}  // namespace rodyn
