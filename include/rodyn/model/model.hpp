#pragma once
/// The immutable robot description (Model of the Model/Data pair, DESIGN.md).

#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include "rodyn/math/transform.hpp"
#include "rodyn/model/frame.hpp"
#include "rodyn/model/geometry.hpp"
#include "rodyn/model/joint.hpp"
#include "rodyn/model/warning.hpp"
#include "rodyn/spatial/inertia.hpp"

namespace rodyn {

/// A URDF mimic relation q_joint = multiplier · q_mimicked + offset. Loaded for reporting only:
/// mimic joints are independent coordinates (as in Pinocchio's default).
struct Mimic {
  int joint = 0;         ///< body index of the mimicking joint
  std::string mimicked;  ///< name of the joint it follows
  double multiplier = 1.0;
  double offset = 0.0;
};

/// Kinematic tree of rigid bodies. Body 0 is the world ("universe"); body i ≥ 1 is moved by
/// joint i relative to its parent body λ(i) = parent[i] < i:
///   T_λ(i)i(q) = T_parent_joint[i] · X_J,i(q_i)
/// where X_J is the joint's own motion (rotation about / translation along `joint_axis[i]`, or
/// the free-flyer placement). Links attached by URDF fixed joints are merged into the body of
/// their nearest moving ancestor; every link remains a frame. Built by ModelBuilder, the URDF
/// or the DH loader, validated once, then only read. Arrays indexed by body have nbodies entries.
struct Model {
  std::string name;
  int nq = 0;                  ///< configuration size (free-flyer contributes 7)
  int nv = 0;                  ///< velocity size (free-flyer contributes 6)
  int nbodies = 1;             ///< bodies including the world body 0
  bool floating_base = false;  ///< body 1 is moved by a free-flyer root joint

  // ---- topology (per body; entry 0 = world) -------------------------------------------------
  std::vector<int> parent;                 ///< λ(i); parent[0] = -1
  std::vector<std::string> body_name;      ///< name of the link that is the body's frame
  std::vector<std::string> joint_name;     ///< name of joint i ("universe" for 0)
  std::vector<JointType> joint_type;       ///< type of joint i (entry 0 unused)
  std::vector<Vector3> joint_axis;         ///< unit axis in the joint frame (revolute, prismatic)
  std::vector<Transform> T_parent_joint;   ///< placement of joint frame i in body λ(i)
  std::vector<int> idx_q;                  ///< first configuration index of joint i
  std::vector<int> idx_v;                  ///< first velocity index of joint i
  std::vector<int> nq_joint;               ///< configuration size of joint i (0 for world)
  std::vector<int> nv_joint;               ///< velocity size of joint i (0 for world)
  std::vector<std::vector<int>> children;  ///< child bodies of each body
  std::vector<SpatialInertia> inertia;     ///< body inertia in its own frame (merged links)
  std::vector<int> subtree_nv;             ///< velocity coordinates in the subtree of body i
  /// One past the last velocity index in the subtree of body i (idx_v[i] + nv_joint[i] for a
  /// leaf; nv for the world): with λ(i) < i, the subtree's coordinates lie in
  /// [idx_v[i], subtree_v_end[i]), all of that range when subtrees_contiguous.
  std::vector<int> subtree_v_end;
  /// True when every subtree occupies consecutive body (and so velocity) indices, as in the
  /// depth-first order of the URDF loader; algorithms then use contiguous blocks.
  bool subtrees_contiguous = true;

  // ---- per velocity coordinate ----------------------------------------------------------------
  std::vector<int> dof_body;    ///< body moved by velocity coordinate k
  std::vector<int> dof_parent;  ///< previous velocity coordinate on the path to the root, or -1

  // ---- limits and joint dynamics ---------------------------------------------------------------
  Eigen::VectorXd lower_position_limit;  ///< (nq) −inf where unlimited; free-flyer: −inf
  Eigen::VectorXd upper_position_limit;  ///< (nq)
  Eigen::VectorXd velocity_limit;        ///< (nv) +inf where none given
  Eigen::VectorXd effort_limit;          ///< (nv) +inf where none given
  Eigen::VectorXd damping;               ///< (nv) URDF <dynamics damping>, N·s/m or N·m·s/rad
  Eigen::VectorXd friction;              ///< (nv) URDF <dynamics friction> (Coulomb)
  /// (nv) joint armature a_k ≥ 0 (rotor inertia reflected through the gearbox, MuJoCo's
  /// `armature`): M(q) + diag(a) is the mass matrix of every dynamics algorithm (rnea, crba,
  /// aba, compute_minverse, kinetic energy); zero from URDF. Set with set_armature.
  Eigen::VectorXd armature;

  std::vector<Mimic> mimics;  ///< mimic relations (reported, not enforced)
  /// Irregularities the load accepted (non-physical or stand-in inertias, massless moving
  /// bodies), one per link at most; a strict load throws them instead (docs/model.md).
  std::vector<ModelWarning> warnings;
  std::vector<Shape> shapes;  ///< visual and collision shapes of the links (URDF), for viewers
  std::vector<Frame> frames;  ///< every link, joint and user frame
  Vector3 gravity{0.0, 0.0, -9.81};  ///< I_g, world frame

  // ---- lookups (throw NameError naming the closest names) --------------------------------------
  int body_id(const std::string& name) const;   ///< by body (link) name
  int joint_id(const std::string& name) const;  ///< body index of the named moving joint
  int frame_id(const std::string& name) const;  ///< a Body frame of that name first, else any
  bool has_frame(const std::string& name) const;
  bool has_joint(const std::string& name) const;

  /// True when body `ancestor` is on the path from body `body` to the world (or equal).
  bool supports(int ancestor, int body) const;

  /// Σ m_i over the moving bodies (links welded to the world are excluded, as in Pinocchio).
  double total_mass() const;

  /// Human-readable names of the nv velocity coordinates ("joint" or "root_joint.vx" ...).
  std::vector<std::string> velocity_names() const;
  /// Human-readable names of the nq configuration coordinates.
  std::vector<std::string> configuration_names() const;

 private:
  // Name → index tables behind body_id, joint_id, frame_id, has_frame and has_joint. Not part of
  // the description (they repeat body_name, joint_name and frames): filled by ModelBuilder::build
  // and, for a new user frame, by add_frame (src/model/builder.cpp); copied with the Model.
  friend class ModelBuilder;
  friend int add_frame(Model& model, const std::string& name, const std::string& body_or_frame,
                       const Transform& T);
  void index_frames();  // rebuilds frame_index_ from frames; a Body frame wins a name clash

  std::unordered_map<std::string, int> body_index_;   // body_name[i] → i
  std::unordered_map<std::string, int> joint_index_;  // joint_name[i] → i, i ≥ 1
  std::unordered_map<std::string, int> frame_index_;  // frames[k].name → k
};

}  // namespace rodyn
