#pragma once
/// Rigid contacts in time: a velocity-level time stepper with unilateral contacts, exact
/// Coulomb friction and Newton restitution, on the planes of an Environment.
///
/// One step of length h from (q, u) under the generalized force τ (everything but the
/// contacts) is a sequence of events and smooth sub-steps (Moreau–Jean with events):
///   impact      touching pairs (gap ≤ ε_g) closing faster than ε_v: u⁺ = u + M⁻¹ Jᵀ P
///               with  K_μ ∋ P ⊥ σ̃,  σ = J u⁺ + e [0, 0, v_n⁻]  (no time passes)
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
  /// When the method of `solver` does not converge, solve again with the other one (same
  /// warm start) and keep the smaller residual; TimeStepReport::fallbacks counts them.
  bool fallback = true;
};

/// One (site, plane) pair after a step (world axes, on the robot).
struct RigidContactPair {
  std::string name;         ///< "site@plane"
  int site = 0, plane = 0;  ///< indices into RigidContactStepper::sites() / planes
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
  int substeps = 0;          ///< smooth sub-steps (1 without events)
  int impacts = 0;           ///< impact events
  int active = 0;            ///< pairs in the last sub-step's solve
  bool converged = true;     ///< every contact solve reached its tolerance
  int fallbacks = 0;         ///< solves retried with the other method
  int corrections = 0;       ///< split-impulse position corrections
  ContactAccuracy accuracy;  ///< worst criteria (signorini, complementarity, cone, residual)
  double penetration = 0.0;  ///< max(0, −min gap) at the end of the step, m
};


/// The time stepper of a model in an environment (planes; points, spheres and boxes on the
/// robot). Holds only its workspace, the sites and the previous impulses (warm start); the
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
  bool kinematics(const Eigen::VectorXd& q, const Eigen::VectorXd& u, const Eigen::VectorXd& tau);
  void gather_touching(double h);
  bool is_touching(int pair) const;
  void contact_solve(const Eigen::VectorXd& u_ref, Eigen::VectorXd& u_out, bool impact, double h);
  void finish(const Eigen::VectorXd& q, double h);
  Vector3 plane_geometry(int pair, const Vector3& centre);
  void position_correction(int touching, double h);

  const Model& model_;
  Environment env_;
  TimeSteppingOptions options_;
  std::vector<ContactSite> sites_;
  std::vector<RigidContactPair> pairs_;
  std::vector<Matrix3> R_plane_;  // [t1 t2 n] per plane, in its body's (or the world's) axes
  std::vector<int> plane_body_;   // the body each plane moves with, 0: the world
  std::vector<Matrix3> R_pair_;   // per pair: its plane's [t1 t2 n] in world axes, now
  Data data_;
  FrictionalContactSolver solver_;
  TimeStepReport report_;
  // workspace, sized for every pair touching at once
  Eigen::LLT<Eigen::MatrixXd> llt_M_;
  Eigen::VectorXd q_w_, u_w_, du_free_, u_f_, u_plus_, u_mid_;
  Eigen::MatrixXd J_all_;                   // (3 pairs × nv) contact-frame rows [t1 t2 n]ᵀ J_P
  Eigen::VectorXd gap_, v_n_, a_n_;         // per pair
  Eigen::MatrixXd J_, Y_, G_;               // touching rows, L⁻¹ Jᵀ, Delassus
  Eigen::VectorXd c_, mu_, p_, w_;          // free velocity, μ, impulses (touching rows)
  Eigen::VectorXd p_prev_, P_sum_, sigma_;  // per pair: last impulse (frame), Σ P (world), σ
  Eigen::VectorXd p_try_, sigma_try_;       // the first method's impulses; σ of the kept ones
  std::vector<int> touching_;               // pair index of each touching row block
  std::vector<char> active_;                // per pair: in the last sub-step's solve
  Matrix6X J6_, J6b_;
  Eigen::VectorXd u_corr_, mu_zero_;  // split-impulse velocity u_c; μ = 0 for its solve
};

}  // namespace rodyn
