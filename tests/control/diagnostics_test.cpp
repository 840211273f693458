// The diagnostics interface (controller.hpp): every control-module controller declares its
// documented diagnostics (name, kind, unit) once and gives its values without allocation,
// diagnostic_snapshot() is exactly their zip, and the values match independent references
// (the errors, V, residuals recomputed here).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "rodyn/control/computed_torque.hpp"
#include "rodyn/control/joint_impedance.hpp"
#include "rodyn/control/operational_space.hpp"
#include "rodyn/control/qp_inverse_dynamics.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/energy.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "support/closed_loop.hpp"
#include "support/no_alloc.hpp"

namespace rodyn {
namespace {

const char* kFrame = "panda_hand_tcp";

// States near the panda home posture with random velocities, times 1 ms apart.
std::vector<RobotState> states(int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(-0.2, 0.2);
  const Model& m = test::panda();
  std::vector<RobotState> xs;
  for (int k = 0; k < count; ++k) {
    RobotState x;
    x.t = 1e-3 * k;
    x.q = test::panda_home();
    x.u = Eigen::VectorXd::Zero(m.nv);
    for (int i = 0; i < 7; ++i) {
      x.q[i] += U(rng);
      x.u[i] = 5.0 * U(rng);
    }
    x.I_F_contact.head<3>() = Vector3(U(rng), U(rng), 10.0 * U(rng));
    xs.push_back(x);
  }
  return xs;
}

std::vector<std::string> names_of(const Controller& c) { return diagnostic_names(c); }

Eigen::VectorXd values_of(const Controller& c) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(names_of(c).size()));
  c.diagnostic_values(v);
  return v;
}

// The contract of the pair for one controller at its current state: the expected names, the
// values without heap allocation, bit-identical on a second call, diagnostic_snapshot() = zip, and a
// SizeError for a wrongly sized output.
void expect_pair_contract(const Controller& c, const std::vector<std::string>& expected) {
  const std::vector<std::string> names = names_of(c);
  EXPECT_EQ(names, expected);
  Eigen::VectorXd v(static_cast<Eigen::Index>(names.size())), w(v.size());
  {
    const test::NoAllocGuard guard;
    c.diagnostic_values(v);
    c.diagnostic_values(w);
  }
  EXPECT_TRUE(v.allFinite());
  for (Eigen::Index i = 0; i < v.size(); ++i) EXPECT_EQ(v[i], w[i]);
  const auto pairs = diagnostic_snapshot(c);
  ASSERT_EQ(pairs.size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(pairs[i].first, names[i]);
    EXPECT_EQ(pairs[i].second, v[static_cast<Eigen::Index>(i)]) << names[i];
  }
  // kinds: every "*_error_norm" but the null-space posture is a tracking error with a unit,
  // nothing else is (the run loop's statistics follow the kinds, never the names)
  std::vector<DiagnosticSpec> specs;
  c.diagnostic_specs(specs);
  for (const DiagnosticSpec& d : specs) {
    const bool error_norm = d.name.size() > 11 &&
                            d.name.compare(d.name.size() - 11, 11, "_error_norm") == 0;
    EXPECT_EQ(d.kind == DiagnosticKind::TrackingError, error_norm && d.name != "posture_error_norm")
        << d.name;
    if (d.kind == DiagnosticKind::TrackingError) {
      EXPECT_FALSE(d.unit.empty()) << d.name;
    }
  }
  Eigen::VectorXd wrong(v.size() + 1);
  EXPECT_THROW(c.diagnostic_values(wrong), SizeError);
}

double value(const Controller& c, const std::string& name) {
  const std::vector<std::string> n = names_of(c);
  const Eigen::VectorXd v = values_of(c);
  for (std::size_t i = 0; i < n.size(); ++i)
    if (n[i] == name) return v[static_cast<Eigen::Index>(i)];
  ADD_FAILURE() << "no diagnostic " << name;
  return std::nan("");
}

// r_ref − r and the rotation angle of C_ref Cᵀ (= ‖C_ref ⊟ C‖ below π) of frame F at q.
void pose_errors(const Transform& T_ref, const Eigen::VectorXd& q, Vector3& dr, double& angle) {
  const Model& m = test::panda();
  Data d(m);
  forward_kinematics(m, d, q);
  const Transform T = frame_placement(m, d, m.frame_id(kFrame));
  dr = T_ref.r - T.r;
  const double c = 0.5 * ((T_ref.C * T.C.transpose()).trace() - 1.0);
  angle = std::acos(std::max(-1.0, std::min(1.0, c)));
}

Transform target() {
  const Model& m = test::panda();
  Data d(m);
  forward_kinematics(m, d, test::panda_home());
  const Transform T0 = frame_placement(m, d, m.frame_id(kFrame));
  return Transform(T0.C, T0.r + Vector3(0.05, -0.03, 0.04));
}

TEST(ControllerDiagnostics, JointImpedanceNamesValuesAndIntegral) {
  const Model& m = test::panda();
  JointImpedanceController c(m, JointImpedanceGains::uniform(m.nv, 100.0, 20.0, 30.0));
  Eigen::VectorXd q_ref = test::panda_home();
  q_ref.array() += 0.05;
  c.reference().set_point(q_ref);
  Eigen::VectorXd integral = Eigen::VectorXd::Zero(m.nv);
  double t_prev = 0.0;
  bool first = true;
  for (const RobotState& x : states(5, 1)) {
    c.compute(x);
    if (!first) integral += (x.t - t_prev) * (q_ref - x.q);  // rectangle rule, no clamp (∞)
    first = false;
    t_prev = x.t;
    expect_pair_contract(c, {"joint_error_norm", "integral_norm"});
    EXPECT_NEAR(value(c, "joint_error_norm"), (q_ref - x.q).norm(), 1e-14);
    EXPECT_NEAR(value(c, "integral_norm"), integral.norm(), 1e-14);
  }
  EXPECT_GT(value(c, "integral_norm"), 0.0);
}

TEST(ControllerDiagnostics, PdGravityLyapunovIsKineticPlusSpringEnergy) {
  const Model& m = test::panda();
  const JointImpedanceGains g = JointImpedanceGains::uniform(m.nv, 200.0, 20.0);
  PdGravityController c(m, g);
  const Eigen::VectorXd q_ref = test::panda_home();
  c.reference().set_point(q_ref);
  Data d(m);
  for (const RobotState& x : states(4, 2)) {
    c.compute(x);
    expect_pair_contract(c, {"lyapunov_V", "joint_error_norm"});
    // set-point (u* = 0): V = T(q, u) + ½ eᵀ K_p e, T from the energy module
    const Eigen::VectorXd e = q_ref - x.q;
    const double V = kinetic_energy(m, d, x.q, x.u) + 0.5 * e.dot(g.K_p.cwiseProduct(e));
    EXPECT_NEAR(value(c, "lyapunov_V"), V, 1e-10 * std::max(1.0, V));
    EXPECT_NEAR(value(c, "joint_error_norm"), e.norm(), 1e-14);
  }
}

TEST(ControllerDiagnostics, ComputedTorqueErrorAndRate) {
  const Model& m = test::panda();
  ComputedTorqueController c(m, ComputedTorqueGains::from_frequency(m.nv, 10.0));
  const Eigen::VectorXd q_ref = test::panda_home();
  c.reference().set_point(q_ref);
  for (const RobotState& x : states(3, 3)) {
    c.compute(x);
    expect_pair_contract(c, {"joint_error_norm", "joint_error_rate_norm"});
    EXPECT_NEAR(value(c, "joint_error_norm"), (q_ref - x.q).norm(), 1e-14);
    EXPECT_NEAR(value(c, "joint_error_rate_norm"), x.u.norm(), 1e-14);
  }
}

TEST(ControllerDiagnostics, OperationalSpacePoseAndPostureErrors) {
  const Model& m = test::panda();
  PostureTask p;
  p.q0 = test::panda_home();
  OperationalSpaceController c(m, kFrame, TaskGains::from_frequency(10.0), p);
  const Transform T_ref = target();
  c.reference().set_point(T_ref);
  for (const RobotState& x : states(3, 4)) {
    c.compute(x);
    expect_pair_contract(c, {"position_error_norm", "orientation_error_norm",
                             "lambda_inv_sigma_min", "posture_error_norm"});
    Vector3 dr;
    double angle = 0.0;
    pose_errors(T_ref, x.q, dr, angle);
    EXPECT_NEAR(value(c, "position_error_norm"), dr.norm(), 1e-12);
    EXPECT_NEAR(value(c, "orientation_error_norm"), angle, 1e-7);  // acos near 0: ~1e-8
    EXPECT_NEAR(value(c, "posture_error_norm"), (p.q0 - x.q).norm(), 1e-14);
    EXPECT_EQ(value(c, "lambda_inv_sigma_min"), c.task_dynamics().sigma_min);
  }
}

TEST(ControllerDiagnostics, HybridSelectedErrorsAndForceError) {
  const Model& m = test::panda();
  const Vector3 sigma_p(1, 1, 0), sigma_r(1, 1, 1);
  Vector6 F_d = Vector6::Zero();
  F_d[2] = 5.0;
  HybridGains g;
  HybridForceMotionController c(m, kFrame, Matrix3::Identity(), sigma_p, sigma_r, F_d, g);
  const Transform T_ref = target();
  c.reference().set_point(T_ref);
  for (const RobotState& x : states(3, 5)) {
    c.compute(x);
    expect_pair_contract(c, {"position_error_norm", "orientation_error_norm",
                             "lambda_inv_sigma_min", "force_error_norm"});
    Vector3 dr;
    double angle = 0.0;
    pose_errors(T_ref, x.q, dr, angle);
    // Σ_p = diag(1, 1, 0) in world axes (C_IC = I): the xy position error; F_meas = −I_F_contact
    EXPECT_NEAR(value(c, "position_error_norm"), dr.head<2>().norm(), 1e-12);
    EXPECT_NEAR(value(c, "orientation_error_norm"), angle, 1e-7);
    EXPECT_NEAR(value(c, "force_error_norm"), std::abs(F_d[2] + x.I_F_contact[2]), 1e-12);
  }
}

TEST(ControllerDiagnostics, QpInverseDynamicsStatusLimitsAndErrors) {
  const Model& m = test::panda();
  PostureTask p;
  p.q0 = test::panda_home();
  QpInverseDynamicsSettings s;
  s.tau_max = 0.2 * m.effort_limit;
  QpInverseDynamicsController c(m, kFrame, TaskGains::from_frequency(20.0), p, s);
  const Transform T_ref = target();
  c.reference().set_point(T_ref);
  int limited = 0;
  for (const RobotState& x : states(4, 6)) {
    const Eigen::VectorXd tau = c.compute(x);
    expect_pair_contract(c, {"qp_status", "qp_iterations", "fallback", "active_torque_limits",
                             "position_error_norm", "orientation_error_norm"});
    EXPECT_EQ(value(c, "qp_status"), 0.0);  // Optimal
    EXPECT_EQ(value(c, "fallback"), 0.0);
    EXPECT_GT(value(c, "qp_iterations"), 0.0);
    int active = 0;
    for (int i = 0; i < m.nv; ++i)
      if (std::abs(tau[i]) >= s.tau_max[i] * (1 - 1e-9)) ++active;
    EXPECT_EQ(value(c, "active_torque_limits"), active);
    limited += active;
    Vector3 dr;
    double angle = 0.0;
    pose_errors(T_ref, x.q, dr, angle);
    EXPECT_NEAR(value(c, "position_error_norm"), dr.norm(), 1e-12);
    EXPECT_NEAR(value(c, "orientation_error_norm"), angle, 1e-7);
  }
  EXPECT_GT(limited, 0) << "the torque limits should bind";
}

TEST(ControllerDiagnostics, HierarchicalResidualsFromTheSolution) {
  const Model& m = test::panda();
  PostureTask p;
  p.q0 = test::panda_home();
  QpInverseDynamicsSettings s;
  s.tau_max = 100.0 * m.effort_limit;  // limits far away: the frame task (level 1) is feasible
  HierarchicalInverseDynamicsController c(m, kFrame, TaskGains::from_frequency(20.0), p, s);
  const Transform T_ref = target();
  c.reference().set_point(T_ref);
  for (const RobotState& x : states(3, 7)) {
    c.compute(x);
    expect_pair_contract(c, {"qp_status", "failed_level", "fallback", "task_residual",
                             "posture_residual", "position_error_norm", "orientation_error_norm"});
    EXPECT_EQ(value(c, "qp_status"), 0.0);
    EXPECT_EQ(value(c, "failed_level"), -1.0);
    EXPECT_EQ(value(c, "fallback"), 0.0);
    const TaskSpaceDynamics& tsd = c.task_dynamics();
    const double task = (tsd.J * c.acceleration() + tsd.dJu - c.task_acceleration()).norm();
    EXPECT_NEAR(value(c, "task_residual"), task, 1e-12 * std::max(1.0, task));
    EXPECT_LT(value(c, "task_residual"), 1e-6);  // level 1 holds exactly
    const double post = (c.acceleration() - c.posture_acceleration()).norm();
    EXPECT_NEAR(value(c, "posture_residual"), post, 1e-12 * std::max(1.0, post));
    Vector3 dr;
    double angle = 0.0;
    pose_errors(T_ref, x.q, dr, angle);
    EXPECT_NEAR(value(c, "position_error_norm"), dr.norm(), 1e-12);
  }
}

TEST(ControllerDiagnostics, ValuesBeforeTheFirstComputeAreTheInitialOnes) {
  const Model& m = test::panda();
  ComputedTorqueController c(m, ComputedTorqueGains::from_frequency(m.nv, 10.0));
  EXPECT_EQ(values_of(c), Eigen::VectorXd::Zero(2));
  QpInverseDynamicsController qp(m, kFrame, TaskGains::from_frequency(20.0));
  EXPECT_EQ(value(qp, "qp_status"), static_cast<double>(static_cast<int>(QpStatus::NotSetUp)));
}

// A controller without any diagnostics (overrides neither virtual).
class Silent final : public Controller {
 public:
  Silent() : tau_(Eigen::VectorXd::Zero(1)) {}
  const Eigen::VectorXd& compute(const RobotState&) override { return tau_; }
  std::string name() const override { return "silent"; }

 private:
  Eigen::VectorXd tau_;
};

TEST(ControllerDiagnostics, ControllerWithoutDiagnosticsDeclaresNone) {
  Silent c;
  EXPECT_TRUE(names_of(c).empty());
  EXPECT_TRUE(diagnostic_snapshot(c).empty());
  Eigen::VectorXd v(0);
  c.diagnostic_values(v);
}

TEST(ControllerDiagnostics, QpFlagsAreDeclaredAsFlags) {
  const Model& m = test::panda();
  QpInverseDynamicsController qp(m, kFrame, TaskGains::from_frequency(20.0));
  std::vector<DiagnosticSpec> specs;
  qp.diagnostic_specs(specs);
  int flags = 0;
  for (const DiagnosticSpec& d : specs)
    if (d.kind == DiagnosticKind::Flag) {
      ++flags;
      EXPECT_TRUE(d.name == "fallback" || d.name == "active_torque_limits") << d.name;
    }
  EXPECT_EQ(flags, 2);
  EXPECT_STREQ(to_string(DiagnosticKind::TrackingError), "tracking_error");
}

}  // namespace
}  // namespace rodyn
