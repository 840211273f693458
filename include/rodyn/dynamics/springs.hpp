#pragma once
/// Elastic elements: linear springs between points of two bodies and joint springs.

#include <vector>

#include "rodyn/model/data.hpp"
#include "rodyn/model/model.hpp"

namespace rodyn {

/// An ideal massless spring, of one of two kinds:
///   Linear: between point P on body A (A_r_AP, body-A axes) and point Q on body B (B_r_BQ),
///           stiffness k (N/m), rest length d0 (m):   U = ½ k (d(q) − d0)²,  d = ‖I_r_PQ‖
///   Joint:  on the 1-dof joint of body `joint`, stiffness k (N·m/rad or N/m), rest position
///           q0:                                        U = ½ k (q_j − q0)²
/// Either body may be the world (index 0). Build with the factories below.
struct Spring {
  enum class Kind { Linear, Joint };
  Kind kind = Kind::Linear;
  int body_A = 0;                    ///< Linear: body of P
  Vector3 A_r_AP = Vector3::Zero();  ///< Linear: P in body A's frame
  int body_B = 0;                    ///< Linear: body of Q
  Vector3 B_r_BQ = Vector3::Zero();  ///< Linear: Q in body B's frame
  int joint = 0;                     ///< Joint: body index of the (1-dof) joint
  double k = 0.0;                    ///< stiffness ≥ 0
  double rest = 0.0;                 ///< Linear: d0 ≥ 0;  Joint: q0

  /// Linear spring between two body points.
  static Spring linear(int body_A, const Vector3& A_r_AP, int body_B, const Vector3& B_r_BQ,
                       double k, double d0);
  /// Linear spring between points given in two frames' axes (F_r_FP, G_r_GQ).
  /// @throws NameError for an unknown frame index
  static Spring between_frames(const Model& model, int frame_F, const Vector3& F_r_FP, int frame_G,
                               const Vector3& G_r_GQ, double k, double d0);
  /// Joint spring on the 1-dof joint moving body `joint`.
  static Spring on_joint(int joint, double k, double q0);
};

/// Elastic energy of the springs:
///   U_s = Σ ½ k (d − d0)²  (linear),   Σ ½ k (q_j − q0)²  (joint)
/// Ref: [RD: 3.2 potential energy of springs]. O(n + #springs), no heap allocation.
/// @param q  (nq) generalized positions; runs forward_kinematics(q)
/// @throws SizeError, DomainError (non-finite q), NameError/ModelError (bad spring: body or
///         joint out of range, joint spring on a free-flyer, negative k or d0)
double spring_potential_energy(const Model& model, Data& data,
                               const Eigen::Ref<const Eigen::VectorXd>& q,
                               const std::vector<Spring>& springs);

/// Generalized spring force τ_s = −∂U_s/∂q mapped to u-space through the point Jacobians:
///   linear:  τ_s = −(J_P,Q − J_P,P)ᵀ k (d − d0) n,   n = I_r_PQ / d
///   joint:   τ_s,j = −k (q_j − q0)
/// (so that uᵀ τ_s = −dU_s/dt). Written into `tau_s` (nv, overwritten).
/// Singularity: for d0 > 0 the direction n is undefined at d = 0 (the force jumps); the call
/// throws DomainError when d < 1e-12 m. For d0 = 0 the force −k I_r_PQ is smooth and
/// no error is raised.
/// Ref: [RD: 3.3 generalized forces]. O(n·#springs), no heap allocation.
/// @throws SizeError, DomainError, NameError/ModelError (as spring_potential_energy)
void spring_generalized_force(const Model& model, Data& data,
                              const Eigen::Ref<const Eigen::VectorXd>& q,
                              const std::vector<Spring>& springs,
                              Eigen::Ref<Eigen::VectorXd> tau_s);

/// Convenience returning τ_s (allocates the result).
Eigen::VectorXd spring_generalized_force(const Model& model, Data& data,
                                         const Eigen::Ref<const Eigen::VectorXd>& q,
                                         const std::vector<Spring>& springs);

}  // namespace rodyn
