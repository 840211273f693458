#pragma once
/// Least-squares identification of the base (identifiable) inertial parameters from
/// stacked regressor samples τ_k = Y_k θ (see regressor.hpp).

#include <vector>

#include <Eigen/Core>

namespace rodyn {

/// Rank decision of the pivoted QR:  |R_jj| > rank_tolerance · |R_00|  counts as independent.
/// The default 1e-8 separates structurally dependent columns (|R_jj|/|R_00| at round-off,
/// ~1e-15) from weakly excited ones; raise it for noisy or poorly exciting data.
struct IdentificationSettings {
  double rank_tolerance = 1e-8;
};

/// Result of identify_base_parameters. With W = [Y_1; …; Y_N] (N·nv × p) and its pivoted QR
/// W P = Q [R11 R12; 0 0] (R11 r×r), the base parameters are
///   θ_B = K θ,   K = [1  R11⁻¹ R12] Pᵀ   (r × p)
/// so that W θ = W_B θ_B for every θ, with W_B = the r independent columns of W.
struct IdentificationResult {
  int rank = 0;                   ///< r, number of base parameters
  int num_parameters = 0;         ///< p, standard parameters (10 per body)
  std::vector<int> base_columns;  ///< r indices into θ of the independent columns (pivot order)
  Eigen::MatrixXd base_map;       ///< K (r × p): θ_B = K θ (entries below 1e-12 set to 0)
  Eigen::VectorXd theta_base;     ///< identified θ_B (r)
  double residual_norm = 0.0;     ///< ‖W_B θ_B − τ‖₂
  double residual_rms = 0.0;      ///< ‖W_B θ_B − τ‖₂ / √(N·nv)
  double condition_number = 0.0;  ///< σ_max / σ_min of W_B

  /// Predicted torques τ = Y_B θ_B = Y.cols(base_columns) θ_B for a new regressor Y (m × p).
  Eigen::VectorXd predict(const Eigen::Ref<const Eigen::MatrixXd>& Y) const;
};

/// Base parameters by QR with column pivoting of the stacked regressor, then least squares
///   θ_B = argmin ‖W_B θ_B − τ‖₂ = R11⁻¹ (Qᵀ τ)_{1..r}
/// Ref: [Gautier 1991, "Numerical calculation of the base inertial parameters of robots"],
/// [RD: 3.5 parameter identification]. Allocates (setup-time code).
/// @param W    stacked regressor (rows × p), rows ≥ 1
/// @param tau  stacked measured torques (rows)
/// @throws SizeError (rows of W ≠ size of tau, empty W), DomainError (non-finite data, or
///         no excited parameter at all: W = 0)
IdentificationResult identify_base_parameters(const Eigen::Ref<const Eigen::MatrixXd>& W,
                                              const Eigen::Ref<const Eigen::VectorXd>& tau,
                                              const IdentificationSettings& settings = {});

/// The same from samples (Y_k, τ_k), stacked in order.
/// @throws SizeError (different counts, or column counts differing between samples)
IdentificationResult identify_base_parameters(const std::vector<Eigen::MatrixXd>& Y,
                                              const std::vector<Eigen::VectorXd>& tau,
                                              const IdentificationSettings& settings = {});

}  // namespace rodyn
