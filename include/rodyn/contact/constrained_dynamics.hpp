#pragma once
/// Support-consistent (hard-contact) dynamics and impacts.
///   M u̇ + b + g = Sᵀτ + J_cᵀ λ,   J_c u̇ + J̇_c u = 0
///   λ = −Λ_c (J_c M⁻¹ (Sᵀτ − b − g) + J̇_c u),   Λ_c = (J_c M⁻¹ J_cᵀ)⁻¹
/// λ is the force the environment exerts on the robot (the course's "λ = −F_c" with F_c the
/// force of the robot on the ground; its F_c formula is this λ with the sign of F_c).
/// Ref: [RD: support-consistent dynamics, impacts]; [RBDA 8];
/// [Carpentier et al. 2021, "Proximal and sparse resolution of constrained dynamic equations"].

#include "rodyn/contact/contact_data.hpp"
#include "rodyn/model/data.hpp"

namespace rodyn {

/// How the contact system is solved. proximal = 0: one Cholesky solve of G = J_c M⁻¹ J_cᵀ,
/// which must be invertible (a redundant set, e.g. four feet plus a sole, is refused).
/// proximal = μ > 0: the proximal-point iteration (G + μ I) λ_{k+1} = μ λ_k − r, which
/// converges for redundant contacts too (to the λ nearest the start, λ₀ = 0), until
/// |G λ + r| ≤ tolerance · max(1, |r|) or max_iterations.
struct ContactSolveOptions {
  double proximal = 0.0;
  int max_iterations = 100;
  double tolerance = 1e-12;
};

/// Constrained forward dynamics options. Baumgarte stabilisation imposes
///   J_c u̇ + J̇_c u = a* = −K_d J_c u − K_p e
/// with e the error of each contact frame from its held placement T_ref (point: I_r − I_r_ref;
/// surface: [F_r; rotation vector of C_refᵀ C_IF], first order, in F's axes). K_p needs
/// set_contact_references first. Both 0: no stabilisation (the exact constraint).
struct ConstrainedDynamicsOptions {
  double baumgarte_kp = 0.0;  ///< K_p, 1/s²
  double baumgarte_kd = 0.0;  ///< K_d, 1/s
  ContactSolveOptions solve;
};

/// u̇ and λ of the support-consistent dynamics at (q, u, τ) (τ: nv generalized forces, the
/// base entries included, zero on an unactuated base):
///   M u̇ + b + g = τ + J_cᵀ λ,   J_c u̇ + J̇_c u = a*
/// by the Cholesky factors M = L Lᵀ and of the Delassus operator G = Yᵀ Y, Y = L⁻¹ J_cᵀ.
/// Writes data.M, data.nle, cdata.J_c, dJ_c_u, G, du, lambda, a_des, iterations, residual.
/// No heap allocation.
/// @return cdata.du
/// @throws SizeError, DomainError (bad input, Baumgarte gains < 0, K_p without references),
///         SingularInertiaError (M singular), SingularContactError (J_c M⁻¹ J_cᵀ singular
///         with proximal = 0: the message names the contacts and suggests proximal > 0)
const Eigen::VectorXd& constrained_forward_dynamics(const Model& model, Data& data,
                                                    const ContactSet& contacts, ContactData& cdata,
                                                    const Eigen::Ref<const Eigen::VectorXd>& q,
                                                    const Eigen::Ref<const Eigen::VectorXd>& u,
                                                    const Eigen::Ref<const Eigen::VectorXd>& tau,
                                                    const ConstrainedDynamicsOptions& options = {});

/// The solve stage of constrained_forward_dynamics alone, from the terms already computed at
/// (q, u): data.M (crba), data.nle = b + g (nonlinear_effects), cdata.J_c and cdata.dJ_c_u
/// (compute_contact_kinematics) and cdata.a_des (the target a*; zero for J_c u̇ + J̇_c u = 0):
///   M = L Lᵀ,  G = J_c M⁻¹ J_cᵀ,  G λ = −(J_c M⁻¹ (τ − b − g) + J̇_c u − a*),
///   u̇ = M⁻¹ (τ − b − g + J_cᵀ λ)
/// For callers that have the terms already (a controller, a simulator). Writes cdata.G, du,
/// lambda, iterations, residual. No heap allocation.
/// @return cdata.du
/// @throws SizeError, DomainError (bad τ or options), SingularInertiaError,
///         SingularContactError (as constrained_forward_dynamics)
const Eigen::VectorXd& solve_constrained_dynamics(const Model& model, const Data& data,
                                                  const ContactSet& contacts, ContactData& cdata,
                                                  const Eigen::Ref<const Eigen::VectorXd>& tau,
                                                  const ContactSolveOptions& options = {});

/// Impact options: Newton's restitution e ∈ [0, 1] on the whole contact velocity
/// (J_c u⁺ = −e J_c u⁻; e = 0 plastic).
struct ImpulseOptions {
  double restitution = 0.0;
  ContactSolveOptions solve;
};

/// The velocity jump of an impact on the contacts (the impulsive dynamics):
///   M (u⁺ − u⁻) = J_cᵀ Λ,   J_c u⁺ = −e J_c u⁻
///   Λ = −(1 + e) Λ_c ṙ⁻,   u⁺ = u⁻ + M⁻¹ J_cᵀ Λ   (e = 0: u⁺ = N_c u⁻)
///   KE⁻ − KE⁺ = ½ (1 − e²) ṙ⁻ᵀ Λ_c ṙ⁻,   ṙ⁻ = J_c u⁻
/// (the course writes the loss as ½ ṙ⁻ᵀ M ṙ⁻; the contact-space inertia Λ_c is meant, M has
/// the wrong size). Writes data.M, cdata.J_c, G, u_plus, impulse, energy_loss, iterations,
/// residual. No heap allocation.
/// @return cdata.u_plus
/// @throws as constrained_forward_dynamics; DomainError (e outside [0, 1])
const Eigen::VectorXd& impulse_dynamics(const Model& model, Data& data, const ContactSet& contacts,
                                        ContactData& cdata,
                                        const Eigen::Ref<const Eigen::VectorXd>& q,
                                        const Eigen::Ref<const Eigen::VectorXd>& u_minus,
                                        const ImpulseOptions& options = {});

/// Λ_c = (J_c M⁻¹ J_cᵀ)⁻¹ (m×m), the contact-space inertia, from the factors of the last
/// constrained_forward_dynamics or impulse_dynamics on cdata.
/// @throws StateError (no solve yet), SingularContactError (redundant contacts)
Eigen::MatrixXd contact_inertia(const ContactData& cdata);

/// N_c = I − M⁻¹ J_cᵀ Λ_c J_c (nv×nv), the dynamically consistent null-space projector of the
/// contacts (last solve on cdata): J_c N_c = 0, N_c² = N_c, and the projected equations
///   N_cᵀ (M u̇ + b + g) = N_cᵀ Sᵀ τ   (the contact forces drop out: N_cᵀ J_cᵀ = 0).
/// @throws as contact_inertia
Eigen::MatrixXd dynamically_consistent_projector(const ContactData& cdata);

}  // namespace rodyn
