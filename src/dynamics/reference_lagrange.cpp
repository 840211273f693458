// Lagrange's equations with forward-mode automatic differentiation (reference formulation,
// clarity first; fixed base, u = q̇).
//   projected kinematics, templated on the scalar X (double or nested Dual):
//     C_IBᵢ = C_IBλ C_λJ Rot(a, qᵢ),  r_IBᵢ = r_IBλ + C_IBλ r_λJ            (revolute)
//     C_IBᵢ = C_IBλ C_λJ,             r_IBᵢ = r_IBλ + C_IBλ (r_λJ + C_λJ a qᵢ) (prismatic)
//     r_Cᵢ = r_IBᵢ + C_IBᵢ cᵢ                                                    (1)
//   velocities as directional derivatives (q + q̇ ε):  ṙ_Cᵢ = ∂_ε r_Cᵢ,
//     S(B_ωᵢ) = C_IBᵢᵀ ∂_ε C_IBᵢ                                               (2)
//   T = Σᵢ ½ mᵢ ṙ_Cᵢ·ṙ_Cᵢ + ½ B_ωᵢᵀ Θ_Cᵢ B_ωᵢ,   U = −Σᵢ mᵢ I_gᵀ r_Cᵢ             (3)
//   M_jj = 2 T(e_j),  M_jk = T(e_j + e_k) − T(e_j) − T(e_k)   (T quadratic in q̇)  (4)
//   ∂M/∂q_l, g_l = ∂U/∂q_l: the same code with q + e_l ε (a second Dual level)     (5)
//   c_jkl = ½ (∂M_jk/∂q_l + ∂M_jl/∂q_k − ∂M_kl/∂q_j),  C_jk = Σ_l c_jkl q̇_l       (6)
// Ref: [RD: 3.1], [Spong, Hutchinson, Vidyasagar 2006, 7.3].
#include "rodyn/dynamics/reference/lagrange.hpp"

#include <array>
#include <string>

#include "rodyn/core/check.hpp"
#include "rodyn/dynamics/reference/dual.hpp"

namespace rodyn {

namespace {

template <typename X>
using Vec = std::array<X, 3>;
template <typename X>
using Mat = std::array<std::array<X, 3>, 3>;

template <typename X>
Vec<X> lift(const Vector3& v) {
  return {X(v[0]), X(v[1]), X(v[2])};
}
template <typename X>
Mat<X> lift(const Matrix3& A) {
  Mat<X> B;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) B[r][c] = X(A(r, c));
  return B;
}
template <typename X>
Mat<X> mul(const Mat<X>& A, const Mat<X>& B) {
  Mat<X> P;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) P[r][c] = A[r][0] * B[0][c] + A[r][1] * B[1][c] + A[r][2] * B[2][c];
  return P;
}
template <typename X>
Vec<X> mul(const Mat<X>& A, const Vec<X>& v) {
  Vec<X> w;
  for (int r = 0; r < 3; ++r) w[r] = A[r][0] * v[0] + A[r][1] * v[1] + A[r][2] * v[2];
  return w;
}
template <typename X>
Vec<X> add(const Vec<X>& a, const Vec<X>& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
template <typename X>
Vec<X> scale(const Vec<X>& a, const X& s) {
  return {a[0] * s, a[1] * s, a[2] * s};
}

/// Rot(a, θ) = cos θ 1 + sin θ S(a) + (1 − cos θ) a aᵀ  (Rodrigues)
template <typename X>
Mat<X> axis_rotation(const Vector3& a, const X& theta) {
  using std::cos;
  using std::sin;
  const X c = cos(theta), s = sin(theta), t = X(1.0) - c;
  Mat<X> R;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) R[r][k] = t * X(a[r] * a[k]) + (r == k ? c : X(0.0));
  R[0][1] -= s * X(a[2]);
  R[0][2] += s * X(a[1]);
  R[1][0] += s * X(a[2]);
  R[1][2] -= s * X(a[0]);
  R[2][0] -= s * X(a[1]);
  R[2][1] += s * X(a[0]);
  return R;
}

/// (1): body rotations C_IBᵢ and CoM positions r_Cᵢ as functions of q.
template <typename X>
void projected_kinematics(const Model& model, const std::vector<X>& q, std::vector<Mat<X>>& C,
                          std::vector<Vec<X>>& r_C) {
  std::vector<Vec<X>> r(model.nbodies);
  C.resize(model.nbodies);
  r_C.resize(model.nbodies);
  C[0] = lift<X>(Matrix3(Matrix3::Identity()));
  r[0] = lift<X>(Vector3(Vector3::Zero()));
  for (int i = 1; i < model.nbodies; ++i) {
    const int p = model.parent[i];
    const Transform& T0 = model.T_parent_joint[i];
    const Mat<X> C_IJ = mul(C[p], lift<X>(T0.C));
    const Vec<X> r_IJ = add(r[p], mul(C[p], lift<X>(T0.r)));
    const X& qi = q[model.idx_q[i]];
    if (model.joint_type[i] == JointType::Prismatic) {
      C[i] = C_IJ;
      r[i] = add(r_IJ, mul(C_IJ, scale(lift<X>(model.joint_axis[i]), qi)));
    } else {
      C[i] = mul(C_IJ, axis_rotation(model.joint_axis[i], qi));
      r[i] = r_IJ;
    }
    r_C[i] = add(r[i], mul(C[i], lift<X>(model.inertia[i].com())));
  }
}

/// (2), (3): T(q, q̇) with q of scalar S (double or Dual<double>) and q̇ of doubles.
template <typename S>
S kinetic_energy_at(const Model& model, const std::vector<S>& q, const Eigen::VectorXd& qd) {
  using D = Dual<S>;
  std::vector<D> qD(q.size());
  for (std::size_t j = 0; j < q.size(); ++j) qD[j] = D(q[j], S(qd[static_cast<Eigen::Index>(j)]));
  std::vector<Mat<D>> C;
  std::vector<Vec<D>> r_C;
  projected_kinematics(model, qD, C, r_C);
  S T(0.0);
  for (int i = 1; i < model.nbodies; ++i) {
    const SpatialInertia& I = model.inertia[i];
    const Matrix3 Theta = I.inertia_com();
    // ṙ_C and S(B_ω) = Cᵀ Ċ
    S v2(0.0);
    for (int k = 0; k < 3; ++k) v2 += r_C[i][k].b * r_C[i][k].b;
    Mat<S> W;
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c) {
        W[a][c] = S(0.0);
        for (int k = 0; k < 3; ++k) W[a][c] += C[i][k][a].a * C[i][k][c].b;
      }
    const Vec<S> w = {S(0.5) * (W[2][1] - W[1][2]), S(0.5) * (W[0][2] - W[2][0]),
                      S(0.5) * (W[1][0] - W[0][1])};
    S wTw(0.0);
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c) wTw += w[a] * S(Theta(a, c)) * w[c];
    T += S(0.5 * I.mass()) * v2 + S(0.5) * wTw;
  }
  return T;
}

/// (3): U(q).
template <typename S>
S potential_energy_at(const Model& model, const std::vector<S>& q) {
  std::vector<Mat<S>> C;
  std::vector<Vec<S>> r_C;
  projected_kinematics(model, q, C, r_C);
  S U(0.0);
  for (int i = 1; i < model.nbodies; ++i)
    for (int k = 0; k < 3; ++k) U -= S(model.inertia[i].mass() * model.gravity[k]) * r_C[i][k];
  return U;
}

/// (4): M(q) by polarization of T.
template <typename S>
std::vector<std::vector<S>> mass_matrix_at(const Model& model, const std::vector<S>& q) {
  const int n = model.nv;
  std::vector<S> Tj(n);
  std::vector<std::vector<S>> M(n, std::vector<S>(n));
  for (int j = 0; j < n; ++j) {
    Tj[j] = kinetic_energy_at(model, q, Eigen::VectorXd::Unit(n, j));
    M[j][j] = S(2.0) * Tj[j];
  }
  for (int j = 0; j < n; ++j)
    for (int k = j + 1; k < n; ++k) {
      const Eigen::VectorXd e = Eigen::VectorXd::Unit(n, j) + Eigen::VectorXd::Unit(n, k);
      M[j][k] = kinetic_energy_at(model, q, e) - Tj[j] - Tj[k];
      M[k][j] = M[j][k];
    }
  return M;
}

}  // namespace

LagrangeTerms lagrange(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& u) {
  for (int i = 1; i < model.nbodies; ++i)
    if (model.joint_type[i] == JointType::FreeFlyer)
      throw ModelError("lagrange: model '" + model.name +
                       "' has a floating base; the Lagrange reference handles fixed-base trees "
                       "only (use projected_newton_euler)");
  check_vector("q", q, model.nq);
  check_vector("u", u, model.nv);
  const int n = model.nv;
  const Eigen::VectorXd qd = u;
  LagrangeTerms out;
  const std::vector<double> q0(q.data(), q.data() + n);
  out.T = kinetic_energy_at(model, q0, qd);
  out.U = potential_energy_at(model, q0);
  // (4)
  const std::vector<std::vector<double>> M = mass_matrix_at(model, q0);
  out.M.resize(n, n);
  for (int j = 0; j < n; ++j)
    for (int k = 0; k < n; ++k) out.M(j, k) = M[j][k];
  // (5)
  using D = Dual<double>;
  out.g.resize(n);
  out.dM.assign(n, Eigen::MatrixXd(n, n));
  for (int l = 0; l < n; ++l) {
    std::vector<D> ql(n);
    for (int j = 0; j < n; ++j) ql[j] = D(q0[j], j == l ? 1.0 : 0.0);
    out.g[l] = potential_energy_at(model, ql).b;
    const std::vector<std::vector<D>> Ml = mass_matrix_at(model, ql);
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) out.dM[l](j, k) = Ml[j][k].b;
  }
  // (6)
  out.C = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < n; ++j)
    for (int k = 0; k < n; ++k)
      for (int l = 0; l < n; ++l)
        out.C(j, k) += 0.5 * (out.dM[l](j, k) + out.dM[k](j, l) - out.dM[j](k, l)) * u[l];
  out.b = out.C * u;
  return out;
}

}  // namespace rodyn
