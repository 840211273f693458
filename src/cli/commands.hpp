#pragma once
// Options and entry points of each subcommand.

#include <limits>
#include <string>
#include <vector>

#include "rodyn/io/summary.hpp"

namespace rodyn {
namespace cli {

struct InfoOptions {
  std::string model;
  bool floating_base = false;
  bool json = false;
  bool strict = false;
  std::vector<std::string> package_paths;
};
int info_command(const InfoOptions& opt);

struct EvalOptions {
  std::string model;
  bool floating_base = false;
  bool strict = false;
  std::string samples;                ///< input JSON
  std::string out;                    ///< output JSON; stdout when empty
  std::vector<std::string> frames;    ///< frames to report; all when empty
  bool summary = false;               ///< also print a readable summary on stdout
  std::vector<std::string> contacts;  ///< rigid contact frames: adds "contact" and "impulse"
  int contact_dim = 3;                ///< 3: point contacts (world axes), 6: surface (frame axes)
  bool derivatives = false;           ///< add "derivatives" (dynamics/rnea_derivatives.hpp)
};
int eval_command(const EvalOptions& opt);

struct SimOptions {
  std::string scenario;           ///< scenario YAML file
  std::string out;                ///< output directory; default ./<scenario name>_out
  bool no_plots = false;          ///< skip the gnuplot plots
  bool quiet = false;             ///< no progress bar and no table
  double duration = 0.0;          ///< > 0: overrides the scenario's duration (s)
  RunSummary* summary = nullptr;  ///< when set, receives the run's summary (in memory)
};
/// Runs a robot or a flight scenario (a file with a `vehicle` key): log.csv, summary.json,
/// plots/*.svg; prints the summary table. Returns 0 when the run completed, 1 when it
/// stopped early (the outputs are kept).
int sim_command(const SimOptions& opt);

struct DemoOptions {
  std::string out = "rodyn-demo-out";  ///< output folder (one sub-folder per scenario)
  std::string scenarios;               ///< scenario folder; default: the source tree's examples/sim
  bool quick = false;                  ///< shorter runs (durations capped), no plots
  bool no_plots = false;
};
/// Runs the default scenarios (double pendulum, panda PD+g / computed torque / OSC circle /
/// hybrid, UR5 QP, quadrotor figure-eight, hexacopter rotor failure, Aerosonde autopilot) and
/// prints one summary table. Returns 0 when all completed.
int demo_command(const DemoOptions& opt);

struct IkOptions {
  std::string model;
  bool floating_base = false;
  bool strict = false;
  std::string frame;   ///< frame whose pose is solved for
  std::string target;  ///< "x y z" or "x y z qw qx qy qz" (world)
  std::string seed;    ///< initial q (nq numbers); neutral when empty
  bool json = false;
  bool position_only = false;
  bool numerical = false;  ///< never use a closed form
  int restarts = 10;       ///< random restarts of the numerical solver
};
/// Solves IK for one frame target (analytic for UR arms, numerical otherwise; see src/cli/ik.cpp).
/// Returns 0 when solved, 3 when no solution was found.
int ik_command(const IkOptions& opt);

struct PropOptions {
  std::string propeller;         ///< propeller description YAML (aerial/propeller_description.hpp)
  std::vector<double> rpm;       ///< rotor speeds, rev/min
  std::vector<double> airspeed;  ///< axial speeds, m/s (default 0: hover)
  std::vector<double> inplane;   ///< in-plane (edgewise) speeds, m/s: forward-flight table
  bool json = false;
};
/// BEMT coefficients of a propeller at each (rpm, airspeed) with momentum theory alongside.
/// Returns 0, or 3 when an annulus did not converge (reported in the table).
int prop_command(const PropOptions& opt);

struct TrimOptions {
  std::string aircraft;    ///< fixed-wing parameter file (YAML) or a preset name ("aerosonde")
  double airspeed = 25.0;  ///< V_a, m/s
  double gamma_deg = 0.0;  ///< flight-path angle, deg
  double radius = std::numeric_limits<double>::infinity();  ///< turn radius, m (signed)
  bool json = false;
};
/// Fixed-wing trim and modes. Returns 0; errors (infeasible trim ...) are exceptions.
int trim_command(const TrimOptions& opt);

}  // namespace cli
}  // namespace rodyn
