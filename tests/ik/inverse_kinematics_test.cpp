#include "rodyn/ik/inverse_kinematics.hpp"

#include <gtest/gtest.h>

#include <random>

#include "rodyn/core/error.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/math/rotation_vector.hpp"
#include "rodyn/model/configuration.hpp"
#include "rodyn/model/urdf.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

Transform fk(const Model& m, const Eigen::VectorXd& q, int frame) {
  Data d(m);
  forward_kinematics(m, d, q);
  return frame_placement(m, d, frame);
}

bool within_limits(const Model& m, const Eigen::VectorXd& q) {
  return ((q - m.lower_position_limit).array() >= -1e-12).all() &&
         ((m.upper_position_limit - q).array() >= -1e-12).all();
}

struct Stats {
  int n = 0, ok = 0;
};

// Targets from FK of random in-limit configurations; every converged result is re-checked by
// an independent FK evaluation and the limits.
Stats run_targets(const Model& m, const std::string& frame_name, const IkOptions& o, int n,
                  bool random_seed, std::uint64_t seed) {
  const int frame = m.frame_id(frame_name);
  std::mt19937_64 rng(seed);
  Data d(m);
  Stats s;
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXd q_goal = random_configuration(m, rng);
    const Transform T_star = fk(m, q_goal, frame);
    const Eigen::VectorXd q0 = random_seed ? random_configuration(m, rng) : neutral(m);
    const IkResult r = solve_ik(m, d, frame, IkTarget::pose(T_star), q0, o);
    ++s.n;
    if (r.status != IkStatus::Converged) continue;
    const Transform T = fk(m, r.q, frame);
    EXPECT_LE((T.r - T_star.r).norm(), o.position_tolerance * 1.0000001);
    EXPECT_LE(log_so3(T_star.C * T.C.transpose()).norm(), o.orientation_tolerance * 1.0000001);
    EXPECT_NEAR(r.position_error, (T.r - T_star.r).norm(), 1e-12);
    EXPECT_TRUE(within_limits(m, r.q));
    ++s.ok;
  }
  return s;
}

IkOptions with_restarts(IkMethod method) {
  IkOptions o;
  o.method = method;
  o.max_restarts = 10;
  o.seed = 7;
  return o;
}

TEST(SolveIk, PandaHandReachesAtLeast99PercentOfRandomPosesWithinLimits) {
  const Model m = load_urdf(test::shared_model_path("panda"));
  for (bool random_seed : {false, true}) {
    const Stats s = run_targets(m, "panda_hand", with_restarts(IkMethod::DampedLeastSquares), 100,
                                random_seed, 31);
    EXPECT_GE(s.ok, 99) << "random seed " << random_seed;
  }
}

TEST(SolveIk, Ur5Tool0ReachesAtLeast99PercentOfRandomPosesWithinLimits) {
  const Model m = load_urdf(test::shared_model_path("ur5_robot"));
  for (bool random_seed : {false, true}) {
    const Stats s =
        run_targets(m, "tool0", with_restarts(IkMethod::DampedLeastSquares), 100, random_seed, 32);
    EXPECT_GE(s.ok, 99) << "random seed " << random_seed;
  }
}

TEST(SolveIk, NewtonRaphsonConvergesOnUr5FromNearbySeeds) {
  const Model m = load_urdf(test::shared_model_path("ur5_robot"));
  const int frame = m.frame_id("tool0");
  std::mt19937_64 rng(33);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  Data d(m);
  IkOptions o;
  o.method = IkMethod::NewtonRaphson;
  int ok = 0;
  for (int k = 0; k < 50; ++k) {
    const Eigen::VectorXd q_goal = random_configuration(m, rng);
    Eigen::VectorXd q0 = q_goal;
    for (int i = 0; i < m.nv; ++i) q0[i] += u(rng);
    const IkResult r = solve_ik(m, d, frame, IkTarget::pose(fk(m, q_goal, frame)), q0, o);
    ok += r.status == IkStatus::Converged;
    if (r.status == IkStatus::Converged) {
      EXPECT_LT(r.iterations, 20);  // quadratic convergence
    }
  }
  EXPECT_GE(ok, 48);
}

TEST(SolveIk, JacobianTransposeConvergesOnPositionTargets) {
  const Model m = load_urdf(test::shared_model_path("ur5_robot"));
  const int frame = m.frame_id("tool0");
  std::mt19937_64 rng(34);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  Data d(m);
  IkOptions o;
  o.method = IkMethod::JacobianTranspose;
  o.max_iterations = 5000;
  int ok = 0;
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd q_goal = random_configuration(m, rng);
    Eigen::VectorXd q0 = q_goal;
    for (int i = 0; i < m.nv; ++i) q0[i] += u(rng);
    const Vector3 r_star = fk(m, q_goal, frame).r;
    const IkResult r = solve_ik(m, d, frame, IkTarget::position(r_star), q0, o);
    ok += r.status == IkStatus::Converged;
    if (r.status == IkStatus::Converged) {
      EXPECT_LE((fk(m, r.q, frame).r - r_star).norm(), 1e-6);
    }
  }
  EXPECT_GE(ok, 19);
}

TEST(SolveIk, OrientationOnlyTargetIsMetAndPositionIsFree) {
  const Model m = load_urdf(test::shared_model_path("panda"));
  const int frame = m.frame_id("panda_hand");
  std::mt19937_64 rng(35);
  Data d(m);
  int ok = 0;
  for (int k = 0; k < 20; ++k) {
    const Matrix3 C_star = fk(m, random_configuration(m, rng), frame).C;
    const IkResult r = solve_ik(m, d, frame, IkTarget::orientation(C_star), neutral(m),
                                with_restarts(IkMethod::DampedLeastSquares));
    if (r.status != IkStatus::Converged) continue;
    ++ok;
    EXPECT_LT(log_so3(C_star * fk(m, r.q, frame).C.transpose()).norm(), 1e-6);
    EXPECT_EQ(r.position_error, 0.0);
  }
  EXPECT_GE(ok, 19);
}

TEST(SolveIk, FloatingBaseRobotReachesFootPlacements) {
  const Model m = load_urdf(test::shared_model_path("solo12"), RootJoint::FreeFlyer);
  ASSERT_TRUE(m.floating_base);
  const int frame = m.frame_id(m.frames.back().name);
  std::mt19937_64 rng(36);
  Data d(m);
  IkOptions o = with_restarts(IkMethod::DampedLeastSquares);
  int ok = 0;
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd q_goal = random_configuration(m, rng);
    const Transform T_star = fk(m, q_goal, frame);
    const IkResult r = solve_ik(m, d, frame, IkTarget::pose(T_star), neutral(m), o);
    if (r.status != IkStatus::Converged) continue;
    ++ok;
    const Transform T = fk(m, r.q, frame);
    EXPECT_LT((T.r - T_star.r).norm(), 1e-6);
    EXPECT_NEAR(r.q.segment<4>(3).norm(), 1.0, 1e-12);  // quaternion stays unit
  }
  EXPECT_EQ(ok, 20);
}

TEST(SolveIk, TargetOutsideTheWorkspaceIsUnreachableNotAnException) {
  const Model m = load_urdf(test::shared_model_path("ur5_robot"));
  const int frame = m.frame_id("tool0");
  Data d(m);
  IkOptions o;
  o.max_iterations = 500;
  o.max_restarts = 3;
  const IkResult r =
      solve_ik(m, d, frame, IkTarget::position(Vector3(3.0, 0.0, 0.5)), neutral(m), o);
  EXPECT_EQ(r.status, IkStatus::Unreachable) << to_string(r.status);
  EXPECT_TRUE(r.q.allFinite());
  EXPECT_GT(r.position_error, 1.5);  // UR5 reach is below 1 m
  EXPECT_EQ(r.attempts, 4);
}

TEST(SolveIk, ReportsMaxIterationsWhenTheBudgetRunsOut) {
  const Model m = load_urdf(test::shared_model_path("panda"));
  const int frame = m.frame_id("panda_hand");
  std::mt19937_64 rng(37);
  Data d(m);
  IkOptions o;
  o.max_iterations = 2;
  const Transform T_star = fk(m, random_configuration(m, rng), frame);
  const IkResult r = solve_ik(m, d, frame, IkTarget::pose(T_star), neutral(m), o);
  EXPECT_EQ(r.status, IkStatus::MaxIterations);
  EXPECT_EQ(r.iterations, 2);
}

TEST(SolveIk, JointLimitsAreRespectedWhenTheUnconstrainedSolutionViolatesThem) {
  // Panda joint 4 ∈ [−3.07, −0.07]: the solver never leaves the limits even from a seed
  // outside them (clamped) and for targets near the limit.
  const Model m = load_urdf(test::shared_model_path("panda"));
  const int frame = m.frame_id("panda_hand");
  Data d(m);
  Eigen::VectorXd q_goal = neutral(m);
  q_goal[3] = m.upper_position_limit[3];  // at the bound
  q_goal[1] = 0.5;
  const IkResult r = solve_ik(m, d, frame, IkTarget::pose(fk(m, q_goal, frame)), neutral(m),
                              with_restarts(IkMethod::DampedLeastSquares));
  EXPECT_EQ(r.status, IkStatus::Converged);
  EXPECT_TRUE(within_limits(m, r.q));
}

TEST(SolveIk, RestartsAreDeterministicForAGivenSeed) {
  const Model m = load_urdf(test::shared_model_path("panda"));
  const int frame = m.frame_id("panda_hand");
  Data d(m);
  std::mt19937_64 rng(38);
  const Transform T_star = fk(m, random_configuration(m, rng), frame);
  IkOptions o = with_restarts(IkMethod::DampedLeastSquares);
  o.max_iterations = 5;  // force restarts
  const IkResult a = solve_ik(m, d, frame, IkTarget::pose(T_star), neutral(m), o);
  const IkResult b = solve_ik(m, d, frame, IkTarget::pose(T_star), neutral(m), o);
  EXPECT_EQ(a.q, b.q);
  EXPECT_EQ(a.iterations, b.iterations);
}

TEST(SolveIk, RejectsBadArguments) {
  const Model m = load_urdf(test::shared_model_path("ur5_robot"));
  Data d(m);
  const IkTarget t = IkTarget::position(Vector3(0.3, 0.1, 0.4));
  EXPECT_THROW(solve_ik(m, d, -1, t, neutral(m)), SizeError);
  EXPECT_THROW(solve_ik(m, d, 0, t, Eigen::VectorXd::Zero(3)), SizeError);
  IkTarget bad = t;
  bad.I_r_star.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(solve_ik(m, d, 0, bad, neutral(m)), DomainError);
  IkOptions o;
  o.step_scale = 2.0;
  EXPECT_THROW(solve_ik(m, d, 0, t, neutral(m), o), DomainError);
  IkTarget skew = IkTarget::pose(Transform());
  skew.C_star(0, 1) = 0.5;
  EXPECT_THROW(solve_ik(m, d, 0, skew, neutral(m)), DomainError);
}

}  // namespace
}  // namespace rodyn
