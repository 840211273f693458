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
// Projected Gauss–Seidel, block i with the others fixed: σ_i = W p_i + b, W = G_ii,
// b = σ_i − W p_i, solved exactly, then relaxed  p_i ← Π_K(p_i + ω (p_i,local − p_i)).
// The local problem, Coulomb cone; W = [W_tt r; rᵀ w], w = W_nn > 0, r = W_tn:
//   b_n ≥ 0: open, p = 0.  Otherwise p_n > 0 and σ_n = 0:                           (5)
//   p_n = −(b_n + rᵀp_t)/w,  σ_t = S p_t + β,  S = W_tt − r rᵀ/w,  β = b_t − r b_n/w  (6)
//   (S + α I) p_t(α) = −β,  α ≥ α₀ = max(0, −s_min): stick at α₀ = 0, slide at α > 0   (7)
//   F(α) = ‖p_t(α)‖ − μ p_n(α) < 0 at α₁ = α₀ + 2‖β‖(w + μ‖r‖)/(μ|b_n|)              (8)
//   S = Q diag(s) Qᵀ:  p_t(α) = −Q (β̂ ./ (s + α)),  β̂ = Qᵀβ;  stick iff F(α₀) ≤ 0    (9)
//   roots of F ⊂ roots of the quartic q = (‖p_t‖² − μ²p_n²) Π_k (s_k + α)²; at most one
//   on (α₀, α₁) by Descartes' rule, else cut at the critical points of q               (9')
//   each root bracketed by safeguarded Newton on ψ = 1/‖p_t‖ − 1/(μ p_n)              (10)
// among stick and the slides the least p_n is returned. Pyramid: 9 modes per tangential
// axis pair, stick (σ_tk = 0) or slide (p_tk = ∓μ p_n), each a 3×3 linear system      (11)
// ADMM on  min_{p ∈ K} ½ pᵀGp + (c + s)ᵀp  split as λ = z ∈ K (dual y, penalty ρ, prox η):
//   (G + (ρ + η) I) λ = ρ z + η λ⁻ − y − c − s                                     (12)
//   λ̂ = ω λ + (1 − ω) z,  z = Π_K(λ̂ + y/ρ),  y ← y + ρ (λ̂ − z)                     (13)
//   s_i = [0, 0, μ_i φ(y_t,i)]   (the dual: −y ∈ K*_μ, −yᵀz = 0 after (13))          (14)
// At a fixed point λ = z, y = −(G z + c + s) = −σ̃ and z = Π_K(z − σ̃/ρ): (3).
// Residual balancing [Boyd et al. 2011, 3.4.1]: primal r_p = ḡ‖λ − z‖∞, dual r_d = ρ‖z − z⁻‖∞,
// at most max_rho_updates changes of ρ.
// Ref: [De Saxcé & Feng 1998], [Jourdan, Alart & Jean 1998], [Le Lidec et al. 2024],
//      [Moré & Sorensen 1983].
#include "rodyn/contact/frictional_contact_solver.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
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

constexpr double kEpsilon = 2.220446049250313e-16;  // DBL_EPSILON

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
  if (o.max_rho_updates < 0) fail("max_rho_updates", "an integer >= 0", o.max_rho_updates);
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

// The former local solve, alternating the exact normal and tangential projections from x:
//   p_n ← max(0, p_n − σ_n/W_nn),  p_t ← Π_{D(μ p_n)}(p_t − σ_t/λ_max(W_tt)).
// Not exact when W couples t and n; kept only as the pyramid's last resort (11).
Vector3 alternating_projections(const Matrix3& W, const Vector3& b, Vector3 x, double mu, double g,
                                double floor, const FrictionalContactOptions& o) {
  const double wn = std::max(W(2, 2), floor);
  const double wt = std::max(max_eigenvalue(W(0, 0), W(0, 1), W(1, 1)), floor);
  const double still = 1e-3 * o.tolerance / g;  // an impulse change that moves σ by ≪ tol
  for (int l = 0; l < o.local_iterations; ++l) {
    const Vector3 x_old = x;
    x(2) = std::max(0.0, x(2) - (W.row(2).dot(x) + b(2)) / wn);
    Eigen::Vector2d xt = x.head<2>() - (W.topRows<2>() * x + b.head<2>()) / wt;
    project_to_slice(xt, mu * x(2), o.cone);
    x.head<2>() = xt;
    if ((x - x_old).cwiseAbs().maxCoeff() <= still) break;
  }
  return x;
}

// Real roots in (lo, hi) of the polynomial Σ_k c(k) x^k of degree ≤ n, ascending, isolated by
// those of its derivative (between two consecutive critical points it is monotone: at most one
// root, found by bisection to rounding). Returns their number (≤ n).
template <int N>
int polynomial_roots(const Eigen::Matrix<double, N + 1, 1>& c, double lo, double hi,
                     double* roots) {
  const auto value = [&](double x) {
    double v = c(N);
    for (int k = N - 1; k >= 0; --k) v = v * x + c(k);
    return v;
  };
  double cut[N + 1];  // lo, the critical points in (lo, hi), hi
  int m = 0;
  cut[m++] = lo;
  if constexpr (N >= 2) {
    Eigen::Matrix<double, N, 1> d;
    for (int k = 1; k <= N; ++k) d(k - 1) = k * c(k);
    m += polynomial_roots<N - 1>(d, lo, hi, cut + 1);
  }
  cut[m++] = hi;
  int count = 0;
  for (int j = 0; j + 1 < m; ++j) {
    double a = cut[j], b = cut[j + 1];
    double fa = value(a);
    const double fb = value(b);
    if (fa == 0.0) {
      if (j > 0) roots[count++] = a;  // a critical point that is a root (lo excluded)
      continue;
    }
    if ((fa > 0.0) == (fb > 0.0) || fb == 0.0) continue;  // b is met as the next piece's a
    for (int it = 0; it < 200; ++it) {
      const double x = 0.5 * (a + b);
      if (!(x > a && x < b)) break;
      const double fx = value(x);
      if ((fx > 0.0) == (fa > 0.0)) {
        a = x;
        fa = fx;
      } else {
        b = x;
      }
    }
    roots[count++] = 0.5 * (a + b);
  }
  return count;
}

// (9): the sliding equation F(α) = ‖p_t(α)‖ − μ p_n(α) of one contact, on the eigenbasis
// S = Q diag(s) Qᵀ of the Schur complement: p_t(α) = −Q (β̂ ./ (s + α)), β̂ = Qᵀβ, r̂ = Qᵀr,
// p_n(α) = (−b_n + Σ_k r̂_k β̂_k/(s_k + α)) / w. Components with β̂_k = 0 are skipped (the
// pseudo-inverse on a null direction of S).
struct SlidingEquation {
  Eigen::Vector2d s, bq, rq;  // eigenvalues of S, β̂, r̂
  Eigen::Matrix2d Q;          // eigenvectors (columns)
  double bn, w, mu;           // b_n, W_nn, μ
  double F = 0.0, dF = 0.0;   // F(α) and F'(α) of the last evaluate()
  double dpn = 0.0;           // p_n'(α)
  Vector3 p;                  // p(α) of the last evaluate()
  void evaluate(double alpha) {
    Eigen::Vector2d u = Eigen::Vector2d::Zero();  // β̂_k/(s_k + α)
    double pt2 = 0.0, pt3 = 0.0, rn = 0.0, rn2 = 0.0;
    for (int k = 0; k < 2; ++k) {
      if (bq(k) == 0.0) continue;
      const double d = s(k) + alpha;
      u(k) = bq(k) / d;
      pt2 += u(k) * u(k);
      pt3 += u(k) * u(k) / d;
      rn += rq(k) * u(k);
      rn2 += rq(k) * u(k) / d;
    }
    const double pt = std::sqrt(pt2);
    p.head<2>() = -(Q * u);
    p(2) = (-bn + rn) / w;
    F = pt - mu * p(2);
    dpn = -rn2 / w;
    dF = (pt > 0.0 ? -pt3 / pt : 0.0) - mu * dpn;
  }
  // (10) the root in [a, b] where F changes sign. Newton steps on the secular form
  //   ψ(α) = 1/‖p_t(α)‖ − 1/(μ p_n(α))      (same sign as −F where p_n > 0; linear in α when
  // W is diagonal with W_t1 = W_t2, so that Newton is exact there [Moré & Sorensen 1983]),
  // on F where p_n ≤ 0; a step that leaves the bracket or does not halve |F| is replaced by
  // bisection (geometric once a > 0). Starts at a (the state at a if evaluated_at_a) when
  // p_n(a) > 0, else at the midpoint. Leaves p at the root.
  void solve(double a, double b, bool positive_at_a, bool evaluated_at_a) {
    double f_prev = std::numeric_limits<double>::infinity();
    double x = a;
    if (!evaluated_at_a) evaluate(x);
    if (!(p(2) > 0.0) || !std::isfinite(F)) {
      x = 0.5 * (a + b);
      evaluate(x);
    }
    for (int it = 0; it < 200; ++it) {
      if (F == 0.0) return;
      if (x > a && x < b) {
        if ((F > 0.0) == positive_at_a) a = x;
        else b = x;
      }
      const double pt = p.head<2>().norm();
      if (std::abs(F) <= 4.0 * kEpsilon * (pt + mu * std::abs(p(2)))) return;
      double x_new = a;
      if (p(2) > 0.0 && pt > 0.0) {
        const double dpt = dF + mu * dpn;  // ‖p_t‖′
        const double psi = 1.0 / pt - 1.0 / (mu * p(2));
        const double dpsi = -dpt / (pt * pt) + dpn / (mu * p(2) * p(2));
        if (dpsi != 0.0) x_new = x - psi / dpsi;
      } else if (dF != 0.0) {
        x_new = x - F / dF;
      }
      if (!(x_new > a && x_new < b) || std::abs(F) > 0.5 * f_prev)
        x_new = (a > 0.0 && b > 4.0 * a) ? std::sqrt(a * b) : 0.5 * (a + b);
      if (!(x_new > a && x_new < b) || b - a <= 4.0 * kEpsilon * b) return;  // at rounding
      f_prev = std::abs(F);
      x = x_new;
      evaluate(x);
    }
  }
};

// (5)–(10): the exact solution of one contact's problem on the Coulomb cone,
//   K_μ ∋ p ⊥ σ̃ ∈ K*_μ,  σ = W p + b:
// open if b_n ≥ 0; else, among stick (if F(α₀) ≤ 0) and every slide (each sign change of F
// on (α₀, α₁)), the one with the least p_n. `floor` bounds W_nn away from 0; g = tr(W)/3
// sets the scale of the singularity tests.
Vector3 solve_contact_coulomb(const Matrix3& W, const Vector3& b, double mu, double g,
                              double floor) {
  if (b(2) >= 0.0) return Vector3::Zero();  // open: p = 0, σ_n = b_n ≥ 0
  const double w = std::max(W(2, 2), floor);
  if (mu == 0.0) return Vector3(0.0, 0.0, -b(2) / w);  // frictionless: σ_n = 0
  // (6) eliminate p_n through σ_n = 0: σ_t = S p_t + β (W read symmetric)
  const Eigen::Vector2d r(0.5 * (W(0, 2) + W(2, 0)), 0.5 * (W(1, 2) + W(2, 1)));
  const double s11 = W(0, 0) - r(0) * r(0) / w, s22 = W(1, 1) - r(1) * r(1) / w;
  const double s12 = 0.5 * (W(0, 1) + W(1, 0)) - r(0) * r(1) / w;
  const Eigen::Vector2d beta = b.head<2>() - (b(2) / w) * r;
  // S = Q diag(s) Qᵀ in closed form (one Jacobi rotation [Golub & Van Loan 2013, 8.5]:
  // t = tan θ the smaller root of t² + 2τt − 1 = 0, τ = (s22 − s11)/(2 s12)), s(0) ≤ s(1)
  SlidingEquation e;
  {
    double cs = 1.0, sn = 0.0;
    if (s12 != 0.0) {
      const double tau = (s22 - s11) / (2.0 * s12);
      const double t = (tau >= 0.0 ? 1.0 : -1.0) / (std::abs(tau) + std::sqrt(1.0 + tau * tau));
      cs = 1.0 / std::sqrt(1.0 + t * t);
      sn = t * cs;
    }
    const double l1 = s11 * cs * cs - 2.0 * s12 * cs * sn + s22 * sn * sn;  // along (c, −s)
    const double l2 = s11 * sn * sn + 2.0 * s12 * cs * sn + s22 * cs * cs;  // along (s, c)
    if (l1 <= l2) {
      e.s << l1, l2;
      e.Q << cs, sn, -sn, cs;
    } else {
      e.s << l2, l1;
      e.Q << sn, cs, cs, -sn;
    }
  }
  e.bq = e.Q.transpose() * beta;
  e.rq = e.Q.transpose() * r;
  e.bn = b(2);
  e.w = w;
  e.mu = mu;
  // (7) α₀ = max(0, −s_min) (S is PSD up to rounding); a direction with s_k + α₀ ≤ τ_s is
  // null: its β̂_k is dropped if it is rounding (≤ τ_β), else stick is impossible (σ_t ≠ 0)
  double a0 = std::max(0.0, -e.s(0));
  const double tau_s = 1e-13 * std::max(g, e.s(1) + a0);
  const double tau_b = 1e-13 * (beta.norm() + b.head<2>().norm() + r.norm() * std::abs(b(2)) / w);
  bool blocked = false;
  for (int k = 0; k < 2; ++k) {
    if (e.s(k) + a0 > tau_s) continue;
    if (std::abs(e.bq(k)) <= tau_b) e.bq(k) = 0.0;
    else blocked = true;
  }
  if (blocked) a0 += tau_s;
  e.evaluate(a0);
  const Vector3 p0 = e.p;
  const bool sticks = e.F <= 0.0;  // stick: σ = −α₀ [p_t; 0] = 0 (α₀ = 0)
  // (8) F(α₁) ≤ −μ|b_n|/(2w) < 0 at twice the bound ‖β‖ (w + μ‖r‖)/(μ |b_n|) on α₁ − α₀
  const double a1 = a0 + 2.0 * beta.norm() * (w + mu * r.norm()) / (mu * -b(2)) + tau_s;
  // F is decreasing, so that it has at most one root, when p_n(α) is non-decreasing: when
  // r̂_k β̂_k ≤ 0 for both k (‖p_t(α)‖ always decreases)
  const auto one_root = [&]() {
    if (sticks) return project_to_cone(p0, mu);
    e.solve(a0, a1, true, true);
    return project_to_cone(e.p, mu);  // slide: σ = −α [p_t; 0], ‖p_t‖ = μ p_n
  };
  if (e.rq(0) * e.bq(0) <= 0.0 && e.rq(1) * e.bq(1) <= 0.0) return one_root();
  // (9') F's real roots on (α₀, α₁) are among those of the quartic
  //   q(x) = Σ_k β̂_k² e_j² − (μ/w)² (−b_n e_0 e_1 + Σ_k r̂_k β̂_k e_j)²,  j = 1 − k,
  //   e_k = s_k + α,  α = α₀ + L x,  L = α₁ − α₀,  x ∈ (0, 1)
  const double L = a1 - a0;
  using Poly = Eigen::Matrix<double, 5, 1>;  // coefficients of x⁰ … x⁴
  const auto mul = [](const Poly& u, const Poly& v) {
    Poly m = Poly::Zero();
    for (int i = 0; i < 5; ++i)
      for (int j = 0; i + j < 5; ++j) m(i + j) += u(i) * v(j);
    return m;
  };
  Poly e0 = Poly::Zero(), e1 = Poly::Zero();
  e0(0) = e.s(0) + a0;
  e1(0) = e.s(1) + a0;
  e0(1) = e1(1) = L;
  const Poly pn = -b(2) * mul(e0, e1) + (e.rq(0) * e.bq(0)) * e1 + (e.rq(1) * e.bq(1)) * e0;
  const Poly q = (e.bq(0) * e.bq(0)) * mul(e1, e1) + (e.bq(1) * e.bq(1)) * mul(e0, e0) -
                 (mu * mu / (w * w)) * mul(pn, pn);
  // Descartes' rule on (0, 1): q has at most V roots there, V the sign changes of the
  // coefficients of (1 + y)⁴ q(1/(1 + y)) = Σ_k q_k (1 + y)^(4−k), y > 0
  int variations = 0;
  {
    static constexpr double kBinomial[5][5] = {
        {1, 0, 0, 0, 0}, {1, 1, 0, 0, 0}, {1, 2, 1, 0, 0}, {1, 3, 3, 1, 0}, {1, 4, 6, 4, 1}};
    Poly shifted = Poly::Zero();
    for (int k = 0; k <= 4; ++k)
      for (int j = 0; j <= 4 - k; ++j) shifted(j) += q(k) * kBinomial[4 - k][j];
    double last = 0.0;
    for (int j = 0; j <= 4; ++j) {
      if (shifted(j) == 0.0) continue;
      if (last != 0.0 && (shifted(j) > 0.0) != (last > 0.0)) ++variations;
      last = shifted(j);
    }
  }
  if (variations <= 1) return one_root();  // one root if F(α₀) > 0, none otherwise
  // several roots: the critical points of q cut (α₀, α₁) into pieces with at most one root
  // each; F at the cuts finds every sign change; the least p_n wins
  double cut[5];
  int m = 0;
  cut[m++] = a0;
  {
    Eigen::Matrix<double, 4, 1> dq;  // q'
    for (int k = 1; k <= 4; ++k) dq(k - 1) = k * q(k);
    double xs[3];
    const int nx = polynomial_roots<3>(dq, 0.0, 1.0, xs);
    for (int k = 0; k < nx; ++k) {
      const double x = a0 + L * xs[k];
      if (x > cut[m - 1] && x < a1) cut[m++] = x;
    }
  }
  cut[m++] = a1;
  Vector3 best = sticks ? p0 : Vector3::Constant(std::numeric_limits<double>::infinity());
  bool f_lo_positive = !sticks;
  for (int j = 0; j + 1 < m; ++j) {
    bool f_hi_positive = false;  // F(α₁) < 0
    if (j + 2 < m) {
      e.evaluate(cut[j + 1]);
      if (e.F == 0.0 && e.p(2) < best(2)) best = e.p;
      f_hi_positive = e.F > 0.0;
    }
    if (f_lo_positive != f_hi_positive) {
      e.solve(cut[j], cut[j + 1], f_lo_positive, false);
      if (e.p(2) < best(2)) best = e.p;
    }
    f_lo_positive = f_hi_positive;
  }
  if (!std::isfinite(best(2))) best = e.p;  // unreachable: F(α₀) > 0 > F(α₁) has a root
  return project_to_cone(best, mu);
}

// (11): the exact solution of one contact's problem on the pyramid, by enumeration. With
// p_n > 0 (σ_n = 0), each tangential k sticks (σ_tk = 0, |p_tk| ≤ μ p_n) or slides
// (p_tk = −m_k μ p_n, m_k σ_tk ≥ 0, m_k = ±1): 9 linear 3×3 systems; of those whose solution
// holds (local residual at rounding) the one with the least p_n wins, as for the cone.
Vector3 solve_contact_pyramid(const Matrix3& W, const Vector3& b, const Vector3& x, double mu,
                              double g, double floor, const FrictionalContactOptions& o) {
  if (b(2) >= 0.0) return Vector3::Zero();  // open
  const double w = std::max(W(2, 2), floor);
  if (mu == 0.0) return Vector3(0.0, 0.0, -b(2) / w);
  const auto local_residual = [&](const Vector3& p) {
    return contact_residual(p, W * p + b, mu, g, FrictionCone::Pyramid);
  };
  Vector3 best = Vector3::Zero(), closest = Vector3::Zero();
  double closest_r = local_residual(closest);
  bool found = false;
  for (int mode = 0; mode < 9; ++mode) {
    const int m[2] = {mode % 3 - 1, mode / 3 - 1};  // m_k ∈ {−1, 0, 1}, 0: stick
    Matrix3 A;
    Vector3 rhs;
    A.row(2) = W.row(2);
    A(2, 2) = w;
    rhs(2) = -b(2);
    for (int k = 0; k < 2; ++k) {
      if (m[k] == 0) {
        A.row(k) = W.row(k);
        rhs(k) = -b(k);
      } else {
        A.row(k).setZero();
        A(k, k) = 1.0;
        A(k, 2) = m[k] * mu;
        rhs(k) = 0.0;
      }
    }
    Matrix3 A_inv;
    double det = 0.0;
    bool invertible = false;
    const double det_scale = A.row(0).norm() * A.row(1).norm() * A.row(2).norm();
    A.computeInverseAndDetWithCheck(A_inv, det, invertible, 1e-13 * det_scale);
    if (!invertible) continue;
    Vector3 p = A_inv * rhs;
    if (!(p(2) >= 0.0)) continue;
    p = project_to_pyramid(p, mu);
    const double r = local_residual(p);
    const double size = std::max(b.cwiseAbs().maxCoeff(), g * p.cwiseAbs().maxCoeff());
    if (r <= 1e-12 * size) {
      if (!found || p(2) < best(2)) best = p;
      found = true;
    } else if (r < closest_r) {
      closest_r = r;
      closest = p;
    }
  }
  if (found) return best;
  // degenerate W (every mode that holds has a singular system): the former iteration
  const Vector3 y = alternating_projections(W, b, x, mu, g, floor, o);
  return local_residual(y) < closest_r ? y : closest;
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
      const Vector3 x = o.cone == FrictionCone::Coulomb
                            ? solve_contact_coulomb(W, b, mu(i), scale(i), floor)
                            : solve_contact_pyramid(W, b, p_i, mu(i), scale(i), floor, o);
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

  // σ = G z + c (for the stopping test) and s of (14) from the dual: s_i = μ_i φ(y_t,i)
  const auto update_velocity = [&]() {
    sigma.noalias() = G * z;
    sigma += c;
    for (Eigen::Index i = 0; i < nc; ++i)
      s(3 * i + 2) = mu(i) * tangential_norm(y.segment<3>(3 * i), o.cone);
  };

  // warm start: z = λ = Π_K(p), y = −σ̃(z)
  s.setZero();
  for (Eigen::Index i = 0; i < nc; ++i)
    z.segment<3>(3 * i) = project_to_friction_cone(p.segment<3>(3 * i), mu(i), o.cone);
  lambda = z;
  sigma.noalias() = G * z;
  sigma += c;
  for (Eigen::Index i = 0; i < nc; ++i)
    s(3 * i + 2) = mu(i) * tangential_norm(sigma.segment<3>(3 * i), o.cone);
  y = -(sigma + s);
  double r = residual(z, sigma, mu, scale, o.cone);
  int updates = 0;  // changes of ρ so far (at most max_rho_updates)
  int k = 0;
  while (r > o.tolerance && k < o.max_iterations) {
    // (12): rhs, then the two triangular solves L Lᵀ λ = rhs in place
    rhs = rho * z + eta * lambda - y - c - s;
    for (Eigen::Index j = 0; j < n; ++j) {
      rhs(j) /= L(j, j);
      rhs.tail(n - j - 1) -= rhs(j) * L.col(j).tail(n - j - 1);
    }
    for (Eigen::Index j = n - 1; j >= 0; --j)
      rhs(j) = (rhs(j) - L.col(j).tail(n - j - 1).dot(rhs.tail(n - j - 1))) / L(j, j);
    lambda = rhs;
    // (13): relaxation, projection, dual ascent
    z_prev = z;
    for (Eigen::Index i = 0; i < nc; ++i) {
      const Vector3 lh = omega * lambda.segment<3>(3 * i) + (1.0 - omega) * z.segment<3>(3 * i);
      const Vector3 zi = project_to_friction_cone(lh + y.segment<3>(3 * i) / rho, mu(i), o.cone);
      y.segment<3>(3 * i) += rho * (lh - zi);
      z.segment<3>(3 * i) = zi;
    }
    // (14) and the stopping test (4) on z
    update_velocity();
    r = residual(z, sigma, mu, scale, o.cone);
    ++k;
    if (!o.adaptive_rho || updates >= o.max_rho_updates || r <= o.tolerance) continue;
    // residual balancing, max_rho_updates times at most; each change refactorizes (12)
    const double r_primal = g_bar * (lambda - z).cwiseAbs().maxCoeff();
    const double r_dual = rho * (z - z_prev).cwiseAbs().maxCoeff();
    double rho_new = rho;
    if (r_primal > o.rho_update_ratio * r_dual)
      rho_new = std::min(rho * o.rho_update_factor, rho_max);
    else if (r_dual > o.rho_update_ratio * r_primal)
      rho_new = std::max(rho / o.rho_update_factor, rho_min);
    if (rho_new != rho) {
      rho = rho_new;
      ++updates;
      factorize(G, rho + eta);
    }
  }
  p = z;
  rho_ = rho;
  accuracy_.iterations = k;
}

}  // namespace rodyn
