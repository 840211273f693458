#pragma once
/// Floating-base (support-consistent) inverse dynamics: the joint torques τ and the contact
/// forces λ that realise a desired generalized acceleration u̇* while the contacts hold,
///   M u̇* + b + g = Sᵀ τ + J_cᵀ λ                                          (EoM)
///   τ* = (N_cᵀ Sᵀ)⁺ N_cᵀ (M u̇* + b + g) + 𝒩(N_cᵀ Sᵀ) τ₀*                  (the course)
///   N_c = I − M⁻¹ J_cᵀ Λ_c J_c,   Λ_c = (J_c M⁻¹ J_cᵀ)⁻¹
///   λ = Λ_c J_c M⁻¹ (M u̇* + b + g − Sᵀ τ)
/// S (n_a×nv) selects the actuated coordinates: [0 I] on a floating base (n_a = nv − 6), I on
/// a fixed base. λ is the force of the environment on the robot in J_c's rows and axes, as
/// ContactData::lambda (contact/constrained_dynamics.hpp). The (τ, λ) satisfying the EoM form an
/// affine family; three members of it are offered (ForceDistribution):
///   MinimumTorque        the course formula: least ‖τ‖ (τ₀ = 0), or that plus 𝒩 τ₀
///   MinimumContactForce  least ‖λ‖: the unactuated rows fix it, J_c,bᵀ λ = (M u̇* + b + g)_b,
///                        then τ = (M u̇* + b + g − J_cᵀ λ)_j from the actuated rows
///   Weighted             min ½ ‖τ‖²_{W_τ} + ½ ‖λ‖²_{W_λ} subject to the EoM (force ratios)
/// u̇* should be support consistent (J_c u̇* + J̇_c u = 0); how far it is from that is reported
/// (consistency), and the EoM residual of the result too: with a base the contacts do not fix
/// (rank J_c,b < 6, e.g. one foot) an inconsistent u̇* has no exact (τ, λ).
/// Ref: [RD: floating-base inverse dynamics, support-consistent dynamics, 8.3].

#include <string>

#include <Eigen/Cholesky>
#include <Eigen/SVD>

#include "rodyn/contact/contact_data.hpp"
#include "rodyn/model/data.hpp"

namespace rodyn {

/// S (n_a×nv): [0 I] on a floating base (n_a = nv − 6), I on a fixed base. Allocates.
Eigen::MatrixXd actuation_selection(const Model& model);

/// Which member of the family of (τ, λ) satisfying the EoM (see the file comment).
enum class ForceDistribution { MinimumTorque, MinimumContactForce, Weighted };
/// "minimum_torque", "minimum_contact_force", "weighted".
const char* to_string(ForceDistribution distribution);
/// @throws NameError listing the known names
ForceDistribution parse_force_distribution(const std::string& name);

/// Settings of support_inverse_dynamics.
struct SupportInverseDynamicsOptions {
  ForceDistribution distribution = ForceDistribution::MinimumTorque;
  /// τ₀ (n_a) projected into 𝒩(N_cᵀ Sᵀ) and added (MinimumTorque only); empty: τ₀ = 0.
  Eigen::VectorXd tau0;
  /// diag(W_τ) (n_a) and diag(W_λ) (m), each entry finite and > 0 (Weighted only); empty: ones.
  Eigen::VectorXd torque_weights, force_weights;
  /// Relative rank tolerance of the pseudo-inverses: σ_i ≤ rank_tolerance · σ_max counts as 0
  /// (the pseudo-inverse of N_cᵀ Sᵀ and the base rows J_c,bᵀ, by SVD).
  double rank_tolerance = 1e-10;
};

/// Results and workspace of support_inverse_dynamics for one (model, contacts): sized once,
/// reused by every call without allocation.
struct SupportInverseDynamicsData {
  SupportInverseDynamicsData(const Model& model, const ContactSet& contacts);

  int nv = 0;  ///< velocity coordinates
  int na = 0;  ///< actuated coordinates n_a (nv − 6 on a floating base, nv on a fixed base)
  int nb = 0;  ///< unactuated (base) coordinates, 6 or 0
  int m = 0;   ///< contact rows (contacts.dim())

  Eigen::VectorXd tau;              ///< (n_a) joint torques τ
  Eigen::VectorXd lambda;           ///< (m) contact forces on the robot, J_c's rows and axes
  Eigen::VectorXd tau_generalized;  ///< (nv) Sᵀ τ
  Eigen::VectorXd h;                ///< (nv) M u̇* + b + g = rnea(q, u, u̇*)
  double residual = 0;     ///< ‖M u̇* + b + g − Sᵀ τ − J_cᵀ λ‖∞ of the result
  double consistency = 0;  ///< ‖J_c u̇* + J̇_c u‖∞: how far u̇* is from the contacts
  /// Numerical rank of the matrix the last call pseudo-inverted: N_cᵀ Sᵀ (MinimumTorque) or
  /// J_c,bᵀ (the others; the coordinates of the base the contacts fix, 0 on a fixed base).
  int rank = 0;

  /// Workspace. Z, G, Λ_c's Cholesky factor and the factors of M are ContactData's.
  struct Workspace {
    Eigen::MatrixXd P;                        ///< (nv×m) M⁻¹ J_cᵀ
    Eigen::MatrixXd W;                        ///< (m×nv) Λ_c J_c M⁻¹
    Eigen::MatrixXd A;                        ///< (nv×n_a) N_cᵀ Sᵀ
    Eigen::VectorXd c;                        ///< (nv) N_cᵀ h
    Eigen::JacobiSVD<Eigen::MatrixXd> svd_A;  ///< N_cᵀ Sᵀ = U Σ Vᵀ (thin U, thin V)
    Eigen::VectorXd t;                        ///< (n_a) Σ⁺ Uᵀ c, Vᵀ τ₀
    Eigen::MatrixXd Jb;                       ///< (nb×m) J_c,bᵀ, the base rows of J_cᵀ
    Eigen::JacobiSVD<Eigen::MatrixXd> svd_b;  ///< J_c,bᵀ = U_b Σ_b V_bᵀ (thin U, full V)
    Eigen::MatrixXd V;                        ///< (m×m) V_b (identity on a fixed base)
    Eigen::MatrixXd H;   ///< (m×m) J_c,j W_τ J_c,jᵀ + W_λ, then Vᵀ H V padded
    Eigen::MatrixXd HV;  ///< (m×m) H V
    Eigen::LLT<Eigen::MatrixXd> llt_H;
    Eigen::VectorXd mu, g, s;  ///< (m) rotated λ, gradient, scratch
    Eigen::VectorXd e;         ///< (nv) EoM residual
  } work;
};

/// Joint torques for a desired acceleration u̇* at (q, u) on the contacts `contacts`, by the
/// distribution of `options` (file comment):
///   h = M u̇* + b + g (one RNEA pass); J_c, J̇_c u (compute_contact_kinematics)
///   MinimumTorque:  M = Lᵀ D L, G = J_c M⁻¹ J_cᵀ = Λ_c⁻¹ (Cholesky), W = Λ_c J_c M⁻¹,
///                   N_cᵀ Sᵀ = (I − J_cᵀ W) Sᵀ, τ = (N_cᵀ Sᵀ)⁺ N_cᵀ h + (I − V_r V_rᵀ) τ₀
///                   (SVD N_cᵀ Sᵀ = U Σ Vᵀ, V_r the columns with σ > tolerance · σ_max),
///                   λ = W (h − Sᵀ τ)
///   MinimumContactForce: λ = (J_c,bᵀ)⁺ h_b (SVD), τ = (h − J_cᵀ λ)_j; on a fixed base λ = 0
///   Weighted:       λ = V_b μ, μ_r = Σ_r⁻¹ U_rᵀ h_b fixed by the base rows, μ_n from
///                   (V_nᵀ H V_n) μ_n = V_nᵀ (J_c,j W_τ h_j − H V_r μ_r),
///                   H = J_c,j W_τ J_c,jᵀ + W_λ;  τ = (h − J_cᵀ λ)_j
/// Redundant contacts (J_c of deficient row rank, Λ_c singular): MinimumTorque throws
/// SingularContactError (it needs Λ_c); MinimumContactForce and Weighted handle them, their
/// minimizing λ being unique. Writes sid.tau, lambda, tau_generalized, h, residual,
/// consistency, rank; cdata.J_c, dJ_c_u (and for MinimumTorque data.M, cdata.G and the
/// factors in cdata.work); data's kinematics. Cost O(nv m² + nv n_a²) (the SVDs). No heap
/// allocation.
/// @param q      generalized positions (nq)
/// @param u      generalized velocities (nv), u = [I_v_B; B_ω_IB; q̇_j]
/// @param du_des desired accelerations u̇* (nv)
/// @return sid.tau (n_a)
/// @throws SizeError (a vector or sid/cdata of other sizes), DomainError (non-finite input,
///         weights ≤ 0, rank_tolerance < 0), SingularInertiaError (M singular),
///         SingularContactError (MinimumTorque on redundant contacts, naming them)
const Eigen::VectorXd& support_inverse_dynamics(const Model& model, Data& data,
                                                const ContactSet& contacts, ContactData& cdata,
                                                SupportInverseDynamicsData& sid,
                                                const Eigen::Ref<const Eigen::VectorXd>& q,
                                                const Eigen::Ref<const Eigen::VectorXd>& u,
                                                const Eigen::Ref<const Eigen::VectorXd>& du_des,
                                                const SupportInverseDynamicsOptions& options = {});

}  // namespace rodyn
