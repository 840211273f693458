#pragma once
// The dynamics quantities `rodyn eval` adds to each sample (dynamics issue contract).

#include <nlohmann/json.hpp>

#include "rodyn/contact/contact_data.hpp"
#include "rodyn/model/data.hpp"

namespace rodyn {
namespace cli {

struct EvalInput {
  Eigen::VectorXd q, v, a, tau;
};

/// Adds "tau", "M", "nle", "g", "ddq", "kinetic_energy", "potential_energy", "com", "Ag".
void add_dynamics_quantities(const Model& model, Data& data, const EvalInput& in,
                             nlohmann::json& out);

/// Adds "derivatives": {"dtau_dq", "dtau_dv"} of rnea(q, v, a) and {"ddq_dq", "ddq_dv",
/// "ddq_dtau"} of aba(q, v, tau), nv×nv row-major, rows and columns in the u layout.
void add_derivative_quantities(const Model& model, Data& data, const EvalInput& in,
                               nlohmann::json& out);

/// Adds "contact": {"ddq", "lambda", "residual"} (support-consistent dynamics at q, v, tau,
/// no Baumgarte) and "impulse": {"v_plus", "impulse"} (plastic impact at q, v); forces and
/// impulses per contact, [F] or [F; T] at the frame origin, world axes.
void add_contact_quantities(const Model& model, Data& data, const ContactSet& contacts,
                            ContactData& cdata, const EvalInput& in, nlohmann::json& out);

}  // namespace cli
}  // namespace rodyn
