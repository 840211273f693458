#include "rodyn/kinematics/manipulability.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

#include "rodyn/core/check.hpp"
#include "rodyn/kinematics/jacobian.hpp"

// J = U Σ Vᵀ (m×n), σ_1 ≥ … ≥ σ_p ≥ 0, p = min(m, n); padded σ_{p+1..m} = 0 when n < m.
//   J Jᵀ = U diag(σ²) Uᵀ                            (1)  eigen-decomposition in task space
//   w = √det(J Jᵀ) = Π_{i=1..m} σ_i                 (2)  Yoshikawa's measure
//   velocity ellipsoid  {J u : uᵀu ≤ 1}  = {U Σ y : ‖y‖ ≤ 1}          semi-axes σ_i U_i   (3)
//   force ellipsoid {F : Fᵀ J Jᵀ F ≤ 1} (τ = Jᵀ F, ‖τ‖ ≤ 1)            semi-axes U_i/σ_i   (4)
// Ref: [Yoshikawa 1985], [Siciliano 2009, 3.9].

namespace rodyn {

ManipulabilityReport manipulability(const Eigen::Ref<const Eigen::MatrixXd>& J, double tol) {
  if (J.rows() == 0 || J.cols() == 0)
    throw SizeError("manipulability: J must be non-empty, got " + std::to_string(J.rows()) + "x" +
                    std::to_string(J.cols()));
  check_finite("manipulability: J", J);
  const double inf = std::numeric_limits<double>::infinity();
  ManipulabilityReport r;
  r.m = static_cast<int>(J.rows());
  r.n = static_cast<int>(J.cols());
  const int p = std::min(r.m, r.n);

  // (1): full U (m×m) so that every task-space axis is reported, also when n < m
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullU | Eigen::ComputeFullV);
  r.sigma = Eigen::VectorXd::Zero(r.m);
  r.sigma.head(p) = svd.singularValues();
  r.U = svd.matrixU();
  r.V = svd.matrixV();
  r.sigma_max = r.sigma[0];
  r.sigma_min = r.sigma[r.m - 1];
  r.tolerance = tol >= 0.0 ? tol
                           : static_cast<double>(std::max(r.m, r.n)) *
                                 std::numeric_limits<double>::epsilon() * r.sigma_max;
  r.rank = 0;
  for (int i = 0; i < p; ++i)
    if (r.sigma[i] > r.tolerance) ++r.rank;
  r.singular = r.rank < r.m;

  // (2): product of the m (padded) singular values
  r.manipulability = r.sigma.prod();
  r.condition_number = r.singular ? inf : r.sigma_max / r.sigma_min;
  r.inverse_condition = r.singular ? 0.0 : r.sigma_min / r.sigma_max;

  // (3), (4)
  r.velocity_axis_lengths = r.sigma;
  r.force_axis_lengths.resize(r.m);
  r.velocity_axes = r.U * r.sigma.asDiagonal();
  r.force_axes = r.U;
  for (int i = 0; i < r.m; ++i) {
    const bool zero = r.sigma[i] <= r.tolerance;
    r.force_axis_lengths[i] = zero ? inf : 1.0 / r.sigma[i];
    if (!zero) r.force_axes.col(i) /= r.sigma[i];
  }
  return r;
}

ManipulabilityReport manipulability(const Eigen::Ref<const Eigen::MatrixXd>& J, JacobianRows rows,
                                    double tol) {
  check_size("manipulability: J (rows of a [J_P; J_R] Jacobian)", J.rows(), 6);
  switch (rows) {
    case JacobianRows::Translational: return manipulability(J.topRows(3), tol);
    case JacobianRows::Rotational: return manipulability(J.bottomRows(3), tol);
    case JacobianRows::All: break;
  }
  return manipulability(J, tol);
}

ManipulabilityReport frame_manipulability(const Model& model, const Data& data, int frame,
                                          ReferenceFrame rf, JacobianRows rows, double tol) {
  if (frame < 0 || frame >= static_cast<int>(model.frames.size()))
    throw NameError("frame_manipulability: frame index " + std::to_string(frame) +
                    " out of range [0, " + std::to_string(model.frames.size()) + ")");
  Matrix6X J(6, model.nv);
  frame_jacobian(model, data, frame, rf, J);
  return manipulability(J, rows, tol);
}

}  // namespace rodyn
