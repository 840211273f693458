// 04: prioritized inverse kinematics on the Panda: the hand tracks a 10 cm circle (pose task,
// first priority, feed-forward twist + feedback) while the elbow (panda_link4) is asked to
// follow the hand's translation, 5 cm to the side of where it started, and the posture is kept
// (second and third priority, each in the null space of the tasks above). The 7-dof arm has a
// one-dimensional null space for a 6-dof hand pose, so the 3-dof elbow task is met only in the
// least-squares sense: the hand error stays at the integration level (it is never disturbed),
// the elbow error decreases only as far as that null space allows.
//   ./example_04_prioritized_ik [MODEL.urdf] [--every N]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include <rodyn/core/error.hpp>
#include <rodyn/ik/differential_ik.hpp>
#include <rodyn/ik/task.hpp>
#include <rodyn/ik/trajectory.hpp>
#include <rodyn/kinematics/forward_kinematics.hpp>
#include <rodyn/kinematics/frames.hpp>
#include <rodyn/kinematics/jacobian.hpp>
#include <rodyn/model/configuration.hpp>
#include <rodyn/model/urdf.hpp>

int main(int argc, char** argv) {
  using namespace rodyn;
  std::string path = std::string(RODYN_SHARED_MODELS_DIR) + "/panda.urdf";
  int every = 250;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--every") && i + 1 < argc) every = std::max(1, std::atoi(argv[++i]));
    else path = argv[i];
  }
  try {
    const Model model = load_urdf(path);
    Data data(model);
    const int hand = model.frame_id("panda_hand");
    const int elbow = model.frame_id("panda_link4");

    // Start configuration (arm + fingers) and the poses there.
    Eigen::VectorXd q = neutral(model);
    q.head<7>() << 0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.785;
    forward_kinematics(model, data, q);
    const Transform T_hand0 = frame_placement(model, data, hand);
    const Vector3 r_elbow0 = frame_placement(model, data, elbow).r;
    const Eigen::VectorXd q_rest = q;

    // Reference: horizontal 10 cm circle through the start, period 4 s, two turns, 1 s ramps.
    const CirclePath circle(T_hand0.r - 0.1 * Vector3::UnitX(), Vector3::UnitZ(), Vector3::UnitX(),
                            0.1, 4.0, T_hand0.C, 2.0, 1.0);

    // Task stack (highest first): hand pose, elbow position, posture.
    Task hand_task = Task::frame_pose(hand, T_hand0.r, T_hand0.C, 20.0);
    Task elbow_task = Task::frame_position(elbow, r_elbow0 + Vector3(0.0, 0.05, 0.0), 5.0);
    Task posture_task = Task::joint_posture(q_rest, 1.0);

    const double dt = 2e-3;
    const int steps = static_cast<int>(circle.duration() / dt + 0.5);
    std::printf(
        "Panda prioritized IK: hand pose (k = 20) > elbow position (k = 5) > posture (k = 1)\n");
    std::printf("circle: radius 0.1 m, period 4 s, 2 turns, 1 s ramps; dt = %.0f ms, Euler steps\n",
                dt * 1e3);
    std::printf("%8s %14s %14s %14s %12s\n", "t [s]", "hand |dr| [m]", "hand |dphi|",
                "elbow |dr| [m]", "|q - q_rest|");
    double max_hand = 0.0, elbow_start = 0.0, elbow_end = 0.0;
    for (int k = 0; k <= steps; ++k) {
      const double t = k * dt;
      const PoseSample ref = circle.sample(t);
      hand_task.I_r_star = ref.T.r;
      hand_task.C_star = ref.T.C;
      hand_task.I_w_ff = ref.twist;  // feed-forward [v*; ω*]
      elbow_task.I_r_star = r_elbow0 + Vector3(0.0, 0.05, 0.0) + (ref.T.r - T_hand0.r);
      elbow_task.I_w_ff.head<3>() = ref.twist.head<3>();
      compute_joint_jacobians(model, data, q);
      const std::vector<TaskEquation> stack = {task_equation(model, data, hand_task, q),
                                               task_equation(model, data, elbow_task, q),
                                               task_equation(model, data, posture_task, q)};
      const Eigen::VectorXd e_hand = task_error(model, data, hand_task, q);
      max_hand = std::max(max_hand, e_hand.head<3>().norm());
      const double e_elbow = task_error(model, data, elbow_task, q).norm();
      if (k == 0) elbow_start = e_elbow;
      elbow_end = e_elbow;
      if (k % every == 0 || k == steps) {
        std::printf("%8.3f %14.3e %14.3e %14.3e %12.4f\n", t, e_hand.head<3>().norm(),
                    e_hand.tail<3>().norm(), e_elbow,
                    task_error(model, data, posture_task, q).norm());
      }
      if (k == steps) break;
      const Eigen::VectorXd u = prioritized_differential_ik(stack, model.nv);
      q = integrate(model, q, u * dt);
    }
    std::printf("max hand position error %.3e m; elbow error %.3e m -> %.3e m (null space only)\n",
                max_hand, elbow_start, elbow_end);
  } catch (const Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
