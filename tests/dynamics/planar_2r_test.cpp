// Planar 2R arm in the vertical x-y plane (gravity −y), two revolute z-joints, links of length
// l1, l2 with masses m1, m2 at the link centres (lc = l/2) and inertias Θ_zz = I1, I2 about
// them. Closed forms (q2 relative to link 1, lecture notation), h = −m2 l1 lc2 sin q2:
//   M11 = I1 + I2 + m1 lc1² + m2 (l1² + lc2² + 2 l1 lc2 cos q2)
//   M12 = I2 + m2 (lc2² + l1 lc2 cos q2),   M22 = I2 + m2 lc2²
//   C   = [h q̇2, h (q̇1 + q̇2); −h q̇1, 0]          (Christoffel symbols of M)
//   g   = [(m1 lc1 + m2 l1) g₀ cos q1 + m2 lc2 g₀ cos(q1 + q2); m2 lc2 g₀ cos(q1 + q2)]
//         (from the potential V = m1 g₀ lc1 sin q1 + m2 g₀ (l1 sin q1 + lc2 sin(q1 + q2)))
#include <gtest/gtest.h>

#include <cstdio>

#include <cmath>

#include "rodyn/dynamics/aba.hpp"
#include "rodyn/dynamics/coriolis.hpp"
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/dynamics/minverse.hpp"
#include "rodyn/dynamics/nonlinear_effects.hpp"
#include "rodyn/dynamics/rnea.hpp"
#include "rodyn/model/builder.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::sci;

using test::rel_err;

struct Arm {
  double m1, m2, l1, l2, I1, I2, g0;
};

Model planar_2r(const Arm& a) {
  ModelBuilder b("planar_2r");
  // small transverse inertias keep the bodies physical; they do not act in the plane
  const auto link = [](double m, double l, double Izz) {
    return SpatialInertia::from_com(m, Vector3(l / 2, 0, 0), Vector3(1e-3, Izz, Izz).asDiagonal());
  };
  const int b1 = b.add_joint(0, JointType::Revolute, "joint1", Transform(), Vector3::UnitZ(),
                             "link1", link(a.m1, a.l1, a.I1));
  b.add_joint(b1, JointType::Revolute, "joint2",
              Transform(Matrix3::Identity(), Vector3(a.l1, 0, 0)), Vector3::UnitZ(), "link2",
              link(a.m2, a.l2, a.I2));
  b.set_gravity(Vector3(0, -a.g0, 0));
  return b.build();
}

Eigen::Matrix2d M_closed(const Arm& a, const Eigen::Vector2d& q) {
  const double lc1 = a.l1 / 2, lc2 = a.l2 / 2, c2 = std::cos(q[1]);
  Eigen::Matrix2d M;
  M(0, 0) = a.I1 + a.I2 + a.m1 * lc1 * lc1 + a.m2 * (a.l1 * a.l1 + lc2 * lc2 + 2 * a.l1 * lc2 * c2);
  M(0, 1) = M(1, 0) = a.I2 + a.m2 * (lc2 * lc2 + a.l1 * lc2 * c2);
  M(1, 1) = a.I2 + a.m2 * lc2 * lc2;
  return M;
}

Eigen::Matrix2d C_closed(const Arm& a, const Eigen::Vector2d& q, const Eigen::Vector2d& dq) {
  const double h = -a.m2 * a.l1 * (a.l2 / 2) * std::sin(q[1]);
  Eigen::Matrix2d C;
  C << h * dq[1], h * (dq[0] + dq[1]), -h * dq[0], 0.0;
  return C;
}

Eigen::Vector2d g_closed(const Arm& a, const Eigen::Vector2d& q) {
  const double lc1 = a.l1 / 2, lc2 = a.l2 / 2, c12 = std::cos(q[0] + q[1]);
  return {(a.m1 * lc1 + a.m2 * a.l1) * a.g0 * std::cos(q[0]) + a.m2 * lc2 * a.g0 * c12,
          a.m2 * lc2 * a.g0 * c12};
}

TEST(Planar2R, MassMatrixCoriolisAndGravityMatchClosedFormsAtTheLectureCheckPoint) {
  // m = 1 kg, l = 1 m, thin rods I = m l²/12, q = (0, π/2), q̇ = (1, 1):
  //   M = [1/6 + 1.5, 1/3; 1/3, 1/3],  h = −0.5,  C = [−0.5, −1; 0.5, 0],  b = C q̇ = (−1.5, 0.5)
  //   g = ((0.5 + 1) g₀, 0) = (14.715, 0) for g₀ = 9.81
  const Arm a{1.0, 1.0, 1.0, 1.0, 1.0 / 12, 1.0 / 12, 9.81};
  const Model m = planar_2r(a);
  Data d(m);
  const Eigen::Vector2d q(0.0, M_PI / 2), dq(1.0, 1.0);
  Eigen::Matrix2d M_hand, C_hand;
  M_hand << 1.0 / 6 + 1.5, 1.0 / 3, 1.0 / 3, 1.0 / 3;
  C_hand << -0.5, -1.0, 0.5, 0.0;
  EXPECT_LT(rel_err(crba(m, d, q), M_hand), 1e-15);
  EXPECT_LT(rel_err(coriolis_matrix(m, d, q, dq), C_hand), 1e-15);
  EXPECT_LT(rel_err(coriolis_centrifugal(m, d, q, dq), Eigen::Vector2d(-1.5, 0.5)), 1e-15);
  EXPECT_LT(rel_err(generalized_gravity(m, d, q), Eigen::Vector2d(14.715, 0.0)), 1e-15);
  EXPECT_LT(rel_err(nonlinear_effects(m, d, q, dq), Eigen::Vector2d(14.715 - 1.5, 0.5)), 1e-15);
}

TEST(Planar2R, AllAlgorithmsMatchClosedFormsAtRandomStates) {
  const Arm a{2.0, 1.3, 0.7, 0.45, 0.09, 0.03, 9.81};
  const Model m = planar_2r(a);
  Data d(m);
  std::mt19937_64 rng(601);
  std::uniform_real_distribution<double> uni(-3.0, 3.0);
  double worst = 0.0;
  for (int s = 0; s < 20; ++s) {
    const Eigen::Vector2d q(uni(rng), uni(rng)), dq(uni(rng), uni(rng)), ddq(uni(rng), uni(rng));
    const Eigen::Matrix2d M = M_closed(a, q), C = C_closed(a, q, dq);
    const Eigen::Vector2d g = g_closed(a, q);
    const Eigen::Vector2d tau = M * ddq + C * dq + g;
    worst = std::max({worst, rel_err(crba(m, d, q), M), rel_err(coriolis_matrix(m, d, q, dq), C),
                      rel_err(generalized_gravity(m, d, q), g),
                      rel_err(rnea(m, d, q, dq, ddq), tau), rel_err(aba(m, d, q, dq, tau), ddq),
                      rel_err(compute_minverse(m, d, q), Eigen::Matrix2d(M.inverse()))});
  }
  EXPECT_LT(worst, 1e-13);
  RecordProperty("worst_rel_err", sci(worst));
}

}  // namespace
}  // namespace rodyn
