#include "rodyn/model/urdf.hpp"

#include <console_bridge/console.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <urdf_parser/urdf_parser.h>

#include "rodyn/core/error.hpp"
#include "rodyn/math/quaternion.hpp"
#include "rodyn/model/builder.hpp"

namespace rodyn {

namespace {

// Collects urdfdom's console_bridge messages so that they end up in the ParseError text
// instead of on the terminal.
class CaptureHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!messages.empty()) messages += "; ";
      messages += text;
    }
  }
  std::string messages;
};

std::mutex& parse_mutex() {
  static std::mutex m;  // console_bridge's handler is global
  return m;
}

Transform to_transform(const urdf::Pose& p) {
  const urdf::Rotation& q = p.rotation;
  return {Quaternion(q.w, q.x, q.y, q.z).rotation_matrix(),
          Vector3(p.position.x, p.position.y, p.position.z)};
}

bool finite(const urdf::Pose& p) {
  return std::isfinite(p.position.x) && std::isfinite(p.position.y) &&
         std::isfinite(p.position.z) && std::isfinite(p.rotation.x) &&
         std::isfinite(p.rotation.y) && std::isfinite(p.rotation.z) && std::isfinite(p.rotation.w);
}

SpatialInertia link_inertia(const urdf::Link& link) {
  if (!link.inertial) return SpatialInertia();
  const urdf::Inertial& in = *link.inertial;
  if (!finite(in.origin)) throw ModelError("link '" + link.name + "': non-finite inertial origin");
  const Transform T = to_transform(in.origin);
  Matrix3 I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  if (!std::isfinite(in.mass) || !I.allFinite())
    throw ModelError("link '" + link.name + "': non-finite mass or inertia");
  // <inertia> is about the CoM in the axes of the <inertial> frame.
  return SpatialInertia::from_com(in.mass, T.r, T.C * I * T.C.transpose());
}

bool is_file(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::is_regular_file(p, ec);
}

// Visual and collision shapes of `link`, meshes resolved (never opened).
void add_shapes(const urdf::Link& link, const std::string& base_dir,
                const std::vector<std::string>& package_paths, std::vector<Shape>& shapes) {
  auto add = [&](const urdf::Pose& origin, const urdf::GeometrySharedPtr& g, bool collision,
                 const urdf::Visual* visual) {
    if (!g || !finite(origin)) return;
    Shape s;
    s.link = link.name;
    s.collision = collision;
    s.T_LS = to_transform(origin);
    switch (g->type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(*g);
        s.type = ShapeType::Box;
        s.size = Vector3(b.dim.x, b.dim.y, b.dim.z);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(*g);
        s.type = ShapeType::Cylinder;
        s.size = Vector3(c.radius, c.length, 0.0);
        break;
      }
      case urdf::Geometry::SPHERE:
        s.type = ShapeType::Sphere;
        s.size = Vector3(static_cast<const urdf::Sphere&>(*g).radius, 0.0, 0.0);
        break;
      case urdf::Geometry::MESH: {
        const auto& mesh = static_cast<const urdf::Mesh&>(*g);
        s.type = ShapeType::Mesh;
        s.filename = mesh.filename;
        s.scale = Vector3(mesh.scale.x, mesh.scale.y, mesh.scale.z);
        s.path = resolve_resource(mesh.filename, base_dir, package_paths);
        break;
      }
    }
    if (visual != nullptr) {
      s.material = visual->material_name;
      if (visual->material) {
        const urdf::Color& c = visual->material->color;
        s.rgba = Eigen::Vector4d(c.r, c.g, c.b, c.a);
      }
    }
    shapes.push_back(std::move(s));
  };
  for (const auto& v : link.visual_array)
    if (v) add(v->origin, v->geometry, false, v.get());
  for (const auto& c : link.collision_array)
    if (c) add(c->origin, c->geometry, true, nullptr);
}

struct Loader {
  ModelBuilder builder;
  const urdf::ModelInterface& urdf;
  const UrdfOptions& options;
  std::string base_dir;
  std::vector<Shape> shapes;

  // Adds the subtree below `link` (which belongs to `body` at T_body_link).
  void add_children(const urdf::Link& link, int body, const Transform& T_body_link) {
    std::vector<urdf::JointSharedPtr> joints = link.child_joints;
    std::sort(joints.begin(), joints.end(),
              [](const urdf::JointSharedPtr& a, const urdf::JointSharedPtr& b) {
                return a->name < b->name;
              });
    for (const auto& j : joints) {
      const urdf::LinkConstSharedPtr child = urdf.getLink(j->child_link_name);
      if (!child) throw ModelError("joint '" + j->name + "': unknown child link");
      if (!finite(j->parent_to_joint_origin_transform))
        throw ModelError("joint '" + j->name + "': non-finite <origin>");
      const Transform T_body_joint = T_body_link *
                                     to_transform(j->parent_to_joint_origin_transform);
      const SpatialInertia inertia = link_inertia(*child);
      add_shapes(*child, base_dir, options.package_paths, shapes);
      const Vector3 axis(j->axis.x, j->axis.y, j->axis.z);
      if (j->type == urdf::Joint::FIXED) {
        builder.add_fixed_link(body, j->name, child->name, T_body_joint, inertia);
        add_children(*child, body, T_body_joint);
        continue;
      }
      JointType type;
      switch (j->type) {
        case urdf::Joint::REVOLUTE: type = JointType::Revolute; break;
        case urdf::Joint::CONTINUOUS: type = JointType::Continuous; break;
        case urdf::Joint::PRISMATIC: type = JointType::Prismatic; break;
        case urdf::Joint::FLOATING:
          throw ModelError("joint '" + j->name +
                           "': type 'floating' inside the tree is not supported (use the "
                           "free-flyer root option)");
        case urdf::Joint::PLANAR:
          throw ModelError("joint '" + j->name + "': type 'planar' is not supported");
        default: throw ModelError("joint '" + j->name + "': unknown joint type");
      }
      JointLimits limits;
      if (j->limits) {
        if (type != JointType::Continuous) {
          limits.lower = j->limits->lower;
          limits.upper = j->limits->upper;
        }
        if (j->limits->velocity > 0.0) limits.velocity = j->limits->velocity;
        if (j->limits->effort > 0.0) limits.effort = j->limits->effort;
      }
      JointDynamics dyn;
      if (j->dynamics) {
        dyn.damping = j->dynamics->damping;
        dyn.friction = j->dynamics->friction;
      }
      const int b = builder.add_joint(body, type, j->name, T_body_joint, axis, child->name, inertia,
                                      limits, dyn);
      if (j->mimic)
        builder.add_mimic(j->name, j->mimic->joint_name, j->mimic->multiplier, j->mimic->offset);
      add_children(*child, b, Transform());
    }
  }
};

}  // namespace

std::string resolve_resource(const std::string& name, const std::string& base_dir,
                             const std::vector<std::string>& package_paths) {
  namespace fs = std::filesystem;
  if (name.empty()) return "";
  const std::string pkg_scheme = "package://", file_scheme = "file://";
  if (name.compare(0, pkg_scheme.size(), pkg_scheme) == 0) {
    std::string rest = name.substr(pkg_scheme.size());
    rest.erase(0, rest.find_first_not_of('/'));  // "package:///pkg/..." as published
    const size_t slash = rest.find('/');
    if (slash == std::string::npos || slash == 0) return "";
    const std::string pkg = rest.substr(0, slash), rel = rest.substr(slash + 1);
    std::vector<std::string> roots = package_paths;
    if (const char* env = std::getenv("ROS_PACKAGE_PATH")) {
      std::string list = env;
      for (size_t a = 0; a <= list.size();) {
        const size_t b = std::min(list.find(':', a), list.size());
        if (b > a) roots.push_back(list.substr(a, b - a));
        a = b + 1;
      }
    }
    for (const std::string& root : roots) {
      const fs::path dir(root);
      if (is_file(dir / pkg / rel)) return (dir / pkg / rel).lexically_normal().string();
      if (dir.filename() == pkg && is_file(dir / rel))
        return (dir / rel).lexically_normal().string();
    }
    return "";
  }
  fs::path p(name.compare(0, file_scheme.size(), file_scheme) == 0 ? name.substr(file_scheme.size())
                                                                   : name);
  if (p.is_relative()) p = fs::path(base_dir.empty() ? "." : base_dir) / p;
  return is_file(p) ? p.lexically_normal().string() : "";
}

Model load_urdf_string(const std::string& xml, const UrdfOptions& options,
                       const std::string& source, const std::string& base_dir) {
  urdf::ModelInterfaceSharedPtr urdf;
  {
    std::lock_guard<std::mutex> lock(parse_mutex());
    CaptureHandler handler;
    console_bridge::useOutputHandler(&handler);
    try {
      urdf = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      console_bridge::restorePreviousOutputHandler();
      throw ParseError(source + ": " + e.what());
    }
    console_bridge::restorePreviousOutputHandler();
    if (!urdf)
      throw ParseError(source + ": invalid URDF" +
                       (handler.messages.empty() ? std::string() : ": " + handler.messages));
  }
  const urdf::LinkConstSharedPtr root_link = urdf->getRoot();
  if (!root_link) throw ParseError(source + ": URDF has no root link");
  try {
    Loader loader{ModelBuilder(urdf->getName()), *urdf, options, base_dir, {}};
    loader.builder.set_strict(options.strict);
    int body = 0;
    const SpatialInertia root_inertia = link_inertia(*root_link);
    add_shapes(*root_link, base_dir, options.package_paths, loader.shapes);
    if (options.root == RootJoint::FreeFlyer) {
      body = loader.builder.add_joint(0, JointType::FreeFlyer, "root_joint", Transform(),
                                      Vector3::Zero(), root_link->name, root_inertia);
    } else {
      // Links welded to the world carry no dynamics (as in Pinocchio): inertia not used.
      loader.builder.set_world_link(root_link->name);
    }
    loader.add_children(*root_link, body, Transform());
    Model model = loader.builder.build();
    model.shapes = std::move(loader.shapes);
    return model;
  } catch (const ModelError& e) {
    throw ModelError(source + ": " + e.what());
  }
}

Model load_urdf_string(const std::string& xml, RootJoint root, const std::string& source) {
  UrdfOptions options;
  options.root = root;
  return load_urdf_string(xml, options, source);
}

Model load_urdf(const std::string& path, const UrdfOptions& options) {
  std::ifstream in(path);
  if (!in) throw ParseError(path + ": cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return load_urdf_string(ss.str(), options, path, dir);
}

Model load_urdf(const std::string& path, RootJoint root) {
  UrdfOptions options;
  options.root = root;
  return load_urdf(path, options);
}

}  // namespace rodyn
