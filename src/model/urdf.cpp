#include "rodyn/model/urdf.hpp"

#include <console_bridge/console.h>

#include <algorithm>
#include <cmath>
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
  if (in.mass < 0.0)
    throw ModelError("link '" + link.name + "': negative mass " + std::to_string(in.mass));
  // <inertia> is about the CoM in the axes of the <inertial> frame.
  return SpatialInertia::from_com(in.mass, T.r, T.C * I * T.C.transpose());
}

struct Loader {
  ModelBuilder builder;
  const urdf::ModelInterface& urdf;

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
      const Transform T_body_joint = T_body_link * to_transform(j->parent_to_joint_origin_transform);
      const SpatialInertia inertia = link_inertia(*child);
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
        default:
          throw ModelError("joint '" + j->name + "': unknown joint type");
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
      const int b = builder.add_joint(body, type, j->name, T_body_joint, axis, child->name,
                                      inertia, limits, dyn);
      if (j->mimic)
        builder.add_mimic(j->name, j->mimic->joint_name, j->mimic->multiplier, j->mimic->offset);
      add_children(*child, b, Transform());
    }
  }
};

}  // namespace

Model load_urdf_string(const std::string& xml, RootJoint root, const std::string& source) {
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
    Loader loader{ModelBuilder(urdf->getName()), *urdf};
    int body = 0;
    const SpatialInertia root_inertia = link_inertia(*root_link);
    if (root == RootJoint::FreeFlyer) {
      body = loader.builder.add_joint(0, JointType::FreeFlyer, "root_joint", Transform(),
                                      Vector3::Zero(), root_link->name, root_inertia);
    } else {
      // Links welded to the world carry no dynamics (as in Pinocchio): inertia not used.
      loader.builder.set_world_link(root_link->name);
    }
    loader.add_children(*root_link, body, Transform());
    return loader.builder.build();
  } catch (const ModelError& e) {
    throw ModelError(source + ": " + e.what());
  }
}

Model load_urdf(const std::string& path, RootJoint root) {
  std::ifstream in(path);
  if (!in) throw ParseError(path + ": cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  return load_urdf_string(ss.str(), root, path);
}

}  // namespace rodyn
