#pragma once
/// Numerical inverse kinematics of one frame: Newton–Raphson with step scaling, Jacobian
/// transpose, damped least squares; position, orientation or full-pose targets; joint limits;
/// seeded random restarts; a result status instead of exceptions for unreachable targets.
///
/// Iteration (world axes, error as a rotation vector):
///   Δχ = [I_r* − I_r_IF(q); C* ⊟ C_IF(q)] = [Δr; log(C* C_IFᵀ)]   (rows per target mode)
///   NewtonRaphson:      Δu = k J⁺ Δχ           (Moore–Penrose, rank tolerance)
///   JacobianTranspose:  Δu = α Jᵀ Δχ,  α = ⟨Δχ, JJᵀΔχ⟩ / ‖JJᵀΔχ‖²  unless a fixed α > 0 is given
///   DampedLeastSquares: Δu = k Jᵀ(JJᵀ + λ²I)⁻¹ Δχ,  λ = λ_rule(σ_min) · min(1, ‖Δχ‖/error_scale)
///                       (λ_rule fixed or adaptive, ik/pseudo_inverse.hpp; the error factor —
///                       Levenberg–Marquardt style [Sugihara 2011] — lets the iteration converge
///                       quadratically to reachable targets even next to a singularity)
///   q ← integrate(q, Δu)   (free-flyer bases included)
/// Joint limits (1-dof joints with finite limits, when respect_joint_limits): an active set —
/// a coordinate at a bound whose step points outward is frozen (its Jacobian column zeroed)
/// and the step recomputed (at most nv passes) — followed by clamping q into the limits.
/// Ref: [RD: 2.7 Inverse kinematics (algorithm, step scaling k, Jᵀ variant, rotation error)],
/// [Buss 2004] (Jᵀ step length), [Nakamura & Hanafusa 1986] (DLS).

#include <cstdint>

#include "rodyn/ik/pseudo_inverse.hpp"
#include "rodyn/math/transform.hpp"
#include "rodyn/model/data.hpp"
#include "rodyn/model/model.hpp"

namespace rodyn {

enum class IkMethod { NewtonRaphson, JacobianTranspose, DampedLeastSquares };

/// Which part of the frame pose is constrained (3, 3 or 6 task rows).
enum class IkTargetMode { Position, Orientation, Pose };

/// Desired placement of frame F: I_r_IF* (Position, Pose) and C_IF* (Orientation, Pose).
struct IkTarget {
  IkTargetMode mode = IkTargetMode::Pose;
  Vector3 I_r_star = Vector3::Zero();
  Matrix3 C_star = Matrix3::Identity();

  static IkTarget pose(const Transform& T_IF_star) {
    return {IkTargetMode::Pose, T_IF_star.r, T_IF_star.C};
  }
  static IkTarget position(const Vector3& I_r_star) {
    return {IkTargetMode::Position, I_r_star, Matrix3::Identity()};
  }
  static IkTarget orientation(const Matrix3& C_star) {
    return {IkTargetMode::Orientation, Vector3::Zero(), C_star};
  }
};

struct IkOptions {
  IkMethod method = IkMethod::DampedLeastSquares;
  int max_iterations = 100;             ///< per attempt
  double position_tolerance = 1e-6;     ///< ‖Δr‖ (m)
  double orientation_tolerance = 1e-6;  ///< ‖Δφ‖ (rad)
  double step_scale = 1.0;              ///< k ∈ (0, 1] (NewtonRaphson, DampedLeastSquares)
  double alpha = 0.0;                   ///< fixed Jᵀ gain α > 0, or 0 for the Buss step length
  Damping damping = Damping::adaptive(0.1, 0.05);  ///< λ rule (DampedLeastSquares)
  double error_scale = 0.1;          ///< ‖Δχ‖ at and above which the full λ applies; 0 = off
  double rank_tol = 1e-8;            ///< relative rank tolerance (NewtonRaphson pseudo-inverse)
  double singular_tol = 1e-6;        ///< σ_min(J) below this counts as singular (status)
  double max_step = 0.5;             ///< bound on ‖Δu‖∞ per iteration (rad or m); 0 = none
  double min_step = 1e-12;           ///< ‖Δu‖∞ below this (not converged) = stalled
  int stall_iterations = 20;         ///< no decrease of ‖Δχ‖ by a relative 1e-9 over this
                                     ///< many iterations = stalled
  bool respect_joint_limits = true;  ///< active set + clamping (see above)
  int max_restarts = 0;              ///< extra attempts from random in-limit configurations
  std::uint64_t seed = 0;            ///< seed of the restart configurations
};

/// Outcome of solve_ik.
///   Converged:     ‖Δr‖ ≤ position_tolerance and ‖Δφ‖ ≤ orientation_tolerance
///   MaxIterations: some attempt used all its iterations while still progressing
///   Unreachable:   every attempt stalled (no progress) above the tolerance: the target is
///                  outside the reachable set (or every seed fell into a local minimum)
///   Singular:      NewtonRaphson stalled with a rank-deficient J (σ_min < singular_tol) —
///                  the undamped step cannot reduce the error; use DampedLeastSquares
enum class IkStatus { Converged, MaxIterations, Unreachable, Singular };

const char* to_string(IkStatus status);

struct IkResult {
  IkStatus status = IkStatus::MaxIterations;
  Eigen::VectorXd q;               ///< (nq) best configuration found (lowest scaled error)
  double position_error = 0.0;     ///< ‖Δr‖ at q (0 for Orientation targets)
  double orientation_error = 0.0;  ///< ‖Δφ‖ at q (0 for Position targets)
  int iterations = 0;              ///< Jacobian evaluations over all attempts
  int attempts = 0;                ///< 1 + restarts used
  double sigma_min = 0.0;          ///< smallest singular value of the task Jacobian at q
};

/// Solves FK_F(q) = target by the iteration above, from q_seed, then from up to
/// max_restarts random configurations (seeded) until one converges.
/// Ref: [RD: 2.7]. Allocates (task Jacobian and SVD workspace); uses data as its FK workspace.
/// @param frame   frame index (model.frame_id(name))
/// @param q_seed  (nq) initial configuration; clamped into the limits when respecting them
/// @return the best attempt; data holds forward kinematics at result.q
/// @throws SizeError (frame index, q_seed size), DomainError (non-finite target or q_seed,
///         C_star not a rotation, invalid options) — never for an unreachable target
IkResult solve_ik(const Model& model, Data& data, int frame, const IkTarget& target,
                  const Eigen::VectorXd& q_seed, const IkOptions& options = {});

}  // namespace rodyn
