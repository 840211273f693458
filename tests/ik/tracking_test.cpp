#include "rodyn/ik/tracking.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rodyn/core/error.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/model/configuration.hpp"
#include "rodyn/model/urdf.hpp"
#include "support/record.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

struct PandaCircle {
  Model model = load_urdf(test::shared_model_path("panda"));
  int frame = model.frame_id("panda_hand");
  Eigen::VectorXd q_start;
  Transform T_start;

  PandaCircle() {
    q_start.resize(model.nq);
    q_start << 0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.785, 0.02, 0.02;  // arm + two fingers
    Data d(model);
    forward_kinematics(model, d, q_start);
    T_start = frame_placement(model, d, frame);
  }
  // 10 cm horizontal circle through the start position (angle 0 there), constant orientation.
  CirclePath circle(double period = 4.0, double turns = 1.0, double ramp = 0.0) const {
    return CirclePath(T_start.r - 0.1 * Vector3::UnitX(), Vector3::UnitZ(), Vector3::UnitX(), 0.1,
                      period, T_start.C, turns, ramp);
  }
  Eigen::VectorXd perturbed(std::uint64_t seed, double size) const {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-size, size);
    Eigen::VectorXd q = q_start;
    for (int i = 0; i < q.size(); ++i) q[i] += u(rng);
    return q;
  }
};

TEST(Tracking, FeedbackTracksPandaCircleBelowOneMicrometre) {
  const PandaCircle p;
  Data d(p.model);
  const CirclePath path = p.circle();
  TrackingOptions o;
  o.kp_position = o.kp_orientation = 20.0;
  o.dt = 2e-3;
  const TrackingLog log = track_trajectory(p.model, d, p.frame, path, p.q_start, o);
  EXPECT_EQ(log.steps, 2000);
  EXPECT_NEAR(log.t.back(), 4.0, 1e-12);
  EXPECT_LT(log.max_position_error(0.0), 1e-6);
  EXPECT_LT(log.max_orientation_error(0.0), 1e-6);
  test::record("max_position_error_m", log.max_position_error(0.0));
  test::record("max_orientation_error_rad", log.max_orientation_error(0.0));
  // The end configuration closes the circle.
  forward_kinematics(p.model, d, log.q_final);
  EXPECT_LT((frame_placement(p.model, d, p.frame).r - p.T_start.r).norm(), 1e-6);
}

TEST(Tracking, PerturbedStartConvergesExponentiallyAtTheFeedbackRate) {
  const PandaCircle p;
  Data d(p.model);
  const CirclePath path = p.circle();
  TrackingOptions o;
  o.kp_position = o.kp_orientation = 20.0;
  o.dt = 2e-3;
  const TrackingLog log = track_trajectory(p.model, d, p.frame, path, p.perturbed(11, 0.05), o);
  const double e0 = log.position_error.front();
  EXPECT_GT(e0, 1e-2);
  // Bounded by the initial error throughout, below 1e-6 after the transient (t ≥ 1 s = 20/k_p).
  EXPECT_LE(log.max_position_error(0.0), e0 * (1 + 1e-9));
  EXPECT_LT(log.max_position_error(1.0), 1e-6);
  EXPECT_LT(log.max_orientation_error(1.0), 1e-6);
  test::record("initial_position_error_m", e0);
  test::record("max_position_error_after_1s_m", log.max_position_error(1.0));
  test::record("max_orientation_error_after_1s_rad", log.max_orientation_error(1.0));
  // J J⁺ = I (full row rank): ė_r = −k_p e_r, so ‖e_r(t)‖ = ‖e_r(0)‖ exp(−k_p t).
  for (std::size_t k : {25, 50, 100}) {  // t = 0.05, 0.1, 0.2 s
    EXPECT_NEAR(log.position_error[k] / e0, std::exp(-20.0 * log.t[k]), 1e-6) << log.t[k];
  }
}

TEST(Tracking, WithoutFeedbackTheErrorDriftsAndAnInitialErrorStays) {
  const PandaCircle p;
  Data d(p.model);
  const CirclePath path = p.circle(4.0, 2.0);  // two turns
  TrackingOptions o;
  o.integrator = TrackingIntegrator::Euler;  // a controller sending u* every 10 ms
  o.dt = 1e-2;
  o.kp_position = o.kp_orientation = 20.0;
  const TrackingLog fb = track_trajectory(p.model, d, p.frame, path, p.q_start, o);
  o.kp_position = o.kp_orientation = 0.0;
  const TrackingLog ff = track_trajectory(p.model, d, p.frame, path, p.q_start, o);
  // Feedback: the Euler step leaves an O(dt ‖ẍ*‖/k_p) error that does not grow.
  const double fb_first = fb.max_position_error(0.0), fb_late = fb.max_position_error(4.0);
  EXPECT_LT(fb_first, 1e-4);
  EXPECT_LT(fb_late, 1.05 * fb.max_position_error(2.0) + 1e-12);
  // Feed-forward only: the integration error accumulates (drift), much larger after two turns.
  const std::size_t mid = ff.t.size() / 2;
  EXPECT_GT(ff.position_error.back(), 10.0 * fb_late);
  EXPECT_GT(ff.max_position_error(4.0), ff.position_error[mid / 2]);
  // A perturbed start is never corrected without feedback.
  const TrackingLog ff_pert = track_trajectory(p.model, d, p.frame, path, p.perturbed(12, 0.05), o);
  EXPECT_GT(ff_pert.position_error.back(), 0.5 * ff_pert.position_error.front());
  test::record("feedback_max_position_error_m", fb_first);
  test::record("feedback_max_position_error_second_turn_m", fb_late);
  test::record("feedforward_final_position_error_m", ff.position_error.back());
  test::record("feedforward_perturbed_initial_position_error_m", ff_pert.position_error.front());
  test::record("feedforward_perturbed_final_position_error_m", ff_pert.position_error.back());
}

TEST(Tracking, SecondaryPostureTaskActsOnlyInTheNullSpace) {
  const PandaCircle p;
  Data d(p.model);
  const CirclePath path = p.circle(4.0, 1.0, 1.0);  // smooth start and stop
  TrackingOptions o;
  o.kp_position = o.kp_orientation = 20.0;
  o.dt = 4e-3;
  o.log_every = 10;
  // Start away from the preferred posture in the null space: same hand pose is not kept by a
  // random perturbation, so start from q_start and prefer another elbow posture.
  Eigen::VectorXd q_pref = p.q_start;
  q_pref[2] += 0.6;
  const TrackingLog plain = track_trajectory(p.model, d, p.frame, path, p.q_start, o);
  o.secondary = {Task::joint_posture(q_pref, 2.0)};
  const TrackingLog both = track_trajectory(p.model, d, p.frame, path, p.q_start, o);
  ASSERT_EQ(both.secondary_error.size(), 1u);
  ASSERT_EQ(both.secondary_error[0].size(), both.t.size());
  EXPECT_LT(both.max_position_error(0.0), 1e-6);
  EXPECT_LT(both.max_orientation_error(0.0), 1e-6);
  EXPECT_LT(both.secondary_error[0].back(), 0.9 * both.secondary_error[0].front());
  EXPECT_LT(both.secondary_error[0].back(),
            0.9 * difference(p.model, plain.q_final, q_pref).norm());
}

TEST(Tracking, PositionModeLeavesOrientationFree) {
  const PandaCircle p;
  Data d(p.model);
  TrackingOptions o;
  o.mode = IkTargetMode::Position;
  o.kp_position = 20.0;
  o.log_every = 100;
  o.dt = 4e-3;
  const TrackingLog log =
      track_trajectory(p.model, d, p.frame, p.circle(), p.perturbed(13, 0.05), o);
  EXPECT_LT(log.max_position_error(1.0), 1e-6);
  EXPECT_GT(log.orientation_error.back(), 1e-3);  // not controlled: the perturbation remains
}

TEST(Tracking, RejectsBadOptions) {
  const PandaCircle p;
  Data d(p.model);
  const CirclePath path = p.circle();
  TrackingOptions o;
  o.dt = 0.0;
  EXPECT_THROW(track_trajectory(p.model, d, p.frame, path, p.q_start, o), DomainError);
  o = {};
  o.mode = IkTargetMode::Orientation;
  EXPECT_THROW(track_trajectory(p.model, d, p.frame, path, p.q_start, o), DomainError);
  o = {};
  o.kp_position = -1.0;
  EXPECT_THROW(track_trajectory(p.model, d, p.frame, path, p.q_start, o), DomainError);
  EXPECT_THROW(track_trajectory(p.model, d, 9999, path, p.q_start, {}), SizeError);
  EXPECT_THROW(track_trajectory(p.model, d, p.frame, path, Eigen::VectorXd::Zero(3), {}),
               SizeError);
}

}  // namespace
}  // namespace rodyn
