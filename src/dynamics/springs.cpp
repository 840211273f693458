// Springs.
//   linear:  d = ‖p_Q − p_P‖,  U = ½ k (d − d0)²,  F_Q = −k (d − d0) n = −F_P,  n = (p_Q − p_P)/d
//            τ = J_P,Qᵀ F_Q + J_P,Pᵀ F_P = −(J_P,Q − J_P,P)ᵀ k (d − d0) n          (1)
//            (d0 = 0: F_Q = −k (p_Q − p_P), smooth at d = 0)
//   joint:   U = ½ k (q_j − q0)²,  τ_j = −k (q_j − q0)                              (2)
// Ref: [RD: 3.2 potential energy, 3.3 generalized forces].
#include "rodyn/dynamics/springs.hpp"

#include <cmath>
#include <string>

#include "rodyn/core/check.hpp"
#include "rodyn/dynamics/external_forces.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/jacobian.hpp"

namespace rodyn {

namespace {

/// Below this distance (m) the direction of a spring with d0 > 0 is undefined.
constexpr double kSpringMinLength = 1e-12;

void check_spring(const Model& model, const Spring& s, std::size_t index) {
  const std::string where = "spring " + std::to_string(index);
  if (!std::isfinite(s.k) || s.k < 0.0)
    throw ModelError(where + ": stiffness k must be finite and >= 0");
  if (!std::isfinite(s.rest)) throw ModelError(where + ": non-finite rest value");
  if (s.kind == Spring::Kind::Linear) {
    for (int b : {s.body_A, s.body_B})
      if (b < 0 || b >= model.nbodies)
        throw NameError(where + ": body index " + std::to_string(b) + " out of range");
    if (s.rest < 0.0) throw ModelError(where + ": rest length d0 must be >= 0");
    if (!s.A_r_AP.allFinite() || !s.B_r_BQ.allFinite())
      throw ModelError(where + ": non-finite point");
  } else {
    if (s.joint < 1 || s.joint >= model.nbodies)
      throw NameError(where + ": joint (body) index " + std::to_string(s.joint) + " out of range");
    if (model.nv_joint[s.joint] != 1)
      throw ModelError(where + ": joint '" + model.joint_name[s.joint] +
                       "' is not a 1-dof joint (joint springs need revolute/prismatic joints)");
  }
}

// p_P, p_Q of a linear spring from data.T_IB.
void spring_points(const Data& data, const Spring& s, Vector3& p, Vector3& q) {
  p = data.T_IB[s.body_A].act(s.A_r_AP);
  q = data.T_IB[s.body_B].act(s.B_r_BQ);
}

}  // namespace

Spring Spring::linear(int body_A, const Vector3& A_r_AP, int body_B, const Vector3& B_r_BQ,
                      double k, double d0) {
  Spring s;
  s.kind = Kind::Linear;
  s.body_A = body_A;
  s.A_r_AP = A_r_AP;
  s.body_B = body_B;
  s.B_r_BQ = B_r_BQ;
  s.k = k;
  s.rest = d0;
  return s;
}

Spring Spring::between_frames(const Model& model, int frame_F, const Vector3& F_r_FP, int frame_G,
                              const Vector3& G_r_GQ, double k, double d0) {
  const int nf = static_cast<int>(model.frames.size());
  for (int f : {frame_F, frame_G})
    if (f < 0 || f >= nf)
      throw NameError("Spring::between_frames: frame index " + std::to_string(f) + " out of range");
  const Frame& F = model.frames[frame_F];
  const Frame& G = model.frames[frame_G];
  return linear(F.body, F.T_BF.act(F_r_FP), G.body, G.T_BF.act(G_r_GQ), k, d0);
}

Spring Spring::on_joint(int joint, double k, double q0) {
  Spring s;
  s.kind = Kind::Joint;
  s.joint = joint;
  s.k = k;
  s.rest = q0;
  return s;
}

double spring_potential_energy(const Model& model, Data& data,
                               const Eigen::Ref<const Eigen::VectorXd>& q,
                               const std::vector<Spring>& springs) {
  forward_kinematics(model, data, q);
  double U = 0.0;
  for (std::size_t n = 0; n < springs.size(); ++n) {
    const Spring& s = springs[n];
    check_spring(model, s, n);
    if (s.kind == Spring::Kind::Linear) {
      Vector3 p, r;
      spring_points(data, s, p, r);
      const double e = (r - p).norm() - s.rest;
      U += 0.5 * s.k * e * e;
    } else {
      const double e = q[model.idx_q[s.joint]] - s.rest;
      U += 0.5 * s.k * e * e;
    }
  }
  return U;
}

void spring_generalized_force(const Model& model, Data& data,
                              const Eigen::Ref<const Eigen::VectorXd>& q,
                              const std::vector<Spring>& springs,
                              Eigen::Ref<Eigen::VectorXd> tau_s) {
  check_size("tau_s", tau_s.size(), model.nv);
  compute_joint_jacobians(model, data, q);
  tau_s.setZero();
  for (std::size_t n = 0; n < springs.size(); ++n) {
    const Spring& s = springs[n];
    check_spring(model, s, n);
    if (s.kind == Spring::Kind::Joint) {
      // (2)
      tau_s[model.idx_v[s.joint]] -= s.k * (q[model.idx_q[s.joint]] - s.rest);
      continue;
    }
    // (1)
    Vector3 p, r;
    spring_points(data, s, p, r);
    const Vector3 I_r_PQ = r - p;
    const double d = I_r_PQ.norm();
    Vector3 F_Q;
    if (s.rest == 0.0) {
      F_Q = -s.k * I_r_PQ;
    } else {
      if (d < kSpringMinLength)
        throw DomainError("spring " + std::to_string(n) +
                          ": points coincide (d = " + std::to_string(d) +
                          " m) with rest length d0 > 0: the force direction is undefined");
      F_Q = -s.k * (d - s.rest) * (I_r_PQ / d);
    }
    add_generalized_force(model, data, {s.body_B, s.B_r_BQ, F_Q, Vector3::Zero()}, tau_s);
    add_generalized_force(model, data, {s.body_A, s.A_r_AP, -F_Q, Vector3::Zero()}, tau_s);
  }
}

Eigen::VectorXd spring_generalized_force(const Model& model, Data& data,
                                         const Eigen::Ref<const Eigen::VectorXd>& q,
                                         const std::vector<Spring>& springs) {
  Eigen::VectorXd tau(model.nv);
  spring_generalized_force(model, data, q, springs, tau);
  return tau;
}

}  // namespace rodyn
