#pragma once
// Options and entry points of each subcommand.

#include <string>
#include <vector>

namespace rodyn {
namespace cli {

struct InfoOptions {
  std::string model;
  bool floating_base = false;
  bool json = false;
};
int info_command(const InfoOptions& opt);

struct EvalOptions {
  std::string model;
  bool floating_base = false;
  std::string samples;              ///< input JSON
  std::string out;                  ///< output JSON; stdout when empty
  std::vector<std::string> frames;  ///< frames to report; all when empty
  bool summary = false;             ///< also print a readable summary on stdout
};
int eval_command(const EvalOptions& opt);

}  // namespace cli
}  // namespace rodyn
