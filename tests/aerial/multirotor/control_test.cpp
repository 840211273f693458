#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "support/record.hpp"
#include "support/test_models.hpp"
#include "rodyn/aerial/multirotor/control.hpp"
#include "rodyn/ik/trajectory.hpp"
#include "rodyn/math/angle.hpp"
#include "rodyn/math/euler.hpp"
#include "rodyn/math/so3.hpp"

namespace rodyn {
namespace {


double angle_between(const Quaternion& a, const Matrix3& R_d) {
  const Matrix3 E = R_d.transpose() * a.rotation_matrix();
  return std::acos(std::max(-1.0, std::min(1.0, 0.5 * (E.trace() - 1.0))));
}

TEST(TaitBryan, JrMatchesFiniteDifferencesAndFixesTheNotesTypo) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(-1.2, 1.2);
  double worst = 0.0;
  for (int k = 0; k < 50; ++k) {
    const Vector3 rpy(U(rng), U(rng), 2.0 * U(rng)), rate(U(rng), U(rng), U(rng));
    auto C = [](const Vector3& a) {
      return rotation_from_euler(EulerSequence::ZYX, Vector3(a[2], a[1], a[0]));
    };
    const double h = 1e-6;
    const Matrix3 dC = (C(rpy + h * rate) - C(rpy - h * rate)) / (2 * h);
    const Matrix3 S = C(rpy).transpose() * dC;
    const Vector3 w_fd(S(2, 1), S(0, 2), S(1, 0));
    worst = std::max(worst, test::rel_err(tait_bryan_J_r(rpy) * rate, w_fd));
    const double cf = std::cos(rpy[0]), sf = std::sin(rpy[0]), ct = std::cos(rpy[1]);
    EXPECT_NEAR(tait_bryan_J_r(rpy)(2, 2), cf * ct, 1e-15);
    EXPECT_NEAR(tait_bryan_J_r(rpy)(1, 2), sf * ct, 1e-15);
  }
  test::record("worst_rel_err", worst);
  EXPECT_LT(worst, 1e-8);
}

TEST(TaitBryan, GimbalLockIsFlagged) {
  const Multirotor v = multirotor_preset("hummingbird");
  MultirotorState x(v);
  x.xi = quat_from_euler(EulerSequence::ZYX, Vector3(0.0, kPi / 2, 0.0));
  TaitBryanStatus st = TaitBryanStatus::Ok;
  attitude_control_tait_bryan(v, x, Vector3::Zero(), Vector3::Constant(10), Vector3::Constant(20),
                              &st);
  EXPECT_EQ(st, TaitBryanStatus::GimbalLock);
  x.xi = quat_from_euler(EulerSequence::ZYX, Vector3(0.0, 0.5, 0.0));
  attitude_control_tait_bryan(v, x, Vector3::Zero(), Vector3::Constant(10), Vector3::Constant(20),
                              &st);
  EXPECT_EQ(st, TaitBryanStatus::Ok);
}

// Attitude-only simulation (thrust = weight); returns the time to get within 1° (or −1).
template <class Ctrl>
double recover(const Multirotor& v, const Quaternion& q0, Ctrl ctrl, double t_end) {
  MultirotorState x(v, hover_rotor_speed(v));
  x.xi = q0;
  const double dt = 1e-3;
  double t_in = -1.0;
  for (int k = 0; k < static_cast<int>(t_end / dt); ++k) {
    const Vector3 M = ctrl(x);
    const Allocation a = allocate(v, Vector4(v.mass * 9.81, M.x(), M.y(), M.z()));
    multirotor_rk4_step(v, x, a.omega, dt);
    const double e = angle_between(x.xi, Matrix3::Identity());
    if (e < kPi / 180.0) {
      if (t_in < 0) t_in = (k + 1) * dt;
    } else {
      t_in = -1.0;
    }
  }
  return t_in;
}

TEST(AttitudeControl, RecoversFrom60DegreesTaitBryanAndSO3And170DegreesSO3) {
  const Multirotor v = multirotor_preset("hummingbird");
  const Vector3 kR(120, 120, 40), kw(22, 22, 12);
  auto so3 = [&](const MultirotorState& x) {
    return attitude_control_so3(v, x, Matrix3::Identity(), kR, kw);
  };
  auto tb = [&](const MultirotorState& x) {
    return attitude_control_tait_bryan(v, x, Vector3::Zero(), Vector3(6, 6, 4),
                                       Vector3(22, 22, 12));
  };
  const Quaternion q60 = quat_from_euler(EulerSequence::ZYX, Vector3(0.0, 0.0, kPi / 3));
  const Quaternion q60b = quat_from_euler(EulerSequence::ZYX, Vector3(0.5, 0.7, -0.6));
  const Quaternion q170 = quat_exp(Vector3(1, 1, 0).normalized() * (170.0 * kPi / 180.0));
  const double t1 = recover(v, q60, tb, 4.0), t2 = recover(v, q60, so3, 4.0);
  const double t3 = recover(v, q60b, tb, 4.0), t4 = recover(v, q170, so3, 6.0);
  test::record("tait_bryan_60_deg_roll_recovery_time_s", t1);
  test::record("so3_60_deg_roll_recovery_time_s", t2);
  test::record("tait_bryan_mixed_60_deg_recovery_time_s", t3);
  test::record("so3_170_deg_recovery_time_s", t4);
  EXPECT_GT(t1, 0.0);
  EXPECT_LT(t1, 3.0);
  EXPECT_GT(t2, 0.0);
  EXPECT_LT(t2, 3.0);
  EXPECT_GT(t3, 0.0);
  EXPECT_LT(t3, 3.0);
  EXPECT_GT(t4, 0.0);
  EXPECT_LT(t4, 5.0);
}

TEST(AltitudeControl, HoldsAltitudeStep) {
  const Multirotor v = multirotor_preset("crazyflie");
  MultirotorState x(v, hover_rotor_speed(v));
  for (int k = 0; k < 4000; ++k) {
    const double T = altitude_control(v, x, 0.5, 0.0, 0.0, 8.0, 5.0);
    const Vector3 M = attitude_control_so3(v, x, Matrix3::Identity(), Vector3::Constant(120),
                                           Vector3::Constant(22));
    const Allocation a = allocate(v, Vector4(T, M.x(), M.y(), M.z()));
    multirotor_rk4_step(v, x, a.omega, 1e-3);
  }
  EXPECT_NEAR(x.r.z(), 0.5, 1e-4);
}

TEST(PositionControl, OneMeterStepSettlesWithStatedOvershootAndSettlingTime) {
  for (const char* name : {"crazyflie", "hummingbird", "firefly"}) {
    const Multirotor v = multirotor_preset(name);
    MultirotorState x(v, hover_rotor_speed(v));
    FlatOutput ref;
    ref.r = Vector3(1.0, 1.0, 1.0) / std::sqrt(3.0) * 1.0;  // 1 m step, diagonal
    const double dt = 1e-3;
    double overshoot = 0.0, t_settle = 0.0;
    for (int k = 0; k < 6000; ++k) {
      const MultirotorCommand c = position_control(v, x, ref);
      multirotor_rk4_step(v, x, c.allocation.omega, dt);
      const double along = x.r.dot(ref.r);  // progress along the step direction (m)
      overshoot = std::max(overshoot, along - 1.0);
      if ((x.r - ref.r).norm() > 0.02) t_settle = (k + 1) * dt;
    }
    test::record(std::string(name) + "_overshoot_m", overshoot);
    test::record(std::string(name) + "_settling_time_2cm_s", t_settle);
    EXPECT_LT(overshoot, 0.10) << name;
    EXPECT_LT(t_settle, 3.0) << name;
    EXPECT_LT((x.r - ref.r).norm(), 1e-4) << name;
  }
}

TEST(PositionControl, FigureEightIsTrackedWithStatedRmsError) {
  const Multirotor v = multirotor_preset("hummingbird");
  const double A = 1.0, Om = 2.0 * kPi / 8.0;  // 8 s period, peak speed ≈ 0.9 m/s
  auto ref_at = [&](double t) {
    FlatOutput f;
    f.r = Vector3(A * std::sin(Om * t), 0.5 * A * std::sin(2 * Om * t), 1.0);
    f.v = Vector3(A * Om * std::cos(Om * t), A * Om * std::cos(2 * Om * t), 0.0);
    f.a = Vector3(-A * Om * Om * std::sin(Om * t), -2 * A * Om * Om * std::sin(2 * Om * t), 0);
    f.j = Vector3(-A * Om * Om * Om * std::cos(Om * t),
                  -4 * A * Om * Om * Om * std::cos(2 * Om * t), 0);
    return f;
  };
  MultirotorState x(v, hover_rotor_speed(v));
  x.r = ref_at(0).r;
  x.v = ref_at(0).v;
  const double dt = 1e-3;
  double se = 0.0, emax = 0.0;
  int n = 0;
  for (int k = 0; k < 16000; ++k) {
    const double t = k * dt;
    const MultirotorCommand c = position_control(v, x, ref_at(t));
    multirotor_rk4_step(v, x, c.allocation.omega, dt);
    if (t >= 8.0) {
      const double e = (x.r - ref_at(t + dt).r).norm();
      se += e * e;
      emax = std::max(emax, e);
      ++n;
    }
  }
  const double rms = std::sqrt(se / n);
  test::record("position_rms_error_m", rms);
  test::record("max_position_error_m", emax);
  EXPECT_LT(rms, 0.005);
}

TEST(PositionControl, TracksAJointTrajectoryQuinticOnXYZYaw) {
  const Multirotor v = multirotor_preset("firefly");
  Eigen::VectorXd q0(4), q1(4);
  q0 << 0, 0, 0, 0;
  q1 << 2, -1, 1.5, 1.0;
  const JointTrajectory traj = JointTrajectory::quintic(q0, q1, 4.0);
  MultirotorState x(v, hover_rotor_speed(v));
  JointSample s(4);
  double emax = 0.0;
  for (int k = 0; k < 6000; ++k) {
    traj.sample(k * 1e-3, s);
    FlatOutput f = flat_output_from_sample(s);
    f.j = quintic_flat_output(q0.head<3>(), 0, q1.head<3>(), 1.0, 4.0, k * 1e-3).j;
    const MultirotorCommand c = position_control(v, x, f);
    multirotor_rk4_step(v, x, c.allocation.omega, 1e-3);
    traj.sample((k + 1) * 1e-3, s);
    emax = std::max(emax, (x.r - s.q.head<3>()).norm());
  }
  const Vector3 ypr = euler_from_quat(EulerSequence::ZYX, x.xi);
  test::record("max_position_error_m", emax);
  test::record("final_yaw_error_rad", std::abs(ypr[0] - 1.0));
  EXPECT_LT(emax, 0.01);
  EXPECT_NEAR(ypr[0], 1.0, 1e-3);
  // The built-in quintic gives the same reference.
  const FlatOutput f = quintic_flat_output(q0.head<3>(), 0, q1.head<3>(), 1.0, 4.0, 1.3);
  traj.sample(1.3, s);
  EXPECT_LT((f.r - s.q.head<3>()).norm(), 1e-12);
  EXPECT_LT((f.v - s.u.head<3>()).norm(), 1e-12);
  EXPECT_LT((f.a - s.du.head<3>()).norm(), 1e-12);
}

}  // namespace
}  // namespace rodyn
