#include "rodyn/model/dh.hpp"

#include <cmath>

#include "rodyn/core/error.hpp"

// Placement of a DH chain in rodyn's joint model.
//
// rodyn: body i moves relative to its parent λ(i) = i−1 as
//   T_{i−1,i}^body(q_i) = T_parent_joint[i] · X_J(q_i),   X_J = Rot(a, q) or Trans(a q)   (1)
// i.e. the joint's motion comes AFTER the constant placement, and body i's frame moves with it.
//
// Standard DH, DH frames F_0 .. F_n:
//   T_{F_{i−1} F_i} = Z_i(q_i) · X_i,   Z_i = Rot_z(θ_i) Trans_z(d_i),  X_i = Trans_x(a_i) Rot_x(α_i)
// so  T_I,Fn = T_base · Z_1 X_1 · Z_2 X_2 ⋯ Z_n X_n.                                         (2)
// The variable part Z_i acts about z_{i−1}, BEFORE X_i. Regroup (2) as
//   T_base Z_1 · (X_1 Z_2) · (X_2 Z_3) ⋯ (X_{n−1} Z_n) · X_n
// and let body i's frame be B_i = F_{i−1} · Z_i(q_i) (origin on z_{i−1}, axes of F_{i−1}
// rotated by θ_i + q_i about z_{i−1}, shifted by d_i). Rot_z and Trans_z commute, hence
//   revolute:  Z_i = Rot_z(θ_i) Trans_z(d_i) · Rot_z(q_i)
//   prismatic: Z_i = Rot_z(θ_i) Trans_z(d_i) · Trans_z(q_i)                                   (3)
// and (1) holds with axis z and
//   T_parent_joint[1] = T_base · Rot_z(θ_1) Trans_z(d_1)
//   T_parent_joint[i] = X_{i−1} · Rot_z(θ_i) Trans_z(d_i),  i ≥ 2                              (4)
// DH frame F_i is fixed on body i at T_{B_i F_i} = X_i ("dh_frame_<i>"), the tool frame at
// X_n · T_tool, and a row's inertia (given in F_i) becomes inertia.transformed(X_i) in B_i.
//
// Modified DH (Craig): T_{F_{i−1} F_i} = X'_i · Z_i(q_i) with X'_i = Rot_x(α_{i−1}) Trans_x(a_{i−1});
// the variable part is already last, so B_i = F_i and T_parent_joint[i] = X'_i Rot_z(θ_i) Trans_z(d_i)
// (T_base in front for i = 1), the tool frame at T_tool on body n.
//
// A standard table is the modified table with rows (a_{i−1}, α_{i−1}, d_i, θ_i) (a_0 = α_0 = 0)
// and tool X_n · T_tool: both regroup (2). TEST(DhModel, StandardAndModifiedTablesOfTheSameRobotAgree).

namespace rodyn {

namespace {

Matrix3 rot_z(double t) {
  const double c = std::cos(t), s = std::sin(t);
  Matrix3 R;
  R << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return R;
}

Matrix3 rot_x(double t) {
  const double c = std::cos(t), s = std::sin(t);
  Matrix3 R;
  R << 1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c;
  return R;
}

// Rot_z(θ) Trans_z(d)
Transform z_part(double theta, double d) { return {rot_z(theta), Vector3(0.0, 0.0, d)}; }
// Trans_x(a) Rot_x(α) = Rot_x(α) Trans_x(a): they commute (Rot_x leaves the x axis fixed), so
// the standard and the modified x-part are the same transform.
Transform x_part(double a, double alpha) { return {rot_x(alpha), Vector3(a, 0.0, 0.0)}; }

void validate_row(const DHRow& row, int i) {
  const std::string where = "DH row " + std::to_string(i) +
                            (row.name.empty() ? "" : " ('" + row.name + "')");
  if (!std::isfinite(row.a) || !std::isfinite(row.alpha) || !std::isfinite(row.d) ||
      !std::isfinite(row.theta))
    throw ModelError(where + ": non-finite DH parameter");
  if (row.type != JointType::Revolute && row.type != JointType::Prismatic)
    throw ModelError(where + ": joint type must be revolute or prismatic, got " +
                     to_string(row.type));
}

}  // namespace

Transform dh_transform(const DHRow& row, DHConvention convention, double q) {
  const bool prismatic = row.type == JointType::Prismatic;
  const double theta = row.theta + (prismatic ? 0.0 : q);
  const double d = row.d + (prismatic ? q : 0.0);
  if (convention == DHConvention::Standard) return z_part(theta, d) * x_part(row.a, row.alpha);
  return x_part(row.a, row.alpha) * z_part(theta, d);
}

Model dh_model(const std::vector<DHRow>& rows, DHConvention convention, const std::string& name,
               const Transform& T_base, const Transform& T_tool) {
  if (rows.empty()) throw ModelError("dh_model '" + name + "': empty DH table");
  for (size_t k = 0; k < rows.size(); ++k) validate_row(rows[k], static_cast<int>(k) + 1);
  if (!T_base.C.allFinite() || !T_base.r.allFinite())
    throw ModelError("dh_model '" + name + "': non-finite T_base");
  if (!T_tool.C.allFinite() || !T_tool.r.allFinite())
    throw ModelError("dh_model '" + name + "': non-finite T_tool");

  ModelBuilder builder(name);
  const bool standard = convention == DHConvention::Standard;
  const Vector3 z_axis = Vector3::UnitZ();
  struct PendingFrame {
    std::string name;
    int body;
    Transform T;
  };
  std::vector<PendingFrame> frames;
  frames.push_back({"dh_frame_0", 0, T_base});

  int parent = 0;
  Transform X_prev = T_base;  // placement of F_{i−1} in body i−1's frame
  for (size_t k = 0; k < rows.size(); ++k) {
    const DHRow& row = rows[k];
    const int i = static_cast<int>(k) + 1;
    const std::string joint = row.name.empty() ? "joint_" + std::to_string(i) : row.name;
    const std::string link = "link_" + std::to_string(i);
    Transform T_parent_joint, T_BF;  // T_BF: DH frame F_i in body i
    if (standard) {
      // (4): T_parent_joint[i] = X_{i−1} Rot_z(θ_i) Trans_z(d_i);  F_i = B_i X_i
      T_parent_joint = X_prev * z_part(row.theta, row.d);
      T_BF = x_part(row.a, row.alpha);
    } else {
      // modified: T_parent_joint[i] = (T_base) X'_i Rot_z(θ_i) Trans_z(d_i);  F_i = B_i
      T_parent_joint = X_prev * x_part(row.a, row.alpha) * z_part(row.theta, row.d);
      T_BF = Transform();
    }
    const SpatialInertia I_B = row.inertia.transformed(T_BF);  // row inertia is given in F_i
    parent =
        builder.add_joint(parent, row.type, joint, T_parent_joint, z_axis, link, I_B, row.limits);
    frames.push_back({"dh_frame_" + std::to_string(i), parent, T_BF});
    X_prev = T_BF;
  }
  for (const PendingFrame& f : frames) builder.add_frame(f.name, f.body, f.T);
  builder.add_frame("tool", parent, X_prev * T_tool);
  return builder.build();
}

}  // namespace rodyn
