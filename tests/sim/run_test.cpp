// The shared run loop (sim/run.hpp) on a system with a closed-form trajectory: x(t) = t
// (ẋ = 1, Euler is exact), a tracking error e = x − t_ref with a known value, a flag and a
// saturation that switch at known times, a divergence and an exception at chosen steps.

#include "rodyn/sim/run.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "rodyn/core/error.hpp"
#include "rodyn/sim/logger.hpp"

namespace rodyn {
namespace {

class Ramp final : public SteppedSystem {
 public:
  explicit Ramp(RunOptions o) : options_(o) {}
  long fail_at = -1;   // advance() into step fail_at diverges
  long throw_at = -1;  // prepare() at step throw_at throws
  int prepares = 0;

  double t() const override { return t_; }
  long steps() const override { return steps_; }
  const RunOptions& run_options() const override { return options_; }
  RunStatus prepare() override {
    if (prepared_) return RunStatus::Running;
    if (steps_ == throw_at) throw std::runtime_error("boom");
    ++prepares;
    prepared_ = true;
    return RunStatus::Running;
  }
  RunStatus advance() override {
    prepared_ = false;
    x_ += options_.dt;
    t_ += options_.dt;
    ++steps_;
    if (steps_ == fail_at) {
      x_ = std::nan("");
      return result_.stop(RunStatus::Diverged, t_, steps_, "x is not finite");
    }
    return RunStatus::Running;
  }
  bool saturated() const override { return t_ >= 0.5 - 1e-12; }  // from t = 0.5 on
  std::vector<std::string> columns() override { return {"t", "x"}; }
  void fill_row(double* row) override {
    row[0] = t_;
    row[1] = x_;
  }
  std::vector<DiagnosticSpec> diagnostic_specs() override {
    return {{"error", DiagnosticKind::TrackingError, "m"},
            {"high", DiagnosticKind::Flag, ""},
            {"x", DiagnosticKind::Value, "m"}};
  }
  void diagnostic_values(Eigen::VectorXd& v) override {
    v[0] = x_ - 2.0 * t_;  // e = −t
    v[1] = t_ >= 0.25 - 1e-12 ? 1.0 : 0.0;
    v[2] = x_;
  }
  RunResult& run_result() override { return result_; }

 private:
  RunOptions options_;
  double t_ = 0.0, x_ = 0.0;
  long steps_ = 0;
  bool prepared_ = false;
  RunResult result_;
};

RunOptions options(double dt, double duration, int log_every = 1, double settle = 0.0) {
  RunOptions o;
  o.dt = dt;
  o.duration = duration;
  o.log_every = log_every;
  o.settle_time = settle;
  return o;
}

TEST(RunLoop, CompletesWithStatisticsOfTheDeclaredKinds) {
  Ramp sys(options(0.01, 1.0, 1, 0.5));
  MemoryLogger log;
  const RunResult& r = run_logged(sys, log);
  EXPECT_EQ(r.status, RunStatus::Completed);
  EXPECT_EQ(r.steps, 100);
  EXPECT_NEAR(r.t_end, 1.0, 1e-12);
  EXPECT_EQ(sys.prepares, 101);  // once per state, the final one included
  ASSERT_EQ(log.rows.size(), 101u);
  EXPECT_NEAR(log.rows.back()[1], 1.0, 1e-12);
  // e_k = −t_k, t_k = k h, k = 0..100: RMS = √(Σ t_k² / 101), max = 1
  double s = 0.0, s_settled = 0.0;
  int n_settled = 0;
  for (int k = 0; k <= 100; ++k) {
    const double t = 0.01 * k;
    s += t * t;
    if (t >= 0.5 - 1e-12) {
      s_settled += t * t;
      ++n_settled;
    }
  }
  ASSERT_EQ(r.tracking.size(), 1u);  // the Value diagnostic has no statistic
  EXPECT_EQ(r.tracking[0].name, "error");
  EXPECT_EQ(r.tracking[0].unit, "m");
  EXPECT_NEAR(r.tracking[0].rms, std::sqrt(s / 101.0), 1e-12);
  EXPECT_NEAR(r.tracking[0].max_abs, 1.0, 1e-12);
  EXPECT_NEAR(r.tracking[0].settled_rms, std::sqrt(s_settled / n_settled), 1e-12);
  // flag active from t = 0.25 to the end (zero-order hold): 0.75 s
  ASSERT_EQ(r.flags.size(), 1u);
  EXPECT_NEAR(r.flags[0].active_time, 0.75, 1e-9);
  // saturated under the commands prepared at t = 0.50 … 0.99: 50 steps
  EXPECT_NEAR(r.saturation_time, 0.5, 1e-9);
  EXPECT_EQ(r.message, "completed 100 steps to t = 1 s");
}

TEST(RunLoop, LogsEveryNthTheLastAndTheOffendingState) {
  Ramp a(options(0.01, 0.095, 3));  // N = ⌈9.5⌉ = 10 steps: rows at 0, 3, 6, 9, 10
  MemoryLogger log;
  run_logged(a, log);
  ASSERT_EQ(log.rows.size(), 5u);
  EXPECT_NEAR(log.rows[3][0], 0.09, 1e-12);
  EXPECT_NEAR(log.rows[4][0], 0.10, 1e-12);

  Ramp b(options(0.01, 1.0, 10));
  b.fail_at = 37;
  MemoryLogger log_b;
  const RunResult& r = run_logged(b, log_b);
  EXPECT_EQ(r.status, RunStatus::Diverged);
  EXPECT_EQ(r.steps, 37);
  EXPECT_EQ(r.message, "t = 0.37 s (step 37): x is not finite");
  ASSERT_EQ(log_b.rows.size(), 5u);  // 0, 10, 20, 30 and the offending state 37
  EXPECT_TRUE(std::isnan(log_b.rows.back()[1]));
}

TEST(RunLoop, EndsTheLogWhenAnExceptionEscapes) {
  struct Counting : MemoryLogger {
    int ended = 0;
    void end() override { ++ended; }
  } log;
  Ramp sys(options(0.01, 1.0));
  sys.throw_at = 5;
  EXPECT_THROW(run_logged(sys, log), std::runtime_error);
  EXPECT_EQ(log.ended, 1);
  EXPECT_EQ(log.rows.size(), 5u);  // states 0 … 4 were logged before the throw
}

TEST(RunLoop, StepOutsideTheLoopCountsSaturation) {
  Ramp sys(options(0.1, 1.0));
  for (int k = 0; k < 10; ++k) EXPECT_EQ(sys.step(), RunStatus::Running);
  EXPECT_NEAR(sys.run_result().saturation_time, 0.5, 1e-12);  // t = 0.5 … 0.9: 5 steps
}

TEST(RunOptions, BadValuesAreNamed) {
  auto message = [](RunOptions o) {
    try {
      check_run_options(o, "MyOptions");
    } catch (const DomainError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(message(options(0.0, 1.0)), "MyOptions.dt: expected a finite step > 0, got 0");
  EXPECT_NE(message(options(0.1, -1.0)).find("MyOptions.duration"), std::string::npos);
  EXPECT_NE(message(options(0.1, 1.0, 0)).find("MyOptions.log_every"), std::string::npos);
  EXPECT_NE(message(options(0.1, 1.0, 1, -2.0)).find("MyOptions.settle_time"), std::string::npos);
  EXPECT_EQ(message(options(0.1, 1.0)), "");
  EXPECT_EQ(options(0.1, 1.0).step_count(), 10);
  EXPECT_EQ(options(0.1, 1.05).step_count(), 11);
}

TEST(RunResult, FiguresByName) {
  RunResult r;
  r.figures = {{"a", 1.5, "m"}, {"b", 2.0, ""}};
  EXPECT_EQ(r.figure("b"), 2.0);
  EXPECT_THROW(r.figure("c"), NameError);
}

}  // namespace
}  // namespace rodyn
