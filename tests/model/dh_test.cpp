#include "rodyn/model/dh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "rodyn/core/error.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/kinematics/jacobian.hpp"
#include "rodyn/math/angle.hpp"
#include "rodyn/math/skew.hpp"
#include "rodyn/model/configuration.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::sci;

using test::rel_err;

// ---- independent oracle: the textbook closed-form 4×4 DH matrices ---------------------------
// Standard [Siciliano (2.52)]:  Rot_z(θ) Trans_z(d) Trans_x(a) Rot_x(α)
Matrix4 standard_matrix(double a, double alpha, double d, double theta) {
  const double ct = std::cos(theta), st = std::sin(theta), ca = std::cos(alpha),
               sa = std::sin(alpha);
  Matrix4 A;
  A << ct, -st * ca, st * sa, a * ct,  //
      st, ct * ca, -ct * sa, a * st,   //
      0, sa, ca, d,                    //
      0, 0, 0, 1;
  return A;
}
// Modified [Craig (3.6)]:  Rot_x(α) Trans_x(a) Rot_z(θ) Trans_z(d)
Matrix4 modified_matrix(double a, double alpha, double d, double theta) {
  const double ct = std::cos(theta), st = std::sin(theta), ca = std::cos(alpha),
               sa = std::sin(alpha);
  Matrix4 A;
  A << ct, -st, 0, a,                  //
      st * ca, ct * ca, -sa, -sa * d,  //
      st * sa, ct * sa, ca, ca * d,    //
      0, 0, 0, 1;
  return A;
}

Matrix4 chain_matrix(const std::vector<DHRow>& rows, DHConvention c, const Eigen::VectorXd& q,
                     int upto) {
  Matrix4 T = Matrix4::Identity();
  for (int i = 0; i < upto; ++i) {
    const DHRow& r = rows[i];
    const bool pr = r.type == JointType::Prismatic;
    const double th = r.theta + (pr ? 0.0 : q[i]), d = r.d + (pr ? q[i] : 0.0);
    T = T * (c == DHConvention::Standard ? standard_matrix(r.a, r.alpha, d, th)
                                         : modified_matrix(r.a, r.alpha, d, th));
  }
  return T;
}

Transform pose(const Model& m, const Eigen::VectorXd& q, const std::string& frame) {
  Data d(m);
  forward_kinematics(m, d, q);
  return frame_placement(m, d, m.frame_id(frame));
}

DHRow rev(double a, double alpha, double d, double theta = 0.0) {
  DHRow r;
  r.a = a;
  r.alpha = alpha;
  r.d = d;
  r.theta = theta;
  return r;
}
DHRow pris(double a, double alpha, double theta, double d = 0.0) {
  DHRow r = rev(a, alpha, d, theta);
  r.type = JointType::Prismatic;
  return r;
}

// PUMA 560, standard DH (Corke's mdl_puma560, from Armstrong et al. 1986), lengths in m.
std::vector<DHRow> puma560() {
  return {rev(0, kPi / 2, 0),      rev(0.4318, 0, 0),   rev(0.0203, -kPi / 2, 0.15005),
          rev(0, kPi / 2, 0.4318), rev(0, -kPi / 2, 0), rev(0, 0, 0)};
}

// Standard table -> modified table of the same chain:
//   Π Z_i X_i = X_0 Z_1 X_1 Z_2 ⋯ X_{n−1} Z_n · X_n  with X_0 = I
// so modified row i carries (a_{i−1}, α_{i−1}, d_i, θ_i) and the tool gets X_n in front.
std::vector<DHRow> to_modified(const std::vector<DHRow>& std_rows, Transform* X_n) {
  std::vector<DHRow> out = std_rows;
  for (size_t i = 0; i < out.size(); ++i) {
    out[i].a = i == 0 ? 0.0 : std_rows[i - 1].a;
    out[i].alpha = i == 0 ? 0.0 : std_rows[i - 1].alpha;
  }
  *X_n = Transform::from_matrix(standard_matrix(std_rows.back().a, std_rows.back().alpha, 0, 0));
  return out;
}

void expect_pose(const Transform& T, const Matrix3& C, const Vector3& r, double tol,
                 const std::string& what) {
  EXPECT_LT((T.r - r).cwiseAbs().maxCoeff(), tol) << what << "\n got r = " << T.r.transpose();
  EXPECT_LT((T.C - C).cwiseAbs().maxCoeff(), tol) << what << "\n got C =\n" << T.C;
}

TEST(DhModel, Puma560StandardTableMatchesHandComputedPoses) {
  const Model m = dh_model(puma560(), DHConvention::Standard, "puma560");
  ASSERT_EQ(m.nq, 6);
  ASSERT_EQ(m.nv, 6);
  // q = 0 (all θ_i = 0): T = Rx(90°)·Tx(0.4318)·Tz(0.15005)Tx(0.0203)Rx(−90°)·Tz(0.4318)·Rx(90°)Rx(−90°)
  //   rotations cancel (Rx(90°)Rx(−90°) twice): C = I;
  //   position: Tx(0.4318) along x; Tz(0.15005) along z_1 = Rx(90°) e_z = −e_y; Tx(0.0203)
  //   along x; Tz(0.4318) along z_3 = e_z  →  r = (0.4318 + 0.0203, −0.15005, 0.4318)
  //   (Corke's p560.fkine(qz) prints [0.4521 −0.1500 0.4318]).
  expect_pose(pose(m, Eigen::VectorXd::Zero(6), "tool"), Matrix3::Identity(),
              Vector3(0.4521, -0.15005, 0.4318), 1e-14, "q = 0");
  // q = (π/2, 0, …): the whole arm turns by Rz(90°): r = Rz(90°)(0.4521, −0.15005, 0.4318)
  //   = (0.15005, 0.4521, 0.4318), C = Rz(90°).
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  q[0] = kPi / 2;
  Matrix3 Rz90;
  Rz90 << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  expect_pose(pose(m, q, "tool"), Rz90, Vector3(0.15005, 0.4521, 0.4318), 1e-14, "q1 = pi/2");
  // q = (0, π/2, 0, …): C_1 = Rx(90°), C_2 = Rx(90°)Rz(90°) = [0 −1 0; 0 0 −1; 1 0 0]:
  //   upper arm Tx(0.4318) along x_2 = e_z → (0, 0, 0.4318); Tz(0.15005) along z_2 = −e_y;
  //   Tx(0.0203) along x_2 = e_z → (0, −0.15005, 0.4521); C_3 = C_2 Rx(−90°) = [0 0 −1; 0 1 0; 1 0 0];
  //   Tz(0.4318) along z_3 = −e_x → r = (−0.4318, −0.15005, 0.4521); the wrist rotations
  //   cancel: C = C_3 = Ry(−90°).
  q.setZero();
  q[1] = kPi / 2;
  Matrix3 C3;
  C3 << 0, 0, -1, 0, 1, 0, 1, 0, 0;
  expect_pose(pose(m, q, "tool"), C3, Vector3(-0.4318, -0.15005, 0.4521), 1e-14, "q2 = pi/2");
}

// SCARA, standard DH: l1 = 0.4, l2 = 0.3, column height h = 0.5, flange offset d4 = 0.1.
//   row 1: a = l1, α = 0, d = h, θ = q1        row 2: a = l2, α = π, θ = q2 (z_2 points down)
//   row 3: prismatic d = q3                     row 4: d = d4, θ = q4
// Closed form: r = (l1 c1 + l2 c12, l1 s1 + l2 s12, h − q3 − d4),
//   C = Rz(q1 + q2) Rx(π) Rz(q4) = Rz(φ) Rx(π) = [cφ sφ 0; sφ −cφ 0; 0 0 −1],  φ = q1 + q2 − q4.
TEST(DhModel, ScaraStandardTableMatchesHandComputedPoses) {
  const std::vector<DHRow> rows = {rev(0.4, 0, 0.5), rev(0.3, kPi, 0), pris(0, 0, 0),
                                   rev(0, 0, 0.1)};
  const Model m = dh_model(rows, DHConvention::Standard, "scara");
  auto C_of = [](double phi) {
    Matrix3 C;
    C << std::cos(phi), std::sin(phi), 0, std::sin(phi), -std::cos(phi), 0, 0, 0, -1;
    return C;
  };
  // q = 0: r = (0.7, 0, 0.4), φ = 0
  expect_pose(pose(m, Eigen::Vector4d(0, 0, 0, 0), "tool"), C_of(0), Vector3(0.7, 0, 0.4), 1e-15,
              "q = 0");
  // q = (π/2, −π/2, 0.2, π/2): c1 = 0, s1 = 1, q12 = 0 → r = (0.3, 0.4, 0.5 − 0.2 − 0.1 = 0.2),
  //   φ = −π/2 → C = [0 −1 0; −1 0 0; 0 0 −1]
  Matrix3 C2;
  C2 << 0, -1, 0, -1, 0, 0, 0, 0, -1;
  expect_pose(pose(m, Eigen::Vector4d(kPi / 2, -kPi / 2, 0.2, kPi / 2), "tool"), C2,
              Vector3(0.3, 0.4, 0.2), 1e-15, "second");
  // q = (π/6, π/3, 0.1, 0): c1 = √3/2, s1 = 1/2, q12 = π/2 → r = (0.2√3, 0.5, 0.3),
  //   φ = π/2 → C = [0 1 0; 1 0 0; 0 0 −1]
  Matrix3 C3;
  C3 << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  expect_pose(pose(m, Eigen::Vector4d(kPi / 6, kPi / 3, 0.1, 0), "tool"), C3,
              Vector3(0.2 * std::sqrt(3.0), 0.5, 0.3), 1e-15, "third");
  // and at random q against the closed form
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-kPi, kPi);
  for (int k = 0; k < 20; ++k) {
    const Eigen::Vector4d q(U(rng), U(rng), 0.1 * U(rng), U(rng));
    const double c1 = std::cos(q[0]), s1 = std::sin(q[0]), c12 = std::cos(q[0] + q[1]),
                 s12 = std::sin(q[0] + q[1]);
    expect_pose(pose(m, q, "tool"), C_of(q[0] + q[1] - q[3]),
                Vector3(0.4 * c1 + 0.3 * c12, 0.4 * s1 + 0.3 * s12, 0.5 - q[2] - 0.1), 1e-14,
                "random");
  }
}

// Random DH tables with revolute and prismatic rows and non-zero offsets.
std::vector<DHRow> random_table(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::vector<DHRow> rows;
  for (int i = 0; i < n; ++i) {
    DHRow r = rev(U(rng), kPi * U(rng), U(rng), kPi * U(rng));
    if (U(rng) > 0.4) r.type = JointType::Prismatic;
    rows.push_back(r);
  }
  return rows;
}

Transform random_transform(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const Vector3 phi(U(rng), U(rng), U(rng));
  const double t = phi.norm();
  const Matrix3 K = skew(phi / t);
  return {Matrix3::Identity() + std::sin(t) * K + (1 - std::cos(t)) * K * K,
          Vector3(U(rng), U(rng), U(rng))};
}

TEST(DhModel, EveryDhFrameMatchesTheProductOfTheClosedFormRowMatrices) {
  std::mt19937_64 rng(11);
  double worst = 0.0;
  for (DHConvention c : {DHConvention::Standard, DHConvention::Modified}) {
    for (int trial = 0; trial < 10; ++trial) {
      const std::vector<DHRow> rows = random_table(rng, 2 + trial % 6);
      const Transform T_base = random_transform(rng), T_tool = random_transform(rng);
      const Model m = dh_model(rows, c, "random", T_base, T_tool);
      const Eigen::VectorXd q = random_configuration(m, rng);
      Data d(m);
      forward_kinematics(m, d, q);
      const int n = static_cast<int>(rows.size());
      for (int i = 0; i <= n; ++i) {
        const Matrix4 T = T_base.matrix() * chain_matrix(rows, c, q, i);
        const Transform got = frame_placement(m, d, m.frame_id("dh_frame_" + std::to_string(i)));
        worst = std::max(worst, rel_err(got.matrix(), T));
        EXPECT_LT(rel_err(got.matrix(), T), 1e-13) << "frame " << i;
      }
      const Matrix4 T_end = T_base.matrix() * chain_matrix(rows, c, q, n) * T_tool.matrix();
      EXPECT_LT(rel_err(frame_placement(m, d, m.frame_id("tool")).matrix(), T_end), 1e-13);
      // dh_transform is the same per-row map
      for (int i = 0; i < n; ++i) {
        const Matrix4 A = chain_matrix({rows[i]}, c, q.segment(i, 1), 1);
        EXPECT_LT(rel_err(dh_transform(rows[i], c, q[i]).matrix(), A), 1e-15);
      }
    }
  }
  RecordProperty("worst_rel_err", sci(worst));
}

TEST(DhModel, StandardAndModifiedTablesOfTheSameRobotAgree) {
  std::mt19937_64 rng(3);
  double worst = 0.0;
  std::vector<std::vector<DHRow>> tables = {puma560()};
  for (int k = 0; k < 8; ++k) tables.push_back(random_table(rng, 3 + k % 5));
  for (const auto& rows : tables) {
    Transform X_n;
    const std::vector<DHRow> mod = to_modified(rows, &X_n);
    const Transform T_base = random_transform(rng), T_tool = random_transform(rng);
    const Model ms = dh_model(rows, DHConvention::Standard, "std", T_base, T_tool);
    const Model mm = dh_model(mod, DHConvention::Modified, "mod", T_base, X_n * T_tool);
    for (int trial = 0; trial < 10; ++trial) {
      const Eigen::VectorXd q = random_configuration(ms, rng);
      const double e = rel_err(pose(ms, q, "tool").matrix(), pose(mm, q, "tool").matrix());
      worst = std::max(worst, e);
      EXPECT_LT(e, 1e-13);
    }
  }
  RecordProperty("worst_rel_err", sci(worst));
}

TEST(DhModel, JointVariableAddsToThetaOrDOffset) {
  DHRow r = rev(0.3, 0.4, 0.5, 0.7);
  const Model m1 = dh_model({r}, DHConvention::Standard);
  r.theta = 0.0;
  const Model m0 = dh_model({r}, DHConvention::Standard);
  Eigen::VectorXd q(1);
  q << 0.2;
  Eigen::VectorXd q_shift(1);
  q_shift << 0.9;
  EXPECT_LT(rel_err(pose(m1, q, "tool").matrix(), pose(m0, q_shift, "tool").matrix()), 1e-15);
  DHRow p = pris(0.3, 0.4, 0.7, 0.5);
  const Model p1 = dh_model({p}, DHConvention::Modified);
  p.d = 0.0;
  const Model p0 = dh_model({p}, DHConvention::Modified);
  q_shift << 0.7;
  EXPECT_LT(rel_err(pose(p1, q, "tool").matrix(), pose(p0, q_shift, "tool").matrix()), 1e-15);
}

TEST(DhModel, GeometricJacobianMatchesCentralFiniteDifferences) {
  std::mt19937_64 rng(5);
  double worst = 0.0;
  std::vector<Model> models = {dh_model(puma560(), DHConvention::Standard)};
  for (int k = 0; k < 4; ++k)
    models.push_back(dh_model(random_table(rng, 4 + k),
                              k % 2 ? DHConvention::Modified : DHConvention::Standard, "r",
                              random_transform(rng), random_transform(rng)));
  for (const Model& m : models) {
    const Eigen::VectorXd q = random_configuration(m, rng);
    Data d(m), dp(m), dm(m);
    compute_joint_jacobians(m, d, q);
    const int f = m.frame_id("tool");
    Matrix6X J(6, m.nv), Jfd(6, m.nv);
    frame_jacobian(m, d, f, ReferenceFrame::World, J);
    const double h = 1e-6;
    for (int k = 0; k < m.nv; ++k) {
      Eigen::VectorXd e = Eigen::VectorXd::Zero(m.nv);
      e[k] = h;
      forward_kinematics(m, dp, integrate(m, q, e));
      forward_kinematics(m, dm, integrate(m, q, -e));
      const Transform Tp = frame_placement(m, dp, f), Tm = frame_placement(m, dm, f);
      Jfd.col(k).head<3>() = (Tp.r - Tm.r) / (2 * h);
      const Matrix3 D = Tp.C * Tm.C.transpose();
      Jfd.col(k).tail<3>() = unskew(D - D.transpose()) / (4 * h);  // 2 sin(2hω) n ≈ 4h ω
    }
    worst = std::max(worst, rel_err(J, Jfd));
    EXPECT_LT(rel_err(J, Jfd), 1e-8) << m.name;
  }
  RecordProperty("worst_rel_err", sci(worst));
}

TEST(DhModel, RowInertiaGivenInDhFrameEndsUpAtTheRightWorldPoint) {
  std::mt19937_64 rng(9);
  for (DHConvention c : {DHConvention::Standard, DHConvention::Modified}) {
    std::vector<DHRow> rows = random_table(rng, 4);
    const Vector3 F_c(0.1, -0.2, 0.3);  // CoM of link 2 in DH frame 2
    rows[1].inertia = SpatialInertia::from_com(2.0, F_c, Matrix3::Identity() * 0.01);
    const Model m = dh_model(rows, c);
    const Eigen::VectorXd q = random_configuration(m, rng);
    Data d(m);
    forward_kinematics(m, d, q);
    const int b = m.body_id("link_2");
    EXPECT_DOUBLE_EQ(m.inertia[b].mass(), 2.0);
    const Vector3 I_c_model = d.T_IB[b].act(m.inertia[b].com());
    const Vector3 I_c_frame = frame_placement(m, d, m.frame_id("dh_frame_2")).act(F_c);
    EXPECT_LT((I_c_model - I_c_frame).norm(), 1e-14);
  }
}

TEST(DhModel, NamesLimitsAndFramesAreCarriedOver) {
  std::vector<DHRow> rows = puma560();
  rows[0].name = "waist";
  rows[0].limits.lower = -2.0;
  rows[0].limits.upper = 2.5;
  const Model m = dh_model(rows, DHConvention::Standard, "puma");
  EXPECT_EQ(m.name, "puma");
  EXPECT_TRUE(m.has_joint("waist"));
  EXPECT_TRUE(m.has_joint("joint_2"));
  EXPECT_EQ(m.lower_position_limit[0], -2.0);
  EXPECT_EQ(m.upper_position_limit[0], 2.5);
  for (int i = 0; i <= 6; ++i) EXPECT_TRUE(m.has_frame("dh_frame_" + std::to_string(i)));
  EXPECT_TRUE(m.has_frame("tool"));
  EXPECT_EQ(m.frames[m.frame_id("tool")].body, 6);
}

TEST(DhModel, RejectsBadTables) {
  EXPECT_THROW(dh_model({}, DHConvention::Standard), ModelError);
  DHRow r = rev(0.1, 0, 0);
  r.type = JointType::FreeFlyer;
  EXPECT_THROW(dh_model({r}, DHConvention::Standard), ModelError);
  r = rev(std::nan(""), 0, 0);
  EXPECT_THROW(dh_model({r}, DHConvention::Modified), ModelError);
  r = rev(0.1, 0, 0);
  r.name = "same";
  EXPECT_THROW(dh_model({r, r}, DHConvention::Standard), ModelError);  // duplicate joint name
  Transform bad;
  bad.r.x() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(dh_model({rev(0.1, 0, 0)}, DHConvention::Standard, "x", bad), ModelError);
}

}  // namespace
}  // namespace rodyn
