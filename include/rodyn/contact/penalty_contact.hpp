#pragma once
/// The compliant (penalty) contact model: every (point, plane) pair of an Environment as a
/// spring–damper in the normal direction with a friction law in the plane (environment.hpp).

#include <vector>

#include "rodyn/contact/environment.hpp"
#include "rodyn/model/data.hpp"
#include "rodyn/model/model.hpp"

namespace rodyn {

/// Explicit state of the stick-slip friction law: per pair, the anchor on the plane (world)
/// while it holds. Advanced once per step (PenaltyContact::evaluate with advance = true).
struct PenaltyContactState {
  std::vector<Vector3> anchor;
  std::vector<char> anchored;
};

/// Soft contacts of an Environment on a Model. Pair c (point P, plane (O, n)):
///   pen = −nᵀ(p − o),  ṗen = −nᵀ v_P,  F_n = max(0, k pen + d ṗen),  I_F = F_n n + F_t
/// and the generalized force τ_c = Σ_c J_P,cᵀ I_F_c (J_P: world-axes point Jacobian).
/// With the Jacobians (active pairs, J_n = nᵀ J_P, P_t = I − n nᵀ):
///   K −= J_Pᵀ (k n nᵀ − ∂F_t/∂p) J_P,   D −= J_Pᵀ (d n nᵀ − ∂F_t/∂v P_t) J_P
/// where regularized friction enters by its secant slope μ F_n tanh(s/v_ε)/s (the tangent
/// slope vanishes while sliding and would let an implicit step reverse the sliding) and a
/// holding stick-slip anchor by k_t, d_t. Construction validates and resolves; evaluate()
/// allocates nothing.
class PenaltyContact {
 public:
  /// Normalizes the plane normals and resolves the points (frame or body) against `model`.
  /// @throws DomainError (non-finite point or offset, zero normal, negative parameter,
  ///         stick-slip without tangential stiffness), NameError (unknown frame or body)
  PenaltyContact(const Model& model, const Environment& environment);

  const Environment& environment() const { return env_; }
  /// The pairs after the last evaluate(), "point@plane", points × planes in that order.
  const std::vector<ContactForce>& pairs() const { return pairs_; }
  bool empty() const { return pairs_.empty(); }
  /// The sensor frame's index, or −1 when the environment names none.
  int sensor_frame() const { return sensor_frame_; }

  /// A state with no anchor set (touch-down places them).
  PenaltyContactState initial_state() const;

  /// Evaluates every pair at (q, u) and adds τ_c to `tau`, and, when given, the stiffness and
  /// damping Jacobians to K and D (nv×nv). `advance`: place a touch-down anchor, drag a
  /// slipping one, release a separated one (once per step); otherwise `state` is only read.
  /// Runs compute_joint_jacobians(q) on `data` when there is a pair.
  void evaluate(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                PenaltyContactState& state, bool advance, Eigen::VectorXd& tau, Eigen::MatrixXd* K,
                Eigen::MatrixXd* D);

  /// Spring energy of the last evaluation: Σ ½ k pen² + Σ ½ k_t ‖(p − a)_t‖² (anchored), J.
  double potential_energy(const PenaltyContactState& state) const;

  /// [Σ I_F; Σ (I_r_IP − I_r_IS) × I_F] of the active pairs about the world point I_r_IS.
  Vector6 wrench(const Vector3& I_r_IS) const;

 private:
  Environment env_;
  std::vector<ContactSite> points_;
  std::vector<ContactForce> pairs_;
  int sensor_frame_ = -1;
  Matrix6X J_;                                   // point Jacobian (6×nv)
  Eigen::Matrix<double, 3, Eigen::Dynamic> JX_;  // 3×nv product
};

}  // namespace rodyn
