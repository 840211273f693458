#pragma once
/// Singularity and manipulability analysis of a Jacobian: singular values, rank, Yoshikawa's
/// manipulability, condition number, velocity and force ellipsoids.

#include <Eigen/Core>

#include "rodyn/kinematics/frames.hpp"
#include "rodyn/model/data.hpp"
#include "rodyn/model/model.hpp"

namespace rodyn {

/// Rows of a 6×n geometric Jacobian J = [J_P; J_R] to analyse.
enum class JacobianRows {
  All,            ///< all 6 rows [J_P; J_R]
  Translational,  ///< J_P (rows 0..2)
  Rotational      ///< J_R (rows 3..5)
};

/// Result of manipulability(): the SVD J = U Σ Vᵀ of an m×n Jacobian read in task space (m).
/// The task-space ellipsoids live in ℝᵐ and have m semi-axes, so the singular values are
/// padded with zeros when n < m (J Jᵀ then has m − n zero eigenvalues).
struct ManipulabilityReport {
  int m = 0;                      ///< task dimension (rows of J)
  int n = 0;                      ///< joint dimension (columns of J)
  Eigen::VectorXd sigma;          ///< (m) σ_1 ≥ … ≥ σ_m ≥ 0, zero-padded beyond min(m, n)
  Eigen::MatrixXd U;              ///< (m×m) left singular vectors: ellipsoid axis directions
  Eigen::MatrixXd V;              ///< (n×n) right singular vectors (joint-space directions)
  double tolerance = 0.0;         ///< σ_i ≤ tolerance counts as zero
  int rank = 0;                   ///< numerical rank: #{σ_i > tolerance}
  bool singular = false;          ///< rank < m (J cannot produce every task velocity)
  double sigma_max = 0.0;         ///< σ_1
  double sigma_min = 0.0;         ///< σ_m (0 when n < m)
  double manipulability = 0.0;    ///< w = √det(J Jᵀ) = Π_{i≤m} σ_i
  double condition_number = 0.0;  ///< κ = σ_max / σ_min; +∞ when singular
  double inverse_condition = 0.0;  ///< 1/κ = σ_min / σ_max ∈ [0, 1]; 0 when singular
  /// (m×m) velocity ellipsoid {J u : ‖u‖ ≤ 1}: semi-axis i is U_i σ_i.
  Eigen::MatrixXd velocity_axes;
  /// (m×m) force ellipsoid {F : ‖Jᵀ F‖ ≤ 1}: semi-axis i is U_i / σ_i. Along a singular
  /// direction (σ_i ≤ tolerance) the ellipsoid is unbounded: the column holds the unit
  /// direction U_i and force_axis_lengths(i) = +∞.
  Eigen::MatrixXd force_axes;
  Eigen::VectorXd velocity_axis_lengths;  ///< (m) σ_i
  Eigen::VectorXd force_axis_lengths;     ///< (m) 1/σ_i, +∞ where σ_i ≤ tolerance
};

/// Singular-value analysis of any m×n Jacobian (m, n ≥ 1):
///   J = U Σ Vᵀ,  w = √det(J Jᵀ) = Π σ_i,  κ = σ_max/σ_min,  rank = #{σ_i > tol}
/// Velocity ellipsoid: ẋ = J u, ‖u‖ ≤ 1 → semi-axes σ_i U_i; force ellipsoid: τ = Jᵀ F,
/// ‖τ‖ ≤ 1 → semi-axes U_i/σ_i (duality: a direction of high velocity gain has low force gain).
/// Ref: [RD: 2.5 singularities], [Yoshikawa 1985], [Siciliano 2009, 3.9].
/// @param J    (m×n) any Jacobian, e.g. a translational 3×n block
/// @param tol  rank tolerance; negative (default) = max(m, n) · ε · σ_max (NumPy's matrix_rank)
/// Allocates the report (not a hot-path algorithm).
/// @throws SizeError if J is empty; DomainError if J is not finite
ManipulabilityReport manipulability(const Eigen::Ref<const Eigen::MatrixXd>& J, double tol = -1.0);

/// manipulability() of a row block of a 6×n geometric Jacobian [J_P; J_R].
///   J_sel = J_P, J_R or J
/// Ref: [RD: 2.5]. @throws SizeError unless J has 6 rows; as manipulability() otherwise.
ManipulabilityReport manipulability(const Eigen::Ref<const Eigen::MatrixXd>& J, JacobianRows rows,
                                    double tol = -1.0);

/// manipulability() of frame F's geometric Jacobian in `rf` axes (rows selected by `rows`).
/// The singular values do not depend on rf (a rotation of the rows), the U directions do.
///   J = frame_jacobian(F, rf) rows
/// Ref: [RD: 2.5]. Needs compute_joint_jacobians(q) first.
/// @throws StateError if the Jacobians were not computed; NameError for a bad frame index
ManipulabilityReport frame_manipulability(const Model& model, const Data& data, int frame,
                                          ReferenceFrame rf = ReferenceFrame::World,
                                          JacobianRows rows = JacobianRows::All, double tol = -1.0);

}  // namespace rodyn
