#pragma once
/// Closed-form inverse kinematics returning every solution: planar 2R (both elbows), planar
/// 3R with end-effector orientation, 6R arms with a spherical wrist given by a standard DH
/// table (PUMA-560 type: position/orientation decoupling, up to 8 solutions) and the
/// Universal Robots family (UR3/5/10 geometry d1, a2, a3, d4, d5, d6; up to 8 solutions).
///
/// Angles are returned wrapped to (−π, π]. Status:
///   Solved:      every returned solution reproduces the target
///   Singular:    solved, but the target is at a singularity (boundary of the workspace,
///                shoulder on axis 1, wrist aligned): infinitely many or coincident solutions;
///                one representative per family is returned (free angle set to 0)
///   Unreachable: no solution (empty list) — never NaN
/// Ref: [RD: 3 Inverse kinematics (2R formula, spherical wrist decoupling)],
/// [Siciliano 2009, 2.12], [Craig 2005, 4.7 (PUMA 560)],
/// [Hawkins 2013, "Analytic IK for the Universal Robots UR-5/UR-10 arms"].

#include <string>
#include <vector>

#include "rodyn/math/transform.hpp"
#include "rodyn/model/dh.hpp"
#include "rodyn/model/model.hpp"

namespace rodyn {

enum class AnalyticIkStatus { Solved, Singular, Unreachable };

const char* to_string(AnalyticIkStatus status);

struct AnalyticIkResult {
  AnalyticIkStatus status = AnalyticIkStatus::Unreachable;
  std::vector<Eigen::VectorXd> solutions;  ///< each of size n (joints), distinct
};

/// Planar 2R in the x-y plane (joint 1 at the origin, links l1, l2 > 0):
///   x = l1 c1 + l2 c12,  y = l1 s1 + l2 s12
///   θ2 = ±acos((x² + y² − l1² − l2²)/(2 l1 l2)),  θ1 = atan2(y, x) − atan2(l2 s2, l1 + l2 c2)
/// Two solutions inside the annulus |l1 − l2| < r < l1 + l2, one (Singular) on its boundary.
/// Ref: [RD: 3 Inverse kinematics]. @throws DomainError for non-finite input or l ≤ 0
AnalyticIkResult planar_2r_ik(double l1, double l2, double x, double y);

/// Planar 3R with end-effector orientation φ = θ1 + θ2 + θ3: the wrist point
/// (x − l3 cos φ, y − l3 sin φ) is solved by planar_2r_ik, θ3 = φ − θ1 − θ2.
/// Ref: [Siciliano 2009, 2.12.1]. @throws DomainError for non-finite input or l ≤ 0
AnalyticIkResult planar_3r_ik(double l1, double l2, double l3, double x, double y, double phi);

/// 6R arm with a spherical wrist from its standard DH table (revolute rows, the PUMA-560
/// structure a1 = 0, α1 = ±π/2, α2 = 0, α3 = ±π/2, a4 = a5 = d5 = 0, α4 = ±π/2, α5 = −α4,
/// a6 = 0). Decoupling: wrist centre p_w = p − d6 C·Rx(α6)ᵀ ẑ fixes θ1 (two shoulder
/// solutions) and θ2, θ3 (two elbows); R_36 = R_03ᵀ R_06 gives the ZYZ-type wrist angles (two
/// flips): up to 8 solutions. The joint variable q_i = θ_i − rows[i].theta.
/// Ref: [RD: 3, exam pattern "PUMA-like"], [Craig 2005, 4.7], [Siciliano 2009, 2.12.2-4].
/// @param T_06 pose of DH frame 6 in DH frame 0 (i.e. without dh_model's T_base/T_tool)
/// @throws ModelError if the table does not have this structure, DomainError if T_06 is not finite
AnalyticIkResult spherical_wrist_6r_ik(const std::vector<DHRow>& rows, const Transform& T_06);

/// Geometry of a Universal Robots arm in its standard DH parameters, α = (π/2, 0, 0, π/2, −π/2, 0),
/// a1 = a4 = a5 = a6 = 0, d2 = d3 = 0 (UR5: d1 = 0.089159, a2 = −0.425, a3 = −0.39225,
/// d4 = 0.10915, d5 = 0.09465, d6 = 0.0823).
struct UrGeometry {
  double d1 = 0.0, a2 = 0.0, a3 = 0.0, d4 = 0.0, d5 = 0.0, d6 = 0.0;
  /// The standard DH table of this geometry (θ offsets zero).
  std::vector<DHRow> dh_rows() const;
};

/// Reads the UR geometry from a model loaded from a ur_description URDF (joints
/// shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3 and frames "base", "tool0"):
///   d1 = z of shoulder_pan, a2 = −z of elbow, a3 = −z of wrist_1,
///   d4 = y(shoulder_lift) + y(elbow) + y(wrist_2), d5 = z of wrist_3, d6 = |tool0 offset|
/// @throws NameError if a joint/frame is missing, ModelError if the geometry is not UR-like
UrGeometry ur_geometry(const Model& model);

/// UR closed form: all solutions of T_06(θ) = T_06* (DH base frame 0 to flange frame 6).
///   θ1: p5·z1 = d4 with p5 = p − d6 z6,  z1 = (s1, −c1, 0)         (2 shoulders)
///   θ5: cos θ5 = z6·z1                                              (2 wrists)
///   θ6: R_06ᵀ z1 = (s5 c6, −s5 s6, c5)                              (singular if s5 = 0)
///   θ2, θ3: planar 2R (a2, a3) for T_14 = T_01⁻¹ T_06 T_56⁻¹ T_45⁻¹  (2 elbows)
///   θ4 = θ234 − θ2 − θ3 from R_14 = Rz(θ234) Rx(π/2)
/// Ref: [Hawkins 2013]; derivation in src/ik/analytic_ik.cpp. @throws DomainError (non-finite)
AnalyticIkResult ur_ik(const UrGeometry& geometry, const Transform& T_06);

/// UR closed form for a ur_description model: target T_I,tool0* in the world, solutions as
/// the model's q (nq = 6; the URDF "base" frame is DH frame 0 and "tool0" is DH frame 6,
/// with identical joint angles — checked by FK in tests/ik/analytic_ik_test.cpp).
/// @throws as ur_geometry, SizeError if the model is not a 6-joint arm
AnalyticIkResult ur_ik(const Model& model, const Transform& T_I_tool0);

}  // namespace rodyn
