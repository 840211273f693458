#pragma once
/// Motion tasks of a floating-base robot at the acceleration level, for the multi-task and
/// whole-body controllers (wbc/prioritized_control.hpp, wbc/whole_body_qp.hpp):
///   J u̇ + J̇ u = ẇ*
/// with ẇ* the commanded task acceleration (a PD on the task error plus a feed-forward).
/// Ref: [RD: multi-task control, floating base].

#include <string>

#include <Eigen/Core>

#include "rodyn/contact/contact_data.hpp"
#include "rodyn/contact/rigid_contact.hpp"
#include "rodyn/math/reference_frame.hpp"
#include "rodyn/math/transform.hpp"
#include "rodyn/model/data.hpp"
#include "rodyn/model/model.hpp"

namespace rodyn {

/// One task: k rows of J (k×nv), J̇ u (k) and ẇ* (k), and per-row weights for the stacked
/// (equal-priority) solve. Sized by resize(); the builders below fill it without allocating.
struct MotionTask {
  std::string name;
  Eigen::MatrixXd J;       ///< (k×nv) task Jacobian
  Eigen::VectorXd dJ_u;    ///< (k) J̇ u
  Eigen::VectorXd dw;      ///< (k) ẇ*, the commanded task acceleration
  Eigen::VectorXd weight;  ///< (k) row weights ≥ 0 (equal priority), ones by default
  Matrix6X J6;             ///< workspace of the frame task (6×nv)

  MotionTask() = default;
  MotionTask(std::string name, int rows, int nv);
  void resize(int rows, int nv);
  int rows() const { return static_cast<int>(J.rows()); }
  /// ‖J u̇ + J̇ u − ẇ*‖₂ of an acceleration u̇.
  double residual(const Eigen::Ref<const Eigen::VectorXd>& du) const;
};

/// PD gains of a task, per row: ẇ* = a_ref + K_d (v_ref − v) + K_p e.
struct MotionTaskGains {
  Eigen::VectorXd K_p;  ///< 1/s² (k)
  Eigen::VectorXd K_d;  ///< 1/s (k)
  /// K_p = ω², K_d = 2 ζ ω on k rows. @throws DomainError (ω ≤ 0, ζ < 0, k < 1)
  static MotionTaskGains uniform(int rows, double omega, double zeta = 1.0);
};

/// The contact task (feet fixed): J = J_c, J̇ u = J̇_c u, ẇ* = 0, from cdata after
/// compute_contact_kinematics (contact/contact_jacobian.hpp).
/// @throws SizeError (task not sized to the contact rows)
void contact_task(const ContactData& cdata, MotionTask& task);

/// Pose task of a frame (a swing foot, the base, a hand), world axes at the frame origin:
///   e = [I_r_des − I_r;  log(C_des C_IFᵀ)],  v = [I_v; I_ω],
///   ẇ* = a_ref + K_d (v_ref − v) + K_p e   (6 rows; rows = 3: the position only)
/// Needs forward_kinematics(q, u) and update_joint_jacobians on data.
/// @throws SizeError (task rows not 3 or 6, gains of another size)
void frame_task(const Model& model, const Data& data, int frame, const Transform& T_des,
                const Vector6& v_ref, const Vector6& a_ref, const MotionTaskGains& gains,
                MotionTask& task);

/// Orientation task of a frame (the base, a torso), world axes:
///   e = log(C_des C_IFᵀ),  ẇ* = ω̇_ref + K_d (ω_ref − ω) + K_p e   (3 rows)
/// Needs forward_kinematics(q, u) and update_joint_jacobians on data.
void orientation_task(const Model& model, const Data& data, int frame, const Matrix3& C_des,
                      const Vector3& w_ref, const Vector3& dw_ref, const MotionTaskGains& gains,
                      MotionTask& task);

/// Centre-of-mass task, world axes: J = J_com, J̇ u = (Ȧ_G u)_lin / m,
///   ẇ* = a_ref + K_d (v_ref − v_C) + K_p (c_des − c)   (3 rows)
/// Runs centroidal_momentum_matrix and its rate on data (q, u).
void com_task(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
              const Eigen::Ref<const Eigen::VectorXd>& u, const Vector3& c_des,
              const Vector3& v_ref, const Vector3& a_ref, const MotionTaskGains& gains,
              MotionTask& task);

/// Centroidal momentum task: J = A_G, J̇ u = Ȧ_G u, ẇ* = ḣ_ref + K_d (h_ref − h_G) (6 rows,
/// [linear; angular about the CoM]; K_p unused). Runs the centroidal functions on data.
void centroidal_momentum_task(const Model& model, Data& data,
                              const Eigen::Ref<const Eigen::VectorXd>& q,
                              const Eigen::Ref<const Eigen::VectorXd>& u, const Vector6& h_ref,
                              const Vector6& dh_ref, const MotionTaskGains& gains,
                              MotionTask& task);

/// Posture task on the actuated joints (nv − 6 rows on a floating base, nv on a fixed one):
///   J = S,  J̇ u = 0,  ẇ* = K_p (q_des − q)_j − K_d u_j
void posture_task(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                  const Eigen::Ref<const Eigen::VectorXd>& u,
                  const Eigen::Ref<const Eigen::VectorXd>& q_des, const MotionTaskGains& gains,
                  MotionTask& task);

}  // namespace rodyn
