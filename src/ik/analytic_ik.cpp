// Closed-form IK (formulas in include/rodyn/ik/analytic_ik.hpp).
//
// Planar 2R with signed link lengths (used by every solver below):
//   p = R(θ1) [a + b c2; b s2]  ⇒  c2 = (|p|² − a² − b²)/(2ab),  θ1 = atan2(p) − atan2(b s2, a + b c2)   (1)
// Spherical-wrist 6R (standard DH, PUMA structure): with a1 = 0, α1 = ±π/2 the wrist centre p_w
// seen from frame 1 has the constant z-component h = d2 + d3 + cos α3 d4, and
//   p1_z = −sin α1 (−s1 p_x + c1 p_y)  ⇒  ρ sin(γ − θ1) = −h / sin α1                            (2)
// (γ = atan2(p_y, p_x), ρ = |p_xy|; p relative to (0, 0, d1)); in frame 1's x-y plane
//   p1_xy = a2 R(θ2) x̂ + R(θ2 + θ3) v,  v = (a3, −sin α3 d4)  — (1) with θ3 + atan2(v)          (3)
// and the wrist  R_03ᵀ R_06 Rx(α6)ᵀ = Rz(θ4) Rx(α4) Rz(θ5) Rx(−α4) Rz(θ6) = Rz(θ4) Ry(−σ θ5) Rz(θ6),
// σ = sign(sin α4) (ZYZ Euler angles, two flips)                                                 (4)
// Universal Robots (α = (π/2, 0, 0, π/2, −π/2, 0)): z1 = R_01 ẑ = (s1, −c1, 0) is normal to the
// plane of joints 2-4, frames 4 and 5 have z1-coordinate d4 and y4 = z1:
//   p5·z1 = d4,  p5 = p6 − d6 z6                                                                 (5)
//   z6 = z5 = −s5 x4 + c5 z1  ⇒  c5 = z6·z1                                                      (6)
//   ⁶z1 = R_46ᵀ ŷ = (s5 c6, −s5 s6, c5)                                                          (7)
//   T_14 = T_01⁻¹ T_06 T_56⁻¹ T_45⁻¹ = Rz(θ2) Tx(a2) Rz(θ3) Tx(a3) Rz(θ4) Tz(d4) Rx(π/2)          (8)
// Ref: [Craig 2005, 4.7], [Siciliano 2009, 2.12], [Hawkins 2013].

#include "rodyn/ik/analytic_ik.hpp"

#include <cmath>
#include <string>

#include "rodyn/core/check.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/math/angle.hpp"

namespace rodyn {
namespace {

constexpr double kHalfPi = 0.5 * kPi;
// Relative tolerance on cos/sin arguments: |x| within 1 + kEdge of 1 counts as the boundary.
constexpr double kEdge = 1e-12;
// sin θ below this is treated as a singular (aligned) configuration.
constexpr double kSingular = 1e-9;

struct Angles2 {
  double t1, t2;
};

// (1): solutions of the signed 2R; returns 0, 1 (boundary, *singular = true) or 2 of them.
int planar2(double a, double b, double px, double py, Angles2 out[2], bool* singular) {
  const double r2 = px * px + py * py;
  const double c2_raw = (r2 - a * a - b * b) / (2.0 * a * b);
  if (std::abs(c2_raw) > 1.0 + kEdge) return 0;
  const double c2 = std::max(-1.0, std::min(1.0, c2_raw));
  const double s2 = std::sqrt(std::max(0.0, 1.0 - c2 * c2));
  const bool edge = s2 < 1e-7;  // |c2| ≈ 1: stretched or folded
  if (edge) *singular = true;
  int n = 0;
  for (double s : {s2, -s2}) {
    const double t2 = std::atan2(s, c2);
    const double t1 = std::atan2(py, px) - std::atan2(b * s, a + b * c2);
    out[n++] = {t1, t2};
    if (edge) break;
  }
  if (r2 < 1e-24) *singular = true;  // folded onto the base: θ1 free
  return n;
}

void check_lengths(std::initializer_list<double> ls, std::initializer_list<double> xs) {
  for (double l : ls)
    if (!(l > 0.0) || !std::isfinite(l)) throw DomainError("link length: expected finite > 0");
  for (double x : xs)
    if (!std::isfinite(x)) throw DomainError("target: non-finite value");
}

AnalyticIkResult finish(std::vector<Eigen::VectorXd> sols, bool singular) {
  AnalyticIkResult r;
  // drop duplicates (coincident solutions at singularities)
  for (auto& s : sols) {
    for (int i = 0; i < s.size(); ++i) s[i] = wrap_angle(s[i]);
    bool dup = false;
    for (const auto& t : r.solutions) {
      Eigen::VectorXd d = s - t;
      for (int i = 0; i < d.size(); ++i) d[i] = wrap_angle(d[i]);
      if (d.cwiseAbs().maxCoeff() < 1e-9) dup = true;
    }
    if (!dup) r.solutions.push_back(s);
  }
  r.status = r.solutions.empty() ? AnalyticIkStatus::Unreachable
             : singular          ? AnalyticIkStatus::Singular
                                 : AnalyticIkStatus::Solved;
  return r;
}

Matrix3 rot_x(double t) {
  Matrix3 R;
  R << 1, 0, 0, 0, std::cos(t), -std::sin(t), 0, std::sin(t), std::cos(t);
  return R;
}

// (4): Rz(a) Ry(b) Rz(c) = M; two solutions (b ≥ 0, b < 0), one when sin b ≈ 0 (a := 0).
int zyz(const Matrix3& M, double out[2][3], bool* singular) {
  const double sb = std::sqrt(M(0, 2) * M(0, 2) + M(1, 2) * M(1, 2));
  if (sb < kSingular) {
    *singular = true;
    if (M(2, 2) > 0) {  // b = 0: Rz(a + c)
      out[0][0] = 0.0, out[0][1] = 0.0, out[0][2] = std::atan2(M(1, 0), M(0, 0));
    } else {  // b = π: Rz(a) diag(−1, 1, −1) Rz(c), a := 0
      out[0][0] = 0.0, out[0][1] = kPi, out[0][2] = std::atan2(M(1, 0), M(1, 1));
    }
    return 1;
  }
  for (int k = 0; k < 2; ++k) {
    const double s = k == 0 ? sb : -sb;
    out[k][1] = std::atan2(s, M(2, 2));
    out[k][0] = std::atan2(M(1, 2) / s, M(0, 2) / s);
    out[k][2] = std::atan2(M(2, 1) / s, -M(2, 0) / s);
  }
  return 2;
}

bool near(double a, double b, double tol = 1e-12) { return std::abs(a - b) <= tol; }

void check_transform(const Transform& T) {
  check_finite("T.C", T.C);
  check_finite("T.r", T.r);
}

}  // namespace

const char* to_string(AnalyticIkStatus status) {
  switch (status) {
    case AnalyticIkStatus::Solved: return "Solved";
    case AnalyticIkStatus::Singular: return "Singular";
    case AnalyticIkStatus::Unreachable: return "Unreachable";
  }
  return "?";
}

AnalyticIkResult planar_2r_ik(double l1, double l2, double x, double y) {
  check_lengths({l1, l2}, {x, y});
  Angles2 a[2];
  bool singular = false;
  const int n = planar2(l1, l2, x, y, a, &singular);
  std::vector<Eigen::VectorXd> sols;
  for (int k = 0; k < n; ++k) sols.push_back(Eigen::Vector2d(a[k].t1, a[k].t2));
  return finish(sols, singular);
}

AnalyticIkResult planar_3r_ik(double l1, double l2, double l3, double x, double y, double phi) {
  check_lengths({l1, l2, l3}, {x, y, phi});
  Angles2 a[2];
  bool singular = false;
  const int n = planar2(l1, l2, x - l3 * std::cos(phi), y - l3 * std::sin(phi), a, &singular);
  std::vector<Eigen::VectorXd> sols;
  for (int k = 0; k < n; ++k)
    sols.push_back(Eigen::Vector3d(a[k].t1, a[k].t2, phi - a[k].t1 - a[k].t2));
  return finish(sols, singular);
}

AnalyticIkResult spherical_wrist_6r_ik(const std::vector<DHRow>& rows, const Transform& T_06) {
  check_transform(T_06);
  if (rows.size() != 6)
    throw ModelError("spherical_wrist_6r_ik: expected 6 DH rows, got " +
                     std::to_string(rows.size()));
  for (const DHRow& r : rows)
    if (r.type != JointType::Revolute)
      throw ModelError("spherical_wrist_6r_ik: every joint must be revolute");
  const DHRow &r1 = rows[0], &r2 = rows[1], &r3 = rows[2], &r4 = rows[3], &r5 = rows[4],
              &r6 = rows[5];
  if (!near(r1.a, 0) || !near(std::abs(r1.alpha), kHalfPi) || !near(r2.alpha, 0) ||
      !near(std::abs(r3.alpha), kHalfPi) || !near(r4.a, 0) || !near(r5.a, 0) || !near(r5.d, 0) ||
      !near(std::abs(r4.alpha), kHalfPi) || !near(r5.alpha, -r4.alpha) || !near(r6.a, 0))
    throw ModelError(
        "spherical_wrist_6r_ik: DH table lacks the PUMA spherical-wrist structure "
        "(a1 = 0, |α1| = π/2, α2 = 0, |α3| = π/2, a4 = a5 = d5 = 0, |α4| = π/2, "
        "α5 = −α4, a6 = 0)");
  auto T = [&](int i, double theta) {
    return dh_transform(rows[i], DHConvention::Standard, theta - rows[i].theta);
  };
  // wrist centre: origin of frame 6 minus d6 along z5 = C_06 Rx(α6)ᵀ ẑ
  const Vector3 z5 = T_06.C * rot_x(r6.alpha).transpose() * Vector3::UnitZ();
  const Vector3 p = T_06.r - r6.d * z5 - Vector3(0, 0, r1.d);
  // (2)
  const double h = r2.d + r3.d + std::cos(r3.alpha) * r4.d;
  const double hp = -h / std::sin(r1.alpha);
  const double rho = std::hypot(p.x(), p.y());
  bool singular = false;
  if (rho < std::abs(hp) * (1.0 - kEdge) - 1e-15) return finish({}, false);
  std::vector<double> theta1;
  if (rho < 1e-12) {  // wrist centre on axis 1 (h = 0): θ1 free
    singular = true;
    theta1.push_back(0.0);
  } else {
    const double s = std::max(-1.0, std::min(1.0, hp / rho));
    const double gamma = std::atan2(p.y(), p.x());
    // ρ sin(γ − θ1) = h'  ⇒  θ1 = γ − asin(h'/ρ)  or  γ − π + asin(h'/ρ)
    theta1.push_back(gamma - std::asin(s));
    if (std::abs(std::abs(s) - 1.0) < 1e-12) singular = true;
    else theta1.push_back(gamma - kPi + std::asin(s));
  }
  // (3): planar problem in frame 1 for each θ1
  const double beta = std::atan2(-std::sin(r3.alpha) * r4.d, r3.a);
  const double lv = std::hypot(r3.a, r4.d);
  std::vector<Eigen::VectorXd> sols;
  for (double t1 : theta1) {
    const Transform T01 = T(0, t1);
    const Vector3 p1 = T01.act_inv(T_06.r - r6.d * z5);
    Angles2 a[2];
    const int n = planar2(r2.a, lv, p1.x(), p1.y(), a, &singular);
    for (int k = 0; k < n; ++k) {
      const double t2 = a[k].t1, t3 = a[k].t2 - beta;
      // (4)
      const Transform T03 = T01 * T(1, t2) * T(2, t3);
      // R_03ᵀ R_06 Rx(α6)ᵀ = Rz(θ4) Rx(α4) Rz(θ5) Rx(−α4) Rz(θ6) = Rz(θ4) Ry(−σθ5) Rz(θ6)
      const Matrix3 M = T03.C.transpose() * T_06.C * rot_x(r6.alpha).transpose();
      const double sigma = std::sin(r4.alpha) > 0 ? 1.0 : -1.0;
      double w[2][3];
      const int nw = zyz(M, w, &singular);
      for (int j = 0; j < nw; ++j) {
        Eigen::VectorXd q(6);
        q << t1, t2, t3, w[j][0], -sigma * w[j][1], w[j][2];
        for (int i = 0; i < 6; ++i) q[i] -= rows[i].theta;  // joint variable q = θ − θ_offset
        sols.push_back(q);
      }
    }
  }
  return finish(sols, singular);
}

std::vector<DHRow> UrGeometry::dh_rows() const {
  std::vector<DHRow> rows(6);
  const double alpha[6] = {kHalfPi, 0, 0, kHalfPi, -kHalfPi, 0};
  const double a[6] = {0, a2, a3, 0, 0, 0};
  const double d[6] = {d1, 0, 0, d4, d5, d6};
  for (int i = 0; i < 6; ++i) {
    rows[i].a = a[i];
    rows[i].alpha = alpha[i];
    rows[i].d = d[i];
  }
  return rows;
}

UrGeometry ur_geometry(const Model& model) {
  auto origin = [&](const char* joint) { return model.T_parent_joint[model.joint_id(joint)].r; };
  UrGeometry g;
  g.d1 = origin("shoulder_pan_joint").z();
  g.a2 = -origin("elbow_joint").z();
  g.a3 = -origin("wrist_1_joint").z();
  g.d4 = origin("shoulder_lift_joint").y() + origin("elbow_joint").y() +
         origin("wrist_2_joint").y();
  g.d5 = origin("wrist_3_joint").z();
  const Frame& tool = model.frames[model.frame_id("tool0")];
  g.d6 = tool.T_BF.r.norm();
  if (!(g.a2 < 0 && g.a3 < 0 && g.d1 > 0 && g.d5 > 0 && g.d6 > 0))
    throw ModelError("ur_geometry: model '" + model.name + "' does not have the UR geometry");
  return g;
}

AnalyticIkResult ur_ik(const UrGeometry& g, const Transform& T_06) {
  check_transform(T_06);
  const std::vector<DHRow> rows = g.dh_rows();
  auto T = [&](int i, double theta) {
    return dh_transform(rows[i], DHConvention::Standard, theta);
  };
  const Vector3 z6 = T_06.C.col(2);
  // (5)
  const Vector3 p5 = T_06.r - g.d6 * z6;
  const double rho = std::hypot(p5.x(), p5.y());
  if (rho < std::abs(g.d4) * (1.0 - kEdge)) return finish({}, false);
  bool singular = false;
  const double s = std::max(-1.0, std::min(1.0, g.d4 / rho));
  const double psi = std::atan2(p5.y(), p5.x());
  std::vector<double> theta1{psi + std::asin(s)};
  // ρ sin(θ1 − ψ) = d4: the second root; coincides on the boundary ρ = d4
  if (std::abs(std::abs(s) - 1.0) < 1e-12) singular = true;
  else theta1.push_back(psi + kPi - std::asin(s));
  std::vector<Eigen::VectorXd> sols;
  for (double t1 : theta1) {
    const Vector3 z1(std::sin(t1), -std::cos(t1), 0.0);
    // (6)
    const double c5_raw = z6.dot(z1);
    if (std::abs(c5_raw) > 1.0 + 1e-12) continue;
    const double c5 = std::max(-1.0, std::min(1.0, c5_raw));
    const double s5_abs = std::sqrt(std::max(0.0, 1.0 - c5 * c5));
    const Vector3 z1_6 = T_06.C.transpose() * z1;  // (7)
    std::vector<std::pair<double, double>> t56;
    if (s5_abs < kSingular) {  // wrist aligned: θ6 free, set to 0
      singular = true;
      t56.push_back({std::atan2(0.0, c5), 0.0});
    } else {
      for (double s5 : {s5_abs, -s5_abs})
        t56.push_back({std::atan2(s5, c5), std::atan2(-z1_6.y() / s5, z1_6.x() / s5)});
    }
    for (const auto& [t5, t6] : t56) {
      // (8)
      const Transform T14 = T(0, t1).inv_times(T_06 * T(5, t6).inverse() * T(4, t5).inverse());
      Angles2 a[2];
      const int n = planar2(g.a2, g.a3, T14.r.x(), T14.r.y(), a, &singular);
      const double t234 = std::atan2(T14.C(1, 0), T14.C(0, 0));
      for (int k = 0; k < n; ++k) {
        Eigen::VectorXd q(6);
        q << t1, a[k].t1, a[k].t2, t234 - a[k].t1 - a[k].t2, t5, t6;
        sols.push_back(q);
      }
    }
  }
  return finish(sols, singular);
}

AnalyticIkResult ur_ik(const Model& model, const Transform& T_I_tool0) {
  check_transform(T_I_tool0);
  if (model.nq != 6 || model.nv != 6)
    throw SizeError("ur_ik: expected a 6-joint arm (nq = 6), got nq = " + std::to_string(model.nq));
  const UrGeometry g = ur_geometry(model);
  const Frame& base = model.frames[model.frame_id("base")];
  if (base.body != 0) throw ModelError("ur_ik: frame 'base' must be fixed to the world");
  return ur_ik(g, base.T_BF.inv_times(T_I_tool0));
}

}  // namespace rodyn
