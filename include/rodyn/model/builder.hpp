#pragma once
/// Programmatic construction of a Model (also used by the URDF and DH loaders).

#include <limits>
#include <string>

#include "rodyn/model/model.hpp"

namespace rodyn {

/// Position, velocity and effort limits of a joint (URDF <limit>); infinite when absent.
struct JointLimits {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  double velocity = std::numeric_limits<double>::infinity();
  double effort = std::numeric_limits<double>::infinity();
};

/// Joint damping (viscous) and Coulomb friction (URDF <dynamics>).
struct JointDynamics {
  double damping = 0.0;
  double friction = 0.0;
};

/// Builds a Model body by body. Bodies are numbered in the order they are added (world = 0),
/// so a parent always precedes its children. Validated as bodies are added and in `build()`:
/// finite placements and inertial values, unit axes, a symmetric Θ_C, unique names (errors);
/// physical plausibility of each link's inertia (m ≥ 0, principal moments ≥ 0 with
/// A + B ≥ C, no stand-in values, no massless moving body) is a ModelWarning on
/// Model::warnings, or a ModelError when strict (docs/model.md, "Loading policy").
class ModelBuilder {
 public:
  explicit ModelBuilder(std::string name = "model");

  /// Strict: every ModelWarning is thrown as a ModelError instead (default: collected).
  void set_strict(bool strict) { strict_ = strict; }

  /// The world body's link name (default "universe"); for a fixed-base URDF the root link.
  void set_world_link(const std::string& link_name);

  /// Adds body i moved by a joint from `parent_body`:
  ///   T_λ(i)i(q) = T_parent_joint · X_J(q)
  /// `axis` (joint frame) is normalized; ignored for FreeFlyer. Returns the new body index.
  /// @throws ModelError on a non-unit-able axis, an unknown parent, a duplicate name.
  int add_joint(int parent_body, JointType type, const std::string& joint_name,
                const Transform& T_parent_joint, const Vector3& axis, const std::string& link_name,
                const SpatialInertia& inertia, const JointLimits& limits = {},
                const JointDynamics& dynamics = {});

  /// Welds a link to `body` (URDF fixed joint): its inertia (given in the link frame) is added
  /// to the body; a FixedJoint frame and a Body frame are created at T_body_link.
  void add_fixed_link(int body, const std::string& joint_name, const std::string& link_name,
                      const Transform& T_body_link, const SpatialInertia& inertia_in_link);

  /// Adds a User frame at T_BF on `body`; returns its frame index in the built model.
  int add_frame(const std::string& name, int body, const Transform& T_BF,
                FrameType type = FrameType::User);

  void add_mimic(const std::string& joint, const std::string& mimicked, double multiplier,
                 double offset);
  void set_gravity(const Vector3& I_g);

  int nbodies() const { return model_.nbodies; }

  /// Validates and returns the model. @throws ModelError naming the body/joint and the reason.
  Model build() const;

 private:
  Model model_;
  bool strict_ = false;
  struct PendingMimic {
    std::string joint, mimicked;
    double multiplier, offset;
  };
  std::vector<PendingMimic> mimics_;
};

/// Adds a User frame to an existing model (e.g. a tool point), returns its index.
/// @throws NameError if the body is unknown, ModelError if the name is taken.
int add_frame(Model& model, const std::string& name, const std::string& body_or_frame,
              const Transform& T);

/// Sets the armature a of every velocity coordinate of joint `joint` (a free-flyer: all six):
///   M(q) ← M(q) + diag(a)
/// rotor inertia reflected through a gearbox (MuJoCo's `armature`, Pinocchio's
/// `Model::armature`); it also makes a model with massless chains simulable.
/// @throws NameError for an unknown joint, DomainError for a negative or non-finite value.
void set_armature(Model& model, const std::string& joint, double armature);

/// Sets the armature of all nv velocity coordinates at once.
/// @throws SizeError (size ≠ nv), DomainError (negative or non-finite entry).
void set_armature(Model& model, const Eigen::Ref<const Eigen::VectorXd>& armature);

}  // namespace rodyn
