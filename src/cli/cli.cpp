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
  CLI::App* c_info = app.add_subcommand("info", "Show a robot model: tree, joints, frames, coordinates");
  c_info->add_option("model", info.model, "URDF file")->required();
  c_info->add_flag("--floating-base", info.floating_base, "Attach the root link with a free-flyer joint");
  c_info->add_flag("--json", info.json, "Machine-readable output");

  EvalOptions eval;
  CLI::App* c_eval = app.add_subcommand("eval", "Evaluate kinematics and dynamics at given states");
  c_eval->add_option("model", eval.model, "URDF file")->required();
  c_eval->add_flag("--floating-base", eval.floating_base, "Attach the root link with a free-flyer joint");
  c_eval->add_option("--samples", eval.samples, "Input JSON {\"samples\": [{\"q\", \"v\", \"a\", \"tau\"}]}")->required();
  c_eval->add_option("--out", eval.out, "Output JSON file (default: standard output)");
  c_eval->add_option("--frame", eval.frames, "Frames to report (default: all)");
  c_eval->add_flag("--summary", eval.summary, "Print a readable summary (with --out)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (*c_info) return info_command(info);
    if (*c_eval) return eval_command(eval);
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
