// 01: load a URDF (fixed or floating base), list its coordinates, and move it.
//   ./example_01_load_urdf [MODEL.urdf] [--floating-base]
#include <iostream>
#include <rodyn/core/error.hpp>
#include <rodyn/kinematics/forward_kinematics.hpp>
#include <rodyn/kinematics/frames.hpp>
#include <rodyn/model/configuration.hpp>
#include <rodyn/model/urdf.hpp>

int main(int argc, char** argv) {
  using namespace rodyn;
  const std::string path = argc > 1 ? argv[1]
                                    : std::string(RODYN_SHARED_MODELS_DIR) + "/solo12.urdf";
  const bool floating = argc > 2 && std::string(argv[2]) == "--floating-base";
  try {
    const Model model = load_urdf(path, floating ? RootJoint::FreeFlyer : RootJoint::Fixed);
    std::cout << model.name << ": nq " << model.nq << ", nv " << model.nv << ", total mass "
              << model.total_mass() << " kg\n";
    const auto names = model.configuration_names();
    for (int k = 0; k < model.nq; ++k) std::cout << "  q[" << k << "] " << names[k] << "\n";

    Data data(model);
    Eigen::VectorXd q = neutral(model);
    const Eigen::VectorXd u = Eigen::VectorXd::Constant(model.nv, 0.1);
    q = integrate(model, q, u, 1.0);  // one second at constant velocity, on the manifold
    forward_kinematics(model, data, q, u);
    update_frame_placements(model, data);
    const int last = static_cast<int>(model.frames.size()) - 1;
    std::cout << "frame " << model.frames[last].name << " at " << data.T_IF[last].r.transpose()
              << ", twist (world axes) "
              << frame_velocity(model, data, last, ReferenceFrame::World).transpose() << "\n";
  } catch (const Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
