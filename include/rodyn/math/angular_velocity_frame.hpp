#pragma once
/// The frame an angular velocity of C_IB is expressed in.

namespace rodyn {

/// I_ω_IB (Inertial: world axes, [S(I_ω)] = Ċ_IB C_IBᵀ) or B_ω_IB (Body: the body's own axes,
/// [S(B_ω)] = C_IBᵀ Ċ_IB), for a rotation C_IB.
/// Ref: [RD: 1.3 Angular velocity].
enum class AngularVelocityFrame { Inertial, Body };

}  // namespace rodyn
