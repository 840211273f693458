// 03: sampled workspace of a tool frame: bounds, reach, voxel occupancy and radial profile.
//   ./example_03_workspace [MODEL.urdf] [FRAME] [SAMPLES] [VOXEL_SIZE]
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <rodyn/core/error.hpp>
#include <rodyn/kinematics/workspace.hpp>
#include <rodyn/model/urdf.hpp>

int main(int argc, char** argv) {
  using namespace rodyn;
  const std::string path = argc > 1 ? argv[1]
                                    : std::string(RODYN_SHARED_MODELS_DIR) + "/ur5_robot.urdf";
  const std::string frame_name = argc > 2 ? argv[2] : "tool0";
  try {
    const Model model = load_urdf(path);
    WorkspaceOptions options;
    options.samples = argc > 3 ? std::atoi(argv[3]) : 200000;
    options.voxel_size = argc > 4 ? std::atof(argv[4]) : 0.1;
    options.keep_points = false;
    // distances from the first joint's origin (the shoulder of an arm)
    options.reference_point = model.nbodies > 1 ? model.T_parent_joint[1].r : Vector3::Zero();
    const int frame = model.frame_id(frame_name);
    const WorkspaceResult w = sample_workspace(model, frame, options);

    std::cout << model.name << ", frame '" << frame_name << "', " << w.samples
              << " samples within the joint limits (seed " << options.seed << ")\n"
              << std::fixed << std::setprecision(3) << "  bounds  x [" << w.lower.x() << ", "
              << w.upper.x() << "]  y [" << w.lower.y() << ", " << w.upper.y() << "]  z ["
              << w.lower.z() << ", " << w.upper.z() << "] m\n"
              << "  distance from " << options.reference_point.transpose() << ": min "
              << w.min_distance << ", max " << w.max_distance << " m\n";
    const VoxelGrid& g = w.grid;
    std::cout << "  voxels " << g.dims.transpose() << " of " << g.voxel_size << " m, "
              << g.occupied_voxels() << " occupied ("
              << g.occupied_voxels() * g.voxel_size * g.voxel_size * g.voxel_size << " m^3)\n"
              << "  enclosed voids (3-D): " << enclosed_voids(g).size()
              << " voxels (a sampled grid is an inner approximation: isolated voids can be\n"
              << "  sampling gaps; rerun with more samples or larger voxels to tell)\n";
    const RadialOccupancy h = radial_occupancy(g, options.reference_point, 0.1);
    std::cout << "  radial occupancy (shells of 0.1 m around the reference point):\n";
    for (int b = 0; b < static_cast<int>(h.voxels.size()); ++b) {
      if (h.voxels[b] == 0) continue;
      if (b * h.bin_width > w.max_distance + h.bin_width) break;
      std::cout << "    [" << b * h.bin_width << ", " << (b + 1) * h.bin_width << ") "
                << std::setw(6) << 100.0 * h.fraction(b) << " %  "
                << std::string(static_cast<size_t>(40 * h.fraction(b)), '#') << "\n";
    }
  } catch (const Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
