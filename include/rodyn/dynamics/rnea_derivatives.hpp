#pragma once
/// Analytical derivatives of the inverse and forward dynamics, in rodyn's tangent convention:
/// column i of ∂f/∂q is d/dt f(integrate(q, t eᵢ)) at t = 0 (eᵢ in the u layout: a free-flyer's
/// position directions are world axes, its rotation directions base axes), with u, u̇, τ held
/// fixed as coordinate vectors (docs/conventions.md, "Derivatives").
///   ∂τ/∂q, ∂τ/∂u of τ = rnea(q, u, u̇) (optionally with body wrenches held in body axes),
///   ∂τ/∂u̇ = M;  ∂u̇/∂q = −M⁻¹ ∂τ/∂q, ∂u̇/∂u = −M⁻¹ ∂τ/∂u at u̇ = aba(q, u, τ), ∂u̇/∂τ = M⁻¹
/// Method: forward-mode differentiation of the Newton–Euler passes, one tangent direction at a
/// time and only where it acts (the joint's subtree forward, the subtree and its ancestors
/// backward), with the exact derivatives of the joint transforms (δ(X m) = −s ×ₘ X m,
/// δ(Xᵀf) = Xᵀ(s ×f f) for the direction's body twist s) and of the free-flyer's q-dependent
/// S and bias: O(Σ_k (|subtree(k)| + depth(k))) passes of O(1), no heap allocation once the
/// outputs have their size. Ref: [Carpentier & Mansard 2018] (the same quantities, by a
/// reverse accumulation), [RBDA ch. 5].

#include <vector>

#include <Eigen/Core>

#include "rodyn/model/data.hpp"
#include "rodyn/model/model.hpp"

namespace rodyn {

/// ∂τ/∂q and ∂τ/∂u of the inverse dynamics τ = M u̇ + b + g (− Σ J_iᵀ f_ext,i), each nv×nv
/// (resized if needed). ∂τ/∂u̇ = M is crba(q). Leaves data as rnea(q, u, u̇) does (data.tau
/// holds τ).
/// @throws SizeError, DomainError (as rnea)
void compute_rnea_derivatives(const Model& model, Data& data,
                              const Eigen::Ref<const Eigen::VectorXd>& q,
                              const Eigen::Ref<const Eigen::VectorXd>& u,
                              const Eigen::Ref<const Eigen::VectorXd>& du, Eigen::MatrixXd& dtau_dq,
                              Eigen::MatrixXd& dtau_du);
/// The same with body wrenches f_ext (rnea's overload; held fixed in body axes).
void compute_rnea_derivatives(const Model& model, Data& data,
                              const Eigen::Ref<const Eigen::VectorXd>& q,
                              const Eigen::Ref<const Eigen::VectorXd>& u,
                              const Eigen::Ref<const Eigen::VectorXd>& du,
                              const std::vector<Force>& f_ext, Eigen::MatrixXd& dtau_dq,
                              Eigen::MatrixXd& dtau_du);

/// ∂g/∂q of the generalized gravity g(q) = rnea(q, 0, 0) (nv×nv, resized if needed).
void compute_gravity_derivatives(const Model& model, Data& data,
                                 const Eigen::Ref<const Eigen::VectorXd>& q,
                                 Eigen::MatrixXd& dg_dq);

/// ∂u̇/∂q, ∂u̇/∂u and ∂u̇/∂τ = M⁻¹ of the forward dynamics u̇ = aba(q, u, τ) (each nv×nv,
/// resized if needed): u̇ from aba, then −M⁻¹ times the RNEA derivatives at (q, u, u̇).
/// data.du (aba's output) holds u̇ afterwards, data.Minv holds M⁻¹.
/// @throws SizeError, DomainError, SingularInertiaError (as aba)
void compute_aba_derivatives(const Model& model, Data& data,
                             const Eigen::Ref<const Eigen::VectorXd>& q,
                             const Eigen::Ref<const Eigen::VectorXd>& u,
                             const Eigen::Ref<const Eigen::VectorXd>& tau, Eigen::MatrixXd& ddu_dq,
                             Eigen::MatrixXd& ddu_du, Eigen::MatrixXd& ddu_dtau);

}  // namespace rodyn
