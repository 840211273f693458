#pragma once
/// Registry of controller types that scenario files name (`controller: {type: NAME, ...}`).

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "rodyn/control/controller.hpp"
#include "rodyn/model/shared_model.hpp"
#include "rodyn/io/config_node.hpp"

namespace rodyn {

/// Builds a controller for `model` (shared: the controller keeps it alive and reads the same
/// Model as the simulator and every other controller of the run) from the scenario's `controller` map (gains, options;
/// read with ConfigNode accessors so that errors name the field, e.g. as_vector(model.nv,
/// "nv")) and its `reference` node (set-point, joint trajectory, task-space path; Null when
/// the scenario has none).
using ControllerFactory = std::function<std::unique_ptr<Controller>(
    const SharedModel& model, const ConfigNode& controller, const ConfigNode& reference)>;

/// Registers (or replaces) the controller type `name`. Built in: "none" (τ = 0) and
/// "gravity_compensation" (τ = g(q), free-flyer rows 0). Registration is explicit (no static
/// initializers, which a static library drops): controllers of the control module are
/// registered in src/sim/standard_controllers.cpp, applications may add their own.
void register_controller_type(const std::string& name, ControllerFactory factory,
                              const std::string& description = "");

/// True when `name` is registered.
bool has_controller_type(const std::string& name);

/// Registered names, sorted, each with its description.
std::vector<std::pair<std::string, std::string>> controller_types();

/// Creates a controller of type `name`.
/// @throws NameError "unknown controller type 'x' (known: a, b, ...)", and whatever the
///         factory throws (ParseError naming the field for bad gains)
std::unique_ptr<Controller> make_controller(const std::string& name, const SharedModel& model,
                                            const ConfigNode& controller = {},
                                            const ConfigNode& reference = {});
/// Same, on a private copy of the model.
inline std::unique_ptr<Controller> make_controller(const std::string& name, const Model& model,
                                                   const ConfigNode& controller = {},
                                                   const ConfigNode& reference = {}) {
  return make_controller(name, share(model), controller, reference);
}

}  // namespace rodyn
