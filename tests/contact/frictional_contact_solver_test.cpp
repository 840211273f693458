// The frictional contact solver (contact/frictional_contact_solver.hpp), both methods:
// closed forms (a point mass and a cube on four corners that stick or slide, a stack at rest
// with masses spanning 1e6), frictionless LCPs against active-set enumeration, PGS against
// ADMM on random frictional problems, the exact local solve of PGS (a strongly coupled
// contact, random coupled and singular blocks: one sweep), ADMM on a singular G that defeated
// its former De Saxcé update, the De Saxcé criteria on hand-made solutions, the cone
// projections against Moreau's decomposition, warm starts, the iteration cap, the
// no-allocation promise and bad input.
#include "rodyn/contact/frictional_contact_solver.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "rodyn/core/error.hpp"
#include "support/no_alloc.hpp"

namespace rodyn {
namespace {

constexpr double kG = 9.81;   // gravity, m/s²
constexpr double kDt = 0.01;  // time step, s

// A contact problem built from its mechanics: G = J M⁻¹ Jᵀ, c = J v_free, and after the solve
// the generalized velocity v⁺ = v_free + M⁻¹ Jᵀ p.
struct Mechanics {
  Eigen::MatrixXd J;     // contact Jacobian (3nc × ndof), contact-frame rows [t1, t2, n]
  Eigen::MatrixXd Minv;  // M⁻¹ (ndof × ndof)
  Eigen::VectorXd v_free;
  Eigen::VectorXd mu;
  Eigen::MatrixXd G;
  Eigen::VectorXd c;
  Eigen::VectorXd velocity_after(const Eigen::VectorXd& p) const {
    return v_free + Minv * J.transpose() * p;
  }
};

Mechanics finish(Mechanics m) {
  m.G = m.J * m.Minv * m.J.transpose();
  m.c = m.J * m.v_free;
  return m;
}

Matrix3 cross_matrix(const Vector3& r) {
  Matrix3 S;
  S << 0, -r(2), r(1), r(2), 0, -r(0), -r(1), r(0), 0;
  return S;
}

// Contact frame rows [t1; t2; n] on the ground (n = e_z), tangents turned by β about n.
Matrix3 ground_frame(double beta) {
  Matrix3 R;
  R << std::cos(beta), std::sin(beta), 0, -std::sin(beta), std::cos(beta), 0, 0, 0, 1;
  return R;
}

// The push direction of the tests (world, horizontal).
Vector3 push_direction() { return Vector3(std::cos(0.3), std::sin(0.3), 0.0); }

// A point of mass m on the ground (G = I/m), pushed horizontally by an impulse
// fraction·μ m g dt along push_direction() while gravity acts for one step.
Mechanics point_mass(double m, double mu, double fraction) {
  Mechanics s;
  s.J = ground_frame(0.7);
  s.Minv = Matrix3::Identity() / m;
  s.v_free = fraction * mu * kG * kDt * push_direction() + Vector3(0, 0, -kG * kDt);
  s.mu = Eigen::VectorXd::Constant(1, mu);
  return finish(s);
}

// A cube (side a, mass m, I_c = m a²/6 I) resting on its four bottom corners r_i (from the
// CoM, world axes), twist [v; ω], corner velocity v − S(r_i) ω, each corner with its own
// tangent directions; pushed at the CoM by fraction·μ m g dt. G is 12×12 of rank 6.
Mechanics cube(double m, double a, double mu, double fraction) {
  Mechanics s;
  s.J.setZero(12, 6);
  s.Minv.setZero(6, 6);
  s.Minv.topLeftCorner<3, 3>() = Matrix3::Identity() / m;
  s.Minv.bottomRightCorner<3, 3>() = Matrix3::Identity() / (m * a * a / 6.0);
  for (int i = 0; i < 4; ++i) {
    const Vector3 r((i & 1) ? a / 2 : -a / 2, (i & 2) ? a / 2 : -a / 2, -a / 2);
    const Matrix3 R = ground_frame(0.4 * i);
    s.J.block<3, 3>(3 * i, 0) = R;
    s.J.block<3, 3>(3 * i, 3) = -R * cross_matrix(r);
  }
  s.v_free.setZero(6);
  s.v_free.head<3>() = fraction * mu * kG * kDt * push_direction() + Vector3(0, 0, -kG * kDt);
  s.mu = Eigen::VectorXd::Constant(4, mu);
  return finish(s);
}

// Point masses m_k stacked vertically: contact 0 between body 0 and the ground, contact k
// between body k (above) and body k−1 (σ_k = v_k − v_{k−1}), all at rest under gravity.
Mechanics stack(const Eigen::VectorXd& masses, double mu) {
  const int nb = static_cast<int>(masses.size());
  Mechanics s;
  s.J.setZero(3 * nb, 3 * nb);
  s.Minv.setZero(3 * nb, 3 * nb);
  s.v_free.setZero(3 * nb);
  for (int k = 0; k < nb; ++k) {
    s.Minv.block<3, 3>(3 * k, 3 * k) = Matrix3::Identity() / masses(k);
    s.J.block<3, 3>(3 * k, 3 * k) = Matrix3::Identity();
    if (k > 0) s.J.block<3, 3>(3 * k, 3 * (k - 1)) = -Matrix3::Identity();
    s.v_free(3 * k + 2) = -kG * kDt;
  }
  s.mu = Eigen::VectorXd::Constant(nb, mu);
  return finish(s);
}

// Random J (3nc × (3nc + 3), full row rank almost surely) and diagonal M: G positive definite.
// The free velocity mostly pushes into the contacts (c_n < 0) with tangential parts of
// either size, so that open, sticking and sliding contacts all occur.
Mechanics random_mechanics(std::mt19937& rng, int nc, double mu_max) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const int ndof = 3 * nc + 3;
  Mechanics s;
  s.J.resize(3 * nc, ndof);
  for (int i = 0; i < 3 * nc; ++i)
    for (int j = 0; j < ndof; ++j) s.J(i, j) = normal(rng);
  s.Minv.setZero(ndof, ndof);
  for (int j = 0; j < ndof; ++j) s.Minv(j, j) = 1.0 / (0.5 + 2.0 * uniform(rng));
  s.G = s.J * s.Minv * s.J.transpose();
  s.c.resize(3 * nc);
  s.mu.resize(nc);
  for (int i = 0; i < nc; ++i) {
    s.mu(i) = mu_max * (0.2 + 0.8 * uniform(rng));
    const double tangential = uniform(rng) < 0.5 ? 0.1 : 1.5;
    s.c(3 * i) = tangential * normal(rng);
    s.c(3 * i + 1) = tangential * normal(rng);
    s.c(3 * i + 2) = uniform(rng) < 0.8 ? -1.0 - uniform(rng) : 0.5 * uniform(rng);
  }
  return s;
}

// 0 ≤ p_n ⊥ A p_n + q ≥ 0 for small n by trying every active set S (A_SS p_S = −q_S); the
// solution is unique for A positive definite.
Eigen::VectorXd lcp_by_enumeration(const Eigen::MatrixXd& A, const Eigen::VectorXd& q) {
  const int n = static_cast<int>(q.size());
  for (int mask = 0; mask < (1 << n); ++mask) {
    Eigen::VectorXi S(n);
    int m = 0;
    for (int i = 0; i < n; ++i)
      if (mask & (1 << i)) S(m++) = i;
    Eigen::MatrixXd A_SS(m, m);
    Eigen::VectorXd q_S(m);
    for (int a = 0; a < m; ++a) {
      q_S(a) = q(S(a));
      for (int b = 0; b < m; ++b) A_SS(a, b) = A(S(a), S(b));
    }
    const Eigen::VectorXd x_S = m == 0 ? Eigen::VectorXd(0) : A_SS.fullPivLu().solve(-q_S);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    for (int a = 0; a < m; ++a) x(S(a)) = x_S(a);
    const Eigen::VectorXd w = A * x + q;
    bool ok = true;
    for (int i = 0; i < n; ++i) ok = ok && x(i) >= -1e-12 && w(i) >= -1e-12;
    if (ok) return x;
  }
  ADD_FAILURE() << "no active set solves the LCP";
  return Eigen::VectorXd::Zero(n);
}

FrictionalContactOptions options_for(ContactSolverMethod method, double tolerance,
                                     int max_iterations) {
  FrictionalContactOptions o;
  o.method = method;
  o.tolerance = tolerance;
  o.max_iterations = max_iterations;
  return o;
}

// Solves from p = 0.
struct Solved {
  Eigen::VectorXd p;
  Eigen::VectorXd sigma;
  ContactAccuracy accuracy;
};
Solved solve(const Mechanics& s, const FrictionalContactOptions& o) {
  FrictionalContactSolver solver;
  Solved r;
  r.p = Eigen::VectorXd::Zero(s.c.size());
  r.accuracy = solver.solve(s.G, s.c, s.mu, o, r.p);
  r.sigma = solver.velocity();
  return r;
}

// ----- projections ---------------------------------------------------------------------------

TEST(FrictionCone, CoulombProjectionMatchesItsClosedForm) {
  // boundary case: t = 5, μ = 0.5: p_n = (1 + 2.5)/1.25 = 2.8, p_t = 0.5·2.8/5 · (3, 4)
  const Vector3 p = project_to_cone(Vector3(3, 4, 1), 0.5);
  EXPECT_NEAR(p(0), 0.84, 1e-15);
  EXPECT_NEAR(p(1), 1.12, 1e-15);
  EXPECT_NEAR(p(2), 2.8, 1e-15);
  EXPECT_EQ(project_to_cone(Vector3(0.1, -0.2, 1), 0.5), Vector3(0.1, -0.2, 1));  // inside
  EXPECT_EQ(project_to_cone(Vector3(1, 0, -3), 0.5), Vector3::Zero());  // in the polar cone
  EXPECT_EQ(project_to_cone(Vector3(1, 2, 3), 0.0), Vector3(0, 0, 3));  // μ = 0: the ray
  EXPECT_EQ(project_to_cone(Vector3(1, 2, -3), 0.0), Vector3::Zero());
}

TEST(FrictionCone, PyramidProjectionMatchesItsClosedForm) {
  // one clamp active: p_n = (1 + 0.5·3)/1.25 = 2, r = 1
  Vector3 p = project_to_pyramid(Vector3(3, 1, 1), 0.5);
  EXPECT_NEAR((p - Vector3(1, 1, 2)).norm(), 0.0, 1e-15);
  // both clamps active: p_n = 0.5·5/1.5 = 5/3, r = 5/6
  p = project_to_pyramid(Vector3(3, -2, 0), 0.5);
  EXPECT_NEAR((p - Vector3(5.0 / 6, -5.0 / 6, 5.0 / 3)).norm(), 0.0, 1e-15);
  EXPECT_EQ(project_to_pyramid(Vector3(0.4, -0.5, 1), 0.5), Vector3(0.4, -0.5, 1));  // inside
  EXPECT_EQ(project_to_pyramid(Vector3(1, 1, -2), 0.5), Vector3::Zero());  // μ‖x_t‖₁ ≤ −x_n
  EXPECT_EQ(project_to_pyramid(Vector3(1, 2, 3), 0.0), Vector3(0, 0, 3));
}

TEST(FrictionCone, ProjectionsSatisfyMoreauDecomposition) {
  // x = Π_K(x) + q with Π_K(x) ∈ K, q ∈ −K* and Π_K(x)ᵀ q = 0 characterizes the projection.
  std::mt19937 rng(11);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.5);
  for (FrictionCone cone : {FrictionCone::Coulomb, FrictionCone::Pyramid}) {
    for (int k = 0; k < 2000; ++k) {
      const Vector3 x(normal(rng), normal(rng), normal(rng));
      const double mu = k % 10 == 0 ? 0.0 : uniform(rng);
      const Vector3 p = project_to_friction_cone(x, mu, cone);
      const Vector3 q = x - p;
      const double pt = cone == FrictionCone::Coulomb ? p.head<2>().norm()
                                                      : p.head<2>().cwiseAbs().maxCoeff();
      const double qt = cone == FrictionCone::Coulomb ? q.head<2>().norm()
                                                      : q.head<2>().cwiseAbs().sum();
      ASSERT_LE(pt, mu * p(2) + 1e-14) << to_string(cone) << " k=" << k;
      ASSERT_GE(p(2), 0.0);
      ASSERT_LE(mu * qt, -q(2) + 1e-14) << to_string(cone) << " k=" << k;
      ASSERT_NEAR(p.dot(q), 0.0, 1e-14) << to_string(cone) << " k=" << k;
      ASSERT_LE((project_to_friction_cone(p, mu, cone) - p).norm(), 1e-15);  // idempotent
    }
  }
}

// ----- the criteria --------------------------------------------------------------------------

// Three decoupled unit contacts (G = I/m): stick, slide and open, exact impulses.
struct HandMade {
  double m = 2.0, mu = 0.5;
  double v = 0.3, w = 0.4;  // tangential and normal speed scales
  Eigen::MatrixXd G = Eigen::MatrixXd::Identity(9, 9) / 2.0;
  Eigen::VectorXd c = Eigen::VectorXd(9), p = Eigen::VectorXd(9), mus;
  HandMade() {
    mus = Eigen::VectorXd::Constant(3, mu);
    c.segment<3>(0) << 0.1, 0.0, -w;  // ‖c_t‖ = 0.1 ≤ μ w = 0.2: sticks, p = −m c
    p.segment<3>(0) = -m * c.segment<3>(0);
    c.segment<3>(3) << v, 0.0, -w;  // v > μ w: slides, σ_t = v − μ w
    p.segment<3>(3) << -mu * m * w, 0.0, m * w;
    c.segment<3>(6) << 0.2, -0.1, w;  // separating: open
    p.segment<3>(6).setZero();
  }
};

TEST(ContactAccuracy, VanishesOnExactStickSlideAndOpenContacts) {
  const HandMade h;
  const ContactAccuracy a = contact_accuracy(h.G, h.c, h.mus, h.p);
  EXPECT_LE(a.signorini, 1e-16);
  EXPECT_LE(a.complementarity, 1e-16);
  EXPECT_LE(a.cone_violation, 0.0);
  EXPECT_LE(a.dual_violation, 1e-16);
  EXPECT_LE(a.residual, 1e-16);
  EXPECT_TRUE(contact_accuracy(h.G, h.c, h.mus, h.p, FrictionCone::Coulomb, 1e-15).converged);
}

TEST(ContactAccuracy, GivesTheClosedFormsOnPerturbedSolutions) {
  const double d = 1e-3;
  {  // open contact with a small impulse δ: σ_n = w + δ/m
    HandMade h;
    h.c.segment<2>(6).setZero();
    h.p(8) = d;
    const ContactAccuracy a = contact_accuracy(h.G, h.c, h.mus, h.p);
    EXPECT_NEAR(a.signorini, d, 1e-16);
    EXPECT_NEAR(a.complementarity, d * (h.w + d / h.m), 1e-16);
    EXPECT_EQ(a.cone_violation, 0.0);
    EXPECT_EQ(a.dual_violation, 0.0);
    EXPECT_NEAR(a.residual, d / h.m, 1e-16);  // p − m σ̃ = −m w e_n projects to 0
  }
  {  // sticking contact pressed too hard: σ = (0, 0, δ/m)
    HandMade h;
    h.p(2) += d;
    const ContactAccuracy a = contact_accuracy(h.G, h.c, h.mus, h.p);
    EXPECT_NEAR(a.signorini, d / h.m, 1e-16);
    EXPECT_NEAR(a.complementarity, (h.m * h.w + d) * d / h.m, 1e-16);
    EXPECT_EQ(a.dual_violation, 0.0);
    EXPECT_NEAR(a.residual, d / h.m, 1e-16);  // p − m σ̃ = exact p, inside K
  }
  {  // sticking contact pressed too little: it penetrates, σ_n = −δ/m
    HandMade h;
    h.p(2) -= d;
    const ContactAccuracy a = contact_accuracy(h.G, h.c, h.mus, h.p);
    EXPECT_NEAR(a.dual_violation, d / h.m, 1e-16);
    EXPECT_NEAR(a.signorini, d / h.m, 1e-16);
    EXPECT_NEAR(a.complementarity, (h.m * h.w - d) * d / h.m, 1e-16);
    EXPECT_EQ(a.cone_violation, 0.0);
  }
  {  // sliding contact with (1 + ε) μ p_n of friction: outside the cone by ε μ m w
    HandMade h;
    const double e = 0.01;
    h.p(3) *= 1.0 + e;
    const double st = h.v - (1.0 + e) * h.mu * h.w;  // σ_t1 > 0 still
    const ContactAccuracy a = contact_accuracy(h.G, h.c, h.mus, h.p);
    EXPECT_NEAR(a.cone_violation, e * h.mu * h.m * h.w, 1e-16);
    EXPECT_NEAR(a.complementarity, e * h.mu * h.m * h.w * st, 1e-16);
    EXPECT_LE(a.signorini, 1e-16);
    EXPECT_GT(a.residual, 1e-4);
  }
}

// ----- both methods --------------------------------------------------------------------------

class FrictionalContact : public ::testing::TestWithParam<ContactSolverMethod> {};

TEST_P(FrictionalContact, PointMassSticksBelowTheConeAndSlidesAboveIt) {
  const double m = 2.0, mu = 0.5;
  const FrictionalContactOptions o = options_for(GetParam(), 1e-14, 10000);
  {  // 0.9 μ m g dt: sticks, σ = 0, p = −m c
    const Mechanics s = point_mass(m, mu, 0.9);
    const Solved r = solve(s, o);
    ASSERT_TRUE(r.accuracy.converged);
    EXPECT_LE(r.sigma.norm(), 1e-12);
    EXPECT_LE((r.p + m * s.c).norm(), 1e-12);
  }
  {  // 1.1 μ m g dt: slides, ‖σ_t‖ = 0.1 μ g dt, p_n = m g dt, p_t = −μ p_n σ̂_t
    const Mechanics s = point_mass(m, mu, 1.1);
    const Solved r = solve(s, o);
    ASSERT_TRUE(r.accuracy.converged);
    const Eigen::Vector2d st = r.sigma.head<2>();
    EXPECT_NEAR(st.norm(), 0.1 * mu * kG * kDt, 1e-12);
    EXPECT_NEAR(r.sigma(2), 0.0, 1e-12);
    EXPECT_NEAR(r.p(2), m * kG * kDt, 1e-12);
    EXPECT_LE((r.p.head<2>() + mu * r.p(2) * st.normalized()).norm(), 1e-12);
    // σ_t along the push, in contact-frame axes
    const Vector3 I_sigma = s.J.transpose() * r.sigma;
    EXPECT_LE((I_sigma - 0.1 * mu * kG * kDt * push_direction()).norm(), 1e-12);
  }
}

TEST_P(FrictionalContact, CubeOnFourCornersRestsSticksAndSlides) {
  const double m = 2.0, a = 0.2, mu = 0.5;
  const FrictionalContactOptions o = options_for(GetParam(), 1e-13, 10000);
  {  // G is 12×12 of rank 6: singular
    Eigen::FullPivLU<Eigen::MatrixXd> lu(cube(m, a, mu, 0.0).G);
    lu.setThreshold(1e-10);
    EXPECT_EQ(lu.rank(), 6);
  }
  for (double fraction : {0.0, 0.9}) {  // at rest, and pushed below the friction limit: sticks
    const Mechanics s = cube(m, a, mu, fraction);
    const Solved r = solve(s, o);
    ASSERT_TRUE(r.accuracy.converged) << fraction;
    EXPECT_LE(s.velocity_after(r.p).norm(), 1e-9) << fraction;
    EXPECT_LE(r.sigma.norm(), 1e-9) << fraction;
    double total = 0.0;
    for (int i = 0; i < 4; ++i) total += r.p(3 * i + 2);
    EXPECT_NEAR(total, m * kG * kDt, 1e-9 * m * kG * kDt) << fraction;
    EXPECT_LE(r.accuracy.cone_violation, 1e-15) << fraction;
  }
  {  // pushed above it: slides with v⁺ = 0.1 μ g dt along the push, no rotation
    const Mechanics s = cube(m, a, mu, 1.1);
    const Solved r = solve(s, o);
    ASSERT_TRUE(r.accuracy.converged);
    const Eigen::VectorXd v = s.velocity_after(r.p);
    const double expected = 0.1 * mu * kG * kDt;
    EXPECT_NEAR(v.head<3>().norm(), expected, 1e-9 * expected);
    EXPECT_LE((v.head<3>() - expected * push_direction()).norm(), 1e-9 * expected);
    EXPECT_LE(v.tail<3>().norm(), 1e-9 * expected / a);
  }
}

TEST_P(FrictionalContact, StackWithTheHeaviestBodyAtTheBottomRestsWithTheWeightsAbove) {
  // 10 point masses, m_k = 10^(6(9−k)/9): 1e6 at the ground down to 1 on top
  Eigen::VectorXd masses(10);
  for (int k = 0; k < 10; ++k) masses(k) = std::pow(10.0, 6.0 * (9 - k) / 9.0);
  const Mechanics s = stack(masses, 0.5);
  const Solved r = solve(s, options_for(GetParam(), 1e-10, 1000));
  ASSERT_TRUE(r.accuracy.converged);
  EXPECT_LE(r.accuracy.residual, 1e-10);
  EXPECT_LE(r.accuracy.iterations, 50);  // measured: PGS 34, ADMM 22
  EXPECT_LE(r.sigma.cwiseAbs().maxCoeff(), 1e-10);
  for (int i = 0; i < 10; ++i) {
    const double weight = kG * kDt * masses.tail(10 - i).sum();  // impulse of the bodies above
    EXPECT_NEAR(r.p(3 * i + 2), weight, 1e-8 * weight) << i;
    EXPECT_LE(r.p.segment<2>(3 * i).norm(), 1e-8 * weight) << i;
  }
}

TEST_P(FrictionalContact, FrictionlessProblemsMatchActiveSetEnumeration) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 30; ++trial) {
    const int nc = 1 + trial % 5;
    Mechanics s = random_mechanics(rng, nc, 1.0);
    s.mu.setZero();
    Eigen::MatrixXd A(nc, nc);
    Eigen::VectorXd q(nc);
    for (int i = 0; i < nc; ++i) {
      q(i) = s.c(3 * i + 2);
      for (int j = 0; j < nc; ++j) A(i, j) = s.G(3 * i + 2, 3 * j + 2);
    }
    const Eigen::VectorXd p_n = lcp_by_enumeration(A, q);
    const Solved r = solve(s, options_for(GetParam(), 1e-12, 20000));
    ASSERT_TRUE(r.accuracy.converged) << trial;
    for (int i = 0; i < nc; ++i) {
      EXPECT_NEAR(r.p(3 * i + 2), p_n(i), 1e-9) << trial << " contact " << i;
      EXPECT_EQ(r.p(3 * i), 0.0);
      EXPECT_EQ(r.p(3 * i + 1), 0.0);
      EXPECT_NEAR(r.sigma(3 * i + 2), A.row(i).dot(p_n) + q(i), 1e-9) << trial;
    }
  }
}

TEST_P(FrictionalContact, PyramidResistsMoreAlongItsDiagonal) {
  // Push along the pyramid's diagonal t1 = t2 of a point mass on the plane (G = I/m).
  const double m = 2.0, mu = 0.5, f = mu * m * kG * kDt;
  const Eigen::MatrixXd G = Eigen::MatrixXd::Identity(3, 3) / m;
  const Eigen::VectorXd mus = Eigen::VectorXd::Constant(1, mu);
  FrictionalContactOptions o = options_for(GetParam(), 1e-14, 10000);
  FrictionalContactSolver solver;
  {  // 1.2 f along the diagonal: 1.2 f/√2 < f per axis, so the pyramid sticks; ‖·‖ > f slides
    const double v = 1.2 * f / std::sqrt(2.0) / m;
    const Eigen::Vector3d c(v, v, -kG * kDt);
    Eigen::VectorXd p = Eigen::VectorXd::Zero(3);
    o.cone = FrictionCone::Pyramid;
    ASSERT_TRUE(solver.solve(G, c, mus, o, p).converged);
    EXPECT_LE(solver.velocity().norm(), 1e-12);  // sticks: 1.2 f < √2 f
    o.cone = FrictionCone::Coulomb;
    p.setZero();
    ASSERT_TRUE(solver.solve(G, c, mus, o, p).converged);
    EXPECT_NEAR(solver.velocity().head<2>().norm(), 0.2 * f / m, 1e-12);  // slides: 1.2 f > f
  }
  {  // 1.5 √2 f: the pyramid slides with each tangential component saturated at μ p_n
    const double v = 1.5 * f / m;
    const Eigen::Vector3d c(v, v, -kG * kDt);
    Eigen::VectorXd p = Eigen::VectorXd::Zero(3);
    o.cone = FrictionCone::Pyramid;
    ASSERT_TRUE(solver.solve(G, c, mus, o, p).converged);
    EXPECT_NEAR(p(0), -f, 1e-12);
    EXPECT_NEAR(p(1), -f, 1e-12);
    EXPECT_NEAR(p(2), m * kG * kDt, 1e-12);
    EXPECT_NEAR(solver.velocity()(0), 0.5 * f / m, 1e-12);
    EXPECT_NEAR(solver.velocity()(1), 0.5 * f / m, 1e-12);
  }
}

TEST_P(FrictionalContact, WarmStartFromTheSolutionStopsAtOnce) {
  const FrictionalContactOptions o = options_for(GetParam(), 1e-12, 10000);
  const Mechanics s = cube(2.0, 0.2, 0.5, 1.1);
  FrictionalContactSolver solver;
  Eigen::VectorXd p = Eigen::VectorXd::Zero(12);
  const int cold = solver.solve(s.G, s.c, s.mu, o, p).iterations;
  ASSERT_TRUE(solver.accuracy().converged);
  EXPECT_GT(cold, 10);
  const Eigen::VectorXd p_solution = p;
  ASSERT_TRUE(solver.solve(s.G, s.c, s.mu, o, p).converged);
  EXPECT_LE(solver.accuracy().iterations, 1);
  EXPECT_LE((p - p_solution).norm(), 1e-12);
  // the next step (free velocity changed by 1 %) from this step's impulses: fewer iterations
  const Eigen::VectorXd c_next = 1.01 * s.c;
  Eigen::VectorXd p_cold = Eigen::VectorXd::Zero(12);
  const int cold_next = solver.solve(s.G, c_next, s.mu, o, p_cold).iterations;
  const int warm_next = solver.solve(s.G, c_next, s.mu, o, p).iterations;
  ASSERT_TRUE(solver.accuracy().converged);
  EXPECT_LT(warm_next, cold_next);
}

TEST_P(FrictionalContact, IterationCapReportsNotConvergedWithTheTrueResidual) {
  const Mechanics s = cube(2.0, 0.2, 0.5, 1.1);
  FrictionalContactSolver solver;
  Eigen::VectorXd p = Eigen::VectorXd::Zero(12);
  const ContactAccuracy& a = solver.solve(s.G, s.c, s.mu, options_for(GetParam(), 1e-13, 2), p);
  EXPECT_FALSE(a.converged);
  EXPECT_EQ(a.iterations, 2);
  EXPECT_GT(a.residual, 1e-13);
  // the reported criteria are those of the returned p (audited independently)
  const ContactAccuracy audit = contact_accuracy(s.G, s.c, s.mu, p);
  EXPECT_DOUBLE_EQ(a.residual, audit.residual);
  EXPECT_DOUBLE_EQ(a.complementarity, audit.complementarity);
  EXPECT_DOUBLE_EQ(a.signorini, audit.signorini);
  EXPECT_LE((solver.velocity() - (s.G * p + s.c)).norm(), 1e-15);
}

TEST_P(FrictionalContact, OverRelaxationReachesTheSameVelocity) {
  const Mechanics s = cube(2.0, 0.2, 0.5, 1.1);
  FrictionalContactOptions o = options_for(GetParam(), 1e-13, 10000);
  const Solved plain = solve(s, o);
  o.relaxation = GetParam() == ContactSolverMethod::Admm ? 1.6 : 1.3;
  const Solved relaxed = solve(s, o);
  ASSERT_TRUE(plain.accuracy.converged);
  ASSERT_TRUE(relaxed.accuracy.converged);
  EXPECT_LE((s.velocity_after(relaxed.p) - s.velocity_after(plain.p)).norm(), 1e-11);
}

TEST_P(FrictionalContact, NoHeapAllocationAfterReserve) {
  const Mechanics big = cube(2.0, 0.2, 0.5, 1.1);     // 4 contacts
  const Mechanics small = point_mass(2.0, 0.5, 1.1);  // 1 contact
  FrictionalContactOptions o = options_for(GetParam(), 1e-13, 10000);
  o.adaptive_rho = true;  // ADMM refactorizes on the way
  FrictionalContactSolver solver;
  solver.reserve(5);
  Eigen::VectorXd p_big = Eigen::VectorXd::Zero(12), p_small = Eigen::VectorXd::Zero(3);
  {
    const test::NoAllocGuard guard;
    solver.solve(big.G, big.c, big.mu, o, p_big);
    solver.solve(small.G, small.c, small.mu, o, p_small);
    solver.solve(big.G, big.c, big.mu, o, p_big);
  }
  EXPECT_TRUE(solver.accuracy().converged);
  EXPECT_EQ(solver.velocity().size(), 12);
}

TEST_P(FrictionalContact, NoContactsIsConvergedAtOnce) {
  FrictionalContactSolver solver;
  Eigen::VectorXd p(0);
  const ContactAccuracy& a = solver.solve(Eigen::MatrixXd(0, 0), Eigen::VectorXd(0),
                                          Eigen::VectorXd(0), options_for(GetParam(), 1e-9, 10), p);
  EXPECT_TRUE(a.converged);
  EXPECT_EQ(a.iterations, 0);
  EXPECT_EQ(solver.velocity().size(), 0);
}

INSTANTIATE_TEST_SUITE_P(Methods, FrictionalContact,
                         ::testing::Values(ContactSolverMethod::ProjectedGaussSeidel,
                                           ContactSolverMethod::Admm),
                         [](const ::testing::TestParamInfo<ContactSolverMethod>& method) {
                           return std::string(to_string(method.param));
                         });

// ----- the methods against each other, and the hard stack ------------------------------------

TEST(FrictionalContactSolver, PgsAndAdmmAgreeOnRandomFrictionalProblems) {
  std::mt19937 rng(5);
  int sliding = 0, sticking = 0, open = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int nc = 1 + trial % 6;
    const Mechanics s = random_mechanics(rng, nc, 0.6);
    const Solved pgs =
        solve(s, options_for(ContactSolverMethod::ProjectedGaussSeidel, 1e-12, 100000));
    const Solved admm = solve(s, options_for(ContactSolverMethod::Admm, 1e-12, 100000));
    ASSERT_TRUE(pgs.accuracy.converged) << trial;
    ASSERT_TRUE(admm.accuracy.converged) << trial;
    EXPECT_LE((pgs.sigma - admm.sigma).cwiseAbs().maxCoeff(), 1e-10) << trial;
    EXPECT_LE((pgs.p - admm.p).cwiseAbs().maxCoeff(), 1e-9) << trial;
    for (const Solved* r : {&pgs, &admm}) {
      EXPECT_LE(r->accuracy.signorini, 1e-11) << trial;
      EXPECT_LE(r->accuracy.complementarity, 1e-11) << trial;
      EXPECT_LE(r->accuracy.cone_violation, 1e-14) << trial;
      EXPECT_LE(r->accuracy.dual_violation, 1e-11) << trial;
    }
    for (int i = 0; i < nc; ++i) {
      if (admm.p(3 * i + 2) < 1e-9) ++open;
      else if (admm.sigma.segment<3>(3 * i).norm() < 1e-9) ++sticking;
      else ++sliding;
    }
  }
  // the draws exercised every regime of the Coulomb law
  EXPECT_GT(open, 5);
  EXPECT_GT(sticking, 5);
  EXPECT_GT(sliding, 5);
}

TEST(FrictionalContactSolver, StackWithTheHeaviestBodyOnTopDefeatsPgsAndSaysSo) {
  // 10 point masses, m_k = 10^(6k/9): 1 at the ground up to 1e6 on top. Gauss–Seidel on a
  // light body under a heavy one contracts by about m_top/(m_top + m_light) per sweep.
  Eigen::VectorXd masses(10);
  for (int k = 0; k < 10; ++k) masses(k) = std::pow(10.0, 6.0 * k / 9.0);
  const Mechanics s = stack(masses, 0.5);
  {  // ADMM: converged, σ ≈ 0 and the weights above each contact
    const Solved r = solve(s, options_for(ContactSolverMethod::Admm, 1e-10, 1000));
    ASSERT_TRUE(r.accuracy.converged);
    EXPECT_LE(r.accuracy.residual, 1e-10);
    EXPECT_LE(r.accuracy.iterations, 150);  // measured: 77
    EXPECT_LE(r.sigma.cwiseAbs().maxCoeff(), 1e-10);
    for (int i = 0; i < 10; ++i) {
      const double weight = kG * kDt * masses.tail(10 - i).sum();
      EXPECT_NEAR(r.p(3 * i + 2), weight, 1e-7 * weight) << i;
    }
  }
  {  // PGS: stops at its cap, far from the tolerance, and reports it
    const Solved r = solve(s, options_for(ContactSolverMethod::ProjectedGaussSeidel, 1e-10, 1000));
    EXPECT_FALSE(r.accuracy.converged);
    EXPECT_EQ(r.accuracy.iterations, 1000);
    EXPECT_GT(r.accuracy.residual, 1e-2);  // measured 7.7e-2 m/s: the stack sinks
    const ContactAccuracy audit = contact_accuracy(s.G, s.c, s.mu, r.p);
    EXPECT_DOUBLE_EQ(r.accuracy.residual, audit.residual);
  }
}

// ----- the exact local solve of PGS, ADMM on a singular G ------------------------------------

// A problem given by its numbers (G, c, μ).
struct Instance {
  Eigen::MatrixXd G;
  Eigen::VectorXd c, mu;
};

// One contact whose G couples the tangential and normal rows strongly (G_tn = 2.98 against
// G_nn = 1.42; eigenvalues 0.209, 2.18, 9.18), μ = 0.8. It slides: p = [0.00107282,
// 0.000994508, 0.00182859], σ_n = 0. The former local iteration of PGS (alternating normal and
// tangential projections, step 1/λ_max(G_tt)) cycled back to p = 0 every sweep: 2000 sweeps,
// residual 4.7e-3.
Instance coupled_single_contact() {
  Instance s;
  s.G.resize(3, 3);
  s.G << 8.0383830921408634, -0.23995028120802941, 2.9750959255693346, -0.23995028120802941,
      2.1144144095802528, 0.29109692967820389, 2.9750959255693346, 0.29109692967820389,
      1.4165619856602447;
  s.c.resize(3);
  s.c << -0.07758896831207629, -0.061486674248931748, -0.0060715582765442644;
  s.mu = Eigen::VectorXd::Constant(1, 0.8);
  return s;
}

// Two contacts, μ = 0.8, G of rank 5 (eigenvalues −8e-17, 0.093, 0.127, 0.665, 1.03, 9.2),
// symmetrised: both slide, p = [−0.0242245 −0.0408634 0.0593802 0.0181242 −0.0273312
// 0.0409932]. The former ADMM (De Saxcé correction on σ(z) = G z + c) did not converge:
// residual balancing set ρ = 0.2 ḡ at iteration 8, below the threshold (about 0.25 ḡ) under
// which that fixed point is unstable; residual near 5e-3 after 200000 iterations.
Instance singular_two_contacts() {
  Instance s;
  s.G.resize(6, 6);
  s.G << 3.1551087621391072, -3.788673284694156, -1.5943488285828042, 0.2812590201566279,
      0.026814306669707848, 0.07397597740316833,  //
      -3.788673284694156, 5.5845711533826137, 2.1035233334547616, 0.38659196129000267,
      0.041248579359306467, 0.13702072769005078,  //
      -1.5943488285828042, 2.1035233334547616, 0.98048228611747412, 0.02704351078440748,
      -0.049129637725540548, -0.11700262281429806,  //
      0.2812590201566279, 0.38659196129000267, 0.02704351078440748, 0.61628006085953202,
      -0.058201758003194791, 0.059285577373412279,  //
      0.026814306669707862, 0.041248579359306467, -0.049129637725540555, -0.058201758003194798,
      0.15412037249167632, 0.15652265240151109,  //
      0.073975977403168316, 0.13702072769005078, -0.11700262281429807, 0.059285577373412307,
      0.15652265240151109, 0.62027670941994573;
  s.G = (0.5 * (s.G + s.G.transpose())).eval();
  s.c.resize(6);
  s.c << 0.010951077619054339, 0.003501944293760384, -0.0079229455429397945, -0.028667210414799693,
      0.05610151481751266, -0.0078848558200231636;
  s.mu = Eigen::VectorXd::Constant(2, 0.8);
  return s;
}

enum class Regime { Open, Stick, Slide };

// The Coulomb law contact by contact on (p, σ = G p + c), with the Coulomb cone: open (p = 0,
// σ_n ≥ 0), stick (σ = 0, ‖p_t‖ ≤ μ p_n) or slide (σ_n = 0, ‖p_t‖ = μ p_n and p_t opposite σ_t:
// p_tᵀσ_t = −μ p_n ‖σ_t‖), within tol_p (impulse) and tol_v (velocity); the regimes found.
std::vector<Regime> expect_coulomb_law(const Eigen::MatrixXd& G, const Eigen::VectorXd& c,
                                       const Eigen::VectorXd& mu, const Eigen::VectorXd& p,
                                       double tol_p, double tol_v, const std::string& label) {
  const Eigen::VectorXd sigma = G * p + c;
  std::vector<Regime> regimes;
  for (int i = 0; i < mu.size(); ++i) {
    const Vector3 pi = p.segment<3>(3 * i), si = sigma.segment<3>(3 * i);
    const double pt = pi.head<2>().norm(), st = si.head<2>().norm();
    EXPECT_GE(pi(2), 0.0) << label << " contact " << i;
    EXPECT_LE(pt, mu(i) * pi(2) + tol_p) << label << " contact " << i;  // p ∈ K_μ
    EXPECT_GE(si(2), -tol_v) << label << " contact " << i;              // σ̃ ∈ K*_μ
    if (pi(2) <= tol_p) {
      regimes.push_back(Regime::Open);
      EXPECT_LE(pi.norm(), tol_p) << label << " contact " << i;
    } else if (si.norm() <= tol_v) {
      regimes.push_back(Regime::Stick);
    } else {
      regimes.push_back(Regime::Slide);
      EXPECT_LE(std::abs(si(2)), tol_v) << label << " contact " << i;
      EXPECT_NEAR(pt, mu(i) * pi(2), tol_p) << label << " contact " << i;
      EXPECT_NEAR(pi.head<2>().dot(si.head<2>()), -mu(i) * pi(2) * st, tol_p * st)
          << label << " contact " << i;
    }
  }
  return regimes;
}

TEST(FrictionalContactSolver, PgsSolvesAStronglyCoupledSlidingContactInOneSweep) {
  const Instance s = coupled_single_contact();
  const Eigen::Vector3d expected(0.00107282, 0.000994508, 0.00182859);  // measured, ADMM
  FrictionalContactSolver solver;
  Eigen::VectorXd p = Eigen::VectorXd::Zero(3);
  const ContactAccuracy& a =
      solver.solve(s.G, s.c, s.mu,
                   options_for(ContactSolverMethod::ProjectedGaussSeidel, 1e-14, 2000), p);
  ASSERT_TRUE(a.converged);
  EXPECT_EQ(a.iterations, 1);    // the local solve is exact: one sweep solves one contact
  EXPECT_LE(a.residual, 1e-16);  // measured 3.7e-18
  EXPECT_LE((p - expected).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_EQ(expect_coulomb_law(s.G, s.c, s.mu, p, 1e-15, 1e-15, "pgs"),
            std::vector<Regime>{Regime::Slide});
  const ContactAccuracy audit = contact_accuracy(s.G, s.c, s.mu, p, FrictionCone::Coulomb, 1e-14);
  EXPECT_TRUE(audit.converged);
  EXPECT_LE(audit.complementarity, 1e-18);
  EXPECT_LE(audit.cone_violation, 1e-18);
  // ADMM reaches the same sliding solution
  Eigen::VectorXd q = Eigen::VectorXd::Zero(3);
  ASSERT_TRUE(solver.solve(s.G, s.c, s.mu, options_for(ContactSolverMethod::Admm, 1e-13, 10000), q)
                  .converged);
  EXPECT_LE((q - p).cwiseAbs().maxCoeff(), 1e-12);
  // the pyramid: one sweep too, and ADMM agrees
  FrictionalContactOptions o = options_for(ContactSolverMethod::ProjectedGaussSeidel, 1e-14, 2000);
  o.cone = FrictionCone::Pyramid;
  p.setZero();
  ASSERT_TRUE(solver.solve(s.G, s.c, s.mu, o, p).converged);
  EXPECT_EQ(solver.accuracy().iterations, 1);
  o.method = ContactSolverMethod::Admm;
  o.tolerance = 1e-13;
  q.setZero();
  ASSERT_TRUE(solver.solve(s.G, s.c, s.mu, o, q).converged);
  EXPECT_LE((q - p).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(FrictionalContactSolver, AdmmConvergesOnASingularTwoContactProblem) {
  const Instance s = singular_two_contacts();
  {
    Eigen::FullPivLU<Eigen::MatrixXd> lu(s.G);
    lu.setThreshold(1e-10);
    EXPECT_EQ(lu.rank(), 5);
  }
  const double tol = 1e-10;
  const Eigen::VectorXd expected =
      (Eigen::VectorXd(6) << -0.0242245, -0.0408634, 0.0593802, 0.0181242, -0.0273312, 0.0409932)
          .finished();  // measured, PGS
  FrictionalContactSolver solver;
  Eigen::VectorXd p = Eigen::VectorXd::Zero(6);
  const ContactAccuracy& a =
      solver.solve(s.G, s.c, s.mu, options_for(ContactSolverMethod::Admm, tol, 100000), p);
  ASSERT_TRUE(a.converged);
  EXPECT_LE(a.residual, tol);
  EXPECT_LE(a.iterations, 300);  // measured 129 (200000 did not suffice before)
  EXPECT_LE((p - expected).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_EQ(expect_coulomb_law(s.G, s.c, s.mu, p, 1e-9, 1e-9, "admm"),
            (std::vector<Regime>{Regime::Slide, Regime::Slide}));
  EXPECT_TRUE(contact_accuracy(s.G, s.c, s.mu, p, FrictionCone::Coulomb, tol).converged);
  const Eigen::VectorXd sigma = solver.velocity();
  // PGS: the same solution (G is singular, but the sliding law pins p here)
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  const ContactAccuracy& b =
      solver.solve(s.G, s.c, s.mu,
                   options_for(ContactSolverMethod::ProjectedGaussSeidel, tol, 10000), q);
  ASSERT_TRUE(b.converged);
  EXPECT_LE(b.iterations, 50);  // measured 12 (63 with the former local iteration)
  EXPECT_LE((solver.velocity() - sigma).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LE((q - p).cwiseAbs().maxCoeff(), 1e-8);
  // the pyramid: ADMM converges; PGS's sweeps 2-cycle at ω = 1 (residual 3.5e-4, the former
  // local iteration too: 1.4e-2), each local solve being exact; under-relaxation ends it
  FrictionalContactOptions pyramid = options_for(ContactSolverMethod::Admm, tol, 100000);
  pyramid.cone = FrictionCone::Pyramid;
  p.setZero();
  ASSERT_TRUE(solver.solve(s.G, s.c, s.mu, pyramid, p).converged);
  EXPECT_LE(solver.accuracy().iterations, 600);  // measured 261
  const Eigen::VectorXd sigma_pyramid = solver.velocity();
  pyramid.method = ContactSolverMethod::ProjectedGaussSeidel;
  pyramid.relaxation = 0.7;
  q.setZero();
  ASSERT_TRUE(solver.solve(s.G, s.c, s.mu, pyramid, q).converged);
  EXPECT_LE(solver.accuracy().iterations, 100);  // measured 21
  EXPECT_LE((solver.velocity() - sigma_pyramid).cwiseAbs().maxCoeff(), 1e-9);
  // the cause: ρ = 0.2 ḡ, where balancing had left the former iteration, now converges
  FrictionalContactOptions fixed = options_for(ContactSolverMethod::Admm, tol, 100000);
  fixed.adaptive_rho = false;
  for (double rho : {0.01, 0.2, 1.0, 3.0}) {
    fixed.rho = rho;
    p.setZero();
    EXPECT_TRUE(solver.solve(s.G, s.c, s.mu, fixed, p).converged) << "rho " << rho;
    EXPECT_LE(solver.accuracy().iterations, 5000) << "rho " << rho;  // measured ≤ 1341
  }
}

// Random SPD W = [W_tt r; rᵀ w] with w = w₀ (1 + ε), w₀ = rᵀ W_tt⁻¹ r, ε ∈ [0.01, 1]: the
// Schur complement w − w₀ of W_tt is at most w/2, so that the normal row is nearly a
// combination of the tangential ones (strong coupling; μ‖r‖ > w, the Painlevé-like case, in
// a quarter of the draws); b random, pushing in (b_n < 0) 85 % of the time.
Instance random_coupled_contact(std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  // one draw per statement: the order of evaluation of arguments is unspecified
  const auto draws = [&](auto& distribution, int count) {
    Eigen::VectorXd v(count);
    for (int k = 0; k < count; ++k) v(k) = distribution(rng);
    return v;
  };
  const Eigen::VectorXd a = draws(normal, 4), u = draws(uniform, 6), t = draws(normal, 4);
  Eigen::Matrix2d A;
  A << a(0), a(1), a(2), a(3);
  const Eigen::Matrix2d Wtt = A * A.transpose() + 0.5 * Eigen::Matrix2d::Identity();
  const Eigen::Vector2d r = (0.3 + 2.7 * u(0)) * t.head<2>();
  const double w0 = r.dot(Wtt.ldlt().solve(r));
  Instance s;
  s.G.resize(3, 3);
  s.G.topLeftCorner<2, 2>() = Wtt;
  s.G.block<2, 1>(0, 2) = r;
  s.G.block<1, 2>(2, 0) = r.transpose();
  s.G(2, 2) = w0 * (1.0 + std::pow(10.0, -2.0 * u(1)));
  s.c = Eigen::Vector3d(t(2), t(3), u(2) < 0.85 ? -u(3) : u(3));
  s.mu = Eigen::VectorXd::Constant(1, u(4) < 0.1 ? 0.0 : 1.5 * u(5));
  return s;
}

TEST(FrictionalContactSolver, PgsSolvesRandomStronglyCoupledContactsInOneSweep) {
  for (FrictionCone cone : {FrictionCone::Coulomb, FrictionCone::Pyramid}) {
    std::mt19937 rng(17);
    int painleve = 0, open = 0, stick = 0, slide = 0;
    FrictionalContactSolver solver(1);
    for (int trial = 0; trial < 300; ++trial) {
      const Instance s = random_coupled_contact(rng);
      const std::string label = std::string(to_string(cone)) + " trial " + std::to_string(trial);
      if (s.mu(0) * s.G.block<2, 1>(0, 2).norm() > s.G(2, 2)) ++painleve;
      FrictionalContactOptions o =
          options_for(ContactSolverMethod::ProjectedGaussSeidel, 1e-11, 100);
      o.cone = cone;
      Eigen::VectorXd p = Eigen::VectorXd::Zero(3);
      const ContactAccuracy& a = solver.solve(s.G, s.c, s.mu, o, p);
      ASSERT_TRUE(a.converged) << label << " residual " << a.residual;
      EXPECT_LE(a.iterations, 1) << label;  // 0: p = 0 is already the solution (open)
      const Eigen::Vector3d sigma = solver.velocity();
      const double scale = 1.0 + p.norm();
      if (cone == FrictionCone::Coulomb) {
        const Regime regime =
            expect_coulomb_law(s.G, s.c, s.mu, p, 1e-10 * scale, 1e-10, label).front();
        open += regime == Regime::Open;
        stick += regime == Regime::Stick;
        slide += regime == Regime::Slide;
      }
      // ADMM from p = 0 finds the same solution (PGS takes the least p_n when there are
      // several; ADMM was seen to reach that one)
      o.method = ContactSolverMethod::Admm;
      o.max_iterations = 20000;
      Eigen::VectorXd q = Eigen::VectorXd::Zero(3);
      ASSERT_TRUE(solver.solve(s.G, s.c, s.mu, o, q).converged) << label;
      EXPECT_LE((q - p).cwiseAbs().maxCoeff(), 1e-8 * scale) << label;
      EXPECT_LE((solver.velocity() - sigma).cwiseAbs().maxCoeff(), 1e-9) << label;
    }
    EXPECT_GT(painleve, 40) << to_string(cone);  // μ‖r‖ > w
    if (cone == FrictionCone::Coulomb) {
      EXPECT_GT(open, 20);
      EXPECT_GT(stick, 10);
      EXPECT_GT(slide, 100);
    }
  }
}

TEST(FrictionalContactSolver, PgsSolvesSingularContactBlocksInOneSweep) {
  // W = J Jᵀ with J 3×2 (rank 2) or 3×1 (rank 1): the contact moves in fewer than 3
  // directions; b = W v is reachable (the velocity of some motion), pushing in mostly
  std::mt19937 rng(23);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (FrictionCone cone : {FrictionCone::Coulomb, FrictionCone::Pyramid}) {
    for (int trial = 0; trial < 200; ++trial) {
      const int rank = 1 + trial % 2;
      Eigen::MatrixXd J(3, rank);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < rank; ++j) J(i, j) = normal(rng);
      const Eigen::MatrixXd W = J * J.transpose();
      Eigen::VectorXd b = W * Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
      if ((b(2) > 0.0) == (uniform(rng) < 0.85)) b = -b;
      const Eigen::VectorXd mu = Eigen::VectorXd::Constant(1, 1.5 * uniform(rng));
      FrictionalContactOptions o =
          options_for(ContactSolverMethod::ProjectedGaussSeidel, 1e-11, 100);
      o.cone = cone;
      FrictionalContactSolver solver;
      Eigen::VectorXd p = Eigen::VectorXd::Zero(3);
      const std::string label = std::string(to_string(cone)) + " trial " + std::to_string(trial);
      ASSERT_TRUE(solver.solve(W, b, mu, o, p).converged) << label;
      EXPECT_LE(solver.accuracy().iterations, 1) << label;
      if (cone == FrictionCone::Coulomb)
        expect_coulomb_law(W, b, mu, p, 1e-10 * (1.0 + p.norm()), 1e-10, label);
    }
  }
}

TEST(FrictionalContactSolver, ExactLocalSolvesAllocateNothing) {
  const Instance one = coupled_single_contact();  // the several-roots path of the local solve
  const Instance two = singular_two_contacts();
  FrictionalContactSolver solver(2);
  Eigen::VectorXd p1 = Eigen::VectorXd::Zero(3), p2 = Eigen::VectorXd::Zero(6);
  for (FrictionCone cone : {FrictionCone::Coulomb, FrictionCone::Pyramid}) {
    FrictionalContactOptions o =
        options_for(ContactSolverMethod::ProjectedGaussSeidel, 1e-12, 1000);
    o.cone = cone;
    o.relaxation = 0.7;  // the pyramid's sweeps 2-cycle on `two` at ω = 1 (see above)
    {
      const test::NoAllocGuard guard;
      solver.solve(one.G, one.c, one.mu, o, p1);
      solver.solve(two.G, two.c, two.mu, o, p2);
    }
    EXPECT_TRUE(solver.accuracy().converged) << to_string(cone);
    p1.setZero();
    p2.setZero();
  }
}

// ----- bad input -----------------------------------------------------------------------------

template <typename E, typename F>
void expect_error(F f, const std::string& substring) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one containing '" << substring << "'";
  } catch (const E& e) {
    EXPECT_NE(std::string(e.what()).find(substring), std::string::npos) << e.what();
  }
}

TEST(FrictionalContactSolver, RejectsBadInputWithTypedErrors) {
  const Mechanics s = cube(2.0, 0.2, 0.5, 0.0);
  FrictionalContactSolver solver;
  const FrictionalContactOptions o;
  Eigen::VectorXd p = Eigen::VectorXd::Zero(12);
  const auto run = [&](const Eigen::MatrixXd& G, const Eigen::VectorXd& c,
                       const Eigen::VectorXd& mu, const FrictionalContactOptions& opt,
                       Eigen::VectorXd& p_io) { solver.solve(G, c, mu, opt, p_io); };
  // sizes
  expect_error<SizeError>([&] { run(s.G, Eigen::VectorXd::Zero(11), s.mu, o, p); },
                          "c: expected a length that is a multiple of 3");
  expect_error<SizeError>([&] { run(s.G.topRows(9), s.c, s.mu, o, p); },
                          "G rows: expected 12, got 9");
  expect_error<SizeError>([&] { run(s.G.leftCols(9), s.c, s.mu, o, p); },
                          "G cols: expected 12, got 9");
  expect_error<SizeError>([&] { run(s.G, s.c, s.mu.head(3), o, p); }, "mu: expected 4, got 3");
  Eigen::VectorXd p_short = Eigen::VectorXd::Zero(9);
  expect_error<SizeError>([&] { run(s.G, s.c, s.mu, o, p_short); }, "p: expected 12, got 9");
  // values
  Eigen::MatrixXd G_nan = s.G;
  G_nan(3, 4) = std::nan("");
  expect_error<DomainError>([&] { run(G_nan, s.c, s.mu, o, p); }, "G: non-finite value");
  Eigen::VectorXd c_inf = s.c;
  c_inf(5) = INFINITY;
  expect_error<DomainError>([&] { run(s.G, c_inf, s.mu, o, p); }, "c: non-finite value");
  Eigen::VectorXd p_nan = p;
  p_nan(0) = std::nan("");
  expect_error<DomainError>([&] { run(s.G, s.c, s.mu, o, p_nan); }, "p: non-finite value");
  Eigen::VectorXd mu_neg = s.mu;
  mu_neg(2) = -0.1;
  expect_error<DomainError>([&] { run(s.G, s.c, mu_neg, o, p); },
                            "mu: expected a friction coefficient >= 0 at contact 2, got -0.1");
  Eigen::MatrixXd G_asym = s.G;
  G_asym(7, 1) += 1e-3;
  expect_error<DomainError>([&] { run(G_asym, s.c, s.mu, o, p); }, "G: not symmetric: G(7,1)");
  Eigen::MatrixXd G_neg = s.G;
  G_neg(4, 4) = -1.0;
  expect_error<DomainError>([&] { run(G_neg, s.c, s.mu, o, p); },
                            "G: negative diagonal entry G(4,4) = -1");
  // ADMM factorizes G + (ρ + η) I: an indefinite G with a positive diagonal is caught there
  Eigen::MatrixXd G_indef = Eigen::MatrixXd::Identity(3, 3);
  G_indef(0, 2) = G_indef(2, 0) = 3.0;
  Eigen::VectorXd p3 = Eigen::VectorXd::Zero(3);
  expect_error<DomainError>(
      [&] { run(G_indef, Eigen::Vector3d(0, 0, -1), Eigen::VectorXd::Constant(1, 0.5), o, p3); },
      "G: not positive semi-definite");
  // options
  const auto with = [&](auto set) {
    FrictionalContactOptions bad;
    set(bad);
    return bad;
  };
  expect_error<DomainError>(
      [&] { run(s.G, s.c, s.mu, with([](auto& b) { b.tolerance = 0.0; }), p); },
      "FrictionalContactOptions.tolerance: expected a finite value > 0, got 0");
  expect_error<DomainError>(
      [&] { run(s.G, s.c, s.mu, with([](auto& b) { b.max_iterations = 0; }), p); },
      "FrictionalContactOptions.max_iterations: expected an integer >= 1, got 0");
  expect_error<DomainError>(
      [&] { run(s.G, s.c, s.mu, with([](auto& b) { b.relaxation = 2.0; }), p); },
      "FrictionalContactOptions.relaxation: expected a value in (0, 2), got 2");
  expect_error<DomainError>([&] { run(s.G, s.c, s.mu, with([](auto& b) { b.rho = -1.0; }), p); },
                            "FrictionalContactOptions.rho: expected a finite value > 0, got -1");
  expect_error<DomainError>(
      [&] { run(s.G, s.c, s.mu, with([](auto& b) { b.local_iterations = 0; }), p); },
      "FrictionalContactOptions.local_iterations");
  expect_error<DomainError>(
      [&] { run(s.G, s.c, s.mu, with([](auto& b) { b.rho_update_factor = 1.0; }), p); },
      "FrictionalContactOptions.rho_update_factor");
  expect_error<DomainError>(
      [&] { run(s.G, s.c, s.mu, with([](auto& b) { b.max_rho_updates = -1; }), p); },
      "FrictionalContactOptions.max_rho_updates: expected an integer >= 0, got -1");
  expect_error<DomainError>([&] { solver.reserve(-1); }, "expected max_contacts >= 0, got -1");
  // the audit function checks the same
  expect_error<SizeError>([&] { contact_accuracy(s.G, s.c, s.mu, p_short); },
                          "p: expected 12, got 9");
  expect_error<DomainError>([&] { contact_accuracy(s.G, s.c, mu_neg, p); }, "at contact 2");
}

}  // namespace
}  // namespace rodyn
