// Simulator::run with every controller type of the registry (src/sim/standard_controllers.cpp)
// allocates nothing between log.begin() and log.end(): the control loop, the controller's
// compute() and its diagnostics (names read once at set-up, values per row) and the logging.
// Also: the declared diagnostics, their statistics by kind, and the logged ctrl:
// columns are those values.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "rodyn/core/error.hpp"
#include "rodyn/io/config_node.hpp"
#include "rodyn/io/controller_registry.hpp"
#include "rodyn/sim/logger.hpp"
#include "rodyn/sim/simulator.hpp"
#include "support/closed_loop.hpp"
#include "support/no_alloc.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

// Writes rows into storage sized at begin() and counts the heap allocations between begin()
// and end() (the whole run loop); row() itself allocates nothing.
class PreallocatedLogger final : public Logger {
 public:
  explicit PreallocatedLogger(std::size_t max_rows) : max_rows_(max_rows) {}
  void begin(const std::vector<std::string>& columns) override {
    columns_ = columns;
    ncols_ = columns.size();
    data_.assign(max_rows_ * ncols_, std::numeric_limits<double>::quiet_NaN());
    rows_ = 0;
    overflow_ = false;
    ended_ = false;
    allocations_at_begin_ = test::allocation_count();
  }
  void row(const double* values) override {
    if (rows_ >= max_rows_) {
      overflow_ = true;
      return;
    }
    std::copy(values, values + ncols_, data_.begin() + static_cast<std::ptrdiff_t>(rows_ * ncols_));
    ++rows_;
  }
  void end() override {
    allocations_ = test::allocation_count() - allocations_at_begin_;
    ended_ = true;
  }

  std::size_t allocations() const { return allocations_; }
  std::size_t rows() const { return rows_; }
  bool overflow() const { return overflow_; }
  bool ended() const { return ended_; }
  int column(const std::string& name) const {
    const auto it = std::find(columns_.begin(), columns_.end(), name);
    return it == columns_.end() ? -1 : static_cast<int>(it - columns_.begin());
  }
  double at(std::size_t row, int col) const {
    return data_[row * ncols_ + static_cast<std::size_t>(col)];
  }

 private:
  std::size_t max_rows_;
  std::vector<std::string> columns_;
  std::size_t ncols_ = 0;
  std::vector<double> data_;
  std::size_t rows_ = 0;
  bool overflow_ = false, ended_ = false;
  std::size_t allocations_at_begin_ = 0, allocations_ = 0;
};

struct Arm {
  std::string name;
  const Model* model;
  std::string frame;
  Eigen::VectorXd q0;
};

Arm panda_arm() { return {"panda", &test::panda(), "panda_hand_tcp", test::panda_home()}; }

Arm ur5_arm() {
  Eigen::VectorXd q(6);
  q << 0.0, -1.2, 1.5, -1.9, -1.57, 0.0;
  return {"ur5", &test::shared_model("ur5_robot"), "tool0", q};
}

std::string yaml_list(const Eigen::VectorXd& v) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  return s + "]";
}

// The controller map and reference of a registry type on `arm` (empty: not a standard type).
// Joint controllers track a set-point 0.1 rad away, task controllers a 5 cm line; the QP
// controllers get torque limits that bind during the run (tau_max_scale).
bool config_of(const std::string& type, const Arm& arm, std::string& controller,
               std::string& reference) {
  const std::string task = "{type: " + type + ", frame: " + arm.frame;
  const std::string line = "{start_q: " + yaml_list(arm.q0) +
                           ", path: {type: line, target: {offset: [0.05, -0.03, 0.04]}, "
                           "duration: 0.1}}";
  Eigen::VectorXd q_ref = arm.q0;
  q_ref.head(std::min<Eigen::Index>(q_ref.size(), 7)).array() += 0.1;  // arm joints, not fingers
  reference = "{q: " + yaml_list(q_ref) + "}";
  if (type == "none" || type == "gravity_compensation") {
    controller = "{type: " + type + "}";
    reference = "null";
  } else if (type == "pd" || type == "pd_gravity" || type == "computed_torque") {
    controller = "{type: " + type + ", settle_time: 0.05}";
  } else if (type == "pid") {
    controller = "{type: pid, ki: 50, settle_time: 0.05}";
  } else if (type == "osc" || type == "hybrid_force") {
    controller = task + ", settle_time: 0.05}";
    reference = type == "osc" ? line : "{start_q: " + yaml_list(arm.q0) + ", force: [0, 0, 2]}";
  } else if (type == "qp_inverse_dynamics" || type == "hierarchical_inverse_dynamics") {
    controller = task + ", omega: 20, tau_max_scale: 0.3, settle_time: 0.05, posture: {q0: " +
                 yaml_list(arm.q0) + "}}";
    reference = line;
  } else {
    return false;
  }
  return true;
}

const std::vector<std::string> kStandardTypes = {"none",
                                                 "gravity_compensation",
                                                 "pd",
                                                 "pid",
                                                 "pd_gravity",
                                                 "computed_torque",
                                                 "osc",
                                                 "hybrid_force",
                                                 "qp_inverse_dynamics",
                                                 "hierarchical_inverse_dynamics"};

bool is_qp(const std::string& type) {
  return type == "qp_inverse_dynamics" || type == "hierarchical_inverse_dynamics";
}

std::unique_ptr<Controller> make(const std::string& type, const Arm& arm) {
  std::string c, r;
  EXPECT_TRUE(config_of(type, arm, c, r)) << type;
  return make_controller(type, *arm.model, parse_yaml(c, "controller"), parse_yaml(r, "reference"));
}

SimulationOptions options() {
  SimulationOptions o;
  o.dt = 1e-3;
  o.duration = 0.2;
  o.integrator = IntegratorType::RK4;
  return o;
}

TEST(SimulatorAlloc, EveryRegisteredTypeHasAConfigurationHere) {
  for (const auto& kv : controller_types()) {
    if (kv.first.rfind("test_", 0) == 0) continue;  // registered by other tests of this binary
    // a floating-base legged controller (no arm configuration): its loop's allocations are
    // tested in tests/wbc/whole_body_controller_test.cpp
    if (kv.first == "whole_body_qp") continue;
    std::string c, r;
    EXPECT_TRUE(config_of(kv.first, panda_arm(), c, r)) << "add '" << kv.first << "' to this test";
  }
  for (const std::string& type : kStandardTypes) EXPECT_TRUE(has_controller_type(type)) << type;
}

// The run loop (between log.begin() and log.end()) allocates nothing for `type` on `arm`.
// The QP controllers set their solvers up at the first compute() (documented in
// qp_inverse_dynamics.hpp), so they get that call before the run; every other type runs
// straight after construction.
void expect_run_does_not_allocate(const std::string& type, const Arm& arm) {
  SCOPED_TRACE(type + " on " + arm.name);
  std::unique_ptr<Controller> c = make(type, arm);
  const SimulationOptions o = options();
  Simulator sim(*arm.model, *c, Environment(), o);
  sim.reset(arm.q0, Eigen::VectorXd::Zero(arm.model->nv));
  if (is_qp(type)) {
    RobotState x;
    x.q = arm.q0;
    x.u = Eigen::VectorXd::Zero(arm.model->nv);
    c->compute(x);
  }
  const std::size_t expected_rows = static_cast<std::size_t>(std::lround(o.duration / o.dt)) + 1;
  PreallocatedLogger log(expected_rows + 2);
  const SimulationResult r = sim.run(log);
  ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
  EXPECT_TRUE(log.ended());
  EXPECT_FALSE(log.overflow());
  EXPECT_EQ(log.rows(), expected_rows);
  EXPECT_EQ(log.allocations(), 0u) << "heap allocations inside Simulator::run's loop";

  // the last row's ctrl: columns are the controller's diagnostic values after the run
  const std::vector<std::string> names = diagnostic_names(*c);
  Eigen::VectorXd values(static_cast<Eigen::Index>(names.size()));
  c->diagnostic_values(values);
  for (std::size_t i = 0; i < names.size(); ++i) {
    const int col = log.column("ctrl:" + names[i]);
    ASSERT_GE(col, 0) << names[i];
    EXPECT_EQ(log.at(log.rows() - 1, col), values[static_cast<Eigen::Index>(i)]) << names[i];
  }
  // the weighted QP ran with binding torque limits (its active-set path included)
  if (type == "qp_inverse_dynamics") {
    double t_lim = -1.0;
    for (const FlagStatistic& f : r.flags)
      if (f.name == "active_torque_limits") t_lim = f.active_time;
    EXPECT_GT(t_lim, 0.0);
  }
}

TEST(SimulatorAlloc, RunLoopAllocatesNothingForEveryRegisteredControllerOnPanda) {
  for (const std::string& type : kStandardTypes) expect_run_does_not_allocate(type, panda_arm());
}

TEST(SimulatorAlloc, RunLoopAllocatesNothingForTheQpControllersOnUr5) {
  expect_run_does_not_allocate("qp_inverse_dynamics", ur5_arm());
  expect_run_does_not_allocate("hierarchical_inverse_dynamics", ur5_arm());
}

// The declared diagnostics of every registered controller type after a run: the names, a
// value per name, and the run loop's statistics by kind — a TrackingError gets RMS and max
// (max ≥ RMS > 0, settled ones within the whole run's), a Flag its active time.
TEST(SimulatorAlloc, DeclaredDiagnosticsAndTheirStatistics) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> expected = {
      {"none", {}},
      {"gravity_compensation", {}},
      {"pd", {"joint_error_norm", "integral_norm"}},
      {"pid", {"joint_error_norm", "integral_norm"}},
      {"pd_gravity", {"lyapunov_V", "joint_error_norm"}},
      {"computed_torque", {"joint_error_norm", "joint_error_rate_norm"}},
      {"osc",
       {"position_error_norm", "orientation_error_norm", "lambda_inv_sigma_min",
        "posture_error_norm"}},
      {"hybrid_force",
       {"position_error_norm", "orientation_error_norm", "lambda_inv_sigma_min",
        "force_error_norm"}},
      {"qp_inverse_dynamics",
       {"qp_status", "qp_iterations", "fallback", "active_torque_limits", "position_error_norm",
        "orientation_error_norm"}},
      {"hierarchical_inverse_dynamics",
       {"qp_status", "failed_level", "fallback", "task_residual", "posture_residual",
        "position_error_norm", "orientation_error_norm"}},
  };
  ASSERT_EQ(expected.size(), kStandardTypes.size());
  const Arm arm = panda_arm();
  for (const auto& e : expected) {
    SCOPED_TRACE(e.first);
    std::unique_ptr<Controller> c = make(e.first, arm);
    SimulationOptions o = options();
    o.duration = 0.1;
    o.settle_time = 0.05;
    Simulator sim(*arm.model, *c, Environment(), o);
    sim.reset(arm.q0, Eigen::VectorXd::Zero(arm.model->nv));
    const SimulationResult r = sim.run();
    ASSERT_EQ(r.status, RunStatus::Completed);
    EXPECT_EQ(diagnostic_names(*c), e.second);
    std::vector<DiagnosticSpec> specs;
    c->diagnostic_specs(specs);
    std::size_t n_tracking = 0, n_flags = 0;
    for (const DiagnosticSpec& d : specs) {
      n_tracking += d.kind == DiagnosticKind::TrackingError;
      n_flags += d.kind == DiagnosticKind::Flag;
    }
    ASSERT_EQ(r.tracking.size(), n_tracking);
    ASSERT_EQ(r.flags.size(), n_flags);
    for (const TrackingStatistic& t : r.tracking) {
      EXPECT_GT(t.rms, 0.0) << t.name;
      EXPECT_LE(t.rms, t.max_abs * (1 + 1e-12)) << t.name;
      EXPECT_LE(t.settled_max_abs, t.max_abs) << t.name;
      EXPECT_LE(t.settled_rms, t.settled_max_abs * (1 + 1e-12)) << t.name;
      EXPECT_FALSE(t.unit.empty()) << t.name;
    }
    for (const FlagStatistic& f : r.flags) {
      EXPECT_GE(f.active_time, 0.0) << f.name;
      EXPECT_LE(f.active_time, o.duration + 1e-12) << f.name;
    }
    if (!specs.empty()) {
      Eigen::VectorXd short_out(static_cast<Eigen::Index>(specs.size() - 1));
      EXPECT_THROW(c->diagnostic_values(short_out), SizeError);
    }
  }
}

// The settled statistics are those of the log's rows with t ≥ settle_time (every step logged).
TEST(SimulatorAlloc, SettledTrackingEqualsTheLoggedRowsAfterTheSettleTime) {
  const Arm arm = panda_arm();
  std::unique_ptr<Controller> c = make("pd_gravity", arm);
  SimulationOptions o = options();
  o.duration = 0.2;
  o.settle_time = 0.1;
  Simulator sim(*arm.model, *c, Environment(), o);
  Eigen::VectorXd q0 = arm.q0;
  q0[0] += 0.1;
  sim.reset(q0, Eigen::VectorXd::Zero(arm.model->nv));
  MemoryLogger log;
  const SimulationResult r = sim.run(log);
  ASSERT_EQ(r.status, RunStatus::Completed);
  ASSERT_EQ(r.tracking.size(), 1u);
  const int ct = log.column("t"), ce = log.column("ctrl:joint_error_norm");
  double sq = 0.0, mx = 0.0, sq_all = 0.0;
  long n = 0;
  for (const auto& row : log.rows) {
    const double e = row[static_cast<std::size_t>(ce)];
    sq_all += e * e;
    if (row[static_cast<std::size_t>(ct)] < o.settle_time - 1e-12) continue;
    sq += e * e;
    mx = std::max(mx, e);
    ++n;
  }
  EXPECT_NEAR(r.tracking[0].settled_rms, std::sqrt(sq / static_cast<double>(n)), 1e-15);
  EXPECT_EQ(r.tracking[0].settled_max_abs, mx);
  EXPECT_NEAR(r.tracking[0].rms, std::sqrt(sq_all / static_cast<double>(log.rows.size())), 1e-15);
  EXPECT_LT(r.tracking[0].settled_rms, r.tracking[0].rms);  // the error decays
}

}  // namespace
}  // namespace rodyn
