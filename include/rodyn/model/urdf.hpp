#pragma once
/// URDF loading (through urdfdom; no urdfdom type appears in rodyn's headers).

#include <string>
#include <vector>

#include "rodyn/model/model.hpp"

namespace rodyn {

/// How the URDF root link is attached to the world.
enum class RootJoint {
  Fixed,     ///< welded to the world (fixed-base arm); the root link is the world body
  FreeFlyer  ///< a free-flyer joint named "root_joint" (floating base)
};

/// How a URDF is loaded.
struct UrdfOptions {
  RootJoint root = RootJoint::Fixed;
  /// Strict: every ModelWarning (non-physical or stand-in inertia, massless moving body) is
  /// a ModelError instead; the default loads the values as written and reports them.
  bool strict = false;
  /// Folders searched for `package://pkg/...` mesh names (as DIR/pkg/... or, when DIR is
  /// itself named pkg, DIR/...), after the folders of ROS_PACKAGE_PATH. Never fails a load.
  std::vector<std::string> package_paths;
};

/// Loads a URDF file into a Model.
/// Joint order: depth-first from the root link, the child joints of a link in alphabetical
/// order of their names (DESIGN.md; same indices as Pinocchio). Fixed joints merge the child
/// link into its parent body; every link stays a frame. A missing <inertial> means a massless
/// link. Inertial values are kept as written; implausible ones are reported on
/// Model::warnings (docs/model.md, "Loading policy"). Visual and collision shapes are kept on
/// Model::shapes with their mesh files resolved (never opened; a missing mesh is not an
/// error). Mimic tags are recorded in Model::mimics only.
/// @throws ParseError "FILE: ..." for a missing file, malformed XML, an unknown joint type,
///         two roots, a cycle, a joint whose child link is missing, no robot name (urdfdom's
///         message is included);
///         ModelError "FILE: link 'x': ..." for NaN values, unsupported joint types, and, when
///         options.strict, for what would otherwise be a warning.
Model load_urdf(const std::string& path, const UrdfOptions& options);
Model load_urdf(const std::string& path, RootJoint root = RootJoint::Fixed);

/// Same as load_urdf from an XML string; `source` names it in error messages and relative
/// mesh names are resolved against `base_dir` (default: the working directory).
Model load_urdf_string(const std::string& xml, const UrdfOptions& options,
                       const std::string& source = "<string>", const std::string& base_dir = "");
Model load_urdf_string(const std::string& xml, RootJoint root = RootJoint::Fixed,
                       const std::string& source = "<string>");

/// Where a resource name of a URDF (`package://pkg/rel`, `file:///abs`, an absolute or a
/// relative path) is on this machine: relative names against `base_dir`, package names
/// against `package_paths` then ROS_PACKAGE_PATH. Returns "" when no such file exists.
std::string resolve_resource(const std::string& name, const std::string& base_dir,
                             const std::vector<std::string>& package_paths);

}  // namespace rodyn
