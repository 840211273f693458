#pragma once
/// Equations of motion by Lagrange's method with automatic differentiation (reference code:
/// clarity first, allocates, never used by fast code). Fixed-base trees of revolute,
/// continuous and prismatic joints only: the floating base would need the quaternion
/// constraint and the non-integrable u_b, which the projected Newton–Euler cross-check covers.

#include <vector>

#include "rodyn/model/model.hpp"

namespace rodyn {

/// Lagrange's terms of  M(q) q̈ + C(q, q̇) q̇ + g(q) = τ  (fixed base, u = q̇).
struct LagrangeTerms {
  double T = 0.0;                   ///< kinetic energy T(q, q̇)
  double U = 0.0;                   ///< gravitational potential energy U(q)
  Eigen::MatrixXd M;                ///< (nv×nv) M_jk = ∂²T/∂q̇_j∂q̇_k
  std::vector<Eigen::MatrixXd> dM;  ///< nv matrices ∂M/∂q_l
  Eigen::MatrixXd C;                ///< (nv×nv) Coriolis matrix from Christoffel symbols
  Eigen::VectorXd b;                ///< (nv) C q̇
  Eigen::VectorXd g;                ///< (nv) ∂U/∂q
};

/// Lagrange's equations from the energies of the projected kinematics (CoM positions r_Cᵢ(q)
/// and body rotations C_IBᵢ(q), written once as a template on the scalar):
///   T = Σᵢ ½ mᵢ ‖ṙ_Cᵢ‖² + ½ B_ωᵢᵀ Θ_Cᵢ B_ωᵢ,  ṙ and S(B_ω) = C_IBᵀ Ċ_IB as dual-number
///       directional derivatives along q̇ (no Jacobian code involved)
///   M_jk = T(q, e_j + e_k) − T(q, e_j) − T(q, e_k),  M_jj = 2 T(q, e_j)  (exact: T is
///       quadratic in q̇)
///   ∂M/∂q_l and g = ∂U/∂q, U = −Σᵢ mᵢ I_gᵀ r_Cᵢ, by forward-mode AD (Dual, nested) — not
///       finite differences
///   C_jk = Σ_l c_jkl q̇_l,  c_jkl = ½ (∂M_jk/∂q_l + ∂M_jl/∂q_k − ∂M_kl/∂q_j)
/// Ref: [RD: 3.1 Lagrange II], [Spong, Hutchinson, Vidyasagar 2006, 7.3]. O(nv³ n), allocates.
/// @param q, u  (nq = nv), (nv)
/// @throws ModelError for a floating base, SizeError, DomainError (non-finite)
LagrangeTerms lagrange(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& u);

}  // namespace rodyn
