#pragma once
/// Joint-space passive forces: viscous damping, regularized Coulomb friction and unilateral
/// position-limit springs, with the Jacobians the implicit integrators need.

#include "rodyn/model/model.hpp"

namespace rodyn {

/// Which passive joint forces act, and the limit springs' constants.
///   τ_p = −d∘u − f∘tanh(u/u_ε) + τ_lim(q, u)
/// d = Model::damping, f = Model::friction (URDF <dynamics>); per 1-dof joint beyond a limit,
///   pen = q − q_max (or q_min − q) > 0:  τ_lim = ∓max(0, k_l pen ± d_l q̇)   (never pulls).
struct JointPassiveForces {
  bool damping = true;              ///< the viscous term
  bool friction = false;            ///< the regularized Coulomb term
  double friction_velocity = 1e-2;  ///< u_ε, rad/s or m/s (> 0)
  Eigen::VectorXd limit_stiffness;  ///< (nv) k_l ≥ 0; empty or 0: no limit spring on that dof
  Eigen::VectorXd limit_damping;    ///< (nv) d_l ≥ 0
};

/// Adds τ_p(q, u) to `tau` (nv) and, when given, its Jacobians to K += ∂τ_p/∂q and
/// D += ∂τ_p/∂u (nv×nv). Friction enters D by its secant slope f tanh(u/u_ε)/u (→ f/u_ε at
/// rest), which keeps an implicit step from reversing the sliding direction.
/// Inputs are not checked (the simulator validates them once). No heap allocation.
void add_joint_passive_forces(const Model& model, const JointPassiveForces& passive,
                              const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                              Eigen::VectorXd& tau, Eigen::MatrixXd* K, Eigen::MatrixXd* D);

/// Potential energy of the limit springs at q: Σ ½ k_l pen², J.
double limit_spring_energy(const Model& model, const JointPassiveForces& passive,
                           const Eigen::VectorXd& q);

}  // namespace rodyn
