#pragma once
// Pinocchio 3.7 reference values (../shared/refs/*.json) converted to rodyn's conventions
// (DESIGN.md): free-flyer q = [x y z qw qx qy qz], u = [I_v_B; B_ω], continuous joints as one
// angle. Joints are matched by name.

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rodyn/model/model.hpp"

namespace rodyn {
namespace test {

struct RefSample {
  Eigen::VectorXd q, u, du, tau_in;                  ///< inputs in rodyn's convention
  std::map<std::string, Transform> body_placements;  ///< link frames, world
  std::string jacobian_link;              ///< link whose frame is the reference joint frame
  Eigen::MatrixXd jacobian;               ///< 6×nv world-aligned Jacobian at that frame
  Eigen::MatrixXd M;                      ///< nv×nv
  Eigen::VectorXd tau_rnea, nle, g, ddq;  ///< ID(q,u,du), b+g, g, FD(q,u,tau_in)
  double kinetic_energy = 0, potential_energy = 0;
  Vector3 com = Vector3::Zero();
  Eigen::MatrixXd Ag;  ///< 6×nv
  /// The conversion of Pinocchio's v-layout vectors: u_pin = A u (velocities), τ = Aᵀ τ_pin
  /// (forces), J = J_pin A (Jacobians), u̇ = Aᵀ a_pin + du_bias (accelerations: the
  /// free-flyer's d/dt I_v_B = C_IB (B_a + B_ω × B_v)).
  Eigen::MatrixXd A;
  Eigen::VectorXd du_bias;
  Eigen::MatrixXd A_u;  ///< (nv×nv) u_pin = A_u u (Pinocchio's v layout from rodyn's u)
};

struct RefModel {
  std::string stem;
  bool floating_base = false;
  double total_mass = 0;
  std::vector<std::string> joint_order;  ///< Pinocchio joint names (no universe)
  std::vector<RefSample> samples;
};

/// A JSON array of numbers as a vector; a JSON array of rows as a matrix (A[i][j]).
Eigen::VectorXd json_vector(const nlohmann::json& a);
Eigen::MatrixXd json_matrix(const nlohmann::json& a);

/// Loads ../shared/refs/<stem>.json converted for `model` (a model loaded from the same URDF).
RefModel load_reference(const std::string& stem, const Model& model);

/// Stems of all reference files.
std::vector<std::string> reference_stems();

}  // namespace test
}  // namespace rodyn
