// 02: Jacobians of the Panda hand: geometric (world and body axes), analytical (ZYX Euler
// angles) and the manipulability report (singular values, ellipsoids, condition number).
//   ./example_02_jacobians [MODEL.urdf] [FRAME]
#include <iomanip>
#include <iostream>
#include <rodyn/core/error.hpp>
#include <rodyn/kinematics/analytical_jacobian.hpp>
#include <rodyn/kinematics/jacobian.hpp>
#include <rodyn/kinematics/manipulability.hpp>
#include <rodyn/model/configuration.hpp>
#include <rodyn/model/urdf.hpp>

namespace {

void print_matrix(const char* title, const Eigen::MatrixXd& M, const std::vector<std::string>& rows,
                  const std::vector<std::string>& cols) {
  std::cout << title << " (" << M.rows() << "x" << M.cols() << ")\n" << std::setw(10) << "";
  for (size_t j = 0; j < cols.size(); ++j)
    std::cout << std::setw(9) << ("u[" + std::to_string(j) + "]");
  std::cout << "\n";
  for (int i = 0; i < M.rows(); ++i) {
    std::cout << std::setw(10) << rows[i];
    for (int j = 0; j < M.cols(); ++j)
      std::cout << std::setw(9) << std::fixed << std::setprecision(4) << M(i, j);
    std::cout << "\n";
  }
  std::cout << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace rodyn;
  const std::string path = argc > 1 ? argv[1]
                                    : std::string(RODYN_SHARED_MODELS_DIR) + "/panda.urdf";
  const std::string frame_name = argc > 2 ? argv[2] : "panda_hand";
  try {
    const Model model = load_urdf(path);
    Data data(model);
    // a generic configuration within the limits: the middle of each joint range
    Eigen::VectorXd q = neutral(model);
    for (int k = 0; k < model.nq; ++k)
      if (std::isfinite(model.lower_position_limit[k]) &&
          std::isfinite(model.upper_position_limit[k]))
        q[k] = 0.5 * (model.lower_position_limit[k] + model.upper_position_limit[k]) + 0.3;
    q = clamp_to_limits(model, q);
    const int frame = model.frame_id(frame_name);
    compute_joint_jacobians(model, data, q);
    std::cout << model.name << ", frame '" << frame_name << "', q = " << q.transpose() << "\n\n";

    const std::vector<std::string> cols = model.velocity_names();
    std::cout << "columns (idx_v, velocity coordinate):";
    for (size_t j = 0; j < cols.size(); ++j) std::cout << "  " << j << " " << cols[j];
    std::cout << "\n\n";
    const std::vector<std::string> twist = {"v_x", "v_y", "v_z", "w_x", "w_y", "w_z"};
    Matrix6X J(6, model.nv);
    frame_jacobian(model, data, frame, ReferenceFrame::World, J);
    print_matrix("geometric Jacobian [J_P; J_R], world axes at the frame origin", J, twist, cols);
    frame_jacobian(model, data, frame, ReferenceFrame::Body, J);
    print_matrix("geometric Jacobian [J_P; J_R], the frame's own (body) axes", J, twist, cols);

    const Eigen::MatrixXd J_A =
        analytical_jacobian(model, data, frame, RotationParametrization::EulerZYX);
    print_matrix("analytical Jacobian [J_P; E_R^-1 J_R], chi = ZYX (yaw, pitch, roll)", J_A,
                 {"x", "y", "z", "yaw", "pitch", "roll"}, cols);

    for (JacobianRows rows : {JacobianRows::All, JacobianRows::Translational}) {
      const ManipulabilityReport r =
          frame_manipulability(model, data, frame, ReferenceFrame::World, rows);
      std::cout << (rows == JacobianRows::All ? "manipulability of the full 6-D twist"
                                              : "manipulability of the translation (J_P)")
                << "\n  singular values  " << r.sigma.transpose() << "\n  rank " << r.rank
                << (r.singular ? " (singular)" : "")
                << ", w = sqrt(det(J J^T)) = " << r.manipulability << ", condition number "
                << r.condition_number << "\n";
      for (int i = 0; i < r.m; ++i)
        std::cout << "  axis " << i << ": direction " << r.U.col(i).transpose()
                  << "  velocity gain " << r.velocity_axis_lengths[i] << ", force gain "
                  << r.force_axis_lengths[i] << "\n";
      std::cout << "\n";
    }
  } catch (const Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
