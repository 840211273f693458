// Base-parameter identification.
//   W P = Q R,  R = [R11 R12; 0 R22],  rank r: |R_jj| > tol |R_00|                       (1)
//   dependent columns: W_2 = W_1 β, β = R11⁻¹ R12 (R22 ≈ 0)  ⇒  W θ = W_1 (θ_1 + β θ_2)      (2)
//   θ_B = R11⁻¹ (Qᵀ τ)_{1..r}  (least squares on W_1 = Q_1 R11)                             (3)
// Ref: [Gautier 1991], [Khalil & Dombre 2002, ch. 12].
#include "rodyn/dynamics/identification.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>
#include <string>

#include "rodyn/core/check.hpp"

namespace rodyn {

Eigen::VectorXd IdentificationResult::predict(const Eigen::Ref<const Eigen::MatrixXd>& Y) const {
  check_size("Y (columns)", Y.cols(), num_parameters);
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(Y.rows());
  for (int j = 0; j < rank; ++j) tau += Y.col(base_columns[j]) * theta_base[j];
  return tau;
}

IdentificationResult identify_base_parameters(const Eigen::Ref<const Eigen::MatrixXd>& W,
                                              const Eigen::Ref<const Eigen::VectorXd>& tau,
                                              const IdentificationSettings& settings) {
  if (W.rows() == 0 || W.cols() == 0) throw SizeError("identify_base_parameters: empty regressor");
  check_size("tau (stacked)", tau.size(), W.rows());
  check_finite("W", W);
  check_finite("tau", tau);
  if (!(settings.rank_tolerance > 0.0) || !std::isfinite(settings.rank_tolerance))
    throw DomainError("identify_base_parameters: rank_tolerance must be positive");
  const int p = static_cast<int>(W.cols());
  // (1)
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(W);
  const Eigen::MatrixXd& QR = qr.matrixQR();
  const double r00 = std::abs(QR(0, 0));
  if (!(r00 > 0.0))
    throw DomainError("identify_base_parameters: the regressor is zero (nothing excited)");
  const int kmax = static_cast<int>(std::min(W.rows(), W.cols()));
  int r = 0;
  while (r < kmax && std::abs(QR(r, r)) > settings.rank_tolerance * r00) ++r;

  IdentificationResult res;
  res.rank = r;
  res.num_parameters = p;
  const auto& perm = qr.colsPermutation().indices();
  res.base_columns.resize(r);
  for (int j = 0; j < r; ++j) res.base_columns[j] = perm[j];
  // (2)
  const auto R11 = QR.topLeftCorner(r, r).triangularView<Eigen::Upper>();
  const Eigen::MatrixXd beta = R11.solve(QR.topRightCorner(r, p - r));
  res.base_map = Eigen::MatrixXd::Zero(r, p);
  for (int j = 0; j < r; ++j) res.base_map(j, perm[j]) = 1.0;
  for (int l = 0; l < p - r; ++l)
    for (int j = 0; j < r; ++j)
      res.base_map(j, perm[r + l]) = std::abs(beta(j, l)) < 1e-12 ? 0.0 : beta(j, l);
  // (3)
  const Eigen::VectorXd Qt_tau = qr.householderQ().transpose() * tau;
  res.theta_base = R11.solve(Qt_tau.head(r));
  Eigen::MatrixXd W_B(W.rows(), r);
  for (int j = 0; j < r; ++j) W_B.col(j) = W.col(perm[j]);
  const Eigen::VectorXd e = W_B * res.theta_base - tau;
  res.residual_norm = e.norm();
  res.residual_rms = res.residual_norm / std::sqrt(static_cast<double>(W.rows()));
  const Eigen::VectorXd sv = Eigen::BDCSVD<Eigen::MatrixXd>(W_B).singularValues();
  res.condition_number = sv[0] / sv[r - 1];
  return res;
}

IdentificationResult identify_base_parameters(const std::vector<Eigen::MatrixXd>& Y,
                                              const std::vector<Eigen::VectorXd>& tau,
                                              const IdentificationSettings& settings) {
  if (Y.size() != tau.size())
    throw SizeError("identify_base_parameters: " + std::to_string(Y.size()) + " regressors but " +
                    std::to_string(tau.size()) + " torque samples");
  if (Y.empty()) throw SizeError("identify_base_parameters: no samples");
  Eigen::Index rows = 0;
  for (std::size_t k = 0; k < Y.size(); ++k) {
    check_size("Y[k] (columns)", Y[k].cols(), Y[0].cols());
    check_size("tau[k]", tau[k].size(), Y[k].rows());
    rows += Y[k].rows();
  }
  Eigen::MatrixXd W(rows, Y[0].cols());
  Eigen::VectorXd t(rows);
  Eigen::Index row = 0;
  for (std::size_t k = 0; k < Y.size(); ++k) {
    W.middleRows(row, Y[k].rows()) = Y[k];
    t.segment(row, Y[k].rows()) = tau[k];
    row += Y[k].rows();
  }
  return identify_base_parameters(W, t, settings);
}

}  // namespace rodyn
