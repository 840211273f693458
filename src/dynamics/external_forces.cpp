// Generalized forces through Jacobians, with the columns of data.J (twist of coordinate k at
// the world origin, world axes: J_k = [v_O,k; ω_k]):
//   J_P,k(P) = v_O,k + ω_k × I_r_IP,  J_R,k = ω_k                                  (1)
//   τ_k += J_P,k(P)·F + ω_k·T = v_O,k·F + ω_k·(I_r_IP × F + T)                      (2)
// Ref: [RD: 3.3 external forces and actuators].
#include "rodyn/dynamics/external_forces.hpp"

#include <string>

#include "kinematics/internal/require_stage.hpp"
#include "rodyn/core/check.hpp"
#include "rodyn/kinematics/jacobian.hpp"

namespace rodyn {

namespace {

void check_body(const Model& model, int body, const char* what) {
  if (body < 0 || body >= model.nbodies)
    throw NameError(std::string(what) + ": body index " + std::to_string(body) +
                    " out of range [0, " + std::to_string(model.nbodies) + ")");
}

// (2) with a point given in the world.
void add_world_point_force(const Model& model, const Data& data, int body, const Vector3& I_r_IP,
                           const Vector3& F, const Vector3& T, Eigen::Ref<Eigen::VectorXd> tau) {
  const Vector3 n = I_r_IP.cross(F) + T;  // moment about the world origin
  for (int b = body; b > 0; b = model.parent[b])
    for (int k = model.idx_v[b]; k < model.idx_v[b] + model.nv_joint[b]; ++k)
      tau[k] += data.J.col(k).head<3>().dot(F) + data.J.col(k).tail<3>().dot(n);
}

}  // namespace

ForceApplication ForceApplication::at_frame(const Model& model, int frame, const Vector3& F_r_FP,
                                            const Vector3& I_F, const Vector3& I_T) {
  if (frame < 0 || frame >= static_cast<int>(model.frames.size()))
    throw NameError("ForceApplication::at_frame: frame index " + std::to_string(frame) +
                    " out of range");
  const Frame& f = model.frames[frame];
  return {f.body, f.T_BF.act(F_r_FP), I_F, I_T};
}

void add_generalized_force(const Model& model, const Data& data, const ForceApplication& app,
                           Eigen::Ref<Eigen::VectorXd> tau) {
  internal::require_stage(model, data, kStageJacobians, "add_generalized_force");
  check_size("tau", tau.size(), model.nv);
  check_body(model, app.body, "add_generalized_force");
  add_world_point_force(model, data, app.body, data.T_IB[app.body].act(app.B_r_BP), app.I_F,
                        app.I_T, tau);
}

void generalized_force(const Model& model, const Data& data,
                       const std::vector<ForceApplication>& applications,
                       Eigen::Ref<Eigen::VectorXd> tau_ext) {
  internal::require_stage(model, data, kStageJacobians, "generalized_force");
  check_size("tau_ext", tau_ext.size(), model.nv);
  tau_ext.setZero();
  for (const ForceApplication& app : applications) add_generalized_force(model, data, app, tau_ext);
}

Eigen::VectorXd generalized_force(const Model& model, Data& data,
                                  const Eigen::Ref<const Eigen::VectorXd>& q,
                                  const std::vector<ForceApplication>& applications) {
  compute_joint_jacobians(model, data, q);
  Eigen::VectorXd tau(model.nv);
  generalized_force(model, data, applications, tau);
  return tau;
}

void actuator_generalized_force(const Model& model, const Data& data,
                                const std::vector<Actuation>& actuations,
                                Eigen::Ref<Eigen::VectorXd> tau_a) {
  internal::require_stage(model, data, kStageJacobians, "actuator_generalized_force");
  check_size("tau_a", tau_a.size(), model.nv);
  tau_a.setZero();
  for (const Actuation& a : actuations) {
    check_body(model, a.body, "actuator_generalized_force (body)");
    check_body(model, a.reaction_body, "actuator_generalized_force (reaction_body)");
    // action on the body at P, reaction on the other body at Q
    add_world_point_force(model, data, a.body, data.T_IB[a.body].act(a.B_r_BP), a.I_F, a.I_T,
                          tau_a);
    add_world_point_force(model, data, a.reaction_body, data.T_IB[a.reaction_body].act(a.R_r_RQ),
                          -a.I_F, -a.I_T, tau_a);
  }
}

Eigen::VectorXd actuator_generalized_force(const Model& model, Data& data,
                                           const Eigen::Ref<const Eigen::VectorXd>& q,
                                           const std::vector<Actuation>& actuations) {
  compute_joint_jacobians(model, data, q);
  Eigen::VectorXd tau(model.nv);
  actuator_generalized_force(model, data, actuations, tau);
  return tau;
}

Force body_wrench(const Model& model, const Data& data, const ForceApplication& app) {
  internal::require_stage(model, data, kStagePositions, "body_wrench");
  check_body(model, app.body, "body_wrench");
  const Matrix3& C_IB = data.T_IB[app.body].C;
  const Vector3 B_F = C_IB.transpose() * app.I_F;
  return {B_F, C_IB.transpose() * app.I_T + app.B_r_BP.cross(B_F)};
}

}  // namespace rodyn
