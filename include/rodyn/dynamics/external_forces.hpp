#pragma once
/// Generalized forces of external forces/torques and of actuators acting between bodies.

#include <vector>

#include "rodyn/model/data.hpp"
#include "rodyn/model/model.hpp"
#include "rodyn/spatial/motion.hpp"

namespace rodyn {

/// A force I_F and a torque I_T (both world axes) applied to body `body` at the point P
/// given in the body's frame (B_r_BP). Body 0 (the world) is allowed and contributes nothing.
struct ForceApplication {
  int body = 0;
  Vector3 B_r_BP = Vector3::Zero();
  Vector3 I_F = Vector3::Zero();
  Vector3 I_T = Vector3::Zero();

  /// The same, with P given in the axes of frame F at its origin (F_r_FP).
  /// @throws NameError for a frame index out of range
  static ForceApplication at_frame(const Model& model, int frame, const Vector3& F_r_FP,
                                   const Vector3& I_F, const Vector3& I_T);
};

/// An actuator's force/torque pair: I_F, I_T (world axes) act on `body` at P (B_r_BP) and
/// the reaction −I_F, −I_T on `reaction_body` at Q (R_r_RQ, in the reaction body's frame):
///   τ_a = (J_P,P − J_P,Q)ᵀ I_F + (J_R,body − J_R,reaction)ᵀ I_T
/// — the lecture's (J_{S_k} − J_{S_{k−1}})ᵀ F_a,k with S_k = P = Q for a joint actuator
/// between body k and its parent. For P ≠ Q the pair is momentum-free only when I_F is
/// parallel to P − Q (a linear actuator along its line).
struct Actuation {
  int body = 0;
  Vector3 B_r_BP = Vector3::Zero();
  int reaction_body = 0;
  Vector3 R_r_RQ = Vector3::Zero();
  Vector3 I_F = Vector3::Zero();
  Vector3 I_T = Vector3::Zero();
};

/// Adds one application's generalized force:  τ += J_P(P)ᵀ I_F + J_Rᵀ I_T
/// (J at P, world axes, u-space columns). Needs compute_joint_jacobians(q) first.
/// Ref: [RD: 3.3 external forces]. O(depth), no heap allocation.
/// @param tau  (nv) accumulated in place
/// @throws StateError (no Jacobians in data), SizeError, NameError (body out of range)
void add_generalized_force(const Model& model, const Data& data, const ForceApplication& app,
                           Eigen::Ref<Eigen::VectorXd> tau);

/// Generalized force of external forces/torques:
///   τ_ext = Σ_k (J_P,kᵀ I_F_k + J_R,kᵀ I_T_k)
/// so that uᵀ τ_ext = Σ_k (I_F_k·I_v_P,k + I_T_k·I_ω_k) (the applied power).
/// Needs compute_joint_jacobians(q) first. Ref: [RD: 3.3]. O(n·#applications), no heap
/// allocation.
/// @param tau_ext  (nv) overwritten
/// @throws StateError, SizeError, NameError
void generalized_force(const Model& model, const Data& data,
                       const std::vector<ForceApplication>& applications,
                       Eigen::Ref<Eigen::VectorXd> tau_ext);

/// Convenience: runs compute_joint_jacobians(q) and returns τ_ext (allocates the result).
Eigen::VectorXd generalized_force(const Model& model, Data& data,
                                  const Eigen::Ref<const Eigen::VectorXd>& q,
                                  const std::vector<ForceApplication>& applications);

/// Generalized force of actuators acting between bodies (see Actuation):
///   τ_a = Σ_k [(J_P,P_k − J_P,Q_k)ᵀ I_F_k + (J_R,body_k − J_R,reaction_k)ᵀ I_T_k]
/// Needs compute_joint_jacobians(q) first. Ref: [RD: 3.3 actuator forces]. No heap allocation.
/// @param tau_a  (nv) overwritten
void actuator_generalized_force(const Model& model, const Data& data,
                                const std::vector<Actuation>& actuations,
                                Eigen::Ref<Eigen::VectorXd> tau_a);

/// Convenience: runs compute_joint_jacobians(q) and returns τ_a (allocates the result).
Eigen::VectorXd actuator_generalized_force(const Model& model, Data& data,
                                           const Eigen::Ref<const Eigen::VectorXd>& q,
                                           const std::vector<Actuation>& actuations);

/// The application as a wrench on its body at the body origin, body axes (the form rnea's
/// f_ext takes):  B_F = C_IBᵀ I_F,  B_T = C_IBᵀ I_T + B_r_BP × B_F.
/// Needs forward_kinematics(q) first (StateError otherwise).
Force body_wrench(const Model& model, const Data& data, const ForceApplication& app);

}  // namespace rodyn
