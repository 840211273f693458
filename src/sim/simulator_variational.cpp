// The Simulator's terms of the variational integrator (integrator.hpp, IntegratorType::
// Variational): the mass matrix and the generalized force of the discrete
// Lagrange–d'Alembert step
//   f = τ + τ_p(q, u) − g(q) + C(q,u)ᵀ u                                    (1)
// where ½ uᵀ(∂M/∂q_k)u = (Cᵀu)_k holds for the Christoffel-consistent C of coriolis_matrix
// (b = C u, Ṁ = C + Cᵀ; Lagrange: b = Ṁu − ½uᵀ(∂M/∂q)u), so that −∂H/∂q(q, M u) = Cᵀu − g.
// Ref: [Echeandia & Wensing 2021] for C; tests/sim/variational_test.cpp checks (1) against
// central differences of ℒ = T − U_g.
#include "rodyn/dynamics/coriolis.hpp"
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/dynamics/nonlinear_effects.hpp"
#include "rodyn/sim/simulator.hpp"

namespace rodyn {

void Simulator::mass_matrix(const Eigen::VectorXd& q, Eigen::MatrixXd& M) {
  M = crba(model_, data_, q);
}

void Simulator::variational_force(const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                                  Eigen::VectorXd& f, Eigen::MatrixXd* D) {
  // passive forces at (q, u): damping, friction, limit and contact springs (D on request)
  passive_forces(q, u, D != nullptr, false);
  if (D != nullptr) *D = D_;
  // (1)
  f = tau_ + tau_p_;
  const Eigen::MatrixXd& C = coriolis_matrix(model_, data_, q, u);
  f.noalias() += C.transpose() * u;
  f -= generalized_gravity(model_, data_, q);
}

}  // namespace rodyn
