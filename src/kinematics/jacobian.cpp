#include "rodyn/kinematics/jacobian.hpp"

#include "kinematics/internal/require_stage.hpp"
#include "rodyn/core/check.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"

namespace rodyn {

const Matrix6X& compute_joint_jacobians(const Model& model, Data& data,
                                        const Eigen::Ref<const Eigen::VectorXd>& q) {
  forward_kinematics(model, data, q);
  return update_joint_jacobians(model, data);
}

const Matrix6X& update_joint_jacobians(const Model& model, Data& data) {
  internal::require_stage(model, data, kStagePositions, "update_joint_jacobians");
  for (int k = 0; k < model.nv; ++k) {
    const Transform& T = data.T_IB[model.dof_body[k]];
    data.J.col(k) = act(T, Motion(Vector6(data.S.col(k)))).vector();
  }
  data.stage |= kStageJacobians;
  return data.J;
}

const Matrix6X& compute_joint_jacobian_rates(const Model& model, Data& data,
                                             const Eigen::Ref<const Eigen::VectorXd>& q,
                                             const Eigen::Ref<const Eigen::VectorXd>& u) {
  forward_kinematics(model, data, q, u);
  for (int k = 0; k < model.nv; ++k) {
    const int b = model.dof_body[k];
    const Transform& T = data.T_IB[b];
    const Motion J_k = act(T, Motion(Vector6(data.S.col(k))));
    data.J.col(k) = J_k.vector();
    // The free-flyer's translation columns are the constant world unit vectors.
    const bool ff_translation = model.joint_type[b] == JointType::FreeFlyer &&
                                k < model.idx_v[b] + 3;
    data.dJ.col(k) = ff_translation ? Vector6::Zero() : cross(act(T, data.v[b]), J_k).vector();
  }
  data.stage |= kStageJacobians | kStageJacobianRates;
  return data.J;
}

namespace {

// Shifts the world-origin columns of every coordinate supporting `body` to the point
// I_r_IP and expresses them in world axes or in the axes C_IF.
template <typename Src>
void shift_columns(const Model& model, const Src& J0, int body, const Vector3& p,
                   const Matrix3& C_IF, ReferenceFrame rf, Eigen::Ref<Matrix6X> J) {
  J.setZero();
  for (int b = body; b > 0; b = model.parent[b]) {
    for (int k = model.idx_v[b]; k < model.idx_v[b] + model.nv_joint[b]; ++k) {
      const Vector3 w = J0.col(k).template tail<3>();
      const Vector3 v = J0.col(k).template head<3>() - p.cross(w);
      if (rf == ReferenceFrame::World) {
        J.col(k).head<3>() = v;
        J.col(k).tail<3>() = w;
      } else {
        J.col(k).head<3>() = C_IF.transpose() * v;
        J.col(k).tail<3>() = C_IF.transpose() * w;
      }
    }
  }
}

}  // namespace

void frame_jacobian(const Model& model, const Data& data, int frame, ReferenceFrame rf,
                    Eigen::Ref<Matrix6X> J) {
  internal::require_stage(model, data, kStageJacobians, "frame_jacobian");
  check_size("J (columns)", J.cols(), model.nv);
  const Transform T_IF = frame_placement(model, data, frame);
  shift_columns(model, data.J, model.frames[frame].body, T_IF.r, T_IF.C, rf, J);
}

void point_jacobian(const Model& model, const Data& data, int body, const Vector3& B_r_BP,
                    ReferenceFrame rf, Eigen::Ref<Matrix6X> J) {
  internal::require_stage(model, data, kStageJacobians, "point_jacobian");
  check_size("J (columns)", J.cols(), model.nv);
  if (body < 0 || body >= model.nbodies)
    throw NameError("body index " + std::to_string(body) + " out of range");
  const Transform& T = data.T_IB[body];
  shift_columns(model, data.J, body, T.act(B_r_BP), T.C, rf, J);
}

void frame_jacobian_rate(const Model& model, const Data& data, int frame, ReferenceFrame rf,
                         Eigen::Ref<Matrix6X> dJ) {
  internal::require_stage(model, data, kStageJacobianRates | kStageVelocities,
                          "frame_jacobian_rate");
  check_size("dJ (columns)", dJ.cols(), model.nv);
  const Frame& F = model.frames[frame];
  const Transform T_IF = frame_placement(model, data, frame);
  const Vector6 I_w_F = frame_velocity(model, data, frame, ReferenceFrame::World);
  const Vector3 p = T_IF.r, pdot = I_w_F.head<3>(), omega = I_w_F.tail<3>();
  dJ.setZero();
  for (int b = F.body; b > 0; b = model.parent[b]) {
    for (int k = model.idx_v[b]; k < model.idx_v[b] + model.nv_joint[b]; ++k) {
      const Vector3 w = data.J.col(k).tail<3>(), dw = data.dJ.col(k).tail<3>();
      // d/dt [J_P,O − p × J_R] = J̇_P,O − ṗ × J_R − p × J̇_R
      const Vector3 v = data.J.col(k).head<3>() - p.cross(w);
      const Vector3 dv = data.dJ.col(k).head<3>() - pdot.cross(w) - p.cross(dw);
      if (rf == ReferenceFrame::World) {
        dJ.col(k).head<3>() = dv;
        dJ.col(k).tail<3>() = dw;
      } else {
        // d/dt (C_IFᵀ x) = C_IFᵀ (ẋ − ω × x)
        dJ.col(k).head<3>() = T_IF.C.transpose() * (dv - omega.cross(v));
        dJ.col(k).tail<3>() = T_IF.C.transpose() * (dw - omega.cross(w));
      }
    }
  }
}

Vector6 frame_jacobian_rate_times_u(const Model& model, const Data& data, int frame,
                                    ReferenceFrame rf) {
  // J̇u = classical acceleration at u̇ = 0: the terms of frame_acceleration that do not
  // depend on u̇, rebuilt here from the body twists (no second kinematics pass).
  internal::require_stage(model, data, kStagePositions | kStageVelocities,
                          "frame_jacobian_rate_times_u");
  const Frame& F = model.frames[frame];
  // bias accelerations a_i(u̇ = 0) along the chain, root to the frame's body
  int chain[256];
  int n = 0;
  for (int b = F.body; b > 0; b = model.parent[b]) {
    if (n == 256) throw InternalError("frame_jacobian_rate_times_u: chain deeper than 256");
    chain[n++] = b;
  }
  Motion a;  // world body: zero
  for (int j = n - 1; j >= 0; --j) {
    const int i = chain[j];
    const Motion& v_i = data.v[i];
    const Motion v_p = act_inv(data.T_pB[i], data.v[model.parent[i]]);
    const Motion v_J = v_i - v_p;
    a = act_inv(data.T_pB[i], a) +
        (model.joint_type[i] == JointType::FreeFlyer ? Motion(-v_J.w.cross(v_J.v), Vector3::Zero())
                                                     : Motion()) +
        cross(v_i, v_J);
  }
  const Motion& v = data.v[F.body];
  const Vector3& r = F.T_BF.r;
  const Vector3 B_a_F = a.v + v.w.cross(v.v) + a.w.cross(r) + v.w.cross(v.w.cross(r));
  const Transform& T_IB = data.T_IB[F.body];
  const Matrix3 C_IF = T_IB.C * F.T_BF.C;
  Vector6 out;
  out << T_IB.C * B_a_F, T_IB.C * a.w;
  if (rf == ReferenceFrame::Body) {
    // J_B = C_IFᵀ J_W, so J̇_B u = C_IFᵀ (J̇_W u) − F_ω × (J_B u)
    const Vector6 F_w = frame_velocity(model, data, frame, ReferenceFrame::Body);
    out.head<3>() = C_IF.transpose() * out.head<3>() - F_w.tail<3>().cross(F_w.head<3>());
    out.tail<3>() = C_IF.transpose() * out.tail<3>();
  }
  return out;
}

Matrix6X compute_frame_jacobian(const Model& model, Data& data,
                                const Eigen::Ref<const Eigen::VectorXd>& q, int frame,
                                ReferenceFrame rf) {
  compute_joint_jacobians(model, data, q);
  Matrix6X J(6, model.nv);
  frame_jacobian(model, data, frame, rf, J);
  return J;
}

}  // namespace rodyn
