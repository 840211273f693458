#pragma once
/// Joint impedance control: PD, PID and PD with gravity compensation (fixed-base models).

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "rodyn/control/controller.hpp"
#include "rodyn/control/reference.hpp"
#include "rodyn/model/data.hpp"
#include "rodyn/model/model.hpp"
#include "rodyn/model/shared_model.hpp"

namespace rodyn {

/// Diagonal joint gains (each of size nv, entries ≥ 0). K_i = empty or zero: no integral.
struct JointImpedanceGains {
  Eigen::VectorXd K_p;  ///< (nv) stiffness, N·m/rad or N/m
  Eigen::VectorXd K_d;  ///< (nv) damping, N·m·s/rad or N·s/m
  Eigen::VectorXd K_i;  ///< (nv or empty) integral gain, N·m/(rad·s)
  /// Anti-windup: each entry of ∫e dt is clamped to ±integral_limit (rad·s or m·s).
  double integral_limit = std::numeric_limits<double>::infinity();

  /// The same gains on every coordinate.
  static JointImpedanceGains uniform(int nv, double K_p, double K_d, double K_i = 0.0);
};

/// Joint impedance (PD or PID) law without model knowledge:
///   τ = K_p (q* − q) + K_d (u* − u) + K_i ∫₀ᵗ (q* − q) dt
/// e = q* − q, ė = u* − u, the reference (q*, u*) from a set-point or JointTrajectory at x.t.
/// The integral uses the time step between successive calls (rectangle rule, clamped by
/// integral_limit); reset() clears it.
/// Floating base (a free-flyer root, every other joint one coordinate): the law acts on the
/// actuated joints only, e and ė are 0 on the 6 base rows (τ_b = 0), and the reference is a
/// configuration-shaped vector (nq: its 7 base entries are ignored; u*, u̇* the same shape).
/// Ref: [RD: 5.1 Joint impedance control].
/// compute(): no heap allocation. Diagnostics: "joint_error_norm" ‖e‖₂, "integral_norm".
class JointImpedanceController final : public Controller {
 public:
  /// Reference = q* = neutral configuration (set another with reference().set_point(...)).
  /// @throws ModelError (a floating base other than a free-flyer root with 1-coordinate
  ///         joints), SizeError/DomainError (gains)
  JointImpedanceController(SharedModel model, const JointImpedanceGains& gains);
  /// Same, on a private copy of the model.
  JointImpedanceController(const Model& model, const JointImpedanceGains& gains)
      : JointImpedanceController(share(model), gains) {}

  const Eigen::VectorXd& compute(const RobotState& x) override;
  std::string name() const override { return integral_ ? "pid" : "pd"; }
  void diagnostic_specs(std::vector<DiagnosticSpec>& out) const override;
  void diagnostic_values(Eigen::Ref<Eigen::VectorXd> out) const override;

  JointReference& reference() { return reference_; }
  const JointImpedanceGains& gains() const { return gains_; }
  /// Clears ∫e dt and the previous call's time.
  void reset();

 private:
  SharedModel shared_model_;  // shared with the simulator and the other controllers
  const Model& model_;        // *shared_model_
  JointImpedanceGains gains_;
  bool integral_ = false;
  JointReference reference_;
  JointSample ref_;
  Eigen::VectorXd e_, de_, int_e_, tau_;
  Eigen::Index base_ = 0;  // 6 on a floating base: the rows without a joint law
  double t_prev_ = 0.0;
  bool has_prev_ = false;
};

/// PD with gravity compensation (set-point regulation):
///   τ = K_p e + K_d ė + g(q),   e = q* − q, ė = u* − u
/// With a constant q* (u* = 0) and an exact g, the Lyapunov function
///   V = ½ uᵀ M(q) u + ½ eᵀ K_p e,   V̇ = −uᵀ K_d u ≤ 0
/// proves stability and (LaSalle) convergence to q*. The controller reports V computed on
/// its own model (M from CRBA) as the diagnostic "lyapunov_V" (with ė in place of −u when
/// following a trajectory). `gravity_model` may differ from the simulated model (mismatch).
/// Ref: [RD: 5 Dynamic control, PD + gravity compensation; Lyapunov stability].
/// compute(): no heap allocation. Diagnostics: "lyapunov_V", "joint_error_norm".
class PdGravityController final : public Controller {
 public:
  /// @throws ModelError (floating base), SizeError/DomainError (gains). K_i is ignored.
  PdGravityController(SharedModel gravity_model, const JointImpedanceGains& gains);
  /// Same, on a private copy of the model.
  PdGravityController(const Model& gravity_model, const JointImpedanceGains& gains)
      : PdGravityController(share(gravity_model), gains) {}

  const Eigen::VectorXd& compute(const RobotState& x) override;
  std::string name() const override { return "pd_gravity"; }
  void diagnostic_specs(std::vector<DiagnosticSpec>& out) const override;
  void diagnostic_values(Eigen::Ref<Eigen::VectorXd> out) const override;

  JointReference& reference() { return reference_; }
  /// V of the last compute() call.
  double lyapunov() const { return V_; }

 private:
  SharedModel shared_model_;  // shared with the simulator and the other controllers
  const Model& model_;        // *shared_model_
  Data data_;
  JointImpedanceGains gains_;
  JointReference reference_;
  JointSample ref_;
  Eigen::VectorXd e_, de_, tau_, Mde_;
  double V_ = 0.0;
};

}  // namespace rodyn
