#pragma once
/// Rigid contacts in time: a velocity-level time stepper with unilateral contacts, exact
/// Coulomb friction and Newton restitution, on the planes and obstacles of an Environment.
///
/// One step of length h from (q, u) under the generalized force τ (everything but the
/// contacts) is a sequence of events and smooth sub-steps (Moreau–Jean with events):
///   impact      touching pairs (gap ≤ ε_g) that were open at the end of the previous step
///               closing faster than ε_v: u⁺ = u + M⁻¹ Jᵀ P with  K_μ ∋ P ⊥ σ̃,
///               σ = J u⁺ + e [0, 0, v_n⁻]  (no time passes); a persisting contact's small
///               closing velocity (J(q⁺) u⁺ ≠ J(q) u⁺ = 0: O(h)) is removed, plastically, by
///               the sub-step's solve
///   sub-step    of length τ up to the next pair that closes (time of impact t* of
///               g + v_n t + ½ a_n t² = 0 under the free motion), with the touching pairs:
///               u_f = u + τ M⁻¹(τ_a − b − g),   σ = J u⁺ = J u_f + G P,  K_μ ∋ P ⊥ σ̃
///               u⁺ = u_f + M⁻¹ Jᵀ P,   q⁺ = q ⊕ τ (u + u⁺)/2
/// A touching pair found inside its plane by more than ε_g (the motion's curvature within a
/// sub-step) is moved out by a split-impulse displacement h M⁻¹ Jᵀ P_c, frictionless, with
/// (J M⁻¹ Jᵀ P_c)_n ≥ −(g + ε_g)/h: no velocity keeps it (nothing bounces, no kinetic energy
/// is added; the lift's potential energy is at most m g |g|).
/// J stacks the point Jacobians of the touching pairs in their contact frames [t1, t2, n]
/// (normal last) and G = J M⁻¹ Jᵀ is the Delassus operator (frictional_contact_solver.hpp).
/// The trapezoidal position update integrates constant accelerations exactly (free flight,
/// sliding, rolling), the events put impacts at their time (a bounce keeps e² of its height).
/// Ref: [Acary & Brogliato 2008, ch. 10–11 (Moreau–Jean)], [Stewart & Trinkle 1996],
///      [Anitescu & Tasora 2010].

#include <string>
#include <vector>

#include "rodyn/contact/environment.hpp"
#include "rodyn/contact/frictional_contact_solver.hpp"
#include "rodyn/dynamics/tree_factorization.hpp"
#include "rodyn/model/data.hpp"
#include "rodyn/model/model.hpp"

namespace rodyn {

/// How a simulation's contacts act (SimulationOptions::contact_model):
///   Penalty  compliant spring–dampers with a friction law (contact/penalty_contact.hpp)
///   Rigid    unilateral rigid contacts, exact Coulomb friction, restitution (this stepper)
enum class ContactModel { Penalty, Rigid };
/// "penalty", "rigid".
const char* to_string(ContactModel model);
/// @throws NameError listing the known names
ContactModel parse_contact_model(const std::string& name);

/// Settings of the time stepper.
struct TimeSteppingOptions {
  /// Method, cone and tolerance of each contact solve. Default: projected Gauss–Seidel with
  /// exact local solves (a few sweeps for feet on the ground; ADMM as the fallback).
  FrictionalContactOptions solver = [] {
    FrictionalContactOptions o;
    o.method = ContactSolverMethod::ProjectedGaussSeidel;
    return o;
  }();
  double contact_tolerance = 1e-9;  ///< ε_g: a pair whose gap is ≤ ε_g touches, m (> 0)
  double impact_velocity = 1e-6;    ///< ε_v: touching and closing faster is an impact, m/s
  int max_events = 100;             ///< impacts and sub-steps resolved in one step (≥ 2)
  /// A pair that would close within event_resolution · h counts as touching now (no sub-step
  /// that short: resting contacts do not chatter), ≥ 0.
  double event_resolution = 1e-6;
  /// After this many sub-steps in one step, every pair that would close before the step ends
  /// joins the solve at once (held at its small gap): a pair whose closing the other
  /// contacts keep deferring (a sole's corner as the sole rocks) cannot split the step into
  /// ever shorter sub-steps. ≥ 1.
  int substep_merge = 4;
  /// When the method of `solver` does not converge, solve again with the other one (same
  /// warm start) and keep the smaller residual; TimeStepReport::fallbacks counts them.
  bool fallback = true;
  /// Energy bound: a step never ends with more mechanical energy T + U_g than it began with
  /// plus the work of τ over its displacement, E⁺ ≤ E⁻ + τᵀ Δq. A last sub-step whose
  /// trapezoidal positions lift more potential energy than that (a contact that stops a motion
  /// within it) takes them from its end velocity (θ = 1) instead, and without its
  /// split-impulse correction if that lift alone is over the budget. A step whose explicit
  /// velocity update (O(h²) per step where M(q) varies) or position correction would still gain
  /// more takes the excess out of the kinetic energy: with contacts active by scaling u⁺
  /// (J u⁺ keeps its signs and cone), in flight by scaling only the motion relative to the
  /// locked robot (u⁺ − u_lock, u_lock the rigid motion with the same centroidal momentum,
  /// M-orthogonal to it), so that momentum is kept. TimeStepReport::energy_removed says how
  /// much. Ref: [Hairer, Lubich, Wanner 2006, IV.4] (projection onto the energy bound).
  bool energy_bound = true;
};

/// One (site, surface) pair after a step (world axes, on the robot); the surface is a plane or
/// an obstacle.
struct RigidContactPair {
  std::string name;         ///< "site@plane" or "site@obstacle"
  int site = 0, plane = 0;  ///< indices into RigidContactStepper::sites() / planes (−1: none)
  int obstacle = -1;        ///< index into Environment::obstacles, −1 for a plane pair
  bool active = false;      ///< took part in the last sub-step's contact solve
  bool sliding = false;     ///< active, pressed and ‖v_t‖ > ε_v
  double gap = 0.0;         ///< g = nᵀ(p − o) − r at the end of the step, m
  Vector3 I_r_IP =
      Vector3::Zero();            ///< contact point (the site's material point nearest the plane)
  Vector3 I_F = Vector3::Zero();  ///< mean contact force over the step, Σ P / h, N
  double normal_force = 0.0;      ///< nᵀ I_F, N
  double cone_usage = 0.0;        ///< ‖F_t‖ / (μ F_n) ∈ [0, 1] (0 when F_n = 0)
};

/// What one step did and how accurate its contact solves were (worst over its solves).
struct TimeStepReport {
  int substeps = 0;             ///< smooth sub-steps (1 without events)
  int impacts = 0;              ///< impact events
  int active = 0;               ///< pairs in the last sub-step's solve
  bool converged = true;        ///< every contact solve reached its tolerance
  int fallbacks = 0;            ///< solves retried with the other method
  int corrections = 0;          ///< split-impulse position corrections
  ContactAccuracy accuracy;     ///< worst criteria (signorini, complementarity, cone, residual)
  double penetration = 0.0;     ///< max(0, −min gap) at the end of the step, m
  double energy = 0.0;          ///< E⁺ = T + U_g at the end of the step, J
  double work = 0.0;            ///< τᵀ Δq, the work of τ over the step's displacement, J
  double energy_removed = 0.0;  ///< kinetic energy the energy bound took out, J (≥ 0)
  /// The energy bound took the last sub-step's positions from its end velocity (θ = 1).
  bool end_velocity_positions = false;
  /// ... and withheld its split-impulse correction, whose lift alone was over the budget.
  bool correction_withheld = false;
};


/// The time stepper of a model in an environment (planes, obstacles; points, spheres and boxes
/// on the robot). Holds only its workspace, the sites and the previous impulses (warm start); the
/// model must outlive it. step() allocates nothing after construction.
class RigidContactStepper {
 public:
  /// @throws DomainError (bad plane, sphere, box or option), NameError (unknown frame/body)
  RigidContactStepper(const Model& model, const Environment& environment,
                      TimeSteppingOptions options = {});

  /// Advances (q, u) by h under τ (nv). Returns false (q, u untouched) when M is singular or
  /// the events did not fit max_events; report() says what happened.
  /// @throws SizeError, DomainError (non-finite input, h ≤ 0)
  bool step(Eigen::VectorXd& q, Eigen::VectorXd& u, const Eigen::VectorXd& tau, double h);

  const TimeStepReport& report() const { return report_; }
  const std::vector<RigidContactPair>& pairs() const { return pairs_; }
  const std::vector<ContactSite>& sites() const { return sites_; }
  const Environment& environment() const { return env_; }
  const TimeSteppingOptions& options() const { return options_; }
  /// Forgets the previous impulses (the next solve starts cold).
  void reset();

  /// Updates every pair's gap and contact point at q (no solve), e.g. for the initial state.
  void observe(const Eigen::VectorXd& q);

 private:
  bool kinematics(const Eigen::VectorXd& q, const Eigen::VectorXd& u, const Eigen::VectorXd& tau,
                  bool new_q);
  void gather_touching(double h, double remaining);
  bool is_touching(int pair) const;
  void contact_solve(const Eigen::VectorXd& u_ref, Eigen::VectorXd& u_out, bool impact, double h);
  void finish(double h);
  void bound_energy(const Eigen::VectorXd& tau, double h);
  Vector3 surface_geometry(int pair, const Vector3& centre);
  void update_gaps();
  void position_correction(int touching, double h);

  const Model& model_;
  Environment env_;
  TimeSteppingOptions options_;
  std::vector<ContactSite> sites_;
  std::vector<RigidContactPair> pairs_;
  std::vector<Matrix3> R_plane_;   // [t1 t2 n] per plane, in its body's (or the world's) axes
  std::vector<int> plane_body_;    // the body each plane moves with, 0: the world
  std::vector<int> surface_body_;  // per pair: its surface's body, 0: the world
  std::vector<double> mu_pair_, e_pair_;  // per pair: its surface's μ and e
  std::vector<Matrix3> R_pair_;           // per pair: its plane's [t1 t2 n] in world axes, now
  std::vector<Vector3> B_r_BP_, b_r_bP_;  // per pair: P on the site's and the plane's body
  Data data_;
  FrictionalContactSolver solver_;
  TimeStepReport report_;
  // workspace, sized for every pair touching at once
  TreeFactorization M_factor_;  // M = Lᵀ D L, M⁻¹ = Bᵀ B
  Eigen::VectorXd q_w_, u_w_, du_free_, u_f_, u_plus_, u_mid_;
  Eigen::MatrixXd J_all_;                   // (3 pairs × nv) contact-frame rows [t1 t2 n]ᵀ J_P
  Eigen::VectorXd gap_, v_n_, a_n_;         // per pair
  Eigen::MatrixXd J_, Z_, G_;               // touching rows, J Bᵀ, Delassus
  Eigen::VectorXd c_, mu_, p_, w_;          // free velocity, μ, impulses (touching rows)
  Eigen::VectorXd p_prev_, P_sum_, sigma_;  // per pair: last impulse (frame), Σ P (world), σ
  Eigen::VectorXd p_try_, sigma_try_;       // the first method's impulses; σ of the kept ones
  std::vector<int> touching_;               // pair index of each touching row block
  std::vector<char> active_;                // per pair: in the last sub-step's solve
  std::vector<char> persisting_;            // per pair: active at the end of the last step
  double energy_start_ = 0.0;               // E⁻ of the step being taken
  Eigen::VectorXd q_sub_;                   // q at the start of the last sub-step
  double t_sub_ = 0.0, work_sub_ = 0.0;     // its length and the work of τ over it
  Matrix6X J6_, J6b_;
  Eigen::VectorXd u_corr_, mu_zero_;  // split-impulse velocity u_c; μ = 0 for its solve
  Eigen::VectorXd u_lock_;            // the locked rigid motion of (8)
};

}  // namespace rodyn
