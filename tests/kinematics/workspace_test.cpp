#include "rodyn/kinematics/workspace.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "rodyn/core/error.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/math/angle.hpp"
#include "rodyn/model/builder.hpp"
#include "rodyn/model/urdf.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::sci;

constexpr double l1 = 1.0, l2 = 0.6;

// Planar 2R in the x-y plane (l1 = 1, l2 = 0.6), end-effector frame "ee"; optional limits on q2.
Model planar_2r(const JointLimits& limits2 = {}) {
  ModelBuilder b("planar_2r");
  const SpatialInertia I =
      SpatialInertia::from_com(1.0, Vector3::Zero(), Matrix3::Identity() * 0.01);
  const int b1 = b.add_joint(0, JointType::Revolute, "j1", Transform(), Vector3::UnitZ(), "l1", I);
  const int b2 = b.add_joint(b1, JointType::Revolute, "j2",
                             Transform(Matrix3::Identity(), Vector3(l1, 0, 0)), Vector3::UnitZ(),
                             "l2", I, limits2);
  b.add_frame("ee", b2, Transform(Matrix3::Identity(), Vector3(l2, 0, 0)));
  return b.build();
}

// Reach of the 2R: r² = l1² + l2² + 2 l1 l2 cos q2, so r ∈ [|l1 − l2|, l1 + l2] = [0.4, 1.6]
// for q2 ∈ [−π, π] (an annulus with a hole of radius 0.4 around the base).
TEST(Workspace, Planar2RRecoversTheAnnulus) {
  const Model m = planar_2r();
  WorkspaceOptions o;
  o.samples = 200000;
  o.voxel_size = 0.05;
  const WorkspaceResult w = sample_workspace(m, m.frame_id("ee"), o);
  ASSERT_EQ(w.points.cols(), o.samples);
  double worst = 0.0;
  for (int k = 0; k < w.points.cols(); ++k) {
    const double r = w.points.col(k).norm();
    worst = std::max({worst, (l1 - l2) - r, r - (l1 + l2)});
    EXPECT_EQ(w.points(2, k), 0.0);
  }
  EXPECT_LE(worst, 1e-12);
  EXPECT_NEAR(w.min_distance, l1 - l2, 1e-2);
  EXPECT_NEAR(w.max_distance, l1 + l2, 1e-2);
  EXPECT_GE(w.min_distance, l1 - l2 - 1e-12);
  EXPECT_LE(w.max_distance, l1 + l2 + 1e-12);
  // the bounding box is the outer circle's
  EXPECT_NEAR(w.lower.x(), -1.6, 1e-2);
  EXPECT_NEAR(w.upper.y(), 1.6, 1e-2);
  // the configurations reported attain the distances (q2 ≈ π and q2 ≈ 0)
  EXPECT_NEAR(std::abs(std::cos(w.q_min_distance[1]) + 1.0), 0.0, 1e-3);
  EXPECT_NEAR(std::cos(w.q_max_distance[1]), 1.0, 1e-3);
  RecordProperty("min_r_minus_0.4", sci(w.min_distance - (l1 - l2)));
  RecordProperty("max_r_minus_1.6", sci(w.max_distance - (l1 + l2)));
  RecordProperty("worst_bound_violation", sci(worst));

  // voxel grid: the plane z = 0 is one slice; a voxel lies entirely within distance
  // [ρ − s/√2, ρ + s/√2] of the base, ρ its centre's distance
  const VoxelGrid& g = w.grid;
  const int iz = 1;  // the samples' layer, above one padding layer
  const double half_diag = g.voxel_size / std::sqrt(2.0);
  int hole = 0, annulus = 0;
  for (int ix = 0; ix < g.dims.x(); ++ix)
    for (int iy = 0; iy < g.dims.y(); ++iy) {
      const double rho = g.center(ix, iy, iz).head<2>().norm();
      if (rho + half_diag < l1 - l2) {
        ++hole;
        EXPECT_FALSE(g.occupied(ix, iy, iz)) << "hole voxel " << ix << "," << iy;
      } else if (rho - half_diag > l1 - l2 && rho + half_diag < l1 + l2) {
        ++annulus;
        EXPECT_TRUE(g.occupied(ix, iy, iz)) << "annulus voxel " << ix << "," << iy;
      }
      for (int jz = 0; jz < g.dims.z(); ++jz)
        if (jz != iz) {
          EXPECT_FALSE(g.occupied(ix, iy, jz));
        }
    }
  EXPECT_GT(hole, 150);  // π (0.4 − 0.035)² / 0.05² ≈ 167 voxels
  EXPECT_GT(annulus, 2500);

  // the hole is an enclosed void of the plane, but not of 3-D space (open along z)
  const std::vector<Eigen::Vector3i> holes = enclosed_voids_in_plane(g, 2, iz);
  EXPECT_GE(static_cast<int>(holes.size()), hole);
  for (const Eigen::Vector3i& v : holes)
    EXPECT_LT(g.center(v.x(), v.y(), v.z()).head<2>().norm(), l1 - l2 + half_diag);
  EXPECT_TRUE(enclosed_voids(g).empty());

  // radial histogram: empty inside 0.4 − s/√2, full between 0.4 + s/√2 and 1.6 − s/√2
  const double bw = 0.1;
  const RadialOccupancy h = radial_occupancy(g, Vector3::Zero(), bw, 2, iz);
  for (int b = 0; b < static_cast<int>(h.voxels.size()); ++b) {
    if ((b + 1) * bw < l1 - l2 - half_diag) {
      EXPECT_EQ(h.fraction(b), 0.0) << b;
    } else if (b * bw > l1 - l2 + half_diag && (b + 1) * bw < l1 + l2 - half_diag) {
      EXPECT_EQ(h.fraction(b), 1.0) << b;
    } else if (b * bw > l1 + l2 + half_diag) {
      EXPECT_EQ(h.fraction(b), 0.0) << b;
    }
  }
}

// With q2 ∈ [0, π/2]: r²(q2) = l1² + l2² + 2 l1 l2 cos q2 decreases monotonically on [0, π/2],
// so r ∈ [r(π/2), r(0)] = [√(l1² + l2²), l1 + l2] = [√1.36 ≈ 1.16619, 1.6].
TEST(Workspace, JointLimitsShrinkThe2RAnnulusToTheClosedFormRadii) {
  JointLimits lim;
  lim.lower = 0.0;
  lim.upper = kPi / 2;
  const Model m = planar_2r(lim);
  WorkspaceOptions o;
  o.samples = 50000;
  const WorkspaceResult w = sample_workspace(m, m.frame_id("ee"), o);
  const double r_min = std::sqrt(l1 * l1 + l2 * l2);
  for (int k = 0; k < w.points.cols(); ++k) {
    const double r = w.points.col(k).norm();
    EXPECT_GE(r, r_min - 1e-12);
    EXPECT_LE(r, l1 + l2 + 1e-12);
  }
  EXPECT_NEAR(w.min_distance, r_min, 1e-2);
  EXPECT_NEAR(w.max_distance, l1 + l2, 1e-2);
  RecordProperty("min_r_minus_closed_form", sci(w.min_distance - r_min));
  RecordProperty("max_r_minus_closed_form", sci(w.max_distance - (l1 + l2)));
  for (int k = 0; k < w.points.cols(); k += 97) {
    // the sampler respects the limits (recover q2 from r)
    const double c2 = (w.points.col(k).squaredNorm() - l1 * l1 - l2 * l2) / (2 * l1 * l2);
    EXPECT_GE(c2, -1e-12);
  }
  // ignoring the limits gives the full annulus back
  o.respect_limits = false;
  const WorkspaceResult full = sample_workspace(m, m.frame_id("ee"), o);
  EXPECT_NEAR(full.min_distance, l1 - l2, 1e-2);
}

TEST(Workspace, IsDeterministicForAGivenSeedAndDependsOnIt) {
  const Model m = load_urdf(test::shared_model_path("ur5_robot"));
  WorkspaceOptions o;
  o.samples = 2000;
  o.voxel_size = 0.1;
  o.seed = 42;
  const int f = m.frame_id("tool0");
  const WorkspaceResult a = sample_workspace(m, f, o), b = sample_workspace(m, f, o);
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.grid.counts, b.grid.counts);
  o.seed = 43;
  const WorkspaceResult c = sample_workspace(m, f, o);
  EXPECT_NE(a.points, c.points);
  // bookkeeping: counts sum to N; every point is in an occupied voxel; bounds contain points;
  // the reported extremal configurations reproduce the distances
  long long sum = 0;
  for (int n : a.grid.counts) sum += n;
  EXPECT_EQ(sum, o.samples);
  for (int k = 0; k < a.points.cols(); ++k) {
    const Eigen::Vector3i v = a.grid.index_of(a.points.col(k));
    EXPECT_TRUE(a.grid.occupied(v.x(), v.y(), v.z()));
    EXPECT_TRUE((a.points.col(k).array() >= a.lower.array()).all());
    EXPECT_TRUE((a.points.col(k).array() <= a.upper.array()).all());
  }
  Data d(m);
  forward_kinematics(m, d, a.q_max_distance);
  EXPECT_NEAR(frame_placement(m, d, f).r.norm(), a.max_distance, 1e-12);
  forward_kinematics(m, d, a.q_min_distance);
  EXPECT_NEAR(frame_placement(m, d, f).r.norm(), a.min_distance, 1e-12);
  // the UR5 reach (tool0) is below the sum of its link lengths ≈ 0.425 + 0.392 + 0.09 + 0.1 + ...
  EXPECT_LT(a.max_distance, 1.2);
}

TEST(Workspace, EnclosedVoidOfAHollowShellIsFound) {
  // hand-made grid: a 5×5×5 cube shell of occupied voxels with an empty centre, padded
  VoxelGrid g;
  g.voxel_size = 1.0;
  g.dims = Eigen::Vector3i(7, 7, 7);
  g.counts.assign(343, 0);
  for (int z = 1; z <= 5; ++z)
    for (int y = 1; y <= 5; ++y)
      for (int x = 1; x <= 5; ++x) {
        const bool inner = x > 1 && x < 5 && y > 1 && y < 5 && z > 1 && z < 5;
        if (!inner) g.counts[x + 7 * (y + 7 * z)] = 1;
      }
  EXPECT_EQ(enclosed_voids(g).size(), 27u);  // the 3×3×3 interior
  g.counts[3 + 7 * (3 + 7 * 5)] = 0;         // punch a hole through the top face
  EXPECT_TRUE(enclosed_voids(g).empty());
  EXPECT_EQ(enclosed_voids_in_plane(g, 2, 3).size(), 9u);  // the slice z = 3 is still a ring
}

TEST(Workspace, RejectsBadOptions) {
  const Model m = planar_2r();
  const int f = m.frame_id("ee");
  WorkspaceOptions o;
  o.samples = 0;
  EXPECT_THROW(sample_workspace(m, f, o), DomainError);
  o = WorkspaceOptions();
  o.voxel_size = 0.0;
  EXPECT_THROW(sample_workspace(m, f, o), DomainError);
  o.voxel_size = 1e-5;
  o.samples = 100;
  EXPECT_THROW(sample_workspace(m, f, o), DomainError);  // > max_voxels
  o = WorkspaceOptions();
  EXPECT_THROW(sample_workspace(m, 999, o), NameError);
  o.reference_point.x() = std::nan("");
  EXPECT_THROW(sample_workspace(m, f, o), DomainError);
  const WorkspaceResult w = sample_workspace(m, f, WorkspaceOptions{});
  EXPECT_THROW(enclosed_voids_in_plane(w.grid, 3, 0), DomainError);
  EXPECT_THROW(enclosed_voids_in_plane(w.grid, 2, 99), DomainError);
  EXPECT_THROW(radial_occupancy(w.grid, Vector3::Zero(), 0.0), DomainError);
}

}  // namespace
}  // namespace rodyn
