// The frictional contact solver on the Delassus operator
// (include/rodyn/contact/frictional_contact_solver.hpp).
//
// Contact i of nc, axes [t1, t2, n]; blocks of 3 rows: p_i, σ_i, c_i, G_ij (3×3).
//   σ = G p + c                                                                     (1)
//   σ̃_i = σ_i + [0, 0, μ_i φ(σ_t,i)],  φ = ‖·‖₂ (Coulomb) or ‖·‖₁ (pyramid)          (2)
//   K_μ ∋ p_i ⊥ σ̃_i ∈ K*_μ   ⇔   p_i = Π_K(p_i − σ̃_i / g)  for any g > 0              (3)
// (3) is Moreau's decomposition x = Π_K(x) + Π_{−K*}(x) applied to x = p_i − σ̃_i/g.
// Its residual in velocity units, with g_i = tr(G_ii)/3, is the stopping test of both methods:
//   r = max_i g_i ‖p_i − Π_K(p_i − σ̃_i / g_i)‖₂                                     (4)
// Projected Gauss–Seidel, block i with the others fixed (b_i = σ_i − G_ii p_i):
//   p_n ← max(0, p_n − σ_n/W_nn),  p_t ← Π_{D(μ p_n)}(p_t − σ_t/λ_max(W_tt)),  W = G_ii  (5)
// repeated on the 3×3 problem, then relaxed  p_i ← Π_K(p_i + ω (p_i,local − p_i)).
// The fixed point of (5) is  0 ≤ p_n ⊥ σ_n ≥ 0  and  p_t = Π_{D(μ p_n)}(p_t − α σ_t), i.e.
// stick (σ_t = 0 in the disc) or slide (on its rim, opposite σ_t): the Coulomb law (NCP).
// ADMM on  min_{p ∈ K} ½ pᵀGp + (c + s)ᵀp  split as λ = z ∈ K (dual y, penalty ρ, prox η):
//   (G + (ρ + η) I) λ = ρ z + η λ⁻ − y − c − s                                      (6)
//   λ̂ = ω λ + (1 − ω) z,  z = Π_K(λ̂ + y/ρ),  y ← y + ρ (λ̂ − z)                      (7)
//   σ = G z + c,  s_i = [0, 0, μ_i φ(σ_t,i)]                                          (8)
// At a fixed point λ = z, y = −(G z + c + s) = −σ̃ and z = Π_K(z − σ̃/ρ): (3).
// Residual balancing [Boyd et al. 2011, 3.4.1]: primal r_p = ḡ‖λ − z‖∞, dual r_d = ρ‖z − z⁻‖∞.
// Ref: [De Saxcé & Feng 1998], [Jourdan, Alart & Jean 1998], [Le Lidec et al. 2024].
#include "rodyn/contact/frictional_contact_solver.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "rodyn/core/check.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/core/format.hpp"

namespace rodyn {

const char* to_string(FrictionCone cone) {
  switch (cone) {
    case FrictionCone::Coulomb: return "coulomb";
    case FrictionCone::Pyramid: return "pyramid";
  }
  return "?";
}

const char* to_string(ContactSolverMethod method) {
  switch (method) {
    case ContactSolverMethod::ProjectedGaussSeidel: return "projected_gauss_seidel";
    case ContactSolverMethod::Admm: return "admm";
  }
  return "?";
}

Vector3 project_to_cone(const Vector3& x, double mu) {
  const double t = x.head<2>().norm();
  const double xn = x(2);
  if (t <= mu * xn) return x;                 // inside K_μ
  if (mu * t <= -xn) return Vector3::Zero();  // inside the polar cone −K*_μ
  // onto the boundary ray through x_t (t > 0 here: t = 0 met one of the cases above)
  const double pn = (xn + mu * t) / (1.0 + mu * mu);
  Vector3 p;
  p.head<2>() = (mu * pn / t) * x.head<2>();
  p(2) = pn;
  return p;
}

Vector3 project_to_pyramid(const Vector3& x, double mu) {
  const double xn = x(2);
  if (mu == 0.0) return Vector3(0.0, 0.0, std::max(xn, 0.0));
  // f(p_n) = (x_n − p_n)² + Σ_k max(0, u_k − μ p_n)², u_1 ≥ u_2 the sorted |x_tk|; f is convex
  // with breakpoints u_2/μ ≤ u_1/μ. Stationary point of each piece, from the outer one in:
  const double u1 = std::max(std::abs(x(0)), std::abs(x(1)));
  const double u2 = std::min(std::abs(x(0)), std::abs(x(1)));
  double pn = xn;      // no tangential clamp active
  if (pn < u1 / mu) {  // the larger component clamped
    pn = (xn + mu * u1) / (1.0 + mu * mu);
    if (pn < u2 / mu)  // both clamped
      pn = (xn + mu * (u1 + u2)) / (1.0 + 2.0 * mu * mu);
  }
  pn = std::max(pn, 0.0);
  const double r = mu * pn;
  return Vector3(std::clamp(x(0), -r, r), std::clamp(x(1), -r, r), pn);
}

Vector3 project_to_friction_cone(const Vector3& x, double mu, FrictionCone cone) {
  return cone == FrictionCone::Coulomb ? project_to_cone(x, mu) : project_to_pyramid(x, mu);
}

namespace {

// φ(σ_t) of (2): the dissipation μ φ(σ_t) = max_{p_t ∈ D(μ)} −p_tᵀσ_t per unit p_n.
inline double tangential_norm(const Vector3& sigma, FrictionCone cone) {
  return cone == FrictionCone::Coulomb ? sigma.head<2>().norm()
                                       : std::abs(sigma(0)) + std::abs(sigma(1));
}

// σ̃ of (2).
inline Vector3 de_saxce(const Vector3& sigma, double mu, FrictionCone cone) {
  Vector3 st = sigma;
  st(2) += mu * tangential_norm(sigma, cone);
  return st;
}

// One contact's term of (4).
inline double contact_residual(const Vector3& p, const Vector3& sigma, double mu, double g,
                               FrictionCone cone) {
  const Vector3 st = de_saxce(sigma, mu, cone);
  return g * (p - project_to_friction_cone(p - st / g, mu, cone)).norm();
}

// (4) over all contacts.
double residual(const Eigen::Ref<const Eigen::VectorXd>& p,
                const Eigen::Ref<const Eigen::VectorXd>& sigma,
                const Eigen::Ref<const Eigen::VectorXd>& mu,
                const Eigen::Ref<const Eigen::VectorXd>& scale, FrictionCone cone) {
  double r = 0.0;
  for (Eigen::Index i = 0; i < mu.size(); ++i)
    r = std::max(r, contact_residual(p.segment<3>(3 * i), sigma.segment<3>(3 * i), mu(i), scale(i),
                                     cone));
  return r;
}

// Every criterion of ContactAccuracy on (p, σ).
void evaluate_accuracy(const Eigen::Ref<const Eigen::VectorXd>& p,
                       const Eigen::Ref<const Eigen::VectorXd>& sigma,
                       const Eigen::Ref<const Eigen::VectorXd>& mu,
                       const Eigen::Ref<const Eigen::VectorXd>& scale, FrictionCone cone,
                       ContactAccuracy& a) {
  a.signorini = a.complementarity = a.cone_violation = a.dual_violation = a.residual = 0.0;
  for (Eigen::Index i = 0; i < mu.size(); ++i) {
    const Vector3 pi = p.segment<3>(3 * i);
    const Vector3 si = sigma.segment<3>(3 * i);
    const Vector3 st = de_saxce(si, mu(i), cone);
    const double pt = cone == FrictionCone::Coulomb ? pi.head<2>().norm()
                                                    : pi.head<2>().cwiseAbs().maxCoeff();
    a.signorini = std::max(a.signorini, std::abs(std::min(pi(2), si(2))));
    a.complementarity = std::max(a.complementarity, std::abs(pi.dot(st)));
    a.cone_violation = std::max({a.cone_violation, pt - mu(i) * pi(2), -pi(2)});
    a.dual_violation = std::max(a.dual_violation, mu(i) * tangential_norm(si, cone) - st(2));
    a.residual = std::max(a.residual, contact_residual(pi, si, mu(i), scale(i), cone));
  }
}

// g_i = tr(G_ii)/3, raised to 1e-12 · max_j g_j (1 when G = 0) so that 1/g_i stays finite
// for a contact that G cannot move (a zero diagonal block).
void block_scales(const Eigen::Ref<const Eigen::MatrixXd>& G, Eigen::Ref<Eigen::VectorXd> g) {
  double g_max = 0.0;
  for (Eigen::Index i = 0; i < g.size(); ++i) {
    g(i) = G.block<3, 3>(3 * i, 3 * i).trace() / 3.0;
    g_max = std::max(g_max, g(i));
  }
  const double floor = g_max > 0.0 ? 1e-12 * g_max : 1.0;
  for (Eigen::Index i = 0; i < g.size(); ++i) g(i) = std::max(g(i), floor);
}

// Sizes, finiteness and μ ≥ 0 (solve and contact_accuracy).
Eigen::Index check_problem(const Eigen::Ref<const Eigen::MatrixXd>& G,
                           const Eigen::Ref<const Eigen::VectorXd>& c,
                           const Eigen::Ref<const Eigen::VectorXd>& mu,
                           const Eigen::Ref<const Eigen::VectorXd>& p) {
  if (c.size() % 3 != 0)
    throw SizeError("c: expected a length that is a multiple of 3 (3 per contact), got " +
                    std::to_string(c.size()));
  const Eigen::Index n = c.size();
  check_size("G rows", G.rows(), n);
  check_size("G cols", G.cols(), n);
  check_size("mu", mu.size(), n / 3);
  check_size("p", p.size(), n);
  check_finite("G", G);
  check_finite("c", c);
  check_finite("mu", mu);
  check_finite("p", p);
  for (Eigen::Index i = 0; i < mu.size(); ++i)
    if (!(mu(i) >= 0.0))
      throw DomainError("mu: expected a friction coefficient >= 0 at contact " + std::to_string(i) +
                        ", got " + format_number(mu(i)));
  return n;
}

void check_options(const FrictionalContactOptions& o) {
  const auto fail = [](const char* field, const char* expected, double got) {
    throw DomainError(std::string("FrictionalContactOptions.") + field + ": expected " + expected +
                      ", got " + format_number(got));
  };
  if (o.max_iterations < 1) fail("max_iterations", "an integer >= 1", o.max_iterations);
  if (!(o.tolerance > 0.0) || !std::isfinite(o.tolerance))
    fail("tolerance", "a finite value > 0", o.tolerance);
  if (!(o.relaxation > 0.0 && o.relaxation < 2.0))
    fail("relaxation", "a value in (0, 2)", o.relaxation);
  if (o.local_iterations < 1) fail("local_iterations", "an integer >= 1", o.local_iterations);
  if (!(o.rho > 0.0) || !std::isfinite(o.rho)) fail("rho", "a finite value > 0", o.rho);
  if (!(o.proximal >= 0.0) || !std::isfinite(o.proximal))
    fail("proximal", "a finite value >= 0", o.proximal);
  if (!(o.rho_update_ratio > 1.0) || !std::isfinite(o.rho_update_ratio))
    fail("rho_update_ratio", "a finite value > 1", o.rho_update_ratio);
  if (!(o.rho_update_factor > 1.0) || !std::isfinite(o.rho_update_factor))
    fail("rho_update_factor", "a finite value > 1", o.rho_update_factor);
  if (!(o.symmetry_tolerance >= 0.0) || !std::isfinite(o.symmetry_tolerance))
    fail("symmetry_tolerance", "a finite value >= 0", o.symmetry_tolerance);
}

// G symmetric within tol · max|G| and with a non-negative diagonal (necessary for PSD).
void check_delassus(const Eigen::Ref<const Eigen::MatrixXd>& G, double tol) {
  const Eigen::Index n = G.rows();
  if (n == 0) return;
  const double bound = tol * G.cwiseAbs().maxCoeff();
  for (Eigen::Index j = 0; j < n; ++j) {
    if (G(j, j) < 0.0)
      throw DomainError("G: negative diagonal entry G(" + std::to_string(j) + "," +
                        std::to_string(j) + ") = " + format_number(G(j, j)) +
                        " (a Delassus operator is positive semi-definite)");
    for (Eigen::Index i = j + 1; i < n; ++i)
      if (std::abs(G(i, j) - G(j, i)) > bound)
        throw DomainError("G: not symmetric: G(" + std::to_string(i) + "," + std::to_string(j) +
                          ") = " + format_number(G(i, j)) + " but G(" + std::to_string(j) + "," +
                          std::to_string(i) + ") = " + format_number(G(j, i)) +
                          " (symmetry_tolerance " + format_number(tol) + " · max|G|)");
  }
}

// λ_max of the symmetric 2×2 [[a, b], [b, d]].
inline double max_eigenvalue(double a, double b, double d) {
  const double h = 0.5 * (a - d);
  return 0.5 * (a + d) + std::sqrt(h * h + b * b);
}

// The slice of K at fixed p_n: the disc ‖p_t‖ ≤ r (Coulomb) or the square ‖p_t‖∞ ≤ r.
inline void project_to_slice(Eigen::Ref<Eigen::Vector2d> pt, double r, FrictionCone cone) {
  if (cone == FrictionCone::Coulomb) {
    const double t = pt.norm();
    if (t > r) pt *= r / t;
  } else {
    pt(0) = std::clamp(pt(0), -r, r);
    pt(1) = std::clamp(pt(1), -r, r);
  }
}

// (5): the local problem σ = W x + b of one contact by alternating exact projections, from x.
Vector3 local_solve(const Matrix3& W, const Vector3& b, Vector3 x, double mu, double g,
                    double floor, const FrictionalContactOptions& o) {
  const double wn = std::max(W(2, 2), floor);
  const double wt = std::max(max_eigenvalue(W(0, 0), W(0, 1), W(1, 1)), floor);
  const double still = 1e-3 * o.tolerance / g;  // an impulse change that moves σ by ≪ tol
  for (int l = 0; l < o.local_iterations; ++l) {
    const Vector3 x_old = x;
    // normal: 0 ≤ p_n ⊥ σ_n ≥ 0
    x(2) = std::max(0.0, x(2) - (W.row(2).dot(x) + b(2)) / wn);
    // tangential, with the new p_n: projected gradient step on the slice D(μ p_n)
    Eigen::Vector2d xt = x.head<2>() - (W.topRows<2>() * x + b.head<2>()) / wt;
    project_to_slice(xt, mu * x(2), o.cone);
    x.head<2>() = xt;
    if ((x - x_old).cwiseAbs().maxCoeff() <= still) break;
  }
  return x;
}

}  // namespace

ContactAccuracy contact_accuracy(const Eigen::Ref<const Eigen::MatrixXd>& G,
                                 const Eigen::Ref<const Eigen::VectorXd>& c,
                                 const Eigen::Ref<const Eigen::VectorXd>& mu,
                                 const Eigen::Ref<const Eigen::VectorXd>& p, FrictionCone cone,
                                 double tolerance) {
  check_problem(G, c, mu, p);
  check_nonnegative("contact_accuracy: tolerance", tolerance);
  const Eigen::VectorXd sigma = G * p + c;
  Eigen::VectorXd scale(mu.size());
  block_scales(G, scale);
  ContactAccuracy a;
  evaluate_accuracy(p, sigma, mu, scale, cone, a);
  a.iterations = 0;
  a.converged = a.residual <= tolerance;
  return a;
}

FrictionalContactSolver::FrictionalContactSolver(int max_contacts) { reserve(max_contacts); }

void FrictionalContactSolver::reserve(int max_contacts) {
  if (max_contacts < 0)
    throw DomainError("FrictionalContactSolver::reserve: expected max_contacts >= 0, got " +
                      std::to_string(max_contacts));
  if (max_contacts <= reserved_) return;
  const Eigen::Index n = 3 * static_cast<Eigen::Index>(max_contacts);
  sigma_.setZero(n);
  scale_.setZero(max_contacts);
  lambda_.setZero(n);
  z_.setZero(n);
  z_prev_.setZero(n);
  y_.setZero(n);
  rhs_.setZero(n);
  s_.setZero(n);
  L_.setZero(n, n);
  reserved_ = max_contacts;
  n_ = 0;
}

const ContactAccuracy& FrictionalContactSolver::solve(const Eigen::Ref<const Eigen::MatrixXd>& G,
                                                      const Eigen::Ref<const Eigen::VectorXd>& c,
                                                      const Eigen::Ref<const Eigen::VectorXd>& mu,
                                                      const FrictionalContactOptions& options,
                                                      Eigen::Ref<Eigen::VectorXd> p) {
  const Eigen::Index n = check_problem(G, c, mu, p);
  check_options(options);
  check_delassus(G, options.symmetry_tolerance);
  const Eigen::Index nc = n / 3;
  if (nc > reserved_) reserve(static_cast<int>(nc));
  n_ = n;
  rho_ = 0.0;
  accuracy_ = ContactAccuracy();
  if (nc == 0) {
    accuracy_.converged = true;
    return accuracy_;
  }
  block_scales(G, scale_.head(nc));
  if (options.method == ContactSolverMethod::ProjectedGaussSeidel) solve_pgs(G, c, mu, options, p);
  else solve_admm(G, c, mu, options, p);
  // the criteria on the returned p and its exact σ (1)
  auto sigma = sigma_.head(n);
  sigma.noalias() = G * p;
  sigma += c;
  const int iterations = accuracy_.iterations;
  evaluate_accuracy(p, sigma, mu, scale_.head(nc), options.cone, accuracy_);
  accuracy_.iterations = iterations;
  accuracy_.converged = accuracy_.residual <= options.tolerance;
  return accuracy_;
}

void FrictionalContactSolver::solve_pgs(const Eigen::Ref<const Eigen::MatrixXd>& G,
                                        const Eigen::Ref<const Eigen::VectorXd>& c,
                                        const Eigen::Ref<const Eigen::VectorXd>& mu,
                                        const FrictionalContactOptions& o,
                                        Eigen::Ref<Eigen::VectorXd> p) {
  const Eigen::Index nc = mu.size();
  const auto scale = scale_.head(nc);
  auto sigma = sigma_.head(n_);
  const double floor = 1e-12 * scale.maxCoeff();
  const double omega = o.relaxation;
  // the warm start, projected onto K
  for (Eigen::Index i = 0; i < nc; ++i)
    p.segment<3>(3 * i) = project_to_friction_cone(p.segment<3>(3 * i), mu(i), o.cone);
  sigma.noalias() = G * p;
  sigma += c;
  double r = residual(p, sigma, mu, scale, o.cone);
  int k = 0;
  while (r > o.tolerance && k < o.max_iterations) {
    for (Eigen::Index i = 0; i < nc; ++i) {
      // local problem of contact i: σ_i = G_ii p_i + b_i with the latest p_j (Gauss–Seidel)
      const Vector3 p_i = p.segment<3>(3 * i);
      const Matrix3 W = G.block<3, 3>(3 * i, 3 * i);
      const Vector3 sigma_i = G.middleCols<3>(3 * i).transpose() * p + c.segment<3>(3 * i);
      const Vector3 b = sigma_i - W * p_i;
      const Vector3 x = local_solve(W, b, p_i, mu(i), scale(i), floor, o);
      // relaxation; Π_K is needed only when ω > 1 extrapolates out of K
      p.segment<3>(3 * i) =
          omega == 1.0 ? x : project_to_friction_cone(p_i + omega * (x - p_i), mu(i), o.cone);
    }
    ++k;
    sigma.noalias() = G * p;
    sigma += c;
    r = residual(p, sigma, mu, scale, o.cone);
  }
  accuracy_.iterations = k;
}

void FrictionalContactSolver::factorize(const Eigen::Ref<const Eigen::MatrixXd>& G, double shift) {
  // L Lᵀ = G + shift I from the lower triangle, right-looking (columns contiguous)
  const Eigen::Index n = n_;
  auto L = L_.topLeftCorner(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    L.col(j).tail(n - j) = G.col(j).tail(n - j);
    L(j, j) += shift;
  }
  for (Eigen::Index j = 0; j < n; ++j) {
    const double d = L(j, j);
    if (!(d > 0.0))
      throw DomainError("G: not positive semi-definite: the Cholesky factorization of G + " +
                        format_number(shift) + " I has the pivot " + format_number(d) + " at row " +
                        std::to_string(j));
    const double l = std::sqrt(d);
    L(j, j) = l;
    L.col(j).tail(n - j - 1) /= l;
    for (Eigen::Index k = j + 1; k < n; ++k) L.col(k).tail(n - k) -= L(k, j) * L.col(j).tail(n - k);
  }
}

void FrictionalContactSolver::solve_admm(const Eigen::Ref<const Eigen::MatrixXd>& G,
                                         const Eigen::Ref<const Eigen::VectorXd>& c,
                                         const Eigen::Ref<const Eigen::VectorXd>& mu,
                                         const FrictionalContactOptions& o,
                                         Eigen::Ref<Eigen::VectorXd> p) {
  const Eigen::Index n = n_;
  const Eigen::Index nc = mu.size();
  const auto scale = scale_.head(nc);
  auto sigma = sigma_.head(n);
  auto lambda = lambda_.head(n);
  auto z = z_.head(n);
  auto z_prev = z_prev_.head(n);
  auto y = y_.head(n);
  auto rhs = rhs_.head(n);
  auto s = s_.head(n);
  const auto L = L_.topLeftCorner(n, n);
  const double omega = o.relaxation;

  // ḡ = tr(G)/n sets the scale of ρ and η
  double g_bar = G.diagonal().mean();
  if (!(g_bar > 0.0)) g_bar = 1.0;
  const double rho_min = 1e-8 * g_bar, rho_max = 1e8 * g_bar;
  const double eta = o.proximal * g_bar;
  double rho = std::clamp(o.rho * g_bar, rho_min, rho_max);
  factorize(G, rho + eta);

  // σ = G z + c and s of (8)
  const auto update_velocity = [&]() {
    sigma.noalias() = G * z;
    sigma += c;
    for (Eigen::Index i = 0; i < nc; ++i)
      s(3 * i + 2) = mu(i) * tangential_norm(sigma.segment<3>(3 * i), o.cone);
  };

  // warm start: z = λ = Π_K(p), y = −σ̃(z)
  s.setZero();
  for (Eigen::Index i = 0; i < nc; ++i)
    z.segment<3>(3 * i) = project_to_friction_cone(p.segment<3>(3 * i), mu(i), o.cone);
  lambda = z;
  update_velocity();
  y = -(sigma + s);
  double r = residual(z, sigma, mu, scale, o.cone);
  int k = 0;
  while (r > o.tolerance && k < o.max_iterations) {
    // (6): rhs, then the two triangular solves L Lᵀ λ = rhs in place
    rhs = rho * z + eta * lambda - y - c - s;
    for (Eigen::Index j = 0; j < n; ++j) {
      rhs(j) /= L(j, j);
      rhs.tail(n - j - 1) -= rhs(j) * L.col(j).tail(n - j - 1);
    }
    for (Eigen::Index j = n - 1; j >= 0; --j)
      rhs(j) = (rhs(j) - L.col(j).tail(n - j - 1).dot(rhs.tail(n - j - 1))) / L(j, j);
    lambda = rhs;
    // (7): relaxation, projection, dual ascent
    z_prev = z;
    for (Eigen::Index i = 0; i < nc; ++i) {
      const Vector3 lh = omega * lambda.segment<3>(3 * i) + (1.0 - omega) * z.segment<3>(3 * i);
      const Vector3 zi = project_to_friction_cone(lh + y.segment<3>(3 * i) / rho, mu(i), o.cone);
      y.segment<3>(3 * i) += rho * (lh - zi);
      z.segment<3>(3 * i) = zi;
    }
    // (8) and the stopping test (4) on z
    update_velocity();
    r = residual(z, sigma, mu, scale, o.cone);
    ++k;
    if (!o.adaptive_rho || r <= o.tolerance) continue;
    // residual balancing; every change of ρ refactorizes (6)
    const double r_primal = g_bar * (lambda - z).cwiseAbs().maxCoeff();
    const double r_dual = rho * (z - z_prev).cwiseAbs().maxCoeff();
    double rho_new = rho;
    if (r_primal > o.rho_update_ratio * r_dual)
      rho_new = std::min(rho * o.rho_update_factor, rho_max);
    else if (r_dual > o.rho_update_ratio * r_primal)
      rho_new = std::max(rho / o.rho_update_factor, rho_min);
    if (rho_new != rho) {
      rho = rho_new;
      factorize(G, rho + eta);
    }
  }
  p = z;
  rho_ = rho;
  accuracy_.iterations = k;
}

}  // namespace rodyn
