#pragma once
/// The simulator's environment: rigid planes (ground, table, wall) and the robot points that
/// touch them through compliant (spring–damper) contacts with Coulomb friction.

#include <string>
#include <vector>

#include "rodyn/math/types.hpp"
#include "rodyn/model/model.hpp"

namespace rodyn {

/// Tangential (friction) law of a contact, F_n the normal force, v_t the tangential velocity
/// of the robot point relative to the plane:
///   None         F_t = 0
///   Regularized  F_t = −μ F_n tanh(‖v_t‖/v_ε) v̂_t          (smooth Coulomb; sticks only
///                                                          approximately: creeps at ~v_ε)
///   StickSlip    spring anchor a on the plane: F_t* = −k_t (p − a)_t − d_t v_t; if
///                ‖F_t*‖ ≤ μ F_n the point sticks (F_t = F_t*), otherwise it slips with
///                F_t = μ F_n F_t*/‖F_t*‖ and the anchor is dragged along so that
///                k_t ‖(p − a)_t‖ = μ F_n (updated once per step). The anchor is placed at
///                the touch-down point.
/// Ref: [Mirtich 1996 / MuJoCo soft contacts], [Armstrong-Hélouvry 1994] for the models.
enum class FrictionModel { None, Regularized, StickSlip };

/// "none", "regularized", "stick_slip".
const char* to_string(FrictionModel model);
/// @throws NameError listing the known names
FrictionModel parse_friction_model(const std::string& name);

/// A rigid half-space {x : nᵀ(x − I_r_IO) ≥ 0 is free} bounded by a plane through I_r_IO
/// (world) with unit normal I_n pointing into free space (ground: n = e_z; a wall at x = 1
/// facing the robot at x < 1: n = −e_x). A robot point P penetrates by
///   pen = −nᵀ(I_r_IP − I_r_IO)   (> 0 inside)
/// and receives the normal force (spring–damper, never pulling)
///   F_n = max(0, k pen + d ṗen),   ṗen = −nᵀ I_v_P
/// plus the friction force of `friction` in the plane; I_F = F_n n + F_t on the robot.
struct ContactPlane {
  std::string name = "plane";
  Vector3 I_r_IO = Vector3::Zero();  ///< a point of the plane, world
  Vector3 I_n = Vector3::UnitZ();    ///< unit normal into free space, world
  double stiffness = 1e4;            ///< k, N/m
  double damping = 1e2;              ///< d, N·s/m
  double mu = 0.5;                   ///< Coulomb friction coefficient μ ≥ 0
  FrictionModel friction = FrictionModel::Regularized;
  double slip_velocity = 1e-3;        ///< v_ε of the regularized model, m/s
  double tangential_stiffness = 1e4;  ///< k_t of the stick-slip anchor spring, N/m
  double tangential_damping = 1e2;    ///< d_t of the stick-slip anchor spring, N·s/m
  /// e of Newton's impact law v_n⁺ = −e v_n⁻ in the rigid (time-stepping) contact model, [0, 1]
  double restitution = 0.0;
  /// Rigid contact model only: the body the plane moves with (I_r_IO and I_n are then given
  /// in that body's axes, e.g. the top face of a box); empty: the world.
  std::string body;
  /// Rigid contact model only: the sites that can touch the plane (point, sphere or box names;
  /// a box stands for its corners); empty: every site on another body.
  std::vector<std::string> touches;
};

/// A robot point that can touch every plane: given either by a frame name (`frame`, the
/// point at F_r_FP in that frame's axes) or by a body name (`body`, point B_r_BP; set
/// `frame` empty). Resolved against the model when the Simulator is built.
struct ContactPoint {
  std::string name;                  ///< label in logs ("tip"); defaults to the frame/body name
  std::string frame;                 ///< frame name (URDF link or user frame), or empty
  std::string body;                  ///< body (link) name when `frame` is empty
  Vector3 offset = Vector3::Zero();  ///< F_r_FP (frame axes) or B_r_BP (body axes), m
};

/// A sphere of radius r on a body, centre C at `offset` (frame or body axes as for
/// ContactPoint). Against a plane (O, n) its gap is nᵀ(I_r_IC − I_r_IO) − r and it touches at
/// the material point C − r n. Rigid contact model only.
struct ContactSphere {
  std::string name;  ///< label; defaults to the frame/body name
  std::string frame;
  std::string body;
  Vector3 offset = Vector3::Zero();
  double radius = 0.0;  ///< r > 0, m
};

/// A box on a body: centre at `offset`, edges along the frame (or body) axes, half extents
/// (a, b, c). Against a plane it touches with its 8 corners (each a point contact).
/// Rigid contact model only.
struct ContactBox {
  std::string name;
  std::string frame;
  std::string body;
  Vector3 offset = Vector3::Zero();
  Vector3 half_extents = Vector3::Zero();  ///< > 0, m
};

/// A box fixed in the world (a step, a platform, a wall): a rigid solid. Centre I_r_IO, axes
/// C_IO (world), half extents h. A site S with radius r (a point: r = 0) is at the signed
/// distance, p = C_IOᵀ (I_r_IS − I_r_IO) in box axes,
///   d = ‖max(|p| − h, 0)‖  (outside),   d = max_k (|p_k| − h_k) ≤ 0  (inside)
/// with the unit normal n from the box's nearest surface point to S (outside) or of the face
/// nearest S (inside); gap = d − r, contact at the material point S − r n. Its edges and
/// corners are the nearest-point normals' (a sphere rolls over an edge). Rigid contact model
/// only.
struct ContactObstacle {
  std::string name = "obstacle";
  Vector3 I_r_IO = Vector3::Zero();        ///< centre, world
  Matrix3 C_IO = Matrix3::Identity();      ///< box axes in world axes (a rotation)
  Vector3 half_extents = Vector3::Zero();  ///< > 0, m
  double mu = 0.5;                         ///< Coulomb friction coefficient μ ≥ 0
  double restitution = 0.0;                ///< e ∈ [0, 1]
  /// The sites that can touch it (as ContactPlane::touches); empty: every site.
  std::vector<std::string> touches;
};

/// The signed distance of a point (box axes, relative to the centre) to a box of half extents
/// h, and the outward unit normal at the nearest surface point (box axes): see
/// ContactObstacle. No heap allocation.
double box_signed_distance(const Vector3& p, const Vector3& h, Vector3& n);

/// Planes and contact points. Every (point, plane) pair is a potential contact.
/// `sensor_frame`, when set, is where the simulator reports the measured contact wrench
/// RobotState::I_F_contact = [Σ I_F; Σ (I_r_IP − I_r_IS) × I_F] (world axes, moment about the
/// frame origin S); when empty the moment is taken about the world origin.
struct Environment {
  std::vector<ContactPlane> planes;
  std::vector<ContactPoint> points;
  std::vector<ContactSphere> spheres;      ///< rigid contact model only
  std::vector<ContactBox> boxes;           ///< rigid contact model only
  std::vector<ContactObstacle> obstacles;  ///< world boxes; rigid contact model only
  std::string sensor_frame;
};

/// One (point, plane) pair's state after a force evaluation (world axes, on the robot).
struct ContactForce {
  std::string name;                  ///< "point@plane"
  int point = 0, plane = 0;          ///< indices into Environment::points / planes
  bool active = false;               ///< pen > 0 and F_n > 0
  bool sticking = false;             ///< stick-slip model: anchor holds
  double penetration = 0.0;          ///< pen, m (negative: distance to the plane)
  double normal_force = 0.0;         ///< F_n ≥ 0, N
  Vector3 I_r_IP = Vector3::Zero();  ///< point position
  Vector3 I_v_P = Vector3::Zero();   ///< point velocity
  Vector3 I_F = Vector3::Zero();     ///< total force on the robot F_n n + F_t
};

/// A point of the robot that can touch the planes (a ContactPoint, a box corner, a sphere's
/// centre with radius > 0), resolved to its body: I_r_IS = T_IB · B_r_BS.
struct ContactSite {
  std::string name;
  int body = 0;
  Vector3 B_r_BS = Vector3::Zero();  ///< site (sphere centre) in body axes
  double radius = 0.0;
};

/// The site of a frame (offset F_r_FS in its axes: B_r_BS = T_BF · F_r_FS) or of a body (offset
/// in body axes); the name defaults to the frame or body name. `what` names the kind in errors.
/// @throws NameError (unknown frame/body, or neither given), DomainError (offset not finite)
ContactSite resolve_contact_site(const Model& model, const std::string& name,
                                 const std::string& frame, const std::string& body,
                                 const Vector3& offset, const char* what);

/// Checks a plane (finite point, non-zero normal, μ ≥ 0) and makes its normal unit.
/// @throws DomainError naming the plane
void normalize_plane(ContactPlane& plane);

}  // namespace rodyn
