#include "cli/cli.hpp"

#include <CLI/CLI.hpp>
#include <iostream>

#include "cli/commands.hpp"
#include "rodyn/core/error.hpp"

namespace rodyn {
namespace cli {

int run(int argc, char** argv) {
  CLI::App app{"rodyn: robot kinematics, dynamics, control and simulation"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "rodyn 0.1.0");

  InfoOptions info;
  CLI::App* c_info =
      app.add_subcommand("info", "Show a robot model: tree, joints, frames, coordinates");
  c_info->add_option("model", info.model, "URDF file")->required();
  c_info->add_flag("--floating-base", info.floating_base,
                   "Attach the root link with a free-flyer joint");
  c_info->add_flag("--json", info.json, "Machine-readable output");
  c_info->add_flag(
      "--strict", info.strict,
      "Refuse the model on any warning (non-physical or stand-in inertia, massless moving body)");
  c_info->add_option("--package-path", info.package_paths,
                     "Folder searched for package:// mesh names (repeatable)");

  EvalOptions eval;
  CLI::App* c_eval = app.add_subcommand("eval", "Evaluate kinematics and dynamics at given states");
  c_eval->add_option("model", eval.model, "URDF file")->required();
  c_eval->add_flag("--floating-base", eval.floating_base,
                   "Attach the root link with a free-flyer joint");
  c_eval
      ->add_option("--samples", eval.samples,
                   "Input JSON {\"samples\": [{\"q\", \"v\", \"a\", \"tau\"}]}")
      ->required();
  c_eval->add_option("--out", eval.out, "Output JSON file (default: standard output)");
  c_eval->add_option("--frame", eval.frames, "Frames to report (default: all)");
  c_eval->add_flag("--summary", eval.summary, "Print a readable summary (with --out)");
  c_eval->add_flag("--strict", eval.strict, "Refuse the model on any warning (see rodyn info)");
  c_eval
      ->add_option("--contacts", eval.contacts,
                   "Rigid contact frames FRAME[,FRAME...]: adds the support-consistent dynamics "
                   "(\"contact\") and a plastic impact (\"impulse\") to every sample "
                   "(needs --floating-base)")
      ->delimiter(',');
  c_eval
      ->add_option("--contact-dim", eval.contact_dim,
                   "3: point contacts (J_c in world axes), 6: surface contacts (J_c in the "
                   "frame's axes); forces are reported in world axes")
      ->check(CLI::IsMember({3, 6}));
  c_eval->add_flag("--derivatives", eval.derivatives,
                   "Add \"derivatives\": dtau_dq, dtau_dv (RNEA at q, v, a), ddq_dq, ddq_dv, "
                   "ddq_dtau (ABA at q, v, tau), nv x nv in rodyn's u layout and tangent "
                   "convention (docs/conventions.md)");

  SimOptions sim;
  CLI::App* c_sim =
      app.add_subcommand("sim", "Run a simulation scenario (YAML): log, summary, plots");
  c_sim->add_option("scenario", sim.scenario, "Scenario file (format: docs/sim.md)")->required();
  c_sim->add_option("--out", sim.out, "Output directory (default: ./<scenario name>_out)");
  c_sim->add_flag("--no-plots", sim.no_plots, "Do not make plots");
  c_sim->add_flag("--quiet", sim.quiet, "No progress bar, no summary table");
  c_sim->add_option("--duration", sim.duration, "Override the scenario's duration (s)");

  DemoOptions demo;
  CLI::App* c_demo =
      app.add_subcommand("demo", "Run the example scenarios and print a summary table");
  c_demo->add_option("--out", demo.out, "Output folder (default: ./rodyn-demo-out)");
  c_demo->add_option("--scenarios", demo.scenarios,
                     "Scenario folder (default: the source tree's examples/sim)");
  c_demo->add_flag("--quick", demo.quick, "Shorter runs, no plots");
  c_demo->add_flag("--no-plots", demo.no_plots, "Do not make plots");

  IkOptions ik;
  CLI::App* c_ik =
      app.add_subcommand("ik", "Inverse kinematics of one frame: analytic (UR) or numerical");
  c_ik->add_option("model", ik.model, "URDF file")->required();
  c_ik->add_flag("--floating-base", ik.floating_base,
                 "Attach the root link with a free-flyer joint");
  c_ik->add_option("--frame", ik.frame, "Frame (link) name")->required();
  c_ik->add_option("--target", ik.target, "\"x y z\" or \"x y z qw qx qy qz\" in the world frame")
      ->required();
  c_ik->add_option("--seed", ik.seed, "Initial configuration (nq numbers; default: neutral)");
  c_ik->add_flag("--json", ik.json, "Machine-readable output");
  c_ik->add_flag("--strict", ik.strict, "Refuse the model on any warning (see rodyn info)");
  c_ik->add_flag("--position-only", ik.position_only, "Ignore the target orientation");
  c_ik->add_option("--restarts", ik.restarts,
                   "Random restarts of the numerical solver (default 10)");
  c_ik->add_flag("--numerical", ik.numerical,
                 "Use the numerical solver even if a closed form exists");

  PropOptions prop;
  CLI::App* c_prop =
      app.add_subcommand("prop",
                         "Propeller BEMT coefficients (thrust, torque, power, FM) vs speed");
  c_prop
      ->add_option("propeller", prop.propeller, "Propeller description (YAML, see docs/aerial.md)")
      ->required();
  c_prop->add_option("--rpm", prop.rpm, "Rotor speeds in rev/min (comma-separated)")
      ->required()
      ->delimiter(',');
  c_prop
      ->add_option("--airspeed", prop.airspeed, "Axial speeds in m/s (comma-separated; default 0)")
      ->delimiter(',');
  c_prop
      ->add_option("--inplane", prop.inplane,
                   "In-plane (forward-flight) speeds in m/s: adds H, R_m (comma-separated)")
      ->delimiter(',');
  c_prop->add_flag("--json", prop.json, "Machine-readable output");

  TrimOptions trim;
  CLI::App* c_trim =
      app.add_subcommand("trim", "Fixed-wing trim (level, climb, turn) and its modes");
  c_trim
      ->add_option("aircraft", trim.aircraft,
                   "Aircraft parameter file (YAML) or preset name (aerosonde)")
      ->required();
  c_trim->add_option("--airspeed", trim.airspeed, "Airspeed V_a in m/s (default 25)");
  c_trim->add_option("--gamma", trim.gamma_deg, "Flight-path angle in degrees (default 0)");
  c_trim->add_option("--radius", trim.radius, "Turn radius in m, signed (default: straight)");
  c_trim->add_flag("--json", trim.json, "Machine-readable output");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (*c_info) return info_command(info);
    if (*c_eval) return eval_command(eval);
    if (*c_sim) return sim_command(sim);
    if (*c_demo) return demo_command(demo);
    if (*c_ik) return ik_command(ik);
    if (*c_prop) return prop_command(prop);
    if (*c_trim) return trim_command(trim);
  } catch (const Error& e) {
    std::cerr << "rodyn: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "rodyn: unexpected error: " << e.what() << "\n";
    return 1;
  }
  return 2;
}

}  // namespace cli
}  // namespace rodyn
