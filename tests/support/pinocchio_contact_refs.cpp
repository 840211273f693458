#include "support/pinocchio_contact_refs.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace rodyn {
namespace test {

namespace {

Eigen::VectorXd vec(const nlohmann::json& a) { return json_vector(a); }
Eigen::MatrixXd mat(const nlohmann::json& a) { return json_matrix(a); }

// nc×d rows → stacked vector; surface rows [F; T] in frame axes → world axes
Eigen::VectorXd stacked(const nlohmann::json& rows, bool surface,
                        const std::vector<Matrix3>& C_IF) {
  const Eigen::MatrixXd R = mat(rows);
  Eigen::VectorXd x(R.size());
  for (Eigen::Index k = 0; k < R.rows(); ++k) {
    const Eigen::VectorXd row = R.row(k).transpose();
    if (surface) {
      x.segment<3>(6 * k) = C_IF[k] * row.head<3>();
      x.segment<3>(6 * k + 3) = C_IF[k] * row.tail<3>();
    } else {
      x.segment<3>(3 * k) = row;
    }
  }
  return x;
}

nlohmann::json read(const std::string& stem) {
  const std::string path = std::string(RODYN_SHARED_MODELS_DIR) + "/../refs-ext/" + stem + ".json";
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  return nlohmann::json::parse(in);
}

}  // namespace

const std::vector<ContactRefCase>& contact_reference_cases() {
  static const std::vector<ContactRefCase> cases = {
      {"solo12", false}, {"anymal", false}, {"talos_reduced", false}, {"talos_reduced", true}};
  return cases;
}

bool has_contact_reference(const std::string& stem, bool surface) {
  const nlohmann::json ref = read(stem);
  if (!ref.contains("contact_frames")) return false;
  return !surface || ref.value("contact_6d", false);
}

ContactRef load_contact_reference(const std::string& stem, const Model& model, bool surface) {
  const nlohmann::json ref = read(stem);
  const RefModel base = load_reference(stem, model);
  ContactRef out;
  out.stem = stem;
  out.surface = surface;
  for (const auto& f : ref["contact_frames"]) out.frames.push_back(f.get<std::string>());
  const char* c_key = surface ? "contact_6d" : "contact_3d";
  const char* i_key = surface ? "impulse_6d" : "impulse_3d";
  const auto& samples = ref["samples"];
  if (samples.size() != base.samples.size())
    throw std::runtime_error(stem + ": refs and refs-ext sample counts differ");
  for (size_t i = 0; i < samples.size(); ++i) {
    const RefSample& b = base.samples[i];
    const nlohmann::json& c = samples[i][c_key];
    const nlohmann::json& im = samples[i][i_key];
    std::vector<Matrix3> C_IF;
    for (const std::string& f : out.frames) C_IF.push_back(b.body_placements.at(f).C);
    ContactRefSample s;
    s.q = b.q;
    s.u = b.u;
    s.tau = b.A.transpose() * vec(c["tau"]);
    s.du = b.A.transpose() * vec(c["ddq"]) + b.du_bias;
    s.lambda = stacked(c["lambda"], surface, C_IF);
    s.J_c = mat(c["Jc"]) * b.A;
    // Pinocchio's J̇_c v is at its a = 0, which is u̇ = du_bias in rodyn's convention
    s.dJ_c_u = vec(c["Jdot_c_v"]) - s.J_c * b.du_bias;
    s.u_plus = b.A.transpose() * vec(im["v_plus"]);
    s.impulse = stacked(im["impulse"], surface, C_IF);
    s.ke_before = im["kinetic_energy_before"];
    s.ke_after = im["kinetic_energy_after"];
    out.samples.push_back(std::move(s));
  }
  return out;
}

}  // namespace test
}  // namespace rodyn
