#pragma once
/// Rigid contacts with exact Coulomb friction for one velocity-level time step, posed on the
/// Delassus operator as a nonlinear complementarity problem (NCP) and solved by projected
/// Gauss–Seidel on contact blocks or by ADMM on the De Saxcé cone complementarity.
///
/// Symbols (nc contacts; contact i has a frame with axes [t1, t2, n], the normal LAST):
///   G        Delassus operator J M⁻¹ Jᵀ (3nc×3nc), symmetric positive SEMI-definite
///            (redundant contacts, e.g. four corners of a box, make it singular)
///   c        free velocity (3nc): the contact velocity with zero impulse, plus any bias the
///            caller adds (restitution, position correction) in the normal entries
///   p        impulses (3nc), p_i = [p_t1, p_t2, p_n] on the robot, contact-frame axes
///   σ        contact velocity after the step, σ = G p + c
///   μ        friction coefficients (nc), μ_i ≥ 0
///   K_μ      friction cone  {p : ‖p_t‖ ≤ μ p_n}             (Coulomb, second-order cone)
///            or pyramid     {p : |p_t1|, |p_t2| ≤ μ p_n}    (4 facets, FrictionCone::Pyramid)
///   K*_μ     its dual cone  {σ : μ‖σ_t‖ ≤ σ_n}  (pyramid: {σ : μ‖σ_t‖₁ ≤ σ_n})
///   σ̃        De Saxcé velocity  σ̃_i = σ_i + [0, 0, μ_i ‖σ_t,i‖]  (pyramid: μ_i ‖σ_t,i‖₁)
///
/// The contact law, per contact (De Saxcé's bipotential form of the exact Coulomb law):
///   K_μ ∋ p_i  ⊥  σ̃_i ∈ K*_μ                                              (NCP)
/// It holds iff the contact is open (p_i = 0, σ_n ≥ 0), sticks (σ_i = 0, p_i ∈ K_μ) or slides
/// (σ_n = 0, p_t = −μ p_n σ_t/‖σ_t‖). With μ = 0 it is the LCP 0 ≤ p_n ⊥ σ_n ≥ 0. Fixing the
/// correction s_i = [0, 0, μ_i ‖σ_t,i‖] turns it into the cone complementarity problem (CCP)
///   K_μ ∋ p ⊥ G p + c + s ∈ K*_μ  ⇔  p = argmin_{p ∈ K_μ} ½ pᵀGp + (c + s)ᵀp,
/// the convex problem ADMM iterates on while it updates s.
/// Ref: [De Saxcé & Feng 1998], [Acary & Brogliato 2008, ch. 13], [Anitescu & Tasora 2010],
///      [Le Lidec et al. 2024], [Carpentier et al. 2021], [Jourdan, Alart & Jean 1998].

#include <Eigen/Core>

#include "rodyn/math/types.hpp"

namespace rodyn {

/// Shape of the friction cone K_μ (see the symbol table above).
///   Coulomb  ‖p_t‖₂ ≤ μ p_n    exact isotropic Coulomb friction (second-order cone)
///   Pyramid  ‖p_t‖∞ ≤ μ p_n    4-facet pyramid with edges between t1 and t2; it contains
///                              the Coulomb cone and allows μ√2 p_n along the diagonals
/// Ref: [Stewart & Trinkle 1996] for polyhedral cones.
enum class FrictionCone { Coulomb, Pyramid };

/// Iterative method of FrictionalContactSolver (both converge to the same law (NCP)).
///   ProjectedGaussSeidel  nonsmooth block Gauss–Seidel on the contacts
///   Admm                  ADMM on the CCP with the De Saxcé correction and adaptive ρ
enum class ContactSolverMethod { ProjectedGaussSeidel, Admm };

/// "coulomb", "pyramid".
const char* to_string(FrictionCone cone);
/// "projected_gauss_seidel", "admm".
const char* to_string(ContactSolverMethod method);

/// Settings of FrictionalContactSolver::solve(). Every parameter is explicit with its default.
/// ρ and η are relative to the mean diagonal ḡ = tr(G)/(3nc) of G, so that the defaults do
/// not depend on the units of mass.
struct FrictionalContactOptions {
  ContactSolverMethod method = ContactSolverMethod::Admm;
  FrictionCone cone = FrictionCone::Coulomb;
  /// Most iterations (PGS sweeps over all contacts, or ADMM iterations), ≥ 1. A solve that
  /// reaches it reports converged = false with its residual.
  int max_iterations = 1000;
  /// Stop once ContactAccuracy::residual ≤ tolerance (> 0; velocity units, m/s).
  double tolerance = 1e-10;
  /// Relaxation ω ∈ (0, 2). PGS: p_i ← Π_K(p_i + ω (p_i,local − p_i)), ω > 1 over-relaxes,
  /// ω < 1 damps sweeps that cycle.
  /// ADMM: λ̂ = ω λ + (1 − ω) z (over-relaxed ADMM [Boyd et al. 2011, 3.4.3]).
  double relaxation = 1.0;
  /// PGS with the pyramid only: passes of the former local iteration (alternating normal and
  /// tangential projections), the last resort when no mode of the exact enumeration holds
  /// (a degenerate, singular block), ≥ 1. The Coulomb local solve is exact and ignores it.
  int local_iterations = 3;
  /// ADMM: initial penalty ρ = rho · ḡ, > 0.
  double rho = 1.0;
  /// ADMM: proximal weight η = proximal · ḡ ≥ 0 added to ρ in the linear step (keeps
  /// G + (ρ + η) I well conditioned when adaptation drives ρ down on a singular G).
  double proximal = 1e-6;
  /// ADMM: residual balancing. When ḡ‖λ − z‖∞ > rho_update_ratio · ρ‖z − z⁻‖∞, ρ is
  /// multiplied by rho_update_factor (and divided in the converse case); each change
  /// refactorizes G + (ρ + η) I (O((3nc)³/3)). ρ stays within ḡ·[1e-8, 1e8].
  bool adaptive_rho = true;
  double rho_update_ratio = 10.0;  ///< > 1
  double rho_update_factor = 5.0;  ///< > 1
  /// ADMM: most changes of ρ in one solve (≥ 0); ρ stays fixed after the last one, so that
  /// the fixed-ρ iteration, which converges, is what runs in the end (see the class notes).
  int max_rho_updates = 20;
  /// G must be symmetric: |G(i,j) − G(j,i)| ≤ symmetry_tolerance · max|G| (≥ 0). Products
  /// use G as given; ADMM factorizes its lower triangle.
  double symmetry_tolerance = 1e-9;
};

/// Accuracy of impulses p on (G, c, μ): all absolute, computed on p and σ = G p + c, each
/// the maximum over the contacts i; 0 exactly when p solves (NCP).
/// The normal complementarity uses σ_n, not σ̃_n: a sliding contact has p_n > 0, σ_n = 0 and
/// σ̃_n = μ‖σ_t‖ > 0, so min(p_n, σ̃_n) would not vanish at the exact solution.
/// The dual-cone test reduces to σ_n ≥ 0, since μ‖σ̃_t‖ − σ̃_n = −σ_n.
struct ContactAccuracy {
  double signorini = 0.0;        ///< max_i |min(p_n,i, σ_n,i)|            (impulse or velocity)
  double complementarity = 0.0;  ///< max_i |p_iᵀ σ̃_i|                     (impulse × velocity)
  double cone_violation = 0.0;   ///< max_i max(0, ‖p_t,i‖ − μ_i p_n,i, −p_n,i)  (impulse)
  double dual_violation = 0.0;  ///< max_i max(0, μ_i‖σ̃_t,i‖ − σ̃_n,i) = max(0, −σ_n,i)
  /// Fixed-point (natural map) residual that the stopping test uses, velocity units:
  ///   max_i g_i ‖p_i − Π_K(p_i − σ̃_i / g_i)‖₂,   g_i = tr(G_ii)/3
  /// (Π_K the exact projection onto K_μ_i); with μ = 0 and p ∈ K it is the min-map
  /// max_i |min(g_i p_n,i, σ_n,i)|.
  double residual = 0.0;
  int iterations = 0;      ///< iterations done (0: the warm start already met the tolerance)
  bool converged = false;  ///< residual ≤ tolerance
};

/// Euclidean projection onto the Coulomb cone K_μ = {‖p_t‖ ≤ μ p_n}, closed form
/// (x = [x_t; x_n], t = ‖x_t‖):
///   x                                        if t ≤ μ x_n       (inside)
///   0                                        if μ t ≤ −x_n      (inside the polar cone −K*_μ)
///   ((x_n + μ t)/(1 + μ²)) [μ x_t/t; 1]      otherwise          (onto the boundary ray)
/// Ref: [Acary & Brogliato 2008, 13.2]. @pre μ ≥ 0 finite (not checked: inner loops).
Vector3 project_to_cone(const Vector3& x, double mu);

/// Euclidean projection onto the pyramid {|p_t1|, |p_t2| ≤ μ p_n}, closed form: for a given
/// p_n ≥ 0 the optimal p_t is the clamp of x_t to [−μ p_n, μ p_n]², which leaves the convex
/// piecewise quadratic  f(p_n) = (x_n − p_n)² + Σ_k max(0, |x_tk| − μ p_n)²  to minimize.
/// @pre μ ≥ 0 finite (not checked).
Vector3 project_to_pyramid(const Vector3& x, double mu);

/// project_to_cone or project_to_pyramid as `cone` says.
Vector3 project_to_friction_cone(const Vector3& x, double mu, FrictionCone cone);

/// The criteria of ContactAccuracy for any impulses p on (G, c, μ), to audit a solution from
/// any source; converged = residual ≤ tolerance, iterations = 0. Allocates σ.
/// @param G  Delassus operator (3nc×3nc), used as given (symmetry is not checked)
/// @param c  free velocity (3nc);  @param mu  friction coefficients (nc);  @param p  (3nc)
/// @throws SizeError on a wrong length, DomainError on a non-finite entry or μ_i < 0
ContactAccuracy contact_accuracy(const Eigen::Ref<const Eigen::MatrixXd>& G,
                                 const Eigen::Ref<const Eigen::VectorXd>& c,
                                 const Eigen::Ref<const Eigen::VectorXd>& mu,
                                 const Eigen::Ref<const Eigen::VectorXd>& p,
                                 FrictionCone cone = FrictionCone::Coulomb, double tolerance = 0.0);

/// Solver of (NCP) for one time step; holds only its workspace (reusable across steps and
/// problem sizes; the caller keeps p between steps for the warm start).
///
/// ProjectedGaussSeidel: sweep the contacts i = 1..nc, each time solving the local problem
/// of contact i with the others fixed, exactly (to rounding), then relaxing
///   p_i ← Π_K(p_i + ω (p_i,local − p_i)),     σ_i = W p_i + b,  W = G_ii,
///   b = c_i + Σ_{j≠i} G_ij p_j.
/// Needs only positive diagonal blocks: singular G (and singular W) is fine; the rate of the
/// sweeps degrades with the mass ratio (see the tests). Cost O((3nc)²) per sweep.
/// Ref: [Jourdan, Alart & Jean 1998], [Acary & Brogliato 2008, 13.7].
///
/// The local problem: one contact, K_μ ∋ p ⊥ σ̃ ∈ K*_μ, σ = W p + b, W symmetric PSD.
/// Write W = [W_tt r; rᵀ w] (w = W_nn > 0, r = W_tn the tangential–normal coupling).
///   open    b_n ≥ 0  ⇒  p = 0 (then σ = b, σ_n ≥ 0: the law holds; taken first).
/// Otherwise p_n > 0, so σ_n = 0, which eliminates p_n (Schur complement of w):
///   p_n = −(b_n + rᵀp_t)/w,   σ_t = S p_t + β,   S = W_tt − r rᵀ/w ⪰ 0,   β = b_t − r b_n/w.
/// Stick (σ_t = 0, ‖p_t‖ ≤ μ p_n) and slide (σ_t = −α p_t with α = ‖σ_t‖/‖p_t‖ > 0,
/// ‖p_t‖ = μ p_n) are one family: a tangential "damping" α ≥ 0,
///   (S + α I) p_t(α) = −β,   F(α) = ‖p_t(α)‖ − μ p_n(α),
///   stick  ⇔  F(0) ≤ 0,         slide  ⇔  F(α) = 0 at some α > 0.
/// ‖p_t(α)‖ ≤ ‖β‖/α and p_n(α) ≥ (|b_n| − ‖r‖‖p_t‖)/w give F(α₁) < 0 at
///   α₁ = 2 ‖β‖ (w + μ‖r‖) / (μ |b_n|),
/// so if stick fails (F(0) > 0), F has a root in (0, α₁) by the intermediate value theorem:
/// the local problem always has a solution, and bracketing finds one. With S = Q diag(s) Qᵀ
/// (one 2×2 Jacobi rotation) p_t(α) = −Q (Qᵀβ ./ (s + α)) is explicit; F's real roots are
/// among those of a quartic in α (F · (‖p_t‖ + μ p_n) · Π_k (s_k + α)²): when Descartes'
/// rule of signs allows at most one root on (0, α₁) (or p_n(α) is monotone), one safeguarded
/// Newton solve on the secular form ψ(α) = 1/‖p_t‖ − 1/(μ p_n) brackets it to rounding
/// [Moré & Sorensen 1983]; otherwise the critical points of the quartic cut (0, α₁) into
/// pieces with one root at most, and every sign change of F is solved.
/// Uniqueness does not hold in general: strong coupling (μ‖r‖ of the order of w or more, as
/// in a Painlevé-like configuration) can give one contact a stick and two slides at once.
/// Among them the local solve takes the least p_n: the one ADMM from p = 0 reached on all
/// of 23000 random strongly coupled contacts where it converged (all but 2 with the pyramid). A null direction
/// of S (singular W) is handled as a pseudo-inverse when β has no component along it, else
/// stick is ruled out.
/// Pyramid: with p_n > 0 each tangential k sticks (σ_tk = 0, |p_tk| ≤ μ p_n) or slides
/// (p_tk = −m μ p_n, m σ_tk ≥ 0, m = ±1): 3² = 9 linear 3×3 systems, exact, and the valid one
/// with the least p_n wins (a degenerate block falls back on local_iterations passes of
/// alternating projections). Example: G_ii eigenvalues 0.21, 2.2, 9.2 with G_tn = 2.98 against
/// G_nn = 1.42 and μ = 0.8: the former alternating projections cycled at p = 0 for 2000
/// sweeps (residual 4.7e-3), the exact solve ends in one sweep (residual 4e-18, sliding).
/// Exact local solves do not make the sweeps converge: with the pyramid, the 2-contact
/// example under Admm below 2-cycles at ω = 1 (residual 3.5e-4, 1.4e-2 with the former local
/// iteration), and ω = 0.7 converges in 21 sweeps.
///
/// Admm: ADMM on the CCP with the splitting λ = z, z ∈ K_μ, dual y (→ −σ̃), k = 0, 1, …
///   (G + (ρ + η) I) λ = ρ z + η λ⁻ − y − c − s       (linear step, Cholesky factor kept)
///   λ̂ = ω λ + (1 − ω) z,   z ← Π_K(λ̂ + y/ρ),   y ← y + ρ (λ̂ − z)
///   s_i = [0, 0, μ_i φ(y_t,i)]                        (De Saxcé correction, on the dual)
/// with ρ adapted by residual balancing at most max_rho_updates times. G + (ρ + η) I is
/// positive definite for singular G. Returns p = z ∈ K_μ; σ = G z + c serves the stopping
/// test only. Cost O((3nc)²) per iteration, O((3nc)³/3) per factorization (at the start and
/// after each ρ change).
/// Ref: [Le Lidec et al. 2024], [Carpentier et al. 2021], [Boyd et al. 2011, 3.4.1].
/// Why the correction is taken on the dual and ρ settles: with s from the primal velocity
/// σ(z) = G z + c (the former update), the De Saxcé fixed point is not a monotone operator
/// and converges only for ρ above a problem-dependent threshold, and on a singular or strongly
/// coupled G residual balancing takes ρ below it and the iterates wander. Example: 2
/// contacts, μ = 0.8, G of rank 5 (eigenvalues 0, 0.093, 0.13, 0.66, 1.0, 9.2): balancing set
/// ρ = 0.2 ḡ at iteration 8 and kept it, and the residual oscillated near 5e-3 for 200000
/// iterations, while any fixed ρ ≥ 0.3 ḡ converged and, with μ = 0 or G + I in place of G,
/// every ρ did.
/// On the dual, −y ∈ K*_μ is complementary to z after every projection (Moreau) and moves by
/// ρ (λ̂ − z) per iteration, so the correction follows the iterates smoothly: that problem then
/// converges for every fixed ρ in ḡ·[0.01, 3] and, with balancing, in 129 iterations.
/// Balancing at every iteration can still cycle (3 % of 600 random strongly coupled single
/// contacts, 8 % with the pyramid); the convergence theory of ADMM with a varying penalty
/// holds once ρ stays fixed after finitely many changes [Boyd et al. 2011, 3.4.1], hence
/// max_rho_updates. Measured on 3600 random problems (1 to 8 contacts, full-rank, singular
/// and rigid-body G, both cones, μ ≤ 1.2, tolerance 1e-10): 114 failures in 20000
/// iterations before, none after. The De Saxcé iteration has no general convergence proof:
/// a failure is reported (converged = false), not hidden.
///
/// Warm start: p holds the previous impulses on entry (zeros for a cold start); it is
/// projected onto K_μ first. ADMM also starts its dual at y = −σ̃(p), so that re-solving from
/// a solution stops after at most one iteration.
class FrictionalContactSolver {
 public:
  FrictionalContactSolver() = default;
  /// reserve(max_contacts).
  explicit FrictionalContactSolver(int max_contacts);

  /// Allocates the workspace for up to max_contacts contacts (≥ 0), (3·max_contacts)² doubles
  /// for ADMM's factor included: solve() then allocates nothing while nc ≤ max_contacts.
  /// @throws DomainError if max_contacts < 0
  void reserve(int max_contacts);
  /// The number of contacts reserve() (or the largest solve so far) made room for.
  int reserved_contacts() const { return reserved_; }

  /// Solves (NCP) for p (in: warm start, out: solution), σ = G p + c, and evaluates the
  /// criteria on the result. nc = c.size()/3; nc = 0 returns at once (converged).
  /// @param G        Delassus operator (3nc×3nc), symmetric positive semi-definite
  /// @param c        free velocity (3nc), contact-frame axes [t1, t2, n] per contact
  /// @param mu       friction coefficients (nc), ≥ 0
  /// @param options  method, cone, stopping test, parameters
  /// @param p        (3nc) impulses: warm start in, solution out
  /// @return         the criteria of the result (also accuracy()); velocity() gives σ
  /// No heap allocation when nc ≤ reserved_contacts() (otherwise the workspace grows first).
  /// @throws SizeError (c not 3nc long, G not 3nc×3nc, mu not nc, p not 3nc),
  ///         DomainError (non-finite entry, μ_i < 0, an option out of range, G not symmetric
  ///         within options.symmetry_tolerance, a negative diagonal entry of G, and, for
  ///         ADMM, G + (ρ + η) I not positive definite: G indefinite)
  const ContactAccuracy& solve(const Eigen::Ref<const Eigen::MatrixXd>& G,
                               const Eigen::Ref<const Eigen::VectorXd>& c,
                               const Eigen::Ref<const Eigen::VectorXd>& mu,
                               const FrictionalContactOptions& options,
                               Eigen::Ref<Eigen::VectorXd> p);

  /// The criteria of the last solve.
  const ContactAccuracy& accuracy() const { return accuracy_; }
  /// σ = G p + c (3nc) of the last solve (a view into the workspace, valid until the next
  /// solve or reserve).
  Eigen::Ref<const Eigen::VectorXd> velocity() const { return sigma_.head(n_); }
  /// ADMM: the penalty ρ (absolute) at the end of the last solve; 0 after a PGS solve.
  double rho() const { return rho_; }

 private:
  void solve_pgs(const Eigen::Ref<const Eigen::MatrixXd>& G,
                 const Eigen::Ref<const Eigen::VectorXd>& c,
                 const Eigen::Ref<const Eigen::VectorXd>& mu, const FrictionalContactOptions& o,
                 Eigen::Ref<Eigen::VectorXd> p);
  void solve_admm(const Eigen::Ref<const Eigen::MatrixXd>& G,
                  const Eigen::Ref<const Eigen::VectorXd>& c,
                  const Eigen::Ref<const Eigen::VectorXd>& mu, const FrictionalContactOptions& o,
                  Eigen::Ref<Eigen::VectorXd> p);
  void factorize(const Eigen::Ref<const Eigen::MatrixXd>& G, double shift);

  int reserved_ = 0;
  Eigen::Index n_ = 0;      // 3nc of the last solve
  Eigen::VectorXd sigma_;   // σ = G p + c (3·reserved)
  Eigen::VectorXd scale_;   // g_i = tr(G_ii)/3 (reserved)
  Eigen::VectorXd lambda_;  // ADMM λ (3·reserved)
  Eigen::VectorXd z_;       // ADMM z
  Eigen::VectorXd z_prev_;  // ADMM z⁻
  Eigen::VectorXd y_;       // ADMM y
  Eigen::VectorXd rhs_;     // ADMM right-hand side
  Eigen::VectorXd s_;       // De Saxcé correction (normal entries)
  Eigen::MatrixXd L_;       // ADMM Cholesky factor of G + (ρ + η) I, lower (3·reserved)²
  double rho_ = 0.0;
  ContactAccuracy accuracy_;
};

}  // namespace rodyn
