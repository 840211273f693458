#pragma once
/// Named frames attached to bodies.

#include <string>

#include "rodyn/math/transform.hpp"

namespace rodyn {

/// Kind of a frame: the URDF link frame (Body), the frame of a moving joint (Joint), of a
/// URDF fixed joint (FixedJoint), or one added by the user at an offset on a body (User).
enum class FrameType { Body, Joint, FixedJoint, User };

const char* to_string(FrameType t);

/// A frame F rigidly attached to body `body`, at placement T_BF in the body frame B.
struct Frame {
  std::string name;
  FrameType type = FrameType::User;
  int body = 0;    ///< index of the body it is attached to (0 = world)
  Transform T_BF;  ///< placement of F in the body frame
};

}  // namespace rodyn
