#pragma once
// Pinocchio 3.7 constraint and impulse dynamics (../shared/refs-ext/*.json, "contact_3d",
// "contact_6d", "impulse_3d", "impulse_6d") converted to rodyn's conventions: u, u̇ as in
// DESIGN.md, forces and impulses in world axes (Pinocchio's 6-D values are in the contact
// frame), J_c and J̇_c u as rodyn's contact_jacobian defines them.
#include <string>
#include <vector>

#include "support/pinocchio_refs.hpp"

namespace rodyn {
namespace test {

struct ContactRefSample {
  Eigen::VectorXd q, u;     ///< the state (rodyn's convention)
  Eigen::VectorXd tau;      ///< τ_c (free-flyer entries zero)
  Eigen::VectorXd du;       ///< constrained u̇
  Eigen::VectorXd lambda;   ///< (m) stacked contact forces / wrenches [F; T], world axes
  Eigen::MatrixXd J_c;      ///< (m×nv) point: world axes; surface: the frame's own axes
  Eigen::VectorXd dJ_c_u;   ///< (m) J̇_c u in J_c's axes
  Eigen::VectorXd u_plus;   ///< post-impact velocity (e = 0)
  Eigen::VectorXd impulse;  ///< (m) stacked impulses, world axes
  double ke_before = 0, ke_after = 0;
};

struct ContactRef {
  std::string stem;
  std::vector<std::string> frames;  ///< contact frames, stacking order
  bool surface = false;             ///< the 6-D values ("contact_6d", "impulse_6d")
  std::vector<ContactRefSample> samples;
};

/// The reference cases: solo12, anymal, talos_reduced with point feet/soles, talos with 6-D
/// soles.
struct ContactRefCase {
  std::string stem;
  bool surface;
};
const std::vector<ContactRefCase>& contact_reference_cases();

/// True when ../shared/refs-ext/<stem>.json holds contact values (legged models); `surface`
/// asks for the 6-D ones (humanoids).
bool has_contact_reference(const std::string& stem, bool surface);
/// Loads them for `model` (the shared URDF with a free-flyer root).
ContactRef load_contact_reference(const std::string& stem, const Model& model, bool surface);

}  // namespace test
}  // namespace rodyn
