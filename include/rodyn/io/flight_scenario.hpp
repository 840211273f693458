#pragma once
/// Flight scenario files: the aerial counterpart of sim/scenario.hpp in the same YAML format
/// (name, initial, controller, reference, duration, dt, outputs), with `vehicle:` in place of
/// `model:`. `rodyn sim` runs a file with a `vehicle` key through this header. Format:
/// docs/aerial.md "Flight scenarios".

#include <functional>
#include <limits>
#include <string>

#include "rodyn/aerial/fixed_wing/flight.hpp"
#include "rodyn/aerial/multirotor/flight.hpp"
#include "rodyn/io/config_node.hpp"
#include "rodyn/io/scenario.hpp"

namespace rodyn {

enum class VehicleKind { Multirotor, FixedWing };

/// A loaded, validated flight scenario.
struct FlightScenario {
  std::string name;
  std::string source;
  VehicleKind kind = VehicleKind::Multirotor;
  std::string vehicle_name;  ///< preset or file the vehicle came from
  std::string controller_type;

  // multirotor
  Multirotor multirotor;
  FlightReference reference = FlightReference::hover(Vector3::Zero());
  PositionControlGains gains;
  std::vector<RotorFault> faults;
  bool has_initial = false;  ///< false: start on the reference (MultirotorFlight's default)
  MultirotorState initial;
  MultirotorFlightOptions options;  ///< dt, duration, log_every, settle_time (both kinds)

  // fixed wing
  FixedWing fixed_wing;
  double trim_airspeed = 25.0, trim_gamma = 0.0;                 ///< m/s, rad
  double trim_radius = std::numeric_limits<double>::infinity();  ///< m (signed; ∞ straight)
  FixedWingTrim trim;                                            ///< solved at load time
  FixedWingControlMode fixed_wing_mode = FixedWingControlMode::Autopilot;
  AutopilotGains autopilot_gains;
  std::vector<AutopilotStep> commands;
  double initial_altitude = 100.0, initial_heading = 0.0;  ///< m, rad
  FixedWingFlightOptions fixed_wing_options;               ///< wind, min_altitude (+ the above)

  ScenarioOutputs outputs;
  ConfigNode root;
};

/// Whether a parsed YAML tree is a flight scenario (a map with a `vehicle` key).
bool is_flight_scenario(const ConfigNode& root);

/// Loads a flight scenario; every error is a ParseError naming file, line and field, e.g.
/// "hover.yaml:4: vehicle.preset: unknown multirotor preset 'x' (known: crazyflie, ...)".
FlightScenario load_flight_scenario(const std::string& path);

/// Same from a parsed tree; relative paths resolve against base_dir.
FlightScenario parse_flight_scenario(const ConfigNode& root, const std::string& source,
                                     const std::string& base_dir);

/// Runs the scenario, streaming rows to `log` (columns of the vehicle's flight class).
FlightResult run_flight_scenario(const FlightScenario& scenario, Logger& log,
                                 const std::function<void(double, double)>& progress = {});

}  // namespace rodyn
