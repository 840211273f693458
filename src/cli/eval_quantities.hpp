#pragma once
// The dynamics quantities `rodyn eval` adds to each sample (dynamics issue contract).

#include <nlohmann/json.hpp>

#include "rodyn/model/data.hpp"

namespace rodyn {
namespace cli {

struct EvalInput {
  Eigen::VectorXd q, v, a, tau;
};

/// Adds "tau", "M", "nle", "g", "ddq", "kinetic_energy", "potential_energy", "com", "Ag".
void add_dynamics_quantities(const Model& model, Data& data, const EvalInput& in,
                             nlohmann::json& out);

}  // namespace cli
}  // namespace rodyn
