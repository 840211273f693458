// Recursive Newton–Euler inverse dynamics.
//
// Body i, parent λ(i); motion/force vectors [linear; angular] in body axes at the body origin.
//   v_i = X_iλ v_λ + S_i u_i                                   (1)
//   a_i = X_iλ a_λ + S_i u̇_i + Ṡ_i u_i + v_i ×ₘ (S_i u_i)      (2)   a_0 = −I_g
//   f_i = I_i a_i + v_i ×f (I_i v_i) − f_ext,i                 (3)
//   τ_i = S_iᵀ f_i,   f_λ += X_iλᵀ f_i                          (4)   Ref: [RBDA Table 5.1]
// Ṡ_i u_i is the free-flyer's joint bias [−B_ω × Cᵀ I_v; 0] (zero for 1-dof joints): its S
// depends on q (DESIGN.md's u_b = [I_v_B; B_ω_IB]), so τ_b = S_1ᵀ f_1 = [I_F; B_T].
#include "rodyn/dynamics/rnea.hpp"

#include "dynamics/internal/recursive_kernels.hpp"
#include "rodyn/model/configuration.hpp"

namespace rodyn {
namespace internal {

void rnea_passes(const Model& model, Data& data, const double* q, const double* u, const double* du,
                 bool gravity, const std::vector<Force>* f_ext, Eigen::VectorXd& tau) {
  const int n = model.nbodies;
  data.v[0] = Motion();
  data.a_gf[0] = gravity ? Motion(-model.gravity, Vector3::Zero()) : Motion();
  // (1)-(3): forward pass, root to leaves
  for (int i = 1; i < n; ++i) {
    update_joint_placement(model, data, i, q);
    const int p = model.parent[i];
    const Transform& T = data.T_pB[i];
    const SpatialInertia& I = model.inertia[i];
    const int iv = model.idx_v[i];
    Motion a = act_inv(T, data.a_gf[p]);
    if (du != nullptr) a += joint_velocity(model, i, data.S, du + iv);
    if (u != nullptr) {
      const Motion v_J = joint_velocity(model, i, data.S, u + iv);
      const Motion v = act_inv(T, data.v[p]) + v_J;
      a += cross(v, v_J);
      if (model.joint_type[i] == JointType::FreeFlyer) a += joint_bias(model, i, v_J);
      data.v[i] = v;
      data.a_gf[i] = a;
      data.f[i] = I * a + cross(v, I * v);
    } else {
      data.v[i] = Motion();
      data.a_gf[i] = a;
      data.f[i] = I * a;
    }
    if (f_ext != nullptr) data.f[i] -= (*f_ext)[i];
  }
  // (4): backward pass, leaves to root
  for (int i = n - 1; i >= 1; --i) {
    const int iv = model.idx_v[i];
    const Force& f = data.f[i];
    if (model.joint_type[i] == JointType::FreeFlyer) {
      tau.segment<6>(iv).noalias() = data.S.middleCols<6>(iv).transpose() * f.vector();
    } else {
      tau[iv] = s_dot(data, iv, f);
    }
    const int p = model.parent[i];
    if (p > 0) data.f[p] += act(data.T_pB[i], f);
  }
  if (du != nullptr)  // armature: τ += diag(a) u̇
    tau += model.armature.cwiseProduct(Eigen::Map<const Eigen::VectorXd>(du, model.nv));
  data.stage = kStagePositions | kStageVelocities;
}

}  // namespace internal

const Eigen::VectorXd& rnea(const Model& model, Data& data,
                            const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& u,
                            const Eigen::Ref<const Eigen::VectorXd>& du) {
  internal::check_dynamics_data(model, data, "rnea");
  check_configuration(model, q, "q");
  check_vector("u", u, model.nv);
  check_vector("du", du, model.nv);
  internal::rnea_passes(model, data, q.data(), u.data(), du.data(), true, nullptr, data.tau);
  return data.tau;
}

const Eigen::VectorXd& rnea(const Model& model, Data& data,
                            const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& u,
                            const Eigen::Ref<const Eigen::VectorXd>& du,
                            const std::vector<Force>& f_ext) {
  internal::check_dynamics_data(model, data, "rnea");
  check_configuration(model, q, "q");
  check_vector("u", u, model.nv);
  check_vector("du", du, model.nv);
  internal::check_external_forces(model, f_ext, "rnea");
  internal::rnea_passes(model, data, q.data(), u.data(), du.data(), true, &f_ext, data.tau);
  return data.tau;
}

Force body_wrench_from_world(const Model& model, const Data& data, int body, const Vector3& I_F,
                             const Vector3& I_T, const Vector3& I_r_IP) {
  if (body < 0 || body >= model.nbodies)
    throw SizeError("body_wrench_from_world: body index " + std::to_string(body) +
                    " out of range [0, " + std::to_string(model.nbodies) + ")");
  if ((data.stage & kStagePositions) == 0 || data.nbodies != model.nbodies)
    throw StateError(
        "body_wrench_from_world: needs the body placements (forward_kinematics(q) "
        "or a dynamics algorithm) first");
  if (!I_F.allFinite() || !I_T.allFinite() || !I_r_IP.allFinite())
    throw DomainError("body_wrench_from_world: non-finite force, torque or point");
  const Transform& T_IB = data.T_IB[body];
  const Vector3 I_T_B = I_T + (I_r_IP - T_IB.r).cross(I_F);
  return {T_IB.C.transpose() * I_F, T_IB.C.transpose() * I_T_B};
}

}  // namespace rodyn
