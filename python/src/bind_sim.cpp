// Scenarios from Python: the same YAML files as `rodyn sim` (robots with any registered
// controller, contacts, whole-body control; multirotors and fixed-wing aircraft), run in C++
// with the GIL released, the log kept in memory. Returns (summary, log): the summary as the
// dict of summary.json, the log as {column: array}.
#include <filesystem>

#include "common.hpp"
#include "rodyn/io/config_node.hpp"
#include "rodyn/io/flight_scenario.hpp"
#include "rodyn/io/scenario.hpp"
#include "rodyn/io/summary.hpp"
#include "rodyn/sim/logger.hpp"
#include "rodyn/sim/simulator.hpp"

namespace rodyn {
namespace py_bind {

namespace {

py::tuple run(const ConfigNode& root, const std::string& source, const std::string& base_dir,
              double duration) {
  MemoryLogger log;
  std::string summary;
  {
    py::gil_scoped_release release;
    if (is_flight_scenario(root)) {
      FlightScenario sc = parse_flight_scenario(root, source, base_dir);
      if (duration > 0.0) sc.options.duration = duration;
      const FlightResult r = run_flight_scenario(sc, log);
      summary = summary_json(flight_summary(sc, r));
    } else {
      Scenario sc = parse_scenario(root, source, base_dir);
      if (duration > 0.0) sc.options.duration = duration;
      std::unique_ptr<Controller> controller = make_scenario_controller(sc);
      Simulator sim(sc.model, *controller, sc.environment, sc.options);
      sim.reset(sc.q0, sc.u0);
      const SimulationResult r = sim.run(log);
      summary = summary_json(robot_summary(sc, controller->name(), r));
    }
  }
  py::dict columns;
  const std::size_t n = log.rows.size();
  for (std::size_t c = 0; c < log.columns.size(); ++c) {
    py::array_t<double> col(static_cast<py::ssize_t>(n));
    double* p = col.mutable_data();
    for (std::size_t r = 0; r < n; ++r) p[r] = log.rows[r][c];
    columns[py::str(log.columns[c])] = col;
  }
  py::object json = py::module_::import("json");
  return py::make_tuple(json.attr("loads")(summary), columns);
}

}  // namespace

void bind_sim(py::module_& m) {
  m.def(
      "simulate",
      [](const std::string& path, double duration) {
        const ConfigNode root = load_yaml(path);
        return run(root, path, std::filesystem::path(path).parent_path().string(), duration);
      },
      py::arg("scenario"), py::arg("duration") = 0.0,
      "Runs a scenario file (docs/sim.md) as `rodyn sim` does, without writing files: returns "
      "(summary dict as in summary.json, log {column: array}); duration > 0 overrides it");
  m.def(
      "simulate_text",
      [](const std::string& text, const std::string& base_dir, double duration) {
        const ConfigNode root = parse_yaml(text, "<text>");
        return run(root, "<text>", base_dir, duration);
      },
      py::arg("text"), py::arg("base_dir") = ".", py::arg("duration") = 0.0,
      "The same from YAML text; relative paths resolve against base_dir");
}

}  // namespace py_bind
}  // namespace rodyn
