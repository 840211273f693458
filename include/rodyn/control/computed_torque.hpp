#pragma once
/// Inverse dynamics control (computed torque) in joint space, fixed-base models.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "rodyn/control/controller.hpp"
#include "rodyn/control/reference.hpp"
#include "rodyn/model/data.hpp"
#include "rodyn/model/model.hpp"
#include "rodyn/model/shared_model.hpp"

namespace rodyn {

/// Diagonal gains of the unit-mass error dynamics ë + K_d ė + K_p e = 0 (each nv, ≥ 0).
struct ComputedTorqueGains {
  Eigen::VectorXd K_p;  ///< (nv) 1/s²
  Eigen::VectorXd K_d;  ///< (nv) 1/s

  /// From a natural frequency ω_n (rad/s) and damping ratio ζ on every coordinate:
  ///   K_p = ω_n²,  K_d = 2 ζ ω_n       (ζ = 1: critical damping, no overshoot)
  /// @throws DomainError (ω_n ≤ 0, ζ < 0, non-finite)
  static ComputedTorqueGains from_frequency(int nv, double omega_n, double zeta = 1.0);
};

/// Computed torque: cancel the (modelled) dynamics and impose unit-mass PD error dynamics:
///   τ = M̂(q) (u̇* + K_d ė + K_p e) + b̂(q,u) + ĝ(q),   e = q* − q, ė = u* − u
/// evaluated as one RNEA pass τ = rneâ(q, u, u̇_cmd). With an exact model (M̂ = M, ...) the
/// closed loop is  ë + K_d ė + K_p e = 0  for each joint. The hats are the controller's own
/// Model, which may differ from the simulated one (model mismatch): then
///   ë + K_d ė + K_p e = M⁻¹ δτ, with δτ the torque error of the model.
/// Ref: [RD: 5.2 Inverse dynamics control]. compute(): O(n), no heap allocation.
/// Diagnostics: "joint_error_norm" ‖e‖₂, "joint_error_rate_norm" ‖ė‖₂.
class ComputedTorqueController final : public Controller {
 public:
  /// Reference = neutral configuration (set another with reference()).
  /// @throws ModelError (floating base), SizeError/DomainError (gains)
  ComputedTorqueController(SharedModel control_model, const ComputedTorqueGains& gains);
  /// Same, on a private copy of the model.
  ComputedTorqueController(const Model& control_model, const ComputedTorqueGains& gains)
      : ComputedTorqueController(share(control_model), gains) {}

  const Eigen::VectorXd& compute(const RobotState& x) override;
  std::string name() const override { return "computed_torque"; }
  void diagnostic_specs(std::vector<DiagnosticSpec>& out) const override;
  void diagnostic_values(Eigen::Ref<Eigen::VectorXd> out) const override;

  JointReference& reference() { return reference_; }
  const ComputedTorqueGains& gains() const { return gains_; }

 private:
  SharedModel shared_model_;  // shared with the simulator and the other controllers
  const Model& model_;        // *shared_model_
  Data data_;
  ComputedTorqueGains gains_;
  JointReference reference_;
  JointSample ref_;
  Eigen::VectorXd e_, de_, du_cmd_, tau_;
};

}  // namespace rodyn
