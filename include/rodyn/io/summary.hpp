#pragma once
/// The summary of a scenario run, typed and in memory: what `rodyn sim` prints, what it writes
/// as summary.json (layout: docs/sim.md "summary.json", version kSummaryVersion) and what
/// `rodyn demo` tabulates, for robots and aircraft alike.

#include <optional>
#include <string>
#include <vector>

#include "rodyn/aerial/fixed_wing/trim.hpp"
#include "rodyn/io/flight_scenario.hpp"
#include "rodyn/io/scenario.hpp"
#include "rodyn/sim/run.hpp"
#include "rodyn/sim/simulator.hpp"

namespace rodyn {

/// 2: tracking entries named after the declared diagnostics (with "unit"), all-run and
/// settled statistics from the run loop, "flags"; aircraft summaries in the same terms.
constexpr int kSummaryVersion = 2;

/// The energy audit of a robot run (SimulationResult), J.
struct EnergyAudit {
  double initial = 0.0, final = 0.0, actuation_work = 0.0, max_gain = 0.0, max_drift = 0.0;
  bool passive = true;
  /// max_drift / max(1e-12, |initial|): the figure of merit of a passive run.
  double relative_drift() const;
};

/// Where the run's files went ("" when not written).
struct SummaryOutputs {
  std::string directory, log;
  std::vector<std::string> plots;
  std::string plots_note;  ///< why there are no plots
};

struct RunSummary {
  std::string scenario;  ///< the scenario file, absolute
  std::string name;
  std::string system;  ///< "robot", "multirotor" or "fixed_wing"
  std::string model;   ///< robot: the URDF; aircraft: the vehicle preset or file
  std::string controller;
  std::string integrator;
  double duration = 0.0, dt = 0.0;  ///< s
  RunResult run;                    ///< status, message, time, steps, statistics, figures
  std::string hint;                 ///< after a stop: what to change
  // robots
  std::optional<double> max_abs_tau;
  std::optional<EnergyAudit> energy;
  // aircraft
  std::optional<double> max_actuator;
  std::string max_actuator_unit;
  std::optional<FixedWingTrim> trim;  ///< fixed wing
  SummaryOutputs outputs;

  bool completed() const { return run.status == RunStatus::Completed; }
};

/// The summary of a robot run of `scenario` with `controller` (its name).
RunSummary robot_summary(const Scenario& scenario, const std::string& controller,
                         const SimulationResult& result);
/// The summary of a flight run.
RunSummary flight_summary(const FlightScenario& scenario, const FlightResult& result);

/// summary.json: the keys of docs/sim.md, 2-space indented, with a final newline.
std::string summary_json(const RunSummary& summary);

}  // namespace rodyn
