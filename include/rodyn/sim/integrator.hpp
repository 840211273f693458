#pragma once
/// Fixed-step integrators of the second-order system  q̇ = E_fb⁺(q) u,  u̇ = f(q, u)
/// on the configuration manifold (free-flyer quaternions never leave the unit sphere).

#include <Eigen/Cholesky>
#include <string>

#include "rodyn/model/model.hpp"

namespace rodyn {

/// The fixed-step schemes of the simulator (h = dt, ⊕ = manifold integrate). The updates, their
/// derivations (RKMK4 stages, the variational step and its iteration) and measured properties
/// are in docs/sim.md, section "Integrators".
/// Ref: [Hairer, Lubich, Wanner 2006, I.1, IV.8, VI.3 (Thm 3.3)], [Marsden & West 2001, §3.2],
///      [Munthe-Kaas 1998, BIT 38], [Sola 2017, (143)] for J_r.
enum class IntegratorType {
  ExplicitEuler,  ///< q⁺ = q ⊕ h u, u⁺ = u + h f(q,u); order 1, energy grows
  SemiImplicitEuler,  ///< u⁺ = u + h f(q,u), q⁺ = q ⊕ h u⁺; order 1, symplectic only for constant M
  RK4,            ///< Runge–Kutta in the tangent space at qₙ (RKMK4); order 4, not symplectic
  ImplicitEuler,  ///< (M − hD − h²K) Δu = h (τ + τ_p − b − g + hKu); order 1, dissipative
  Variational,    ///< symplectic Euler of H(q, p = M(q) u) for any M(q); order 1, fixed base
};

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
/// q_out may alias q. Checked like integrate() (the integrators step with an unchecked copy).
/// No heap allocation unless throwing.
/// @param q     (nq) configuration; free-flyer [I_r_IB; ξ_IB], w first
/// @param v     (nv) tangent vector [I_v_B; B_ω_IB; q̇_j]
/// @param q_out (nq) result
/// @throws SizeError if q, v or q_out has the wrong length; DomainError for non-finite q, v or
///         dt, or a quaternion off unit norm by more than kQuaternionNormTolerance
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
