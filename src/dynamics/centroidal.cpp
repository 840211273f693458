// Centre of mass and centroidal momentum, world axes, [linear; angular].
//   m = Σᵢ mᵢ,  m I_r_IC = Σᵢ (mᵢ I_r_IBᵢ + C_IBᵢ hᵢ)                         (1)
//   composite inertias (body axes): I^c_i = I_i + Σ_{children c} X*_ic I^c_c X_ci  (2)
//   coordinate k of body b: [f; n_O] = Ad*(T_Ib) (I^c_b S_k)  (momentum at the world origin
//   of the subtree moved by a unit u_k), A_G,k = [f; n_O − I_r_IC × f],
//   J_com,k = f / m                                                           (3)
//   body sums: [L; k_O] = Σᵢ Ad*(T_Ii) (Iᵢ vᵢ),  h_G = [L; k_O − I_r_IC × L]     (4)
//   rate at u̇ = 0: [L̇; k̇_O] = Σᵢ Ad*(T_Ii)(Iᵢ aᵢ⁰ + vᵢ ×f Iᵢ vᵢ),
//   Ȧ_G u = [L̇; k̇_O − I_r_IC × L̇]   (v_C × L = 0)                              (5)
// Ref: [Orin, Goswami, Lee 2013, "Centroidal dynamics of a humanoid robot"], [RBDA 6.2].
#include "rodyn/dynamics/centroidal.hpp"

#include <string>

#include "model/internal/joint_motion.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"

namespace rodyn {

namespace {

// (1) from data.T_IB; returns the total mass, sets data.com.
double compute_com(const Model& model, Data& data, const char* caller) {
  double m = 0.0;
  Vector3 mc = Vector3::Zero();
  for (int i = 1; i < model.nbodies; ++i) {
    const SpatialInertia& I = model.inertia[i];
    m += I.mass();
    mc += I.mass() * data.T_IB[i].r + data.T_IB[i].C * I.first_moment();
  }
  if (!(m > 0.0))
    throw DomainError(std::string(caller) + ": the moving bodies of model '" + model.name +
                      "' have zero total mass");
  data.com = mc / m;
  return m;
}

// (2) into data.Ic (body axes; data.Ic[0] is left zero).
void composite_inertias(const Model& model, Data& data) {
  data.Ic[0] = SpatialInertia::Zero();
  for (int i = 1; i < model.nbodies; ++i) data.Ic[i] = model.inertia[i];
  for (int i = model.nbodies - 1; i > 1; --i) {
    const int p = model.parent[i];
    if (p > 0) data.Ic[p].add_transformed(data.Ic[i], data.T_pB[i]);
  }
}

// (3): momentum [f; n_O] at the world origin, world axes, of velocity coordinate k.
Force column_momentum(const Model& model, const Data& data, int k) {
  const int b = model.dof_body[k];
  const Force B_h = data.Ic[b] * Motion(Vector6(data.S.col(k)));
  return act(data.T_IB[b], B_h);
}

// (4) from data.T_IB and data.v: [L; k_O].
Force body_momentum_sum(const Model& model, const Data& data) {
  Force h;
  for (int i = 1; i < model.nbodies; ++i) h += act(data.T_IB[i], model.inertia[i] * data.v[i]);
  return h;
}

}  // namespace

const Vector3& center_of_mass(const Model& model, Data& data,
                              const Eigen::Ref<const Eigen::VectorXd>& q) {
  forward_kinematics(model, data, q);
  compute_com(model, data, "center_of_mass");
  return data.com;
}

const Vector3& center_of_mass(const Model& model, Data& data,
                              const Eigen::Ref<const Eigen::VectorXd>& q,
                              const Eigen::Ref<const Eigen::VectorXd>& u) {
  forward_kinematics(model, data, q, u);
  const double m = compute_com(model, data, "center_of_mass");
  // m I_v_C = Σᵢ C_IBᵢ (mᵢ v + ω × hᵢ) = L
  Vector3 L = Vector3::Zero();
  for (int i = 1; i < model.nbodies; ++i) {
    const SpatialInertia& I = model.inertia[i];
    const Motion& v = data.v[i];
    L += data.T_IB[i].C * (I.mass() * v.v + v.w.cross(I.first_moment()));
  }
  data.vcom = L / m;
  return data.com;
}

const Eigen::Matrix<double, 3, Eigen::Dynamic>& com_jacobian(
    const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  forward_kinematics(model, data, q);
  const double m = compute_com(model, data, "com_jacobian");
  composite_inertias(model, data);
  // (3), linear rows only
  for (int k = 0; k < model.nv; ++k) data.J_com.col(k) = column_momentum(model, data, k).f / m;
  return data.J_com;
}

const Matrix6X& centroidal_momentum_matrix(const Model& model, Data& data,
                                           const Eigen::Ref<const Eigen::VectorXd>& q) {
  forward_kinematics(model, data, q);
  const double m = compute_com(model, data, "centroidal_momentum_matrix");
  composite_inertias(model, data);
  // (3)
  for (int k = 0; k < model.nv; ++k) {
    const Force h = column_momentum(model, data, k);
    data.A_G.col(k).head<3>() = h.f;
    data.A_G.col(k).tail<3>() = h.n - data.com.cross(h.f);
    data.J_com.col(k) = h.f / m;
  }
  return data.A_G;
}

const Vector6& centroidal_momentum(const Model& model, Data& data,
                                   const Eigen::Ref<const Eigen::VectorXd>& q,
                                   const Eigen::Ref<const Eigen::VectorXd>& u) {
  forward_kinematics(model, data, q, u);
  const double m = compute_com(model, data, "centroidal_momentum");
  // (4)
  const Force h = body_momentum_sum(model, data);
  data.h_G.head<3>() = h.f;
  data.h_G.tail<3>() = h.n - data.com.cross(h.f);
  data.vcom = h.f / m;
  return data.h_G;
}

const Vector6& centroidal_momentum_matrix_rate_times_u(const Model& model, Data& data,
                                                       const Eigen::Ref<const Eigen::VectorXd>& q,
                                                       const Eigen::Ref<const Eigen::VectorXd>& u) {
  centroidal_momentum(model, data, q, u);
  // accelerations at u̇ = 0:  aᵢ⁰ = Ad(T_λi)⁻¹ a_λ⁰ + c_J,i + vᵢ ×ₘ v_J,i,  a_0 = 0
  data.a[0] = Motion();
  for (int i = 1; i < model.nbodies; ++i) {
    const int p = model.parent[i];
    const Motion v_J = internal::joint_velocity(model, i, data.S, u.data() + model.idx_v[i]);
    data.a[i] = act_inv(data.T_pB[i], data.a[p]) + internal::joint_bias(model, i, v_J) +
                cross(data.v[i], v_J);
  }
  data.stage &= ~static_cast<std::uint32_t>(kStageAccelerations);
  // (5)
  Force dh;
  for (int i = 1; i < model.nbodies; ++i) {
    const SpatialInertia& I = model.inertia[i];
    dh += act(data.T_IB[i], I * data.a[i] + cross(data.v[i], I * data.v[i]));
  }
  data.dA_G_u.head<3>() = dh.f;
  data.dA_G_u.tail<3>() = dh.n - data.com.cross(dh.f);
  return data.dA_G_u;
}

Vector6 momentum_about_point(const Model& model, Data& data,
                             const Eigen::Ref<const Eigen::VectorXd>& q,
                             const Eigen::Ref<const Eigen::VectorXd>& u, const Vector3& I_r_IP) {
  centroidal_momentum(model, data, q, u);
  Vector6 h = data.h_G;
  h.tail<3>() += (data.com - I_r_IP).cross(data.h_G.head<3>());
  return h;
}

}  // namespace rodyn
