#include "rodyn/kinematics/workspace.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "rodyn/core/error.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/math/angle.hpp"
#include "rodyn/model/configuration.hpp"
#include "rodyn/model/data.hpp"

// Sampling: q_k,i ~ U(lo_i, hi_i) per 1-dof joint (free-flyer at neutral), p_k = I_r_IF(q_k).
// Grid:     origin = lower − 1.5 s (one empty padding layer; the extra half voxel keeps the
//           lowest samples away from a voxel face, so index_of needs no round-off clamp),
//           dims = ⌊(upper − origin)/s⌋ + 2: every sample lies in [1, dims − 2] and the
//           layers 0 and dims − 1 are empty.
// Voids:    breadth-first flood of the empty voxels from the boundary layer (face
//           neighbours); the empty voxels it does not reach are enclosed.

namespace rodyn {

namespace {


long long flat(const VoxelGrid& g, int ix, int iy, int iz) {
  return ix + static_cast<long long>(g.dims.x()) * (iy + static_cast<long long>(g.dims.y()) * iz);
}

void check_slice(const VoxelGrid& g, int axis, int slice, const char* who) {
  if (axis < 0 || axis > 2)
    throw DomainError(std::string(who) + ": axis must be 0, 1 or 2, got " + std::to_string(axis));
  if (slice < 0 || slice >= g.dims[axis])
    throw DomainError(std::string(who) + ": slice " + std::to_string(slice) + " outside [0, " +
                      std::to_string(g.dims[axis]) + ")");
}

}  // namespace

bool VoxelGrid::in_range(int ix, int iy, int iz) const {
  return ix >= 0 && iy >= 0 && iz >= 0 && ix < dims.x() && iy < dims.y() && iz < dims.z();
}

int VoxelGrid::count(int ix, int iy, int iz) const {
  return in_range(ix, iy, iz) ? counts[static_cast<size_t>(flat(*this, ix, iy, iz))] : 0;
}

Eigen::Vector3i VoxelGrid::index_of(const Vector3& p) const {
  const Vector3 x = (p - origin) / voxel_size;
  return {static_cast<int>(std::floor(x.x())), static_cast<int>(std::floor(x.y())),
          static_cast<int>(std::floor(x.z()))};
}

Vector3 VoxelGrid::center(int ix, int iy, int iz) const {
  return origin + voxel_size * Vector3(ix + 0.5, iy + 0.5, iz + 0.5);
}

long long VoxelGrid::occupied_voxels() const {
  return std::count_if(counts.begin(), counts.end(), [](int c) { return c > 0; });
}

double RadialOccupancy::fraction(int b) const {
  if (b < 0 || b >= static_cast<int>(voxels.size()) || voxels[b] == 0) return 0.0;
  return static_cast<double>(occupied[b]) / static_cast<double>(voxels[b]);
}

WorkspaceResult sample_workspace(const Model& model, int frame, const WorkspaceOptions& options) {
  if (frame < 0 || frame >= static_cast<int>(model.frames.size()))
    throw NameError("sample_workspace: frame index " + std::to_string(frame) +
                    " out of range [0, " + std::to_string(model.frames.size()) + ")");
  if (options.samples < 1)
    throw DomainError("sample_workspace: samples must be >= 1, got " +
                      std::to_string(options.samples));
  if (!(options.voxel_size > 0.0) || !std::isfinite(options.voxel_size))
    throw DomainError("sample_workspace: voxel_size must be finite and > 0");
  if (!options.reference_point.allFinite())
    throw DomainError("sample_workspace: reference_point: non-finite value");

  // per-coordinate sampling ranges
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::VectorXd lo = neutral(model), hi = lo;
  for (int i = 1; i < model.nbodies; ++i) {
    if (model.joint_type[i] == JointType::FreeFlyer) continue;  // held at neutral
    const int iq = model.idx_q[i];
    const bool revolute = model.joint_type[i] != JointType::Prismatic;
    double a = model.lower_position_limit[iq], b = model.upper_position_limit[iq];
    if (revolute && !options.respect_limits) a = b = inf;
    if (!std::isfinite(a) || !std::isfinite(b) || a >= b) {
      a = revolute ? -kPi : -1.0;
      b = revolute ? kPi : 1.0;
    }
    lo[iq] = a;
    hi[iq] = b;
  }

  WorkspaceResult res;
  const int N = options.samples;
  res.samples = N;
  Eigen::Matrix3Xd P(3, N);
  Data data(model);
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::VectorXd q = lo;
  res.min_distance = inf;
  res.max_distance = -inf;
  for (int k = 0; k < N; ++k) {
    for (int j = 0; j < model.nq; ++j)
      if (hi[j] > lo[j]) q[j] = lo[j] + (hi[j] - lo[j]) * unit(rng);
    forward_kinematics(model, data, q);
    const Vector3 p = frame_placement(model, data, frame).r;
    P.col(k) = p;
    const double r = (p - options.reference_point).norm();
    if (r < res.min_distance) {
      res.min_distance = r;
      res.q_min_distance = q;
    }
    if (r > res.max_distance) {
      res.max_distance = r;
      res.q_max_distance = q;
    }
  }
  res.lower = P.rowwise().minCoeff();
  res.upper = P.rowwise().maxCoeff();

  // occupancy grid with one padding layer
  VoxelGrid& g = res.grid;
  const double s = options.voxel_size;
  g.voxel_size = s;
  g.origin = res.lower - Vector3::Constant(1.5 * s);
  long long total = 1;
  for (int a = 0; a < 3; ++a) {
    const double extent = (res.upper[a] - g.origin[a]) / s;
    if (extent > 1e9) throw DomainError("sample_workspace: voxel grid too fine");
    g.dims[a] = static_cast<int>(std::floor(extent)) + 2;
    total *= g.dims[a];
  }
  if (total > options.max_voxels)
    throw DomainError("sample_workspace: grid of " + std::to_string(total) +
                      " voxels exceeds max_voxels = " + std::to_string(options.max_voxels) +
                      "; increase voxel_size");
  g.counts.assign(static_cast<size_t>(total), 0);
  for (int k = 0; k < N; ++k) {
    Eigen::Vector3i idx = g.index_of(P.col(k));
    // samples lie in [lower, upper]: clamp away round-off into the padding layers
    for (int a = 0; a < 3; ++a) idx[a] = std::min(std::max(idx[a], 1), g.dims[a] - 2);
    ++g.counts[static_cast<size_t>(flat(g, idx.x(), idx.y(), idx.z()))];
  }
  if (options.keep_points) res.points = std::move(P);
  return res;
}

namespace {

// Flood fill of the empty voxels of the box [lo, hi] (inclusive) from its boundary, face
// neighbours within the box; returns the empty voxels not reached.
std::vector<Eigen::Vector3i> unreached_empty(const VoxelGrid& g, const Eigen::Vector3i& lo,
                                             const Eigen::Vector3i& hi) {
  std::vector<char> seen(g.counts.size(), 0);
  std::vector<Eigen::Vector3i> stack;
  auto push = [&](int x, int y, int z) {
    if (x < lo.x() || y < lo.y() || z < lo.z() || x > hi.x() || y > hi.y() || z > hi.z()) return;
    const long long f = flat(g, x, y, z);
    if (seen[f] || g.counts[f] > 0) return;
    seen[f] = 1;
    stack.emplace_back(x, y, z);
  };
  for (int z = lo.z(); z <= hi.z(); ++z)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int x = lo.x(); x <= hi.x(); ++x) {
        // boundary faces of the box; an axis of thickness 1 (a plane slice) has none, so a
        // slice's boundary is its in-plane border
        const bool bx = lo.x() != hi.x() && (x == lo.x() || x == hi.x());
        const bool by = lo.y() != hi.y() && (y == lo.y() || y == hi.y());
        const bool bz = lo.z() != hi.z() && (z == lo.z() || z == hi.z());
        if (bx || by || bz) push(x, y, z);
      }
  while (!stack.empty()) {
    const Eigen::Vector3i v = stack.back();
    stack.pop_back();
    push(v.x() + 1, v.y(), v.z());
    push(v.x() - 1, v.y(), v.z());
    push(v.x(), v.y() + 1, v.z());
    push(v.x(), v.y() - 1, v.z());
    push(v.x(), v.y(), v.z() + 1);
    push(v.x(), v.y(), v.z() - 1);
  }
  std::vector<Eigen::Vector3i> out;
  for (int z = lo.z(); z <= hi.z(); ++z)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int x = lo.x(); x <= hi.x(); ++x) {
        const long long f = flat(g, x, y, z);
        if (g.counts[f] == 0 && !seen[f]) out.emplace_back(x, y, z);
      }
  return out;
}

}  // namespace

std::vector<Eigen::Vector3i> enclosed_voids(const VoxelGrid& g) {
  if (g.counts.empty()) return {};
  return unreached_empty(g, Eigen::Vector3i::Zero(), g.dims - Eigen::Vector3i::Ones());
}

std::vector<Eigen::Vector3i> enclosed_voids_in_plane(const VoxelGrid& g, int axis, int slice) {
  check_slice(g, axis, slice, "enclosed_voids_in_plane");
  Eigen::Vector3i lo = Eigen::Vector3i::Zero(), hi = g.dims - Eigen::Vector3i::Ones();
  lo[axis] = hi[axis] = slice;
  return unreached_empty(g, lo, hi);
}

RadialOccupancy radial_occupancy(const VoxelGrid& g, const Vector3& c, double bin_width, int axis,
                                 int slice) {
  if (!(bin_width > 0.0) || !std::isfinite(bin_width))
    throw DomainError("radial_occupancy: bin_width must be finite and > 0");
  if (!c.allFinite()) throw DomainError("radial_occupancy: centre: non-finite value");
  Eigen::Vector3i lo = Eigen::Vector3i::Zero(), hi = g.dims - Eigen::Vector3i::Ones();
  if (axis >= 0) {
    check_slice(g, axis, slice, "radial_occupancy");
    lo[axis] = hi[axis] = slice;
  }
  RadialOccupancy h;
  h.bin_width = bin_width;
  for (int z = lo.z(); z <= hi.z(); ++z)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int x = lo.x(); x <= hi.x(); ++x) {
        const size_t b = static_cast<size_t>((g.center(x, y, z) - c).norm() / bin_width);
        if (b >= h.voxels.size()) {
          h.voxels.resize(b + 1, 0);
          h.occupied.resize(b + 1, 0);
        }
        ++h.voxels[b];
        if (g.counts[static_cast<size_t>(flat(g, x, y, z))] > 0) ++h.occupied[b];
      }
  return h;
}

}  // namespace rodyn
