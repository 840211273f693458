#pragma once
/// The simulated robot as a second-order system for the integrators:
///   M(q) u̇ + b(q,u) + g(q) = τ + τ_p(q,u),   τ_p = joint passive forces + Σ_c J_P,cᵀ I_F_c

#include <vector>

#include "rodyn/contact/penalty_contact.hpp"
#include "rodyn/dynamics/passive_forces.hpp"
#include "rodyn/model/data.hpp"
#include "rodyn/model/shared_model.hpp"
#include "rodyn/sim/integrator.hpp"

namespace rodyn {

/// The plant a Simulator integrates: a model (with its gravity), the joint passive forces,
/// the penalty contacts of an environment with their stick-slip state, and the applied τ,
/// held over a step. It computes forces and energies; time, state, control and statistics
/// are the Simulator's. Every method allocates nothing after construction.
class RobotPlant final : public SecondOrderSystem {
 public:
  /// @throws as PenaltyContact (environment), SizeError (limit spring vectors not nv or empty)
  /// The model is shared (read-only) with the simulator's controllers: its gravity is the run's.
  RobotPlant(SharedModel model, const Environment& environment, JointPassiveForces passive);
  /// Same, on a private copy of the model.
  RobotPlant(const Model& model, const Environment& environment, JointPassiveForces passive)
      : RobotPlant(share(model), environment, std::move(passive)) {}

  const Model& model() const { return model_; }
  const JointPassiveForces& passive() const { return passive_; }
  /// Position-limit spring constants k_l, d_l per velocity coordinate (0: none).
  void set_limit_springs(const Eigen::VectorXd& stiffness, const Eigen::VectorXd& damping);

  /// The applied τ (nv), held until the next call.
  void set_tau(const Eigen::VectorXd& tau) { tau_ = tau; }
  const Eigen::VectorXd& tau() const { return tau_; }

  /// Evaluates τ_p and the contacts at a state the run accepts (the initial state, the end of
  /// a step) and advances the contact state there (stick-slip anchors); integrator stages
  /// only read it.
  void observe(const Eigen::VectorXd& q, const Eigen::VectorXd& u);
  /// Forgets the contact state (no anchor set).
  void reset_contacts() { contact_state_ = contact_.initial_state(); }

  const Eigen::VectorXd& tau_passive() const { return tau_p_; }  ///< at the last evaluation
  const std::vector<ContactForce>& contacts() const { return contact_.pairs(); }
  /// The environment's sensor frame index, −1 when none.
  int sensor_frame() const { return contact_.sensor_frame(); }
  /// [Σ I_F; Σ (I_r_IP − I_r_IS) × I_F] at the last observe(), world axes, about the
  /// environment's sensor frame origin S (the world origin when none).
  Vector6 contact_wrench();
  /// E = T + U_g + U_contact springs + U_limit springs at (q, u) (contacts as last evaluated).
  double energy(const Eigen::VectorXd& q, const Eigen::VectorXd& u);

  // ---- SecondOrderSystem ------------------------------------------------------------------
  /// u̇ = ABA(q, u, τ + τ_p(q, u)).
  void acceleration(const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                    Eigen::VectorXd& du) override;
  /// A = M − h D − h² K, r = h (τ + τ_p − b − g + h K u): K, D the stiffness/damping
  /// Jacobians of τ_p (contact springs, dampers and friction secants, joint damping, friction
  /// and limit springs); the geometric terms (∂J/∂q) and the dependence of friction on F_n
  /// are omitted, which keeps A symmetric positive definite.
  void implicit_system(const Eigen::VectorXd& q, const Eigen::VectorXd& u, double h,
                       Eigen::MatrixXd& A, Eigen::VectorXd& r) override;
  /// M = CRBA(q).
  void mass_matrix(const Eigen::VectorXd& q, Eigen::MatrixXd& M) override;
  /// f = τ + τ_p(q, u) − g(q) + C(q,u)ᵀ u (C: coriolis_matrix, Christoffel-consistent, so that
  /// C(q,u)ᵀu = ½ uᵀ(∂M/∂q)u); D = ∂τ_p/∂u when requested.
  void variational_force(const Eigen::VectorXd& q, const Eigen::VectorXd& u, Eigen::VectorXd& f,
                         Eigen::MatrixXd* D) override;

 private:
  void passive_forces(const Eigen::VectorXd& q, const Eigen::VectorXd& u, bool jacobians,
                      bool advance);

  SharedModel shared_model_;
  const Model& model_;  // *shared_model_
  Data data_;
  JointPassiveForces passive_;
  PenaltyContact contact_;
  PenaltyContactState contact_state_;
  Eigen::VectorXd tau_, tau_p_, tau_total_;
  Eigen::MatrixXd K_, D_;  // ∂τ_p/∂q, ∂τ_p/∂u (nv×nv)
};

}  // namespace rodyn
