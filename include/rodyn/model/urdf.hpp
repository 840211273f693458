#pragma once
/// URDF loading (through urdfdom; no urdfdom type appears in rodyn's headers).

#include <string>

#include "rodyn/model/model.hpp"

namespace rodyn {

/// How the URDF root link is attached to the world.
enum class RootJoint {
  Fixed,     ///< welded to the world (fixed-base arm); the root link is the world body
  FreeFlyer  ///< a free-flyer joint named "root_joint" (floating base)
};

/// Loads a URDF file into a Model.
/// Joint order: depth-first from the root link, the child joints of a link in alphabetical
/// order of their names (DESIGN.md; same indices as Pinocchio). Fixed joints merge the child
/// link into its parent body; every link stays a frame. A missing <inertial> means a massless
/// link; meshes are never opened. Mimic tags are recorded in Model::mimics only.
/// @throws ParseError "FILE: ..." for a missing file, malformed XML, an unknown joint type,
///         two roots or a cycle (urdfdom's message is included);
///         ModelError "FILE: link 'x': ..." for non-physical inertias, NaN origins etc.
Model load_urdf(const std::string& path, RootJoint root = RootJoint::Fixed);

/// Same as load_urdf from an XML string; `source` names it in error messages.
Model load_urdf_string(const std::string& xml, RootJoint root = RootJoint::Fixed,
                       const std::string& source = "<string>");

}  // namespace rodyn
