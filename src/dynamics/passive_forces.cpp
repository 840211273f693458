// Joint-space passive forces (include/rodyn/dynamics/passive_forces.hpp).
//   τ_p = −d∘u − f∘tanh(u/u_ε) + τ_lim(q, u)                                  (1)
//   τ_lim = −max(0, k pen_up + d q̇)  or  +max(0, k pen_lo − d q̇)             (2)
#include "rodyn/dynamics/passive_forces.hpp"

#include <algorithm>
#include <cmath>

namespace rodyn {

void add_joint_passive_forces(const Model& model, const JointPassiveForces& passive,
                              const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                              Eigen::VectorXd& tau, Eigen::MatrixXd* K, Eigen::MatrixXd* D) {
  const int nv = model.nv;
  // (1) viscous damping and regularized Coulomb friction
  if (passive.damping) {
    tau.array() -= model.damping.array() * u.array();
    if (D != nullptr) D->diagonal() -= model.damping;
  }
  if (passive.friction) {
    const double ue = passive.friction_velocity;
    for (int k = 0; k < nv; ++k) {
      const double f = model.friction[k];
      if (f == 0.0) continue;
      const double th = std::tanh(u[k] / ue);
      tau[k] -= f * th;
      // secant slope f tanh(u/u_ε)/u (→ f/u_ε at rest), as for the contact friction
      if (D != nullptr) (*D)(k, k) -= std::abs(u[k]) > 1e-12 * ue ? f * th / u[k] : f / ue;
    }
  }
  // (2) limit springs
  if (passive.limit_stiffness.size() != nv) return;
  for (int i = 1; i < model.nbodies; ++i) {
    if (model.joint_type[i] == JointType::FreeFlyer) continue;
    const int iq = model.idx_q[i], iv = model.idx_v[i];
    const double k = passive.limit_stiffness[iv], d = passive.limit_damping[iv];
    if (k == 0.0 && d == 0.0) continue;
    const double pen_up = q[iq] - model.upper_position_limit[iq];
    const double pen_lo = model.lower_position_limit[iq] - q[iq];
    double F = 0.0;
    if (pen_up > 0.0) {
      F = k * pen_up + d * u[iv];
      if (F > 0.0) tau[iv] -= F;
    } else if (pen_lo > 0.0) {
      F = k * pen_lo - d * u[iv];
      if (F > 0.0) tau[iv] += F;
    }
    if (F > 0.0) {
      if (K != nullptr) (*K)(iv, iv) -= k;
      if (D != nullptr) (*D)(iv, iv) -= d;
    }
  }
}

double limit_spring_energy(const Model& model, const JointPassiveForces& passive,
                           const Eigen::VectorXd& q) {
  if (passive.limit_stiffness.size() != model.nv) return 0.0;
  double E = 0.0;
  for (int i = 1; i < model.nbodies; ++i) {
    if (model.joint_type[i] == JointType::FreeFlyer) continue;
    const int iq = model.idx_q[i], iv = model.idx_v[i];
    const double pen =
        std::max(q[iq] - model.upper_position_limit[iq], model.lower_position_limit[iq] - q[iq]);
    if (pen > 0.0) E += 0.5 * passive.limit_stiffness[iv] * pen * pen;
  }
  return E;
}

}  // namespace rodyn
