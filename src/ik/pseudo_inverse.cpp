// Generalized inverses by SVD.
//   J = U Σ Vᵀ (thin),  J⁺ = V Σ⁺ Uᵀ,  J⁺_λ = V diag(σ/(σ²+λ²)) Uᵀ  = Jᵀ(JJᵀ + λ²I)⁻¹     (1)
//   weighted (joint space, W = L Lᵀ):  u = L⁻ᵀ z,  min ‖z‖ s.t. (J L⁻ᵀ) z = w
//     ⇒ J⁺_W = L⁻ᵀ (J L⁻ᵀ)⁺   (= W⁻¹Jᵀ(JW⁻¹Jᵀ)⁻¹ for full row rank)                      (2)
//   weighted (task space):  ‖W^{1/2}(w − Ju)‖² = ‖Lᵀ(w − Ju)‖²
//     ⇒ J⁺ᵂ = (Lᵀ J)⁺ Lᵀ      (= (JᵀWJ)⁻¹JᵀW for full column rank)                     (3)
// Ref: [Golub & Van Loan 2013, 5.5], [Siciliano 2009, 3.5], [Maciejewski & Klein 1988].

#include "rodyn/ik/pseudo_inverse.hpp"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <cmath>
#include <string>

#include "rodyn/core/check.hpp"
#include "rodyn/core/error.hpp"

namespace rodyn {
namespace {

// Σ⁺-type filter applied to the singular values: f(σ) = σ/(σ² + λ²) for σ > cutoff.
Eigen::MatrixXd svd_inverse(const Eigen::Ref<const Eigen::MatrixXd>& J, double rank_tol,
                            bool damped, const Damping& damping, PinvInfo* info) {
  const Eigen::Index m = J.rows(), n = J.cols();
  Eigen::MatrixXd X = Eigen::MatrixXd::Zero(n, m);
  PinvInfo inf;
  if (m == 0 || n == 0) {
    if (info) *info = inf;
    return X;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const auto& s = svd.singularValues();
  const Eigen::Index p = s.size();
  inf.sigma_max = s[0];
  inf.sigma_min = s[p - 1];
  const double cutoff = rank_tol * inf.sigma_max;
  double lambda = 0.0;
  for (Eigen::Index i = 0; i < p; ++i)
    if (s[i] > cutoff && s[i] > 0.0) ++inf.rank;
  if (inf.rank > 0) inf.sigma_min_nonzero = s[inf.rank - 1];
  if (damped) lambda = damping_lambda(damping, inf.sigma_min_nonzero);
  inf.lambda = lambda;
  Eigen::VectorXd f = Eigen::VectorXd::Zero(p);
  for (Eigen::Index i = 0; i < inf.rank; ++i) f[i] = s[i] / (s[i] * s[i] + lambda * lambda);
  X.noalias() = svd.matrixV() * f.asDiagonal() * svd.matrixU().transpose();
  if (info) *info = inf;
  return X;
}

void check_tol(double rank_tol) {
  if (!(rank_tol >= 0.0) || !std::isfinite(rank_tol))
    throw DomainError("rank_tol: expected a finite value >= 0, got " + std::to_string(rank_tol));
}

// W = L Lᵀ with W validated (finite, symmetric, positive definite).
Eigen::MatrixXd cholesky_factor(const char* what, const Eigen::Ref<const Eigen::MatrixXd>& W,
                                Eigen::Index size) {
  check_size((std::string(what) + " rows").c_str(), W.rows(), size);
  check_size((std::string(what) + " cols").c_str(), W.cols(), size);
  check_finite(what, W);
  const double scale = std::max(1.0, W.cwiseAbs().maxCoeff());
  if ((W - W.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale)
    throw DomainError(std::string(what) + ": not symmetric");
  const Eigen::LLT<Eigen::MatrixXd> llt(W);
  if (llt.info() != Eigen::Success)
    throw DomainError(std::string(what) + ": not positive definite");
  return llt.matrixL();
}

}  // namespace

double damping_lambda(const Damping& damping, double sigma_min) {
  switch (damping.mode) {
    case Damping::Mode::Fixed:
      if (!(damping.lambda >= 0.0) || !std::isfinite(damping.lambda))
        throw DomainError("damping.lambda: expected a finite value >= 0");
      return damping.lambda;
    case Damping::Mode::Adaptive: {
      if (!(damping.lambda_max >= 0.0) || !std::isfinite(damping.lambda_max) ||
          !(damping.epsilon > 0.0) || !std::isfinite(damping.epsilon))
        throw DomainError("damping: expected lambda_max >= 0 and epsilon > 0, finite");
      // λ² = λ_max² (1 − (σ_min/ε)²) inside the singular region σ_min < ε, else 0
      if (sigma_min >= damping.epsilon) return 0.0;
      const double r = sigma_min / damping.epsilon;
      return damping.lambda_max * std::sqrt(1.0 - r * r);
    }
  }
  return 0.0;
}

Eigen::MatrixXd pseudo_inverse(const Eigen::Ref<const Eigen::MatrixXd>& J, double rank_tol,
                               PinvInfo* info) {
  check_finite("J", J);
  check_tol(rank_tol);
  return svd_inverse(J, rank_tol, false, Damping{}, info);
}

Eigen::MatrixXd damped_pseudo_inverse(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                      const Damping& damping, double rank_tol, PinvInfo* info) {
  check_finite("J", J);
  check_tol(rank_tol);
  // (1): with λ > 0 every σ > 0 is kept (the filter is bounded by 1/(2λ)); λ = 0 falls back
  // to the Moore–Penrose cutoff.
  const double lambda = damping_lambda(damping, 0.0);  // validates the parameters
  (void)lambda;
  return svd_inverse(J, rank_tol, true, damping, info);
}

Eigen::MatrixXd weighted_pseudo_inverse(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                        const Eigen::Ref<const Eigen::MatrixXd>& W, double rank_tol,
                                        PinvInfo* info) {
  check_finite("J", J);
  check_tol(rank_tol);
  const Eigen::MatrixXd L = cholesky_factor("W", W, J.cols());
  // (2): J L⁻ᵀ = (L⁻¹ Jᵀ)ᵀ
  const Eigen::MatrixXd Linv_Jt = L.triangularView<Eigen::Lower>().solve(J.transpose());
  const Eigen::MatrixXd Z = svd_inverse(Linv_Jt.transpose(), rank_tol, false, Damping{}, info);
  return L.transpose().triangularView<Eigen::Upper>().solve(Z);
}

Eigen::MatrixXd task_weighted_pseudo_inverse(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                             const Eigen::Ref<const Eigen::MatrixXd>& W,
                                             double rank_tol, PinvInfo* info) {
  check_finite("J", J);
  check_tol(rank_tol);
  const Eigen::MatrixXd L = cholesky_factor("W", W, J.rows());
  // (3)
  const Eigen::MatrixXd LtJ = L.transpose() * J;
  return svd_inverse(LtJ, rank_tol, false, Damping{}, info) * L.transpose();
}

Eigen::MatrixXd null_space_projector(const Eigen::Ref<const Eigen::MatrixXd>& J, double rank_tol,
                                     PinvInfo* info) {
  const Eigen::MatrixXd Jp = pseudo_inverse(J, rank_tol, info);
  Eigen::MatrixXd N = -Jp * J;
  N.diagonal().array() += 1.0;
  return N;
}

}  // namespace rodyn
