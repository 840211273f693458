#pragma once
/// Configuration-space operations on q (nq) and u (nv) (DESIGN.md floating-base convention).
///   free-flyer: q_b = [I_r_IB; ξ_IB] (w first), u_b = [I_v_B; B_ω_IB]

#include <cstdint>
#include <random>

#include "rodyn/model/model.hpp"

namespace rodyn {

/// Tolerance on |‖ξ‖ − 1| within which an input quaternion is silently renormalized (a local
/// copy); beyond it the algorithms throw DomainError.
constexpr double kQuaternionNormTolerance = 1e-6;

/// Neutral configuration: zeros, identity quaternions, revolute/prismatic joints at 0 clamped
/// into their limits.
Eigen::VectorXd neutral(const Model& model);

/// Uniform random configuration within the position limits (seeded, deterministic).
/// Infinite or degenerate (lower ≥ upper) limits are replaced by [−π, π] for revolute and
/// continuous joints, [−1, 1] m for prismatic joints and free-flyer translation; free-flyer
/// quaternions are uniform on SO(3).
Eigen::VectorXd random_configuration(const Model& model, std::mt19937_64& rng);
Eigen::VectorXd random_configuration(const Model& model, std::uint64_t seed);

/// q ⊕ u·dt: integrates a constant velocity u over dt on the configuration manifold:
///   revolute/prismatic: q + u dt;  free-flyer: I_r += I_v dt,  ξ ← ξ ⊗ exp(B_ω dt)
/// (exact for constant u, since I_v is in world axes and B_ω in body axes).
/// @throws SizeError, DomainError (non-finite, quaternion off unit norm)
Eigen::VectorXd integrate(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                          const Eigen::Ref<const Eigen::VectorXd>& u, double dt = 1.0);

/// q₁ ⊖ q₀: the velocity u that integrate(q0, u, 1) maps to q1:
///   free-flyer: [I_r₁ − I_r₀; log(ξ₀* ⊗ ξ₁)] (shortest rotation).
Eigen::VectorXd difference(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q0,
                           const Eigen::Ref<const Eigen::VectorXd>& q1);

/// Copy of q with every free-flyer quaternion normalized.
/// @throws DomainError for a zero or non-finite quaternion.
Eigen::VectorXd normalize(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q);

/// E_fb (nv × nq) with u = E_fb(q) q̇:  base block [I 0; 0 2 H(ξ)],
///   B_ω = 2 H(ξ) ξ̇,  H(ξ) = [−ξ̌  ξ₀I − S(ξ̌)] (3×4), identity for the joints.
Eigen::MatrixXd E_fb(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q);

/// The pseudo-inverse map q̇ = E_fb⁺ u (nq × nv): ξ̇ = ½ H(ξ)ᵀ B_ω.
Eigen::MatrixXd E_fb_inverse(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q);

/// Validates q: size nq, finite, quaternions within kQuaternionNormTolerance of unit norm.
/// @throws SizeError / DomainError naming `what` and the joint.
void check_configuration(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                         const char* what = "q");

/// Clamps the revolute and prismatic coordinates of q into the position limits.
Eigen::VectorXd clamp_to_limits(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q);

}  // namespace rodyn
