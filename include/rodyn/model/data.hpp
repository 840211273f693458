#pragma once
/// Workspace of the algorithms (Data of the Model/Data pair, DESIGN.md). Sized once from a
/// Model; algorithms never resize it. Fields are grouped by the algorithm that sets them.

#include <cstdint>
#include <vector>

#include "rodyn/model/model.hpp"
#include "rodyn/spatial/inertia.hpp"
#include "rodyn/spatial/motion.hpp"

namespace rodyn {

/// Stages of computation recorded in Data::stage, checked by the algorithms that reuse
/// earlier results (they throw StateError when the stage is missing).
enum Stage : std::uint32_t {
  kStagePositions = 1u << 0,      ///< forward_kinematics(q): T_IB, T_pB, S
  kStageVelocities = 1u << 1,     ///< forward_kinematics(q,u): v
  kStageAccelerations = 1u << 2,  ///< forward_kinematics(q,u,du): a
  kStageFrames = 1u << 3,         ///< update_frame_placements: T_IF
  kStageJacobians = 1u << 4,      ///< compute_joint_jacobians: J
  kStageJacobianRates = 1u << 5,  ///< compute_joint_jacobian_rates: dJ
};

struct Data {
  explicit Data(const Model& model);

  int nq = 0, nv = 0, nbodies = 0;  ///< sizes of the model Data was made for
  std::uint32_t stage = 0;          ///< which Stage bits hold valid results

  // ---- kinematics: forward_kinematics -------------------------------------------------------
  std::vector<Transform> T_IB;  ///< world pose of each body (nbodies); T_IB[0] = identity
  std::vector<Transform> T_pB;  ///< T_λ(i)i, body i in its parent (nbodies)
  Matrix6X S;                   ///< (6×nv) motion subspace of each velocity coordinate, in the
                                ///< axes of its body at the body origin: v_i = X v_λ + S_i u_i
  std::vector<Motion> v;        ///< body spatial velocity, body axes, at body origin (nbodies)
  std::vector<Motion> a;        ///< body spatial acceleration a = d/dt of v in the moving
                                ///< body axes (Featherstone), body axes (nbodies)
  std::vector<Motion> c_J;      ///< joint bias Ṡ u (non-zero for the free-flyer only), body axes

  // ---- frames: update_frame_placements ------------------------------------------------------
  std::vector<Transform> T_IF;  ///< world pose of each frame (nframes)

  // ---- Jacobians: compute_joint_jacobians (+ compute_joint_jacobian_rates) -----------------
  Matrix6X J;   ///< (6×nv) column k: motion of coordinate k as a spatial velocity at the world
                ///< origin, world axes ([v_O; ω]); frame Jacobians are shifted from it
  Matrix6X dJ;  ///< (6×nv) d/dt of J

  // ---- dynamics (rnea, crba, aba, compute_minverse, coriolis_matrix) ------------------------
  Eigen::VectorXd tau;    ///< (nv) generalized forces; set by rnea
  Eigen::VectorXd nle;    ///< (nv) b + g; set by nonlinear_effects
  Eigen::VectorXd g;      ///< (nv) gravity term g(q); set by generalized_gravity
  Eigen::VectorXd b;      ///< (nv) Coriolis and centrifugal term b(q,u); set by coriolis_centrifugal
  Eigen::VectorXd du;     ///< (nv) generalized accelerations u̇; set by aba / forward_dynamics
  Eigen::MatrixXd M;      ///< (nv×nv) mass matrix, both triangles; set by crba
  Eigen::MatrixXd Minv;   ///< (nv×nv) M⁻¹, both triangles; set by compute_minverse
  Eigen::MatrixXd C;      ///< (nv×nv) Coriolis matrix, b = C u; set by coriolis_matrix
  std::vector<Motion> a_gf;  ///< (nbodies) body accelerations with gravity as base acceleration
                             ///< (a_0 = −I_g), body axes; rnea, aba (data.a stays kinematic)
  std::vector<Force> f;   ///< body forces (nbodies), body axes at the body origin; rnea's
                          ///< backward pass: wrench transmitted from λ(i) to i through joint i
  std::vector<SpatialInertia> Ic;  ///< composite inertias I^c_i (nbodies), body axes at the
                                   ///< body origin; crba, compute_minverse (workspace of the
                                   ///< centroidal algorithms too)
  std::vector<Transform> T_crba;   ///< (nbodies) crba, compute_minverse: T_λ(i)i(q) of their
                                   ///< own pass, so that the kinematics results and stages stay
                                   ///< as they were; a free-flyer's entry holds C_J(ξ) only
  std::vector<SpatialInertia> I_Ic;  ///< composite inertias (nbodies) at the world origin,
                                     ///< world axes; coriolis_matrix
  std::vector<Matrix6> IA;         ///< articulated inertias (nbodies), body axes; aba, compute_minverse_articulated
  std::vector<Force> pA;           ///< articulated bias forces (nbodies), body axes; aba
  std::vector<Motion> c_aba;       ///< (nbodies) velocity-product acceleration
                                   ///< c_i = Ṡ_i u_i + v_i ×ₘ S_i u_i, body axes; aba
  Matrix6X U;                      ///< (6×nv) U_i = IA_i S_i per joint columns; aba
  Eigen::VectorXd D_inv;           ///< (nv) D⁻¹ = (Sᵀ IA S)⁻¹ at idx_v of 1-dof joints; aba.
                                   ///< compute_minverse: 1/D_k of M = Lᵀ D L, every k
  std::vector<Matrix6> D6_inv;     ///< (nbodies) 6×6 D⁻¹ for free-flyer joints; aba
  Eigen::VectorXd u_aba;           ///< (nv) τ − Sᵀ pA; aba
  std::vector<Matrix6X> F_minv;    ///< (nbodies, 6×nv each) compute_minverse_articulated:
                                   ///< articulated bias forces of unit τ (backward), then the
                                   ///< body accelerations of unit τ (forward), body axes
  std::vector<Matrix6> I_Bc;       ///< (nbodies) composite Coriolis factor B(v) (world); coriolis_matrix

  // ---- centroidal -----------------------------------------------------------------------------
  Vector3 com = Vector3::Zero();    ///< I_r_IC, centre of mass of the moving bodies
  Vector3 vcom = Vector3::Zero();   ///< I_v_C
  Eigen::Matrix<double, 3, Eigen::Dynamic> J_com;  ///< (3×nv) CoM Jacobian
  Matrix6X A_G;                     ///< (6×nv) centroidal momentum matrix [linear; angular@CoM]
  Vector6 h_G = Vector6::Zero();    ///< centroidal momentum A_G u
  Vector6 dA_G_u = Vector6::Zero(); ///< Ȧ_G u
};

}  // namespace rodyn
