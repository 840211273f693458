#include "rodyn/ik/trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "rodyn/core/error.hpp"
#include "rodyn/math/angle.hpp"
#include "rodyn/math/rotation.hpp"
#include "rodyn/math/rotation_vector.hpp"
#include "support/no_alloc.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {


Eigen::VectorXd uniform(std::mt19937_64& rng, int n, double lo, double hi) {
  std::uniform_real_distribution<double> d(lo, hi);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = d(rng);
  return v;
}

Matrix3 random_rotation(std::mt19937_64& rng) {
  return exp_so3(Vector3(uniform(rng, 3, -2.0, 2.0)));
}

double before(double t) { return std::nextafter(t, -std::numeric_limits<double>::infinity()); }

// Central differences of q and u agree with u and u̇ at random interior times.
void expect_consistent_derivatives(const JointTrajectory& traj, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> dt(0.0, traj.duration());
  const double h = 1e-6;
  for (int k = 0; k < 50; ++k) {
    const double t = dt(rng);
    if (t < h || t > traj.duration() - h) continue;
    const JointSample s = traj(t), sp = traj(t + h), sm = traj(t - h);
    EXPECT_LT(test::rel_err((sp.q - sm.q) / (2 * h), s.u), 1e-7) << "t = " << t;
    EXPECT_LT(test::rel_err((sp.u - sm.u) / (2 * h), s.du), 1e-6) << "t = " << t;
  }
}

TEST(JointTrajectory, CubicMeetsBoundaryPositionsAndVelocitiesExactly) {
  std::mt19937_64 rng(1);
  const int n = 7;
  const Eigen::VectorXd q0 = uniform(rng, n, -2, 2), q1 = uniform(rng, n, -2, 2);
  const Eigen::VectorXd u0 = uniform(rng, n, -1, 1), u1 = uniform(rng, n, -1, 1);
  const JointTrajectory traj = JointTrajectory::cubic(q0, q1, 1.7, u0, u1);
  EXPECT_EQ(traj.dimension(), n);
  EXPECT_DOUBLE_EQ(traj.duration(), 1.7);
  const JointSample a = traj(0.0), b = traj(1.7);
  EXPECT_LT(test::rel_err(a.q, q0), 1e-12);
  EXPECT_LT(test::rel_err(a.u, u0), 1e-12);
  EXPECT_LT(test::rel_err(b.q, q1), 1e-12);
  EXPECT_LT(test::rel_err(b.u, u1), 1e-12);
  expect_consistent_derivatives(traj, rng);
  // Default boundary velocities are zero.
  const JointTrajectory rest = JointTrajectory::cubic(q0, q1, 2.0);
  EXPECT_LT(rest(0.0).u.norm(), 1e-12);
  EXPECT_LT(rest(2.0).u.norm(), 1e-12);
  EXPECT_LT(test::rel_err(rest(1.0).q, 0.5 * (q0 + q1)), 1e-12);  // symmetric
}

TEST(JointTrajectory, QuinticMeetsBoundaryPositionsVelocitiesAccelerationsExactly) {
  std::mt19937_64 rng(2);
  const int n = 6;
  const Eigen::VectorXd q0 = uniform(rng, n, -2, 2), q1 = uniform(rng, n, -2, 2);
  const Eigen::VectorXd u0 = uniform(rng, n, -1, 1), u1 = uniform(rng, n, -1, 1);
  const Eigen::VectorXd a0 = uniform(rng, n, -3, 3), a1 = uniform(rng, n, -3, 3);
  const double T = 0.8;
  const JointTrajectory traj = JointTrajectory::quintic(q0, q1, T, u0, u1, a0, a1);
  const JointSample a = traj(0.0), b = traj(T);
  EXPECT_LT(test::rel_err(a.q, q0), 1e-12);
  EXPECT_LT(test::rel_err(a.u, u0), 1e-12);
  EXPECT_LT(test::rel_err(a.du, a0), 1e-12);
  EXPECT_LT(test::rel_err(b.q, q1), 1e-12);
  EXPECT_LT(test::rel_err(b.u, u1), 1e-12);
  EXPECT_LT(test::rel_err(b.du, a1), 1e-12);
  expect_consistent_derivatives(traj, rng);

  const JointTrajectory rest = JointTrajectory::quintic(q0, q1, T);
  for (double t : {0.0, T}) {
    EXPECT_LT(rest(t).u.norm(), 1e-12);
    EXPECT_LT(rest(t).du.norm(), 1e-12);
  }
  EXPECT_LT(test::rel_err(rest(T).q, q1), 1e-12);
  expect_consistent_derivatives(rest, rng);
}

TEST(JointTrajectory, SampleClampsTimeAndAllocatesNothing) {
  std::mt19937_64 rng(3);
  const Eigen::VectorXd q0 = uniform(rng, 4, -1, 1), q1 = uniform(rng, 4, -1, 1);
  const JointTrajectory traj = JointTrajectory::via_points({q0, q1, q0, q1}, {0.0, 0.5, 1.0, 2.0},
                                                           ViaContinuity::QuinticAcceleration);
  JointSample s(4);
  {
    test::NoAllocGuard guard;
    traj.sample(-1.0, s);
    traj.sample(0.7, s);
    traj.sample(5.0, s);
  }
  EXPECT_LT(test::rel_err(s.q, q1), 1e-12);
  traj.sample(-1.0, s);
  EXPECT_LT(test::rel_err(s.q, q0), 1e-12);
  JointSample wrong(3);
  EXPECT_THROW(traj.sample(0.1, wrong), SizeError);
  EXPECT_THROW(traj.sample(std::nan(""), s), DomainError);
  EXPECT_THROW(JointTrajectory().sample(0.0, s), StateError);
}

TEST(JointTrajectory, JerkIsTheDerivativeOfTheAccelerationAndOptional) {
  std::mt19937_64 rng(5);
  const Eigen::VectorXd q0 = uniform(rng, 3, -1, 1), q1 = uniform(rng, 3, -1, 1);
  const JointTrajectory traj = JointTrajectory::via_points({q0, q1, q0}, {0.0, 0.8, 2.0},
                                                           ViaContinuity::QuinticAcceleration);
  const double h = 1e-5;
  JointSample s(3), sp(3), sm(3);
  for (double t : {0.1, 0.5, 1.1, 1.9}) {
    traj.sample(t, s);
    traj.sample(t + h, sp);
    traj.sample(t - h, sm);
    EXPECT_LT(test::rel_err(s.ddu, (sp.du - sm.du) / (2 * h)), 1e-6) << t;
  }
  JointSample no_jerk(3);
  no_jerk.ddu.resize(0);  // not requested: left empty
  traj.sample(0.5, no_jerk);
  EXPECT_EQ(no_jerk.ddu.size(), 0);
  JointSample wrong(3);
  wrong.ddu.resize(2);
  EXPECT_THROW(traj.sample(0.5, wrong), SizeError);
}

TEST(JointTrajectory, ViaPointsPassThroughPointsAndAreContinuous) {
  std::mt19937_64 rng(4);
  const int n = 3;
  std::vector<Eigen::VectorXd> q;
  for (int k = 0; k < 6; ++k) q.push_back(uniform(rng, n, -2, 2));
  const std::vector<double> times = {0.0, 0.4, 1.1, 1.5, 2.6, 3.0};
  for (ViaContinuity c :
       {ViaContinuity::Velocity, ViaContinuity::Acceleration, ViaContinuity::QuinticAcceleration}) {
    const JointTrajectory traj = JointTrajectory::via_points(q, times, c);
    EXPECT_EQ(traj.segments(), 5);
    EXPECT_LT(traj(0.0).u.norm(), 1e-12);
    EXPECT_LT(traj(3.0).u.norm(), 1e-12);
    for (std::size_t k = 0; k < q.size(); ++k)
      EXPECT_LT(test::rel_err(traj(times[k]).q, q[k]), 1e-12) << "point " << k;
    for (std::size_t k = 1; k + 1 < q.size(); ++k) {
      // Left segment at its end (τ = h − ulp) against the right one at τ = 0.
      const JointSample l = traj(before(times[k])), r = traj(times[k]);
      EXPECT_LT(test::rel_err(l.q, r.q), 1e-12);
      EXPECT_LT(test::rel_err(l.u, r.u), 1e-12);
      if (c != ViaContinuity::Velocity) {
        EXPECT_LT(test::rel_err(l.du, r.du), 1e-11);
      }
    }
    expect_consistent_derivatives(traj, rng);
    if (c == ViaContinuity::QuinticAcceleration) {
      EXPECT_LT(traj(0.0).du.norm(), 1e-12);
      EXPECT_LT(traj(3.0).du.norm(), 1e-12);
    }
  }
}

TEST(JointTrajectory, ViaPointVelocityHeuristicStopsAtReversals) {
  // 1-D: 0 → 1 → 0: the slope changes sign at the middle point, so q̇ = 0 there.
  Eigen::VectorXd a(1), b(1);
  a << 0.0;
  b << 1.0;
  const JointTrajectory traj = JointTrajectory::via_points({a, b, a}, {0.0, 1.0, 2.0});
  EXPECT_LT(std::abs(traj(1.0).u[0]), 1e-12);
  // 0 → 1 → 3 at times 0, 1, 2: slopes 1 and 2, mean 1.5.
  Eigen::VectorXd c(1);
  c << 3.0;
  EXPECT_NEAR(JointTrajectory::via_points({a, b, c}, {0.0, 1.0, 2.0})(1.0).u[0], 1.5, 1e-12);
}

TEST(JointTrajectory, TrapezoidalRespectsLimitsAndReachesGoalAtComputedTime) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 7;
    const Eigen::VectorXd q0 = uniform(rng, n, -2, 2);
    // Alternate long (trapezoid) and short (triangle) moves.
    const Eigen::VectorXd q1 = q0 + uniform(rng, n, -1, 1) * (trial % 2 ? 2.0 : 0.05);
    const Eigen::VectorXd u_max = uniform(rng, n, 0.5, 2.0), du_max = uniform(rng, n, 1.0, 5.0);
    const JointTrajectory traj = JointTrajectory::trapezoidal(q0, q1, u_max, du_max);
    const double T = traj.duration();
    EXPECT_LT(test::rel_err(traj(0.0).q, q0), 1e-12);
    EXPECT_LT(test::rel_err(traj(T).q, q1), 1e-12);
    EXPECT_LT(traj(0.0).u.norm(), 1e-12);
    EXPECT_LT(traj(T).u.norm(), 1e-12);
    double u_ratio = 0, du_ratio = 0;  // max over t of max_i |u_i|/u_max,i (resp. du)
    for (int k = 0; k <= 2000; ++k) {
      const JointSample s = traj(T * k / 2000.0);
      u_ratio = std::max(u_ratio, (s.u.array().abs() / u_max.array()).maxCoeff());
      du_ratio = std::max(du_ratio, (s.du.array().abs() / du_max.array()).maxCoeff());
    }
    EXPECT_LE(u_ratio, 1.0 + 1e-12);
    EXPECT_LE(du_ratio, 1.0 + 1e-12);
    // Minimum time: one limit is saturated (acceleration always; velocity for trapezoids).
    EXPECT_NEAR(du_ratio, 1.0, 1e-12);
    // All joints move on the straight joint-space line (synchronized).
    const JointSample mid = traj(0.37 * T);
    const Eigen::VectorXd d = q1 - q0;
    const double s = (mid.q - q0).dot(d) / d.squaredNorm();
    EXPECT_LT(test::rel_err(mid.q, q0 + s * d), 1e-12);
    expect_consistent_derivatives(traj, rng);
  }
  // 1 joint, D = 1, v = 1, a = 2: t_a = 0.5, T = 1/v + v/a = 1.5; triangle D = 0.25: T = 2√(D/a).
  Eigen::VectorXd z = Eigen::VectorXd::Zero(1), one = Eigen::VectorXd::Ones(1);
  EXPECT_NEAR(JointTrajectory::trapezoidal(z, one, one, 2 * one).duration(), 1.5, 1e-15);
  EXPECT_NEAR(JointTrajectory::trapezoidal(z, 0.25 * one, one, 2 * one).duration(),
              2 * std::sqrt(0.125), 1e-15);
  EXPECT_EQ(JointTrajectory::trapezoidal(z, z, one, one).duration(), 0.0);
  EXPECT_EQ(JointTrajectory::trapezoidal(one, one, one, one)(3.0).q[0], 1.0);
}

TEST(JointTrajectory, RejectsBadArguments) {
  Eigen::VectorXd a = Eigen::VectorXd::Zero(2), b = Eigen::VectorXd::Ones(2),
                  c = Eigen::VectorXd::Ones(3);
  EXPECT_THROW(JointTrajectory::cubic(a, c, 1.0), SizeError);
  EXPECT_THROW(JointTrajectory::cubic(a, b, 0.0), DomainError);
  EXPECT_THROW(JointTrajectory::cubic(a, b, 1.0, c), SizeError);
  EXPECT_THROW(JointTrajectory::quintic(a, b, -1.0), DomainError);
  EXPECT_THROW(JointTrajectory::via_points({a}, {0.0}), SizeError);
  EXPECT_THROW(JointTrajectory::via_points({a, b}, {0.0, 0.0}), DomainError);
  EXPECT_THROW(JointTrajectory::via_points({a, b}, {0.5, 1.0}), DomainError);
  EXPECT_THROW(JointTrajectory::via_points({a, b}, {0.0}), SizeError);
  EXPECT_THROW(JointTrajectory::trapezoidal(a, b, a, b), DomainError);
  a[0] = std::nan("");
  EXPECT_THROW(JointTrajectory::quintic(a, b, 1.0), DomainError);
}

// Twist and acceleration of a task path against central differences of its poses:
//   ω ≈ log(C(t+h) C(t−h)ᵀ)/(2h),  v ≈ (r(t+h) − r(t−h))/(2h),  acc ≈ (twist(t+h) − twist(t−h))/(2h)
void expect_consistent_path(const TaskTrajectory& path, std::mt19937_64& rng, double tol = 1e-7) {
  std::uniform_real_distribution<double> dt(0.0, path.duration());
  const double h = 1e-5;
  for (int k = 0; k < 50; ++k) {
    const double t = dt(rng);
    if (t < h || t > path.duration() - h) continue;
    const PoseSample s = path.sample(t), sp = path.sample(t + h), sm = path.sample(t - h);
    Vector6 fd_twist;
    fd_twist << (sp.T.r - sm.T.r) / (2 * h), log_so3(sp.T.C * sm.T.C.transpose()) / (2 * h);
    EXPECT_LT(test::rel_err(fd_twist, s.twist), tol) << "t = " << t;
    EXPECT_LT(test::rel_err((sp.twist - sm.twist) / (2 * h), s.acc), tol) << "t = " << t;
    EXPECT_TRUE(is_rotation_matrix(s.T.C, 1e-12));
  }
}

TEST(LinePath, StartsAndEndsAtRestOnTheGivenPoses) {
  std::mt19937_64 rng(6);
  const Transform T0(random_rotation(rng), Vector3(uniform(rng, 3, -1, 1)));
  const Transform T1(random_rotation(rng), Vector3(uniform(rng, 3, -1, 1)));
  const LinePath path(T0, T1, 2.5);
  EXPECT_DOUBLE_EQ(path.duration(), 2.5);
  for (double t : {-1.0, 0.0}) {
    const PoseSample s = path.sample(t);
    EXPECT_LT(test::rel_err(s.T.r, T0.r), 1e-12);
    EXPECT_LT(test::rel_err(s.T.C, T0.C), 1e-12);
    EXPECT_LT(s.twist.norm(), 1e-12);
    EXPECT_LT(s.acc.norm(), 1e-12);
  }
  const PoseSample e = path.sample(2.5);
  EXPECT_LT(test::rel_err(e.T.r, T1.r), 1e-12);
  EXPECT_LT(test::rel_err(e.T.C, T1.C), 1e-12);
  EXPECT_LT(e.twist.norm(), 1e-12);
  EXPECT_LT(e.acc.norm(), 1e-12);
  // The position stays on the segment; the angular velocity keeps one axis (slerp).
  const PoseSample m = path.sample(0.9);
  const Vector3 d = T1.r - T0.r;
  EXPECT_LT((m.T.r - T0.r).cross(d).norm(), 1e-12);
  EXPECT_LT(m.twist.tail<3>().normalized().cross(log_so3(T1.C * T0.C.transpose())).norm(), 1e-12);
  {
    test::NoAllocGuard guard;
    volatile double x = path.sample(1.3).T.r.x();
    (void)x;
  }
  expect_consistent_path(path, rng);
}

TEST(CirclePath, FollowsTheCircleWithConsistentTwistAndAcceleration) {
  std::mt19937_64 rng(7);
  const Vector3 c(0.4, 0.1, 0.5), n(0.2, -0.3, 1.0), e0(1.0, 0.0, 0.0);
  const Matrix3 C = random_rotation(rng);
  const CirclePath path(c, n, e0, 0.1, 2.0, C);
  EXPECT_DOUBLE_EQ(path.duration(), 2.0);
  const Vector3 nn = n.normalized();
  const Vector3 e0p = (e0 - nn * nn.dot(e0)).normalized();
  EXPECT_LT(test::rel_err(path.sample(0.0).T.r, Vector3(c + 0.1 * e0p)), 1e-12);
  EXPECT_LT(test::rel_err(path.sample(2.0).T.r, Vector3(c + 0.1 * e0p)), 1e-12);
  EXPECT_LT(test::rel_err(path.sample(1.0).T.r, Vector3(c - 0.1 * e0p)), 1e-12);
  for (int k = 0; k < 20; ++k) {
    const PoseSample s = path.sample(0.1 * k);
    EXPECT_NEAR((s.T.r - c).norm(), 0.1, 1e-15);
    EXPECT_NEAR((s.T.r - c).dot(nn), 0.0, 1e-15);
    EXPECT_NEAR(s.twist.head<3>().norm(), 0.1 * kPi, 1e-14);      // ρ Ω
    EXPECT_NEAR(s.acc.head<3>().norm(), 0.1 * kPi * kPi, 1e-13);  // ρ Ω²
    EXPECT_LT(test::rel_err(s.T.C, C), 1e-12);
    EXPECT_LT(s.twist.tail<3>().norm(), 1e-15);
  }
  // Counter-clockwise about n: v(0) points along n × e0.
  EXPECT_GT(path.sample(0.0).twist.head<3>().dot(nn.cross(e0p)), 0.0);
  expect_consistent_path(path, rng, 1e-6);
}

TEST(CirclePath, SmoothRampStartsAndStopsAtRestWithSlerpOrientation) {
  std::mt19937_64 rng(8);
  const Matrix3 C0 = random_rotation(rng), C1 = random_rotation(rng);
  const CirclePath path(Vector3(0.3, 0.0, 0.6), Vector3::UnitX(), Vector3::UnitY(), 0.1, 1.5, C0,
                        C1, 2.0, 0.8);
  EXPECT_DOUBLE_EQ(path.duration(), 2.0 * 1.5 + 0.8);
  for (double t : {0.0, path.duration()}) {
    const PoseSample s = path.sample(t);
    EXPECT_LT(s.twist.norm(), 1e-15);
    EXPECT_LT(s.acc.norm(), 1e-15);
    EXPECT_LT(test::rel_err(s.T.r, Vector3(0.3, 0.1, 0.6)), 1e-12);
  }
  EXPECT_LT(test::rel_err(path.sample(0.0).T.C, C0), 1e-12);
  EXPECT_LT(test::rel_err(path.sample(path.duration()).T.C, C1), 1e-12);
  // Total angle 2π·turns; the rate reaches Ω = 2π/P after the ramp.
  double th, dth, ddth;
  path.angle(path.duration(), th, dth, ddth);
  EXPECT_NEAR(th, 4 * kPi, 1e-12);
  path.angle(1.0, th, dth, ddth);
  EXPECT_NEAR(dth, 2 * kPi / 1.5, 1e-12);
  EXPECT_NEAR(ddth, 0.0, 1e-12);
  // Angle law continuous in θ, θ̇, θ̈ across the ramp boundaries.
  for (double tb : {0.8, path.duration() - 0.8}) {
    double a0, a1, a2, b0, b1, b2;
    path.angle(before(tb), a0, a1, a2);
    path.angle(tb, b0, b1, b2);
    EXPECT_NEAR(a0, b0, 1e-12);
    EXPECT_NEAR(a1, b1, 1e-12);
    EXPECT_NEAR(a2, b2, 1e-11);
  }
  expect_consistent_path(path, rng, 1e-6);
}

TEST(CirclePath, RejectsDegenerateGeometry) {
  const Matrix3 I = Matrix3::Identity();
  const Vector3 z = Vector3::UnitZ(), x = Vector3::UnitX(), o = Vector3::Zero();
  EXPECT_THROW(CirclePath(o, z, z, 0.1, 1.0, I), DomainError);            // e0 ∥ n
  EXPECT_THROW(CirclePath(o, o, x, 0.1, 1.0, I), DomainError);            // n = 0
  EXPECT_THROW(CirclePath(o, z, x, 0.0, 1.0, I), DomainError);            // ρ = 0
  EXPECT_THROW(CirclePath(o, z, x, 0.1, 0.0, I), DomainError);            // P = 0
  EXPECT_THROW(CirclePath(o, z, x, 0.1, 1.0, I, 1.0, 2.0), DomainError);  // ramp > turns P
  EXPECT_THROW(CirclePath(o, z, x, 0.1, 1.0, 2 * I), DomainError);        // not a rotation
  EXPECT_THROW(LinePath(Transform(), Transform(), 0.0), DomainError);
}

}  // namespace
}  // namespace rodyn

namespace rodyn {
namespace {

TEST(JointTrajectory, HoldsTheEndPointAtRestOutsideItsTimeSpan) {
  Eigen::VectorXd q0(2), q1(2), u0(2), u1(2);
  q0 << 0.0, 1.0;
  q1 << 0.5, -1.0;
  u0 << 0.3, 0.0;
  u1 << -0.2, 0.4;  // non-zero end velocity
  const JointTrajectory traj = JointTrajectory::cubic(q0, q1, 2.0, u0, u1);
  JointSample s(2);
  traj.sample(2.0, s);
  EXPECT_LT((s.u - u1).norm(), 1e-12);  // at T: the polynomial's own boundary velocity
  traj.sample(2.5, s);
  EXPECT_LT((s.q - q1).norm(), 1e-12);
  EXPECT_EQ(s.u.norm(), 0.0);
  EXPECT_EQ(s.du.norm(), 0.0);
  traj.sample(-1.0, s);
  EXPECT_LT((s.q - q0).norm(), 1e-12);
  EXPECT_EQ(s.u.norm(), 0.0);
}

}  // namespace
}  // namespace rodyn
