#include "cli/eval_quantities.hpp"

namespace rodyn {
namespace cli {

void add_dynamics_quantities(const Model&, Data&, const EvalInput&, nlohmann::json&) {}

}  // namespace cli
}  // namespace rodyn
