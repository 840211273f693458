#pragma once
// The panda scene the simulation benchmarks share (bench/sim_bench.cpp and the MuJoCo side by
// side in bench/peers/sim_peers_bench.cpp): the home configuration and an operational-space
// controller holding the hand 2 cm off its home pose.

#include <memory>

#include <Eigen/Core>

#include "rodyn/control/operational_space.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"

namespace rodyn {
namespace bench {

/// q of the panda at home (7 arm joints, 2 finger joints).
inline Eigen::VectorXd panda_home() {
  Eigen::VectorXd q(9);
  q << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02, 0.02;
  return q;
}

/// OSC of panda_hand_tcp (ω = 30 rad/s, posture at home) to the home pose shifted by 2 cm in x.
inline std::unique_ptr<OperationalSpaceController> panda_osc(const Model& model) {
  PostureTask posture;
  posture.q0 = panda_home();
  auto osc = std::make_unique<OperationalSpaceController>(model, "panda_hand_tcp",
                                                          TaskGains::from_frequency(30.0), posture);
  Data data(model);
  forward_kinematics(model, data, panda_home());
  Transform T = frame_placement(model, data, model.frame_id("panda_hand_tcp"));
  T.r.x() += 0.02;
  osc->reference().set_point(T);
  return osc;
}

}  // namespace bench
}  // namespace rodyn
