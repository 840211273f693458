#pragma once
/// Workspace of the algorithms (Data of the Model/Data pair, DESIGN.md). Sized once from a
/// Model; algorithms never resize it. The results sit at top level, grouped by the stage or
/// algorithm that sets them; each algorithm's intermediate values sit in a named scratch
/// struct (data.crba, data.aba, data.minverse, data.coriolis) after them.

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
  Eigen::VectorXd tau;   ///< (nv) generalized forces; set by rnea
  Eigen::VectorXd nle;   ///< (nv) b + g; set by nonlinear_effects
  Eigen::VectorXd g;     ///< (nv) gravity term g(q); set by generalized_gravity
  Eigen::VectorXd b;     ///< (nv) Coriolis and centrifugal term b(q,u); set by coriolis_centrifugal
  Eigen::VectorXd du;    ///< (nv) generalized accelerations u̇; set by aba / forward_dynamics
  Eigen::MatrixXd M;     ///< (nv×nv) mass matrix, both triangles; set by crba
  Eigen::MatrixXd Minv;  ///< (nv×nv) M⁻¹, both triangles; set by compute_minverse(_articulated)
  Eigen::MatrixXd C;     ///< (nv×nv) Coriolis matrix, b = C u; set by coriolis_matrix
  std::vector<Motion> a_gf;  ///< (nbodies) body accelerations with gravity as base acceleration
                             ///< (a_0 = −I_g), body axes; rnea, aba (data.a stays kinematic).
                             ///< nonlinear_effects, generalized_gravity and coriolis_centrifugal
                             ///< run rnea's passes and leave theirs (a_0 = 0 for the last)
  std::vector<Force> f;      ///< (nbodies) joint wrenches, body axes at the body origin: the wrench
                             ///< transmitted from λ(i) to i through joint i; rnea (and the rnea
                             ///< passes of nonlinear_effects, generalized_gravity and
                             ///< coriolis_centrifugal)
  std::vector<SpatialInertia> Ic;  ///< (nbodies) composite inertia I^c_i of the subtree of body
                                   ///< i, body axes at the body origin; the same quantity from
                                   ///< crba, compute_minverse, com_jacobian and
                                   ///< centroidal_momentum_matrix (the centroidal ones set
                                   ///< entry 0 to zero, crba leaves it)

  // ---- centroidal -----------------------------------------------------------------------------
  Vector3 com = Vector3::Zero();                   ///< I_r_IC, centre of mass of the moving bodies
  Vector3 vcom = Vector3::Zero();                  ///< I_v_C
  Eigen::Matrix<double, 3, Eigen::Dynamic> J_com;  ///< (3×nv) CoM Jacobian
  Matrix6X A_G;                      ///< (6×nv) centroidal momentum matrix [linear; angular@CoM]
  Vector6 h_G = Vector6::Zero();     ///< centroidal momentum A_G u
  Vector6 dA_G_u = Vector6::Zero();  ///< Ȧ_G u

  // ---- scratch of the algorithms: intermediate values, one struct per algorithm ---------------
  // Overwritten by every call of their algorithm; documented so that tests and curious readers
  // can look, not as results. The centroidal algorithms have no scratch of their own (their
  // composite inertias are Ic above).

  /// crba's scratch (compute_minverse runs crba's passes and writes it too).
  struct Crba {
    explicit Crba(const Model& model);
    /// (nbodies) T_λ(i)i(q) of crba's own pass, so that the kinematics results and stages stay
    /// as they were; a free-flyer's entry holds its rotation C_J(ξ) only (r = 0: unused)
    std::vector<Transform> T_pB;
  };
  Crba crba;

  /// The articulated-body scratch of aba; compute_minverse_articulated writes IA, U, D_inv and
  /// D6_inv too (the same quantities at u = 0). Body axes at the body origin throughout.
  struct Aba {
    explicit Aba(const Model& model);
    std::vector<Matrix6> IA;  ///< (nbodies) articulated inertias IA_i
    std::vector<Force> pA;    ///< (nbodies) articulated bias forces pA_i; aba only
    std::vector<Motion> c;    ///< (nbodies) velocity-product acceleration
                              ///< c_i = Ṡ_i u_i + v_i ×ₘ S_i u_i; aba only
    Matrix6X U;               ///< (6×nv) U_i = IA_i S_i, the columns of joint i at idx_v[i]
    Eigen::VectorXd D_inv;  ///< (nv) D_i⁻¹ = (S_iᵀ IA_i S_i + a_i)⁻¹ at idx_v[i] of each 1-dof
                            ///< joint i (a_i its armature); free-flyer entries unused
    std::vector<Matrix6> D6_inv;  ///< (nbodies) the 6×6 D_i⁻¹ = (S_iᵀ IA_i S_i + diag a_i)⁻¹ of
                                  ///< each free-flyer joint i
    Eigen::VectorXd u;  ///< (nv) u_i = τ_i − S_iᵀ pA_i (RBDA's u_i, a force); aba only
  };
  Aba aba;

  /// compute_minverse's and compute_minverse_articulated's scratch.
  struct Minverse {
    explicit Minverse(const Model& model);
    Eigen::VectorXd D_inv;  ///< (nv) 1/D_k of M = Lᵀ D L, every coordinate k; compute_minverse
    /// (nbodies, 6×nv each) compute_minverse_articulated: the responses of body i to the unit
    /// generalized forces τ = e_k (columns k ≥ idx_v[i]), body axes: articulated bias forces
    /// in the backward pass, overwritten by the body accelerations in the forward pass
    std::vector<Matrix6X> F;
  };
  Minverse minverse;

  /// coriolis_matrix's scratch: composite sums (2) of src/dynamics/coriolis.cpp, world axes at
  /// the world origin.
  struct Coriolis {
    explicit Coriolis(const Model& model);
    std::vector<SpatialInertia> I_Ic;  ///< (nbodies) composite inertias Ic_i
    std::vector<Matrix6> I_Bc;         ///< (nbodies) composite Coriolis factors Bc_i(v)
  };
  Coriolis coriolis;

  /// The dynamics derivatives' scratch (dynamics/rnea_derivatives.hpp): the tangents of one
  /// direction (body velocities, accelerations, wrenches, body axes), which bodies it reaches,
  /// and compute_aba_derivatives's intermediate ∂τ/∂q, ∂τ/∂u at u̇ = aba.
  struct Derivatives {
    explicit Derivatives(const Model& model);
    std::vector<Motion> dv, da;
    std::vector<Force> df;
    std::vector<char> hit;
    Eigen::VectorXd zero, ddu;
    Eigen::MatrixXd dtau_dq, dtau_du, scratch;
  };
  Derivatives derivatives;
};

}  // namespace rodyn
