#pragma once
/// Visual and collision shapes of the links, kept for viewers (never used by the dynamics).

#include <string>

#include "rodyn/math/transform.hpp"

namespace rodyn {

/// URDF geometry kinds. Sizes in `Shape::size`: Box (x, y, z edge lengths), Cylinder
/// (radius, length, 0; axis z), Sphere (radius, 0, 0), Mesh (0, 0, 0; see `scale`).
enum class ShapeType { Box, Cylinder, Sphere, Mesh };

/// "box", "cylinder", "sphere", "mesh".
const char* to_string(ShapeType t);

/// One <visual> or <collision> element of a link, at T_LS in the link frame L.
/// For a mesh, `filename` is what the file says (`package://pkg/path`, a relative or an
/// absolute path, `file://…`) and `path` where it was found on this machine: resolved against
/// the URDF's folder (relative names) and the package search paths (`package://pkg/…` as
/// DIR/pkg/…, or DIR/… when DIR itself is named pkg). `path` is empty when no file exists:
/// a missing mesh never fails a load.
struct Shape {
  std::string link;        ///< URDF link name (also the frame name)
  bool collision = false;  ///< a <collision> element (else <visual>)
  ShapeType type = ShapeType::Box;
  Transform T_LS;  ///< placement in the link frame (URDF <origin>)
  Vector3 size = Vector3::Zero();
  Vector3 scale = Vector3::Ones();  ///< mesh scale
  std::string filename;             ///< mesh name as written
  std::string path;                 ///< resolved mesh file, empty when not found
  std::string material;             ///< material name, may be empty
  Eigen::Vector4d rgba = Eigen::Vector4d(-1.0, -1.0, -1.0, -1.0);  ///< colour, or −1 if none
};

}  // namespace rodyn
