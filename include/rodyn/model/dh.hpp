#pragma once
/// Denavit–Hartenberg chains (standard and modified/Craig) as rodyn Models.
///
/// A DH table describes a serial chain of revolute and prismatic joints, one row per joint.
/// `dh_model` turns it into an ordinary Model (built by ModelBuilder), so every algorithm
/// (kinematics, Jacobians, dynamics) works on it unchanged. The placement derivation is in
/// docs/kinematics.md ("DH placement") and at the top of src/model/dh.cpp.

#include <string>
#include <vector>

#include "rodyn/math/transform.hpp"
#include "rodyn/model/builder.hpp"
#include "rodyn/model/joint.hpp"
#include "rodyn/model/model.hpp"
#include "rodyn/spatial/inertia.hpp"

namespace rodyn {

/// The two DH conventions. Row i gives the transform from DH frame i−1 to DH frame i:
///   Standard:         T_{i−1,i} = Rot_z(θ_i) Trans_z(d_i) Trans_x(a_i) Rot_x(α_i)
///   Modified (Craig): T_{i−1,i} = Rot_x(α_{i−1}) Trans_x(a_{i−1}) Rot_z(θ_i) Trans_z(d_i)
/// In the modified convention the row's `a`, `alpha` fields hold a_{i−1}, α_{i−1} (the
/// values printed on the same row of Craig's tables).
enum class DHConvention { Standard, Modified };

/// One row of a DH table (lengths in m, angles in rad). The joint variable q_i adds to θ_i
/// (Revolute: θ = θ_i + q_i) or to d_i (Prismatic: d = d_i + q_i); the other one of θ_i, d_i
/// is a constant.
struct DHRow {
  double a = 0.0;                        ///< link length (Standard: a_i; Modified: a_{i−1})
  double alpha = 0.0;                    ///< link twist  (Standard: α_i; Modified: α_{i−1})
  double d = 0.0;                        ///< link offset d_i (offset of q_i if prismatic)
  double theta = 0.0;                    ///< joint angle θ_i (offset of q_i if revolute)
  JointType type = JointType::Revolute;  ///< Revolute or Prismatic only
  std::string name;                      ///< joint name; "joint_<i>" when empty (i = 1..n)
  JointLimits limits;                    ///< limits on q_i (not on θ_i + q_i)
  SpatialInertia inertia;                ///< inertia of link i in DH frame i (default massless)
};

/// Builds the Model of a DH chain; joint i moves body i ("link_<i>"), i = 1..n.
///   T_I,tool(q) = T_base · Π_i T_{i−1,i}(q_i) · T_tool
/// Frames added: "dh_frame_<i>" at DH frame i for i = 0..n (dh_frame_0 = T_base on the world
/// body) and "tool" at DH frame n · T_tool.
/// Placement (Standard, derivation in src/model/dh.cpp): body i's frame is DH frame i−1
/// moved by Rot_z(θ_i + q_i) Trans_z(d_i) — the joint acts about z_{i−1} before row i's
/// (a_i, α_i) offset, so that offset goes into joint i+1's T_parent_joint (and into the
/// "tool" frame for i = n):
///   T_parent_joint[1] = T_base · Rot_z(θ_1) Trans_z(d_1)
///   T_parent_joint[i] = Trans_x(a_{i−1}) Rot_x(α_{i−1}) · Rot_z(θ_i) Trans_z(d_i)
///   dh_frame_i on body i at Trans_x(a_i) Rot_x(α_i),   axis z for every joint
/// Placement (Modified): body i's frame is DH frame i:
///   T_parent_joint[i] = (T_base if i = 1) · Rot_x(α_{i−1}) Trans_x(a_{i−1}) Rot_z(θ_i) Trans_z(d_i)
/// Ref: [RD: 2.1 Denavit–Hartenberg], [Siciliano 2009, 2.8], [Craig 2005, 3.4].
/// @param rows   the DH table, one row per joint (n ≥ 1)
/// @param T_base placement of DH frame 0 in the world
/// @param T_tool placement of the "tool" frame in DH frame n
/// @return the built Model (nq = nv = n); body inertias are the rows' inertias re-expressed
///         in the body frames
/// @throws ModelError on an empty table, a joint type other than Revolute/Prismatic,
///         non-finite parameters, or what ModelBuilder::build rejects (duplicate names ...)
Model dh_model(const std::vector<DHRow>& rows, DHConvention convention,
               const std::string& name = "dh_chain", const Transform& T_base = {},
               const Transform& T_tool = {});

/// The homogeneous transform of one DH row at joint value q (θ_i + q or d_i + q):
///   Standard: Rot_z(θ) Trans_z(d) Trans_x(a) Rot_x(α);  Modified: Rot_x(α) Trans_x(a) Rot_z(θ) Trans_z(d)
/// Ref: [Siciliano 2009, (2.52)], [Craig 2005, (3.6)]. No heap allocation.
Transform dh_transform(const DHRow& row, DHConvention convention, double q);

}  // namespace rodyn
