// Analytical derivatives of the dynamics (include/rodyn/dynamics/rnea_derivatives.hpp), by
// forward-mode differentiation of the Newton–Euler passes of dynamics/rnea.cpp:
//   v_i = X_i v_λ + v_J,   a_i = X_i a_λ + S_i u̇_i + v_i ×ₘ v_J + c_J,
//   f_i = I_i a_i + v_i ×f I_i v_i − f_ext,i,   τ_i = S_iᵀ f_i,   f_λ += X_iᵀ f_i
// For tangent direction k of joint j with body twist s (S_j's column k, body axes):
//   q: δ(X_j m) = −s ×ₘ X_j m,  δ(X_jᵀ f) = X_jᵀ (s ×f f)                                   (1)
//      free-flyer rotation (s = [0; e]): δ(Cᵀ x) = −e × Cᵀ x in v_J, S_j u̇_j and
//      c_J = [−ω × v_lin; 0], and δτ_lin = C (e × f_lin) (τ_lin = C f_lin)                  (2)
//   u: δv_J = s;  free-flyer δc_J = [−(s_ω × v_lin + ω × s_v); 0]                           (3)
// then below j: δv_i = X_i δv_λ, δa_i = X_i δa_λ + δv_i ×ₘ v_J, δf_i = I δa_i +
// δv_i ×f I v_i + v_i ×f I δv_i, and backward δf_λ += X_iᵀ δf_i, δτ_i = S_iᵀ δf_i.      (4)
// A root free-flyer's position directions give zero columns: s = [Cᵀe; 0] ×ₘ [a; 0] = 0 (5)
#include "rodyn/dynamics/rnea_derivatives.hpp"

#include "dynamics/internal/recursive_kernels.hpp"
#include "rodyn/dynamics/aba.hpp"
#include "rodyn/dynamics/minverse.hpp"
#include "rodyn/dynamics/rnea.hpp"
#include "rodyn/model/configuration.hpp"

namespace rodyn {

namespace internal {
void rnea_passes(const Model& model, Data& data, const double* q, const double* u, const double* du,
                 bool gravity, const std::vector<Force>* f_ext, Eigen::VectorXd& tau);
}  // namespace internal

namespace {

using internal::joint_velocity;

// The free-flyer's linear part of a joint motion, Cᵀ x (body axes) of joint i for the 3 u
// entries x at `p`.
Vector3 ff_linear(const Data& data, int iv, const double* p) {
  return data.S.block<3, 3>(0, iv) * Vector3(p[0], p[1], p[2]);
}

// One tangent direction: column c of the output (the joint body j, its coordinate c), with
// respect to q (wrt_q) or u. Nominal quantities from the passes just run: data.T_pB, S, v,
// a_gf, and the accumulated wrenches f (rnea's backward pass adds children into data.f).
void direction(const Model& model, Data& data, const double* u, const double* du, int j, int c,
               bool wrt_q, std::vector<Motion>& dv, std::vector<Motion>& da, std::vector<Force>& df,
               std::vector<char>& hit, Eigen::Ref<Eigen::VectorXd> out) {
  const int n = model.nbodies;
  const bool ff = model.joint_type[j] == JointType::FreeFlyer;
  const int ivj = model.idx_v[j], k = c - ivj;  // coordinate within the joint
  const Motion s = internal::s_col(data, c);
  for (int i = 0; i < n; ++i) hit[i] = 0;
  out.setZero();
  // (1)-(3) at j
  {
    const int p = model.parent[j];
    const Transform& T = data.T_pB[j];
    const Motion v_J = joint_velocity(model, j, data.S, u + ivj);
    const Motion& v = data.v[j];
    Motion dv_J, dc_J;
    Motion dvi, dai;
    if (wrt_q) {
      const Motion Xv = act_inv(T, data.v[p]), Xa = act_inv(T, data.a_gf[p]);
      dvi = cross(s, Xv) * -1.0;
      dai = cross(s, Xa) * -1.0;
      if (ff && k >= 3) {  // (2)
        const Vector3 e = s.w;
        dv_J = Motion(-e.cross(v_J.v), Vector3::Zero());
        dai += Motion(-e.cross(ff_linear(data, ivj, du + ivj)), Vector3::Zero());
        dc_J = Motion(v_J.w.cross(e.cross(v_J.v)), Vector3::Zero());
      }
    } else {  // (3)
      dv_J = s;
      if (ff) dc_J = Motion(-(s.w.cross(v_J.v) + v_J.w.cross(s.v)), Vector3::Zero());
    }
    dvi += dv_J;
    dai += cross(dvi, v_J) + cross(v, dv_J) + dc_J;
    const SpatialInertia& I = model.inertia[j];
    dv[j] = dvi;
    da[j] = dai;
    df[j] = I * dai + cross(dvi, I * v) + cross(v, I * dvi);
    hit[j] = 1;
  }
  // (4) forward below j
  for (int i = j + 1; i < n; ++i) {
    const int p = model.parent[i];
    if (!hit[p]) continue;
    const Transform& T = data.T_pB[i];
    const Motion v_J = joint_velocity(model, i, data.S, u + model.idx_v[i]);
    const Motion& v = data.v[i];
    const SpatialInertia& I = model.inertia[i];
    dv[i] = act_inv(T, dv[p]);
    da[i] = act_inv(T, da[p]) + cross(dv[i], v_J);
    df[i] = I * da[i] + cross(dv[i], I * v) + cross(v, I * dv[i]);
    hit[i] = 1;
  }
  // (4) backward: the subtree, then up the ancestors of j
  for (int i = n - 1; i >= 1; --i) {
    if (!hit[i]) continue;
    const int iv = model.idx_v[i];
    if (model.joint_type[i] == JointType::FreeFlyer)
      out.segment<6>(iv).noalias() = data.S.middleCols<6>(iv).transpose() * df[i].vector();
    else out[iv] = internal::s_dot(data, iv, df[i]);
    const int p = model.parent[i];
    if (p == 0) continue;
    Force up = act(data.T_pB[i], df[i]);
    if (i == j && wrt_q) up = up + act(data.T_pB[i], cross(s, data.f[i]));  // (1)
    if (hit[p]) {
      df[p] = df[p] + up;
    } else {  // an ancestor of j: only the propagated wrench changes
      df[p] = up;
      hit[p] = 1;
    }
  }
  if (ff && wrt_q && k >= 3)  // (2): τ_lin = C f_lin
    out.segment<3>(ivj) += data.S.block<3, 3>(0, ivj).transpose() * s.w.cross(data.f[j].f);
}

void derivatives(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                 const Eigen::Ref<const Eigen::VectorXd>& u,
                 const Eigen::Ref<const Eigen::VectorXd>& du, const std::vector<Force>* f_ext,
                 Eigen::MatrixXd& dtau_dq, Eigen::MatrixXd& dtau_du) {
  internal::rnea_passes(model, data, q.data(), u.data(), du.data(), true, f_ext, data.tau);
  const int nv = model.nv;
  dtau_dq.resize(nv, nv);
  dtau_du.resize(nv, nv);
  auto& w = data.derivatives;
  for (int j = 1; j < model.nbodies; ++j)
    for (int c = model.idx_v[j]; c < model.idx_v[j] + joint_nv(model.joint_type[j]); ++c) {
      // (5) a free-flyer on the world moved along the world axes changes nothing (its parent
      // has v = 0 and a purely linear a₀ = −g, and S does not depend on the position)
      if (model.joint_type[j] == JointType::FreeFlyer && model.parent[j] == 0 &&
          c - model.idx_v[j] < 3)
        dtau_dq.col(c).setZero();
      else
        direction(model, data, u.data(), du.data(), j, c, true, w.dv, w.da, w.df, w.hit,
                  dtau_dq.col(c));
      direction(model, data, u.data(), du.data(), j, c, false, w.dv, w.da, w.df, w.hit,
                dtau_du.col(c));
    }
}

}  // namespace

void compute_rnea_derivatives(const Model& model, Data& data,
                              const Eigen::Ref<const Eigen::VectorXd>& q,
                              const Eigen::Ref<const Eigen::VectorXd>& u,
                              const Eigen::Ref<const Eigen::VectorXd>& du, Eigen::MatrixXd& dtau_dq,
                              Eigen::MatrixXd& dtau_du) {
  internal::check_dynamics_data(model, data, "compute_rnea_derivatives");
  check_configuration(model, q, "q");
  check_vector("u", u, model.nv);
  check_vector("du", du, model.nv);
  derivatives(model, data, q, u, du, nullptr, dtau_dq, dtau_du);
}

void compute_rnea_derivatives(const Model& model, Data& data,
                              const Eigen::Ref<const Eigen::VectorXd>& q,
                              const Eigen::Ref<const Eigen::VectorXd>& u,
                              const Eigen::Ref<const Eigen::VectorXd>& du,
                              const std::vector<Force>& f_ext, Eigen::MatrixXd& dtau_dq,
                              Eigen::MatrixXd& dtau_du) {
  internal::check_dynamics_data(model, data, "compute_rnea_derivatives");
  check_configuration(model, q, "q");
  check_vector("u", u, model.nv);
  check_vector("du", du, model.nv);
  internal::check_external_forces(model, f_ext, "compute_rnea_derivatives");
  derivatives(model, data, q, u, du, &f_ext, dtau_dq, dtau_du);
}

void compute_gravity_derivatives(const Model& model, Data& data,
                                 const Eigen::Ref<const Eigen::VectorXd>& q,
                                 Eigen::MatrixXd& dg_dq) {
  internal::check_dynamics_data(model, data, "compute_gravity_derivatives");
  check_configuration(model, q, "q");
  auto& w = data.derivatives;
  w.zero.setZero(model.nv);
  derivatives(model, data, q, w.zero, w.zero, nullptr, dg_dq, w.scratch);
}

void compute_aba_derivatives(const Model& model, Data& data,
                             const Eigen::Ref<const Eigen::VectorXd>& q,
                             const Eigen::Ref<const Eigen::VectorXd>& u,
                             const Eigen::Ref<const Eigen::VectorXd>& tau, Eigen::MatrixXd& ddu_dq,
                             Eigen::MatrixXd& ddu_du, Eigen::MatrixXd& ddu_dtau) {
  aba(model, data, q, u, tau);  // validates; data.du = u̇
  auto& w = data.derivatives;
  w.ddu = data.du;
  derivatives(model, data, q, u, w.ddu, nullptr, w.dtau_dq, w.dtau_du);
  compute_minverse(model, data, q);
  const int nv = model.nv;
  ddu_dq.resize(nv, nv);
  ddu_du.resize(nv, nv);
  ddu_dq.noalias() = -data.Minv * w.dtau_dq;
  ddu_du.noalias() = -data.Minv * w.dtau_du;
  ddu_dtau = data.Minv;
  data.du = w.ddu;
}

}  // namespace rodyn
