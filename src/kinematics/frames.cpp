#include "rodyn/kinematics/frames.hpp"

#include "kinematics/internal/require_stage.hpp"
#include "rodyn/core/error.hpp"

namespace rodyn {

namespace {

void check_frame(const Model& model, int frame) {
  if (frame < 0 || frame >= static_cast<int>(model.frames.size()))
    throw NameError("frame index " + std::to_string(frame) + " out of range [0, " +
                    std::to_string(model.frames.size()) + ")");
}

void check_body(const Model& model, int body) {
  if (body < 0 || body >= model.nbodies)
    throw NameError("body index " + std::to_string(body) + " out of range [0, " +
                    std::to_string(model.nbodies) + ")");
}

// [a; b] in the requested axes, given both in world axes and the frame rotation C_IF.
Vector6 express(const Vector3& I_a, const Vector3& I_b, const Matrix3& C_IF, ReferenceFrame rf) {
  Vector6 out;
  if (rf == ReferenceFrame::World) out << I_a, I_b;
  else out << C_IF.transpose() * I_a, C_IF.transpose() * I_b;
  return out;
}

}  // namespace

const std::vector<Transform>& update_frame_placements(const Model& model, Data& data) {
  internal::require_stage(model, data, kStagePositions, "update_frame_placements");
  for (size_t k = 0; k < model.frames.size(); ++k)
    data.T_IF[k] = data.T_IB[model.frames[k].body] * model.frames[k].T_BF;
  data.stage |= kStageFrames;
  return data.T_IF;
}

Transform frame_placement(const Model& model, const Data& data, int frame) {
  check_frame(model, frame);
  internal::require_stage(model, data, kStagePositions, "frame_placement");
  return data.T_IB[model.frames[frame].body] * model.frames[frame].T_BF;
}

Vector6 frame_velocity(const Model& model, const Data& data, int frame, ReferenceFrame rf) {
  check_frame(model, frame);
  internal::require_stage(model, data, kStagePositions | kStageVelocities, "frame_velocity");
  const Frame& F = model.frames[frame];
  const Transform& T_IB = data.T_IB[F.body];
  const Motion& v = data.v[F.body];  // body axes, body origin
  const Vector3 B_v_F = v.v + v.w.cross(F.T_BF.r);
  return express(T_IB.C * B_v_F, T_IB.C * v.w, T_IB.C * F.T_BF.C, rf);
}

Vector6 frame_acceleration(const Model& model, const Data& data, int frame, ReferenceFrame rf) {
  check_frame(model, frame);
  internal::require_stage(model, data, kStagePositions | kStageVelocities | kStageAccelerations,
                          "frame_acceleration");
  const Frame& F = model.frames[frame];
  const Transform& T_IB = data.T_IB[F.body];
  const Motion& v = data.v[F.body];
  const Motion& a = data.a[F.body];
  const Vector3& r = F.T_BF.r;
  // classical acceleration of the body origin: a.v + ω × v, then the rigid-body shift to F
  const Vector3 B_a_B = a.v + v.w.cross(v.v);
  const Vector3 B_a_F = B_a_B + a.w.cross(r) + v.w.cross(v.w.cross(r));
  return express(T_IB.C * B_a_F, T_IB.C * a.w, T_IB.C * F.T_BF.C, rf);
}

Vector3 point_position(const Model& model, const Data& data, int body, const Vector3& B_r_BP) {
  check_body(model, body);
  internal::require_stage(model, data, kStagePositions, "point_position");
  return data.T_IB[body].act(B_r_BP);
}

Vector3 point_velocity(const Model& model, const Data& data, int body, const Vector3& B_r_BP) {
  check_body(model, body);
  internal::require_stage(model, data, kStagePositions | kStageVelocities, "point_velocity");
  const Motion& v = data.v[body];
  return data.T_IB[body].C * (v.v + v.w.cross(B_r_BP));
}

Vector3 point_acceleration(const Model& model, const Data& data, int body, const Vector3& B_r_BP) {
  check_body(model, body);
  internal::require_stage(model, data, kStagePositions | kStageVelocities | kStageAccelerations,
                          "point_acceleration");
  const Motion& v = data.v[body];
  const Motion& a = data.a[body];
  const Vector3 B_a = a.v + v.w.cross(v.v) + a.w.cross(B_r_BP) + v.w.cross(v.w.cross(B_r_BP));
  return data.T_IB[body].C * B_a;
}

Vector6 relative_twist(const Model& model, const Data& data, int frame_A, int frame_B) {
  const Vector6 wA = frame_velocity(model, data, frame_A, ReferenceFrame::World);
  const Vector6 wB = frame_velocity(model, data, frame_B, ReferenceFrame::World);
  const Transform T_IA = frame_placement(model, data, frame_A);
  const Transform T_IB = frame_placement(model, data, frame_B);
  // d/dt (C_IAᵀ (r_B − r_A)) = C_IAᵀ (v_B − v_A − ω_A × (r_B − r_A))
  const Vector3 dr = T_IB.r - T_IA.r;
  Vector6 out;
  out << T_IA.C.transpose() * (wB.head<3>() - wA.head<3>() - wA.tail<3>().cross(dr)),
      T_IA.C.transpose() * (wB.tail<3>() - wA.tail<3>());
  return out;
}

}  // namespace rodyn
