#pragma once
/// End-effector (operational-space) dynamics of one frame: Λ, μ, p, the dynamically
/// consistent inverse J̄ and null-space projector, for fixed-base models.

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "rodyn/math/transform.hpp"
#include "rodyn/math/types.hpp"
#include "rodyn/model/data.hpp"
#include "rodyn/model/model.hpp"

namespace rodyn {

/// Workspace and result of compute_task_space_dynamics (sized by the constructor).
/// All task quantities are for the frame's origin in world axes, twists [v; ω].
struct TaskSpaceDynamics {
  TaskSpaceDynamics() = default;
  explicit TaskSpaceDynamics(const Model& model);

  Transform T_IF;          ///< pose of the frame
  Vector6 I_w_F;           ///< twist w = J u
  Matrix6X J;              ///< (6×nv) geometric Jacobian, world axes at F
  Vector6 dJu;             ///< J̇ u (classical acceleration of F at u̇ = 0)
  Eigen::MatrixXd Minv;    ///< (nv×nv) M⁻¹
  Eigen::VectorXd b, g;    ///< (nv) Coriolis/centrifugal and gravity terms
  Matrix6X JMinv;          ///< (6×nv) J M⁻¹
  Matrix6 Lambda_inv;      ///< J M⁻¹ Jᵀ
  Matrix6 Lambda;          ///< (damped) inverse of Lambda_inv
  Matrix6X Jbar_T;         ///< (6×nv) J̄ᵀ = Λ J M⁻¹  (J̄ = M⁻¹ Jᵀ Λ)
  Vector6 mu;              ///< Λ J M⁻¹ b − Λ J̇ u
  Vector6 p;               ///< Λ J M⁻¹ g
  double sigma_min = 0.0;  ///< smallest eigenvalue of Λ⁻¹ (→ 0 at a singularity)
  double sigma_max = 0.0;  ///< largest eigenvalue of Λ⁻¹
  Eigen::SelfAdjointEigenSolver<Matrix6> eig;  ///< decomposition of Λ⁻¹ (fixed size)
};

/// End-effector dynamics  Λ ẇ + μ + p = F  of frame `frame` (world axes):
///   Λ = (J M⁻¹ Jᵀ)⁻¹,  μ = Λ J M⁻¹ b − Λ J̇ u,  p = Λ J M⁻¹ g,  J̄ = M⁻¹ Jᵀ Λ
/// The inverse is damped near singularities with the explicit parameter λ ≥ 0:
///   Λ⁻¹ = V diag(σᵢ) Vᵀ  →  Λ = V diag(σᵢ / (σᵢ² + λ²)) Vᵀ   (exact for λ = 0)
/// (λ in the units of σ, 1/kg; λ = 1e-3 changes Λ by < 1e-4 relative where σᵢ > 0.1).
/// The dynamically consistent null-space projector is N_J = I − J̄ J; apply its transpose
/// with apply_null_space_transpose. Ref: [RD: 5.3 Task-space dynamic control, 6.1 OSC],
/// [Khatib 1987]. Cost: CRBA-free, M⁻¹ by compute_minverse (O(n²)), no heap allocation.
/// @param frame   frame index (model.frames)
/// @param q,u     (nq), (nv)
/// @param damping λ ≥ 0
/// @return out; data is used as scratch
/// @throws SizeError (sizes; a frame index out of range), DomainError (non-finite, λ < 0)
const TaskSpaceDynamics& compute_task_space_dynamics(const Model& model, Data& data, int frame,
                                                     const Eigen::Ref<const Eigen::VectorXd>& q,
                                                     const Eigen::Ref<const Eigen::VectorXd>& u,
                                                     double damping, TaskSpaceDynamics& out);

/// τ_out = N_Jᵀ τ₀ = τ₀ − Jᵀ (J̄ᵀ τ₀): joint torques that produce no task-space acceleration
/// (J M⁻¹ N_Jᵀ = 0). Uses out.J and out.Jbar_T of the last compute. No heap allocation.
void apply_null_space_transpose(const TaskSpaceDynamics& tsd,
                                const Eigen::Ref<const Eigen::VectorXd>& tau0,
                                Eigen::Ref<Eigen::VectorXd> tau_out);

}  // namespace rodyn
