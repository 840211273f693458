// The compliant (penalty) contact model (include/rodyn/contact/penalty_contact.hpp).
// Pair c (point P, plane (O, n)):  pen = −nᵀ(p − o),  ṗen = −nᵀ v_P
//   F_n = max(0, k pen + d ṗen),  I_F = F_n n + F_t                               (1)
// regularized friction  F_t = −μ F_n tanh(‖v_t‖/v_ε) v̂_t                          (2)
// stick-slip  F_t* = −k_t (p − a)_t − d_t v_t, clipped to the cone μ F_n           (3)
// Jacobians (active pairs, P_t = I − n nᵀ):
//   K −= J_Pᵀ (k n nᵀ − ∂F_t/∂p) J_P,   D −= J_Pᵀ (d n nᵀ − ∂F_t/∂v P_t) J_P      (4)
#include "rodyn/contact/penalty_contact.hpp"

#include <cmath>

#include "rodyn/core/check.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/core/format.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/kinematics/jacobian.hpp"

namespace rodyn {

PenaltyContact::PenaltyContact(const Model& model, const Environment& environment)
    : env_(environment) {
  for (const ContactPlane& p : env_.planes)
    if (!p.body.empty() || !p.touches.empty())
      throw DomainError("plane '" + p.name +
                        "': planes on bodies need the rigid contact model (contact: rigid)");
  if (!env_.spheres.empty() || !env_.boxes.empty() || !env_.obstacles.empty())
    throw DomainError(
        "penalty contacts act on points and planes only: the environment's spheres, boxes and "
        "obstacles need the rigid contact model (contact: rigid)");
  // planes: unit normals, non-negative parameters
  for (ContactPlane& p : env_.planes) {
    normalize_plane(p);
    const std::string w = "plane '" + p.name + "'";
    check_nonnegative(w + ": stiffness", p.stiffness);
    check_nonnegative(w + ": damping", p.damping);
    check_nonnegative(w + ": tangential_stiffness", p.tangential_stiffness);
    check_nonnegative(w + ": tangential_damping", p.tangential_damping);
    if (!(p.slip_velocity > 0.0)) throw DomainError(w + ": slip_velocity must be > 0");
    if (p.friction == FrictionModel::StickSlip && !(p.tangential_stiffness > 0.0))
      throw DomainError(w + ": stick_slip friction needs tangential_stiffness > 0");
  }
  // points: frame (+ offset in frame axes) or body (+ offset in body axes)
  for (ContactPoint& c : env_.points) {
    points_.push_back(resolve_contact_site(model, c.name, c.frame, c.body, c.offset,
                                           "contact point"));
    c.name = points_.back().name;
  }

  if (!env_.sensor_frame.empty()) sensor_frame_ = model.frame_id(env_.sensor_frame);
  for (std::size_t ip = 0; ip < env_.points.size(); ++ip)
    for (std::size_t jp = 0; jp < env_.planes.size(); ++jp) {
      ContactForce c;
      c.name = env_.points[ip].name + "@" + env_.planes[jp].name;
      c.point = static_cast<int>(ip);
      c.plane = static_cast<int>(jp);
      pairs_.push_back(c);
    }
  J_ = Matrix6X::Zero(6, model.nv);
  JX_ = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, model.nv);
}

PenaltyContactState PenaltyContact::initial_state() const {
  PenaltyContactState s;
  s.anchor.assign(pairs_.size(), Vector3::Zero());
  s.anchored.assign(pairs_.size(), 0);
  return s;
}

void PenaltyContact::evaluate(const Model& model, Data& data, const Eigen::VectorXd& q,
                              const Eigen::VectorXd& u, PenaltyContactState& state, bool advance,
                              Eigen::VectorXd& tau, Eigen::MatrixXd* K, Eigen::MatrixXd* D) {
  if (pairs_.empty()) return;
  compute_joint_jacobians(model, data, q);
  for (std::size_t c = 0; c < pairs_.size(); ++c) {
    ContactForce& cf = pairs_[c];
    const ContactSite& pt = points_[cf.point];
    const ContactPlane& pl = env_.planes[cf.plane];
    const Vector3& n = pl.I_n;
    cf.I_r_IP = point_position(model, data, pt.body, pt.B_r_BS);
    cf.penetration = -n.dot(cf.I_r_IP - pl.I_r_IO);
    cf.active = false;
    cf.sticking = false;
    cf.normal_force = 0.0;
    cf.I_F.setZero();
    if (cf.penetration <= 0.0) {
      cf.I_v_P.setZero();
      if (advance) state.anchored[c] = 0;
      continue;
    }
    point_jacobian(model, data, pt.body, pt.B_r_BS, ReferenceFrame::World, J_);
    const auto J_P = J_.topRows<3>();
    cf.I_v_P.noalias() = J_P * u;
    const double pen_rate = -n.dot(cf.I_v_P);
    // (1)
    const double Fn = pl.stiffness * cf.penetration + pl.damping * pen_rate;
    if (!(Fn > 0.0)) {
      // separating faster than the spring pushes: no force (never pulling)
      if (advance) state.anchored[c] = 0;
      continue;
    }
    cf.active = true;
    cf.normal_force = Fn;
    const Vector3 v_t = cf.I_v_P - n.dot(cf.I_v_P) * n;
    Vector3 F_t = Vector3::Zero();
    Matrix3 dFt_dv = Matrix3::Zero();  // ∂F_t/∂v (tangent plane), for D
    Matrix3 dFt_dp = Matrix3::Zero();  // ∂F_t/∂p, for K
    const Matrix3 P_t = Matrix3::Identity() - n * n.transpose();
    if (pl.friction == FrictionModel::Regularized && pl.mu > 0.0) {
      // (2)
      const double s = v_t.norm();
      const double ve = pl.slip_velocity;
      const double th = std::tanh(s / ve);
      const double g = s > 1e-12 * ve ? th / s : 1.0 / ve;  // tanh(s/v_ε)/s → 1/v_ε
      F_t = -pl.mu * Fn * g * v_t;
      // secant (lagged-coefficient) linearization F_t(v⁺) ≈ −μ F_n (tanh(s/v_ε)/s) v_t⁺: the
      // tangent ∂F_t/∂v_t vanishes for s ≫ v_ε and would let the implicit step overshoot and
      // reverse the sliding direction; the secant never does
      if (K != nullptr || D != nullptr) dFt_dv = -pl.mu * Fn * g * P_t;
    } else if (pl.friction == FrictionModel::StickSlip && pl.mu > 0.0) {
      // (3): the anchor is placed at touch-down
      const Vector3 p_on_plane = cf.I_r_IP + cf.penetration * n;
      if (!state.anchored[c] && advance) {
        state.anchor[c] = p_on_plane;
        state.anchored[c] = 1;
      }
      const Vector3 a = state.anchored[c] ? state.anchor[c] : p_on_plane;
      const Vector3 e_t = P_t * (cf.I_r_IP - a);
      const Vector3 F_star = -pl.tangential_stiffness * e_t - pl.tangential_damping * v_t;
      const double lim = pl.mu * Fn;
      const double mag = F_star.norm();
      if (mag <= lim) {
        F_t = F_star;
        cf.sticking = true;
        dFt_dp = -pl.tangential_stiffness * P_t;
        dFt_dv = -pl.tangential_damping * P_t;
      } else {
        const Vector3 dir = F_star / mag;
        F_t = lim * dir;
        // slip: drag the anchor so that the spring alone carries μ F_n along dir
        if (advance) state.anchor[c] = p_on_plane + (lim / pl.tangential_stiffness) * dir;
      }
    }
    cf.I_F = Fn * n + F_t;
    tau.noalias() += J_P.transpose() * cf.I_F;
    // (4)
    if (K != nullptr) {
      const Matrix3 Kc = pl.stiffness * n * n.transpose() - dFt_dp;
      JX_.noalias() = Kc * J_P;
      K->noalias() -= J_P.transpose() * JX_;
    }
    if (D != nullptr) {
      const Matrix3 Dc = pl.damping * n * n.transpose() - dFt_dv * P_t;
      JX_.noalias() = Dc * J_P;
      D->noalias() -= J_P.transpose() * JX_;
    }
  }
}

double PenaltyContact::potential_energy(const PenaltyContactState& state) const {
  double E = 0.0;
  for (std::size_t c = 0; c < pairs_.size(); ++c) {
    const ContactForce& cf = pairs_[c];
    if (cf.penetration <= 0.0) continue;
    const ContactPlane& pl = env_.planes[cf.plane];
    E += 0.5 * pl.stiffness * cf.penetration * cf.penetration;
    if (pl.friction == FrictionModel::StickSlip && state.anchored[c]) {
      const Vector3 e_t = (Matrix3::Identity() - pl.I_n * pl.I_n.transpose()) *
                          (cf.I_r_IP - state.anchor[c]);
      E += 0.5 * pl.tangential_stiffness * e_t.squaredNorm();
    }
  }
  return E;
}

Vector6 PenaltyContact::wrench(const Vector3& I_r_IS) const {
  Vector6 W = Vector6::Zero();
  for (const ContactForce& cf : pairs_) {
    if (!cf.active) continue;
    W.head<3>() += cf.I_F;
    W.tail<3>() += (cf.I_r_IP - I_r_IS).cross(cf.I_F);
  }
  return W;
}

}  // namespace rodyn
