#pragma once
/// Fixed-step integrators of the second-order system  q̇ = E_fb⁺(q) u,  u̇ = f(q, u)
/// on the configuration manifold (free-flyer quaternions never leave the unit sphere).

#include <Eigen/Cholesky>
#include <string>

#include "rodyn/model/model.hpp"

namespace rodyn {

/// The fixed-step schemes of the simulator (h = dt, ⊕ = manifold integrate):
///   ExplicitEuler      q⁺ = q ⊕ h u,   u⁺ = u + h f(q, u)            order 1, energy grows
///   SemiImplicitEuler  u⁺ = u + h f(q, u),  q⁺ = q ⊕ h u⁺           order 1; symplectic only
///                      when M is constant (then it is symplectic Euler of H(q, p)); with
///                      a configuration-dependent M(q) its energy error is O(h) and drifts
///   RK4                classical Runge–Kutta in the tangent space at qₙ (RKMK4, below),
///                      order 4, not symplectic: tiny but secular energy drift
///   ImplicitEuler      linearly-implicit (one Newton step of backward) Euler, order 1,
///                      unconditionally stable for the linear spring–dampers of the contacts
///                      and joint limits, dissipative:
///                        (M − h D − h² K) Δu = h (τ + τ_p − b − g + h K u),
///                        u⁺ = u + Δu,  q⁺ = q ⊕ h u⁺
///                      with τ_p the passive forces, D = ∂τ_p/∂u, K = ∂τ_p/∂q (tangent space;
///                      see SecondOrderSystem::implicit_system).
///   Variational        symplectic Euler (variant B) of H(q, p) = ½ pᵀM(q)⁻¹p + U(q) in the
///                      canonical coordinates p = M(q) u, forced by the discrete
///                      Lagrange–d'Alembert principle (fixed base; order 1, symplectic for
///                      any M(q): energy error bounded, no drift):
///                        p = M(qₙ) uₙ
///                        M(qₙ) u⁺ = p + h f(qₙ, u⁺)          (implicit in u⁺, solved below)
///                        qₙ₊₁ = qₙ + h u⁺,   pₙ₊₁ = M(qₙ) u⁺,   uₙ₊₁ = M(qₙ₊₁)⁻¹ pₙ₊₁
///                      with f = −∂H/∂q(qₙ, pₙ₊₁) + τ + τ_p = τ + τ_p(qₙ, u⁺) − g(qₙ) + C(qₙ,u⁺)ᵀu⁺,
///                      by −∂H/∂q(q, p) = ∂ℒ/∂q(q, u) = ½ uᵀ(∂M/∂q)u − g and the identity
///                        ½ uᵀ (∂M/∂q_k) u = (C(q,u)ᵀ u)_k
///                      for the Christoffel-consistent C (C u = b and Ṁ = C + Cᵀ): Lagrange's
///                      equations give b = Ṁu − ½ uᵀ(∂M/∂q)u, hence ½uᵀ(∂M/∂q)u = Ṁu − Cu = Cᵀu.
///                      Position forces (springs, contacts, limits) act at qₙ, velocity forces
///                      (damping, friction) at the discrete velocity u⁺ = (qₙ₊₁ − qₙ)/h.
///                      The equation in u⁺ is solved by the quasi-Newton iteration
///                        (M − h D) Δ = p + h f(qₙ, u⁺) − M u⁺,  u⁺ ← u⁺ + Δ,  u⁺₀ = uₙ
///                      (D = ∂τ_p/∂u at (qₙ, uₙ)) until ‖Δ‖∞ ≤ kVariationalTolerance ·
///                      max(1, ‖u⁺‖∞), at most kVariationalMaxIterations times; the ∂(Cᵀu)/∂u
///                      term is left out of the matrix (it is O(h‖u‖) relative to M).
///                      Free-flyer models are rejected (DomainError): the scheme is written
///                      for q ∈ ℝⁿ (issue 5 is fixed-base).
/// RK4 on the manifold (Munthe-Kaas): stage i lies at qᵢ = qₙ ⊕ Θᵢ, and its tangent-space
/// rate is Kᵢ = dexp⁻¹(Θᵢ) uᵢ (identity for 1-dof joints and the free-flyer translation; for
/// the free-flyer rotation θ̇ = J_r⁻¹(θ) B_ω = ω + ½ θ×ω + (1/θ² − (1+cos θ)/(2θ sin θ)) θ×(θ×ω)):
///   Θ₁ = 0,      u₁ = uₙ,              K₁ = uₙ,          L₁ = f(qₙ, uₙ)
///   Θ₂ = h/2 K₁, u₂ = uₙ + h/2 L₁,     K₂ = dexp⁻¹(Θ₂)u₂, L₂ = f(qₙ ⊕ Θ₂, u₂)
///   Θ₃ = h/2 K₂, u₃ = uₙ + h/2 L₂,     K₃ = dexp⁻¹(Θ₃)u₃, L₃ = f(qₙ ⊕ Θ₃, u₃)
///   Θ₄ = h K₃,   u₄ = uₙ + h L₃,       K₄ = dexp⁻¹(Θ₄)u₄, L₄ = f(qₙ ⊕ Θ₄, u₄)
///   qₙ₊₁ = qₙ ⊕ h/6 (K₁ + 2K₂ + 2K₃ + K₄),  uₙ₊₁ = uₙ + h/6 (L₁ + 2L₂ + 2L₃ + L₄)
/// Ref: [Hairer, Lubich, Wanner 2006, Geometric Numerical Integration, I.1, IV.8, VI.3
///      (Thm 3.3, symplectic Euler)], [Marsden & West 2001, Discrete mechanics and variational
///      integrators, Acta Numerica, §3.2 (forced systems)], [Munthe-Kaas 1998, BIT 38],
///      [Sola 2017, (143)] for J_r.
enum class IntegratorType { ExplicitEuler, SemiImplicitEuler, RK4, ImplicitEuler, Variational };

/// Convergence tolerance of the variational step's iteration (relative, ∞-norm of Δu).
constexpr double kVariationalTolerance = 1e-13;
/// Iterations of the variational step before the step is reported as failed.
constexpr int kVariationalMaxIterations = 50;

/// "explicit_euler", "semi_implicit_euler", "rk4", "implicit_euler", "variational".
const char* to_string(IntegratorType type);

/// Parses the names of to_string (also "euler" = explicit; "symplectic", "symplectic_euler" and
/// "variational_euler" = variational, the scheme that is symplectic for any M(q) — the
/// velocity-form semi-implicit Euler is symplectic only for constant M).
/// @throws NameError listing the known names
IntegratorType parse_integrator(const std::string& name);

/// q ⊕ v·dt written into q_out, the allocation-free form of integrate() (model/configuration.hpp):
///   revolute/prismatic: q + v dt;  free-flyer: I_r += I_v dt,  ξ ← ξ ⊗ exp(B_ω dt), renormalized.
/// q_out may alias q. Sizes are not checked (internal hot path: callers validated them).
/// No heap allocation.
void integrate_into(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Ref<const Eigen::VectorXd>& v, double dt,
                    Eigen::Ref<Eigen::VectorXd> q_out);

/// The right-hand side the integrators step: u̇ = f(q, u), plus the linear system of the
/// implicit scheme. The simulator implements it; tests may implement simple systems.
class SecondOrderSystem {
 public:
  virtual ~SecondOrderSystem() = default;
  /// u̇ = f(q, u) into du (nv). No heap allocation expected.
  virtual void acceleration(const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                            Eigen::VectorXd& du) = 0;
  /// The linearly-implicit Euler system A Δu = r at (q, u) for step h:
  ///   A = M − h D − h² K,   r = h (τ + τ_p − b − g + h K u)
  /// (nv×nv A, symmetric positive definite for passive springs/dampers; nv r).
  virtual void implicit_system(const Eigen::VectorXd& q, const Eigen::VectorXd& u, double h,
                               Eigen::MatrixXd& A, Eigen::VectorXd& r) = 0;
  /// The mass matrix M(q) into M (nv×nv), for the variational scheme.
  /// Default: throws StateError (the system does not support IntegratorType::Variational).
  virtual void mass_matrix(const Eigen::VectorXd& q, Eigen::MatrixXd& M);
  /// The generalized force of the variational step at (q, u), into f (nv):
  ///   f = τ + τ_p(q, u) − g(q) + C(q,u)ᵀ u       (= τ + τ_p + ∂ℒ/∂q, ℒ = ½uᵀMu − U_g)
  /// and, when D is not null, D = ∂τ_p/∂u (nv×nv; the passive damping, may be 0).
  /// Default: throws StateError.
  virtual void variational_force(const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                                 Eigen::VectorXd& f, Eigen::MatrixXd* D);
};

/// Preallocated stage storage for integrator_step (sized from the model, reused every step).
struct IntegratorWorkspace {
  explicit IntegratorWorkspace(const Model& model);
  Eigen::VectorXd q_stage;            ///< (nq) stage configuration
  Eigen::VectorXd u_stage;            ///< (nv) stage velocity
  Eigen::VectorXd theta;              ///< (nv) tangent offset Θ of the stage (RK4)
  Eigen::VectorXd K1, K2, K3, K4;     ///< (nv) tangent rates (RK4)
  Eigen::VectorXd L1, L2, L3, L4;     ///< (nv) accelerations (RK4; L1 also Euler)
  Eigen::MatrixXd A;                  ///< (nv×nv) implicit system matrix
  Eigen::VectorXd r;                  ///< (nv) implicit right-hand side, then Δu
  Eigen::LDLT<Eigen::MatrixXd> ldlt;  ///< factorization of A (preallocated)
  Eigen::MatrixXd M;                  ///< (nv×nv) M(qₙ) (variational)
  Eigen::MatrixXd D;                  ///< (nv×nv) ∂τ_p/∂u at (qₙ, uₙ) (variational)
  Eigen::VectorXd p;                  ///< (nv) momentum M(qₙ) uₙ, then pₙ₊₁ (variational)
  Eigen::VectorXd f;                  ///< (nv) generalized force f(qₙ, u⁺) (variational)
  int iterations = 0;                 ///< iterations of the last variational step
  bool converged = true;              ///< the last variational step converged
};

/// One step of `type` with step h: (q, u) ← Φ_h(q, u) in place (see IntegratorType).
/// No heap allocation beyond what `system` does.
/// @return false when the implicit system matrix is not positive definite, or (variational)
///         M − hD or M(qₙ₊₁) is not positive definite or the iteration did not converge
///         (ws.converged = false); (q, u) are then not updated. true otherwise.
/// @throws DomainError for Variational on a floating-base model
bool integrator_step(IntegratorType type, const Model& model, SecondOrderSystem& system,
                     IntegratorWorkspace& ws, double h, Eigen::VectorXd& q, Eigen::VectorXd& u);

}  // namespace rodyn
