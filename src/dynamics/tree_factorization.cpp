// M = Lᵀ D L without fill-in (include/rodyn/dynamics/tree_factorization.hpp).
//   factor      LᵀDL in place over the upper triangle (internal/ltdl_kernel.hpp)       (1)
//   Lᵀ y = x    leaves to root: y_k = x_k − Σ_{j: k ∈ anc(j)} L_jk y_j, i.e. for k = nv−1 … 0,
//               x_i −= L_ki x_k for i ∈ anc(k)                                          (2)
//   L y = x     root to leaves: y_k = x_k − Σ_{i ∈ anc(k)} L_ki y_i                     (3)
//   M⁻¹ = L⁻¹ D⁻¹ L⁻ᵀ = Bᵀ B,  B = D^{-½} L⁻ᵀ                                           (4)
//   X Bᵀ = X L⁻¹ D^{-½}: z L = x, i.e. for k = nv−1 … 0, z_i −= L_ki z_k for i ∈ anc(k) (5)
//   G = J M⁻¹ Jᵀ = Z Zᵀ,  Z = J Bᵀ                                                       (6)
// Ref: [Featherstone 2005], [RBDA 6.5, Table 6.3].
#include "rodyn/dynamics/tree_factorization.hpp"

#include <cmath>

#include "dynamics/internal/ltdl_kernel.hpp"

namespace rodyn {

namespace {

// (2) in place over one column
inline void solve_lt(const std::vector<int>& parent, const Eigen::MatrixXd& U, double* x) {
  for (int k = static_cast<int>(parent.size()) - 1; k >= 0; --k) {
    const double x_k = x[k];
    if (x_k == 0.0) continue;  // off the column's support: nothing to pass to the ancestors
    const double* const L_k = U.data() + static_cast<std::ptrdiff_t>(k) * U.rows();
    for (int i = parent[k]; i >= 0; i = parent[i]) x[i] -= L_k[i] * x_k;
  }
}

// (3) in place
inline void solve_l(const std::vector<int>& parent, const Eigen::MatrixXd& U, double* x) {
  const int nv = static_cast<int>(parent.size());
  for (int k = 0; k < nv; ++k) {
    const double* const L_k = U.data() + static_cast<std::ptrdiff_t>(k) * nv;
    double s = x[k];
    for (int i = parent[k]; i >= 0; i = parent[i]) s -= L_k[i] * x[i];
    x[k] = s;
  }
}

}  // namespace

TreeFactorization::TreeFactorization(const Model& model)
    : parent_(model.dof_parent),
      chain_(internal::leading_chain(model.dof_parent)),
      U_(Eigen::MatrixXd::Zero(model.nv, model.nv)),
      d_inv_(Eigen::VectorXd::Zero(model.nv)),
      d_inv_sqrt_(Eigen::VectorXd::Zero(model.nv)) {}

bool TreeFactorization::compute(const Eigen::MatrixXd& M) {
  const int n = nv();
  U_ = M;  // the upper triangle is factored in place; the lower one is not read
  d_inv_ = M.diagonal();
  // (1)
  singular_ = internal::ltdl_in_place(parent_, chain_, U_.data(), d_inv_.data());
  if (singular_ >= 0) return false;
  for (int k = 0; k < n; ++k) d_inv_sqrt_[k] = std::sqrt(d_inv_[k]);
  return true;
}

void TreeFactorization::solve_in_place(Eigen::Ref<Eigen::VectorXd> x) const {
  solve_lt(parent_, U_, x.data());
  x.array() *= d_inv_.array();
  solve_l(parent_, U_, x.data());
}

namespace {

// The rows [r0, r1) outside which column x (rows entries) is zero; r0 == r1 when it is zero.
inline void nonzero_rows(const double* x, Eigen::Index rows, Eigen::Index& r0, Eigen::Index& r1) {
  r0 = 0;
  r1 = rows;
  while (r0 < r1 && x[r0] == 0.0) ++r0;
  while (r1 > r0 && x[r1 - 1] == 0.0) --r1;
}

}  // namespace

// (5): z L = x for each row x of X, leaves to root over the columns, each column's update on
// the rows it reaches only (a foot's leg columns reach that foot's rows)
void TreeFactorization::right_apply_Bt(Eigen::Ref<Eigen::MatrixXd> X) const {
  const int n = nv();
  const Eigen::Index rows = X.rows(), stride = X.outerStride();
  double* const x = X.data();
  for (int k = n - 1; k >= 0; --k) {
    if (parent_[k] < 0) continue;
    const double* const x_k = x + k * stride;
    Eigen::Index r0, r1;
    nonzero_rows(x_k, rows, r0, r1);
    if (r0 == r1) continue;  // no row reaches k: nothing to pass on
    const double* const L_k = U_.data() + static_cast<std::ptrdiff_t>(k) * n;
    for (int i = parent_[k]; i >= 0; i = parent_[i]) {
      const double l = L_k[i];
      double* const x_i = x + i * stride;
      for (Eigen::Index r = r0; r < r1; ++r) x_i[r] -= l * x_k[r];
    }
  }
  for (int k = 0; k < n; ++k) {
    double* const x_k = x + k * stride;
    const double s = d_inv_sqrt_[k];
    for (Eigen::Index r = 0; r < rows; ++r) x_k[r] *= s;
  }
}

// (6): G = Σ_c z_c z_cᵀ over the columns of Z, each on the rows it reaches (lower triangle,
// then mirrored)
void TreeFactorization::delassus(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                 Eigen::Ref<Eigen::MatrixXd> Z,
                                 Eigen::Ref<Eigen::MatrixXd> G) const {
  Z = J;
  right_apply_Bt(Z);
  const Eigen::Index m = Z.rows(), stride = Z.outerStride();
  G.setZero();
  for (int c = 0; c < nv(); ++c) {
    const double* const z = Z.data() + c * stride;
    Eigen::Index r0, r1;
    nonzero_rows(z, m, r0, r1);
    for (Eigen::Index j = r0; j < r1; ++j) {
      const double z_j = z[j];
      if (z_j == 0.0) continue;
      double* const g_j = G.data() + j * G.outerStride();
      for (Eigen::Index i = j; i < r1; ++i) g_j[i] += z[i] * z_j;
    }
  }
  G.triangularView<Eigen::StrictlyUpper>() = G.transpose();
}

void TreeFactorization::apply_Bt(Eigen::Ref<Eigen::VectorXd> x) const {
  x.array() *= d_inv_sqrt_.array();
  solve_l(parent_, U_, x.data());
}

}  // namespace rodyn
