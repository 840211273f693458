#pragma once
/// Workspace analysis by sampling: the reachable positions of a frame, their bounds, their
/// distances from a reference point, and a voxel occupancy grid from which holes and voids
/// can be read.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "rodyn/math/types.hpp"
#include "rodyn/model/model.hpp"

namespace rodyn {

/// Settings of sample_workspace.
struct WorkspaceOptions {
  int samples = 20000;     ///< number N of random configurations (≥ 1)
  std::uint64_t seed = 1;  ///< seed of the std::mt19937_64 sampler (deterministic)
  /// true: revolute/prismatic q_i uniform in [lower_i, upper_i]; false: revolute joints
  /// uniform in [−π, π] whatever their limits. Either way an infinite range is replaced by
  /// [−π, π] (revolute, continuous) or [−1, 1] m (prismatic).
  bool respect_limits = true;
  double voxel_size = 0.05;                   ///< edge length of the cubic voxels (m, > 0)
  Vector3 reference_point = Vector3::Zero();  ///< I_r_IO: distances are measured from it
  bool keep_points = true;                    ///< store every sample in WorkspaceResult::points
  long long max_voxels = 50'000'000;  ///< guard against a too fine grid (DomainError beyond)
};

/// Axis-aligned voxel occupancy grid: voxel (ix, iy, iz) is the cube
///   origin + voxel_size · [ix, ix+1) × [iy, iy+1) × [iz, iz+1)
/// with ix ∈ [0, dims.x()) etc.; counts are stored with x fastest,
///   index = ix + dims.x() · (iy + dims.y() · iz).
/// The grid has one empty voxel layer of padding around the samples' bounds, so the region
/// outside the workspace is connected around it (see enclosed_voids).
struct VoxelGrid {
  Vector3 origin = Vector3::Zero();                ///< world position of voxel (0,0,0)'s min corner
  double voxel_size = 0.05;                        ///< edge length (m)
  Eigen::Vector3i dims = Eigen::Vector3i::Zero();  ///< voxels along x, y, z
  std::vector<int> counts;                         ///< samples per voxel (dims.prod())

  bool in_range(int ix, int iy, int iz) const;
  /// Samples in voxel (ix, iy, iz); 0 outside the grid.
  int count(int ix, int iy, int iz) const;
  /// count(ix, iy, iz) > 0.
  bool occupied(int ix, int iy, int iz) const { return count(ix, iy, iz) > 0; }
  /// Voxel containing the world point p (may lie outside [0, dims)).
  Eigen::Vector3i index_of(const Vector3& p) const;
  /// World position of the centre of voxel (ix, iy, iz).
  Vector3 center(int ix, int iy, int iz) const;
  /// Number of occupied voxels.
  long long occupied_voxels() const;
};

/// Result of sample_workspace. Distances r = ‖I_r_IF − I_r_IO‖ from options.reference_point.
struct WorkspaceResult {
  int samples = 0;                  ///< N
  Eigen::Matrix3Xd points;          ///< (3×N) I_r_IF of every sample (empty unless keep_points)
  Vector3 lower = Vector3::Zero();  ///< component-wise minimum of the samples (AABB)
  Vector3 upper = Vector3::Zero();  ///< component-wise maximum
  double min_distance = 0.0;        ///< min r over the samples
  double max_distance = 0.0;        ///< max r over the samples
  Eigen::VectorXd q_min_distance;   ///< (nq) a configuration attaining min_distance
  Eigen::VectorXd q_max_distance;   ///< (nq) a configuration attaining max_distance
  VoxelGrid grid;                   ///< occupancy of the samples
};

/// Samples the reachable positions of frame F: N configurations q_k drawn uniformly within
/// the joint ranges (seeded), I_r_IF(q_k) by forward kinematics.
///   W ≈ { I_r_IF(q_k) : k = 1..N },  q_k ~ U(lower, upper)
/// A free-flyer root is held at the neutral placement (identity): the workspace is relative
/// to the base. Sampling is an inner approximation: voxels are only filled where samples
/// fell, so thin or sparsely reached regions need more samples.
/// Ref: [RD: 2.5 workspace], [Siciliano 2009, 2.11]. Allocates (points, grid); O(N n).
/// @param frame  frame index (Model::frame_id)
/// @throws NameError for a bad frame index; DomainError for samples < 1, voxel_size ≤ 0 or
///         non-finite, a non-finite reference point, or a grid above options.max_voxels
WorkspaceResult sample_workspace(const Model& model, int frame, const WorkspaceOptions& options);

/// Voids: the empty voxels not connected to the grid boundary through empty voxels
/// (flood fill from the boundary, face neighbours — 6 in 3-D).
///   void = empty ∖ flood(boundary ∩ empty)
/// Ref: [Siciliano 2009, 2.11] (holes and voids of a workspace). Allocates the result.
std::vector<Eigen::Vector3i> enclosed_voids(const VoxelGrid& grid);

/// Holes in the plane slice `axis` = `slice` (axis 0, 1, 2 = x, y, z): empty voxels of that
/// slice not connected to the slice's border through empty voxels (4 in-plane neighbours).
/// For a planar arm in the x-y plane, enclosed_voids_in_plane(grid, 2, iz) returns the
/// inner hole of its annulus (which is not a 3-D void: it is open along z).
/// @throws DomainError if axis ∉ {0,1,2} or slice is outside the grid
std::vector<Eigen::Vector3i> enclosed_voids_in_plane(const VoxelGrid& grid, int axis, int slice);

/// Radial occupancy histogram around a centre c: for bin b = [b·w, (b+1)·w), the number of
/// voxels whose centre lies at ‖centre − c‖ in that bin and how many of them are occupied.
struct RadialOccupancy {
  double bin_width = 0.0;
  std::vector<long long> voxels;    ///< voxels per bin
  std::vector<long long> occupied;  ///< occupied voxels per bin
  /// occupied[b] / voxels[b] (0 for an empty bin).
  double fraction(int b) const;
};

/// radial_occupancy over the whole grid (axis < 0) or over the plane slice axis = slice.
///   fraction(b) = #{occupied voxels, ‖centre − c‖ ∈ bin b} / #{voxels in bin b}
/// Ref: this header. Allocates the result.
/// @throws DomainError if bin_width ≤ 0 or the slice is outside the grid
RadialOccupancy radial_occupancy(const VoxelGrid& grid, const Vector3& c, double bin_width,
                                 int axis = -1, int slice = 0);

}  // namespace rodyn
