#pragma once
/// Results and scratch of the rigid-contact algorithms (contact Jacobian, constrained dynamics,
/// impacts) for one ContactSet on one Model: the Model/Data pattern applied to contacts.

#include <Eigen/Cholesky>
#include <vector>

#include "rodyn/contact/rigid_contact.hpp"
#include "rodyn/dynamics/tree_factorization.hpp"
#include "rodyn/math/transform.hpp"

namespace rodyn {

/// Sized once for (model, contacts); the algorithms write into it and allocate nothing.
/// Results are top level, the algorithms' workspace is grouped below them.
struct ContactData {
  ContactData(const Model& model, const ContactSet& contacts);

  int nv = 0, m = 0;  ///< sizes it was made for (m = contacts.dim())

  Eigen::MatrixXd J_c;      ///< (m×nv) stacked contact Jacobian; contact_jacobian
  Eigen::VectorXd dJ_c_u;   ///< (m) J̇_c u; contact_jacobian_rate_times_u
  Eigen::MatrixXd G;        ///< (m×m) Delassus operator J_c M⁻¹ J_cᵀ = Λ_c⁻¹ (last solve)
  Eigen::VectorXd du;       ///< (nv) u̇ of constrained_forward_dynamics
  Eigen::VectorXd lambda;   ///< (m) contact forces on the robot, J_c's rows and axes
  Eigen::VectorXd a_des;    ///< (m) a* = J_c u̇ + J̇_c u imposed (0 without Baumgarte)
  Eigen::VectorXd u_plus;   ///< (nv) post-impact velocity of impulse_dynamics
  Eigen::VectorXd impulse;  ///< (m) contact impulse on the robot, J_c's rows and axes
  double energy_loss = 0;  ///< KE⁻ − KE⁺ = ½ (1 − e²) ṙ⁻ᵀ Λ_c ṙ⁻ of the last impact, J
  int iterations = 0;   ///< proximal iterations of the last solve (1: a direct solve)
  double residual = 0;  ///< max |J_c u̇ + J̇_c u − a*| (or |J_c u⁺ + e J_c u⁻|) after it

  /// Placements held by the Baumgarte position term (set_contact_references).
  std::vector<Transform> T_ref;
  bool has_references = false;
  /// `work` holds the factors of the last solve (contact_inertia reads them).
  bool factored = false;

  /// Workspace: the branch-sparse factors of M (M⁻¹ = Bᵀ B, tree_factorization.hpp), the
  /// Cholesky factor of G (+ μ I), Z = J_c Bᵀ (G = Z Zᵀ), the right-hand side, one frame
  /// Jacobian.
  struct Workspace {
    TreeFactorization M_factor;
    Eigen::LLT<Eigen::MatrixXd> llt_G;
    Eigen::MatrixXd Z;
    Eigen::VectorXd r, s, w;
    Matrix6X J6;
  } work;
};

}  // namespace rodyn
