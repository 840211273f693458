#pragma once
/// The hierarchical-QP whole-body controller's optimization of (u̇, λ, τ), with τ eliminated
/// through the actuated rows of the equations of motion, τ = S (M u̇ + b + g − J_cᵀ λ), so that
/// the variables are x = (u̇, λ):
///   level 0 (hard)  (I − SᵀS)(M u̇ + b + g − J_cᵀ λ) = 0  (the unactuated rows, 6 on a free base)
///                   J_c u̇ + J̇_c u = 0                   (contacts held)
///                   λ_k ∈ the linearized friction cone, nᵀλ_k ≥ f_min (point contacts);
///                   for a sole also its centre of pressure in the sole and |T_z| ≤ μ_z F_z
///                   −τ_max ≤ S (M u̇ + b + g − J_cᵀ λ) ≤ τ_max
///   levels 1 … p     the motion tasks, each level its tasks stacked with their row weights
///   level p + 1      the distribution: λ → 0 (least contact force) or τ → 0 (least torque)
/// solved lexicographically by HierarchicalQp (qp/hierarchical_qp.hpp): a lower level never
/// changes a higher level's optimum. Why τ is eliminated: the problem has the same optima and
/// n_a fewer variables and equality rows (30 instead of 42 variables, 18 instead of 30 hard
/// equalities on ANYmal standing), and the hard level's null space (a QR of its equalities,
/// the dominant cost) is several times cheaper; the torque limits become general rows instead
/// of bounds, and τ stays exact (the actuated rows hold by construction). The cone is the
/// inscribed polygon with `cone_facets` facets (μ cos(π/facets)).
/// Ref: [RD: hierarchical QP with x = (u̇, F_c, τ)], [Kanoun et al. 2011],
/// [Escande, Mansard & Wieber 2014].

#include <vector>

#include "rodyn/contact/contact_data.hpp"
#include "rodyn/contact/rigid_contact.hpp"
#include "rodyn/qp/hierarchical_qp.hpp"
#include "rodyn/wbc/motion_task.hpp"

namespace rodyn {

/// What the last (distribution) level minimizes.
enum class WbcDistribution { LeastContactForce, LeastTorque };

/// Settings of WholeBodyQp.
struct WholeBodyQpSettings {
  int cone_facets = 4;                ///< facets of the linearized cone (≥ 3)
  double mu = 0.6;                    ///< Coulomb μ of every contact (> 0)
  double min_normal_force = 0.0;      ///< f_min ≥ 0, N
  Vector3 normal = Vector3::UnitZ();  ///< contact normal of the point contacts, world axes
  /// Surface contacts: the sole's half extents (x, y) in its frame, which bound the centre of
  /// pressure, and the torsional coefficient μ_z (|T_z| ≤ μ_z F_z); the frame's z is the
  /// sole's normal.
  double sole_half_length = 0.1, sole_half_width = 0.05, torsion_mu = 0.01;
  /// |τ| ≤ tau_max (n_a); empty: the model's effort limits (∞ where none).
  Eigen::VectorXd tau_max;
  WbcDistribution distribution = WbcDistribution::LeastContactForce;
  HqpSettings hqp;
};

/// One priority level of motion tasks (stacked with their row weights).
using TaskLevel = std::vector<const MotionTask*>;

/// The optimization of one control step; holds the hierarchy (warm: its shape is set up once
/// and updated in place while the contact set and the task shapes repeat).
class WholeBodyQp {
 public:
  /// @throws DomainError (bad settings), SizeError (tau_max), ModelError (no floating base)
  WholeBodyQp(const Model& model, const ContactSet& contacts,
              const WholeBodyQpSettings& settings = {});

  /// Solves at the state whose terms are in data (data.M from crba, data.nle = b + g) and
  /// cdata (J_c, J̇_c u from compute_contact_kinematics), with the task levels (highest
  /// first). Returns the HierarchicalQp result (status, per-level residuals, x).
  const HqpResult& solve(const Data& data, const ContactData& cdata,
                         const std::vector<TaskLevel>& levels);

  int nv() const { return nv_; }
  int contact_rows() const { return m_; }
  int actuated() const { return na_; }
  /// Parts of the last solution: u̇ (nv), λ (m, J_c's rows and axes), and τ (n_a) from the
  /// actuated rows of the equations of motion at them.
  Eigen::Ref<const Eigen::VectorXd> du() const { return hqp_.result().x.head(nv_); }
  Eigen::Ref<const Eigen::VectorXd> lambda() const { return hqp_.result().x.segment(nv_, m_); }
  const Eigen::VectorXd& tau() const { return tau_; }
  /// max over the contacts of ‖λ_t‖ / (μ nᵀλ) (point; sole: its force) of the last solution,
  /// and the worst violation of the hard inequalities (cones, CoP, limits), ≥ 0.
  double cone_usage() const;
  double inequality_violation() const;
  /// Wall time of the last solve() (building the levels and the hierarchical solve), s.
  double solve_time() const { return solve_time_; }
  const WholeBodyQpSettings& settings() const { return settings_; }
  const HierarchicalQp& hierarchy() const { return hqp_; }

 private:
  void build_constraints();

  const Model& model_;
  const ContactSet& contacts_;
  WholeBodyQpSettings settings_;
  int nv_ = 0, m_ = 0, na_ = 0, n_ = 0;
  int torque_row_ = 0;  // first torque-limit row of hard_.C
  Eigen::VectorXd tau_;
  HqpLevel hard_;
  std::vector<HqpLevel> levels_;
  HierarchicalQp hqp_;
  bool set_up_ = false;
  double solve_time_ = 0.0;
  std::vector<int> level_rows_;  // the shape the hierarchy was set up for
};

}  // namespace rodyn
