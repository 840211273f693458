#pragma once
/// Control allocation of a multirotor: the wrench matrix A mapping squared rotor speeds to the
/// body wrench w = (T, M_x, M_y, M_z) (total thrust along +B_z; roll, pitch, yaw moments about
/// B_x, B_y, B_z at the CoM), its pseudo-inverse, and prioritized saturation handling.
/// Axes: body z up, x forward, y left (see multirotor.hpp). Rotor i at B_r_i = (x_i, y_i, z_i)
/// with thrust (0, 0, bω²) gives the moment B_r_i × (0, 0, T_i) = (y_i T_i, −x_i T_i, 0), so
///   A = [ η_i b … ;  η_i b y_i … ;  −η_i b x_i … ;  s_i η_i d … ]   (4×n),   w = A u,   u_i = ω_i²
/// with the rotor efficiencies η_i of multirotor.hpp (1 when healthy).
/// Ref: [notes §6 Rotorcraft], [Mahony, Kumar, Corke 2012, (9)].

#include "rodyn/aerial/multirotor/multirotor.hpp"

namespace rodyn {

/// Wrench matrix (4×n, inline storage ≤ 4×8).
using WrenchMatrix = Eigen::Matrix<double, 4, Eigen::Dynamic, 0, 4, kMaxRotors>;
/// Allocation matrix (n×4, inline storage ≤ 8×4).
using AllocationMatrix = Eigen::Matrix<double, Eigen::Dynamic, 4, 0, kMaxRotors, 4>;

/// The wrench matrix A of the vehicle, w = A u with u_i = ω_i²:
///   A_0i = η_i b,  A_1i = η_i b y_i,  A_2i = −η_i b x_i,  A_3i = s_i η_i d
/// Ref: this header. No heap allocation.
WrenchMatrix wrench_matrix(const Multirotor& vehicle);

/// Moore–Penrose pseudo-inverse of A (A has full row rank 4 for every non-degenerate layout):
///   A⁺ = Aᵀ (A Aᵀ)⁻¹,   A A⁺ = I₄
/// Ref: [Siciliano 2009, (3.52)]. No heap allocation.
/// @throws DomainError if A A ᵀ is singular (degenerate layout, e.g. collinear rotors).
AllocationMatrix allocation_matrix(const Multirotor& vehicle);

/// Body wrench of rotor speeds ω (n): w = A (ω ⊙ ω).
///   w = (Σ b ω_i², Σ b y_i ω_i², −Σ b x_i ω_i², Σ s_i d ω_i²)
/// Ref: this header. No heap allocation.
/// @throws SizeError if ω.size() ≠ n.
Vector4 rotor_wrench(const Multirotor& vehicle, const RotorVector& omega);

/// Result of allocate().
struct Allocation {
  RotorVector omega;                 ///< rotor speeds (rad/s), within [ω_min, ω_max]
  Vector4 wrench = Vector4::Zero();  ///< achieved w = A ω² (T, M_x, M_y, M_z)
  bool saturated = false;            ///< the requested wrench was not feasible
  bool thrust_clamped = false;       ///< T was clamped to [n b ω_min², n b ω_max²]
  double yaw_scale = 1.0;            ///< fraction of the requested yaw moment kept
  double roll_pitch_scale = 1.0;     ///< fraction of the requested roll/pitch moment kept
};

/// Prioritized allocation u = ω² of a requested wrench w_d within u_i ∈ [ω_min², ω_max²]:
///   1. T ← clamp(T_d, n b ω_min², n b ω_max²)
///   2. u = A⁺ (T, M_x, M_y, M_z); done if feasible
///   3. else u = A⁺(T, M_x, M_y, 0) + α A⁺(0, 0, 0, M_z) with the largest α ∈ [0, 1] (yaw reduced)
///   4. if A⁺(T, M_x, M_y, 0) is itself infeasible: yaw dropped and
///      u = A⁺(T, 0, 0, 0) + β A⁺(0, M_x, M_y, 0) with the largest β ∈ [0, 1] (roll/pitch scaled
///      together, so the tilt direction is kept)
///   5. u clamped to the bounds (only rounding is removed for symmetric layouts); ω = √u
/// Thrust has priority over roll/pitch, roll/pitch over yaw. Thrust bounds are Σ η_i b ω²;
/// a lost rotor (η_i = 0) has no column in A and is commanded ω_i = 0.
/// Ref: [Mahony, Kumar, Corke 2012], [Faessler et al. 2016 (priority on thrust and tilt)].
/// No heap allocation.
/// @throws DomainError if w_d is not finite or A is rank deficient.
Allocation allocate(const Multirotor& vehicle, const Vector4& wrench_desired);

}  // namespace rodyn
