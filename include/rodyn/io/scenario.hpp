#pragma once
/// Scenario files: a robot, its initial state, a controller, a reference, an environment and
/// the simulation settings in one YAML file (format: docs/sim.md).

#include <memory>
#include <string>

#include "rodyn/control/controller.hpp"
#include "rodyn/model/model.hpp"
#include "rodyn/model/urdf.hpp"
#include "rodyn/io/config_node.hpp"
#include "rodyn/model/shared_model.hpp"
#include "rodyn/contact/environment.hpp"
#include "rodyn/sim/simulator.hpp"

namespace rodyn {

/// What a run writes (paths relative to the output directory chosen by the caller).
struct ScenarioOutputs {
  bool log = true;  ///< CSV log
  std::string log_file = "log.csv";
  bool summary = true;  ///< summary.json
  bool plots = true;    ///< SVG plots with gnuplot (skipped when it is missing)
};

/// A loaded, validated scenario.
struct Scenario {
  std::string name;        ///< `name`, default: the file stem
  std::string source;      ///< the scenario file (or the text's source name)
  std::string model_path;  ///< the URDF, resolved against the scenario's directory
  RootJoint base = RootJoint::Fixed;
  SharedModel model;       ///< loaded, gravity and armature as the scenario sets them; shared
                           ///< by the simulator and the controller of the run
  Eigen::VectorXd q0, u0;  ///< initial state (nq, nv)
  std::string controller_type = "none";
  ConfigNode controller;  ///< the `controller` map (type and parameters)
  ConfigNode reference;   ///< the `reference` node (Null when absent)
  Environment environment;
  SimulationOptions options;
  ScenarioOutputs outputs;
  ConfigNode root;  ///< the whole file
};

/// Loads a scenario file. Every error is a ParseError (or NameError) naming the file, line
/// and field: "arm.yaml:7: controller.type: unknown controller type 'pid2' (known: none, ...)",
/// "arm.yaml:3: model: cannot load 'robots/arm.urdf' (resolved ...): ...",
/// "arm.yaml:9: initial.q: expected 7 values (nq), got 6".
Scenario load_scenario(const std::string& path);

/// Same from YAML text; relative paths resolve against `base_dir`.
Scenario parse_scenario(const std::string& text, const std::string& source,
                        const std::string& base_dir);

/// Same from a parsed YAML tree (a file read once, e.g. by `rodyn sim`).
Scenario parse_scenario(const ConfigNode& root, const std::string& source,
                        const std::string& base_dir);

/// The scenario's controller from the registry (controller_registry.hpp). Errors name the
/// `controller` field.
std::unique_ptr<Controller> make_scenario_controller(const Scenario& scenario);

}  // namespace rodyn
