// `rodyn eval MODEL.urdf [--floating-base] --samples IN.json [--out OUT.json] [--frame NAME ...]
//  [--contacts FRAME[,FRAME...] [--contact-dim 3|6]] [--derivatives]`
// Evaluates kinematics (and dynamics) at each sample. The output is built completely in memory
// and written atomically: an error never leaves a partial file.
#include <cstdio>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/eval_quantities.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/kinematics/jacobian.hpp"
#include "rodyn/model/configuration.hpp"

namespace rodyn {
namespace cli {

namespace {

Eigen::VectorXd read_vector(const nlohmann::json& sample, const char* key, Eigen::Index n,
                            size_t index, bool required) {
  const std::string where = "sample " + std::to_string(index) + ", field '" + key + "'";
  if (!sample.contains(key)) {
    if (required) throw ParseError(where + ": missing");
    return Eigen::VectorXd::Zero(n);
  }
  const nlohmann::json& a = sample[key];
  if (!a.is_array()) throw ParseError(where + ": expected an array of numbers");
  if (static_cast<Eigen::Index>(a.size()) != n)
    throw SizeError(where + ": expected " + std::to_string(n) + " values, got " +
                    std::to_string(a.size()));
  Eigen::VectorXd x(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!a[i].is_number())
      throw ParseError(where + ": entry " + std::to_string(i) + " is not a number" +
                       (a[i].is_null() ? " (null: NaN or infinity are not allowed)" : ""));
    x[i] = a[i].get<double>();
    if (!std::isfinite(x[i]))
      throw DomainError(where + ": non-finite value at index " + std::to_string(i));
  }
  return x;
}

std::string compact(const nlohmann::json& x) {
  if (x.is_number()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", x.get<double>());
    return buf;
  }
  if (x.is_array()) {
    std::string s = "(";
    for (size_t i = 0; i < x.size(); ++i) s += (i ? " " : "") + compact(x[i]);
    return s + ")";
  }
  return x.dump();
}

void print_summary(const EvalOptions& opt, const nlohmann::json& out, std::ostream& os) {
  const auto& samples = out["samples"];
  os << "evaluated " << samples.size() << " sample(s) of "
     << out["model"]["name"].get<std::string>() << " (nq " << out["model"]["nq"] << ", nv "
     << out["model"]["nv"] << ")";
  if (!opt.out.empty()) os << "; full results in " << opt.out;
  os << "\n";
  for (size_t s = 0; s < samples.size(); ++s) {
    const auto& o = samples[s];
    os << "sample " << s << ":\n";
    size_t shown = 0;
    for (auto it = o["frames"].begin(); it != o["frames"].end() && shown < 4; ++it, ++shown) {
      os << "  frame " << it.key() << ": position " << compact(it.value()["p"]) << " m\n";
      const auto& J = o["jacobians"][it.key()];
      os << "    jacobian (world axes, linear rows first):\n";
      for (const auto& row : J) os << "      " << compact(row) << "\n";
    }
    if (o["frames"].size() > shown)
      os << "  ... " << o["frames"].size() - shown << " more frames\n";
    for (const char* key : {"tau", "g", "nle", "ddq", "com", "kinetic_energy", "potential_energy"})
      if (o.contains(key)) os << "  " << key << ": " << compact(o[key]) << "\n";
  }
}

}  // namespace

int eval_command(const EvalOptions& opt) {
  const Model model = load_model(opt.model, opt.floating_base, opt.strict);
  nlohmann::json input;
  try {
    input = nlohmann::json::parse(read_file(opt.samples));
  } catch (const nlohmann::json::parse_error& e) {
    throw ParseError(opt.samples + ": invalid JSON: " + e.what());
  }
  if (!input.is_object() || !input.contains("samples") || !input["samples"].is_array())
    throw ParseError(opt.samples + ": expected an object {\"samples\": [...]}");

  std::vector<int> frames;
  if (opt.frames.empty()) {
    for (int k = 0; k < static_cast<int>(model.frames.size()); ++k) frames.push_back(k);
  } else {
    for (const std::string& name : opt.frames) frames.push_back(model.frame_id(name));
  }

  if (!opt.contacts.empty() && !model.floating_base)
    throw ModelError(opt.model +
                     ": --contacts needs a floating base (--floating-base): the contact "
                     "dynamics of the eval contract are those of a free-flying robot");
  const ContactSet contacts(model, opt.contacts,
                            opt.contact_dim == 6 ? ContactType::Surface : ContactType::Point);
  ContactData cdata(model, contacts);

  Data data(model);
  Matrix6X J(6, model.nv);
  nlohmann::json out_samples = nlohmann::json::array();
  const nlohmann::json& samples = input["samples"];
  for (size_t s = 0; s < samples.size(); ++s) {
    const nlohmann::json& sample = samples[s];
    if (!sample.is_object())
      throw ParseError("sample " + std::to_string(s) + ": expected an object");
    EvalInput in;
    in.q = read_vector(sample, "q", model.nq, s, true);
    in.v = read_vector(sample, "v", model.nv, s, false);
    in.a = read_vector(sample, "a", model.nv, s, false);
    in.tau = read_vector(sample, "tau", model.nv, s, false);
    try {
      check_configuration(model, in.q, "q");
    } catch (const Error& e) {
      throw DomainError("sample " + std::to_string(s) + ", field 'q': " + e.what());
    }

    nlohmann::json o;
    compute_joint_jacobians(model, data, in.q);
    update_frame_placements(model, data);
    nlohmann::json jf = nlohmann::json::object(), jj = nlohmann::json::object();
    for (int k : frames) {
      const Transform& T = data.T_IF[k];
      jf[model.frames[k].name] = {{"p", to_json_vector(T.r)}, {"R", to_json(T.C)}};
      frame_jacobian(model, data, k, ReferenceFrame::World, J);
      jj[model.frames[k].name] = to_json(J);
    }
    o["frames"] = std::move(jf);
    o["jacobians"] = std::move(jj);
    add_dynamics_quantities(model, data, in, o);
    if (opt.derivatives) add_derivative_quantities(model, data, in, o);
    if (!contacts.empty()) {
      try {
        add_contact_quantities(model, data, contacts, cdata, in, o);
      } catch (const SingularContactError& e) {
        throw SingularContactError("sample " + std::to_string(s) + ": " + e.what());
      }
    }
    out_samples.push_back(std::move(o));
  }
  nlohmann::json out = {{"model", model_json(model)}, {"samples", std::move(out_samples)}};
  const std::string text = out.dump();
  if (opt.out.empty()) std::cout << text << "\n";
  else write_file_atomic(opt.out, text + "\n");
  if (opt.summary) print_summary(opt, out, std::cout);
  return 0;
}

}  // namespace cli
}  // namespace rodyn
