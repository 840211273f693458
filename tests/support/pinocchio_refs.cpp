#include "support/pinocchio_refs.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "rodyn/math/quaternion.hpp"

namespace rodyn {
namespace test {

Eigen::VectorXd json_vector(const nlohmann::json& a) {
  Eigen::VectorXd x(a.size());
  for (size_t i = 0; i < a.size(); ++i) x[i] = a[i].get<double>();
  return x;
}

Eigen::MatrixXd json_matrix(const nlohmann::json& a) {
  Eigen::MatrixXd A(a.size(), a.empty() ? 0 : a[0].size());
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t j = 0; j < a[i].size(); ++j) A(i, j) = a[i][j].get<double>();
  return A;
}

namespace {

Eigen::VectorXd vec(const nlohmann::json& a) { return json_vector(a); }
Eigen::MatrixXd mat(const nlohmann::json& a) { return json_matrix(a); }

Transform placement(const nlohmann::json& p) {
  return {Matrix3(mat(p["rotation"])), Vector3(vec(p["translation"]))};
}

}  // namespace

std::vector<std::string> reference_stems() {
  return {"double_pendulum", "panda",         "ur5_robot",  "solo12",
          "anymal",          "talos_reduced", "iris_simple"};
}

RefModel load_reference(const std::string& stem, const Model& model) {
  const std::string path = std::string(RODYN_SHARED_MODELS_DIR) + "/../refs/" + stem + ".json";
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  const nlohmann::json ref = nlohmann::json::parse(in);
  RefModel out;
  out.stem = stem;
  out.floating_base = ref["root_type"] == "free_flyer";
  out.total_mass = ref["total_mass"].get<double>();
  struct J {
    std::string name, type;
    int iq, iv, nq, nv, riq, riv;
  };
  std::vector<J> joints;
  for (const auto& j : ref["joints"]) {
    if (j["name"] == "universe") continue;
    const std::string name = j["name"];
    out.joint_order.push_back(name);
    const int b = model.joint_id(name);
    joints.push_back({name, j["type"], j["idx_q"], j["idx_v"], j["nq"], j["nv"], model.idx_q[b],
                      model.idx_v[b]});
  }
  std::string jac_joint = ref["jacobian_joint"];
  const int nv = model.nv, nq = model.nq;
  for (const auto& s : ref["samples"]) {
    RefSample r;
    const Eigen::VectorXd q = vec(s["q"]), v = vec(s["v"]), a = vec(s["a"]), tau = vec(s["tau"]);
    const Eigen::VectorXd ddq_pin = vec(s["ddq_aba"]);
    r.q = Eigen::VectorXd::Zero(nq);
    r.u = r.du = r.tau_in = r.ddq = r.du_bias = Eigen::VectorXd::Zero(nv);
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(nv, nv);  // u_pin = A u_rodyn
    for (const J& j : joints) {
      if (j.type == "JointModelFreeFlyer") {
        const Quaternion x(q[j.iq + 6], q[j.iq + 3], q[j.iq + 4], q[j.iq + 5]);
        const Matrix3 R = x.rotation_matrix();
        const Vector3 vl = v.segment<3>(j.iv), w = v.segment<3>(j.iv + 3);
        const Vector3 al = a.segment<3>(j.iv), dw = a.segment<3>(j.iv + 3);
        r.q.segment<3>(j.riq) = q.segment<3>(j.iq);
        r.q.segment<4>(j.riq + 3) = x.wxyz();
        r.u.segment<3>(j.riv) = R * vl;
        r.u.segment<3>(j.riv + 3) = w;
        r.du.segment<3>(j.riv) = R * (al + w.cross(vl));
        r.du.segment<3>(j.riv + 3) = dw;
        r.tau_in.segment<3>(j.riv) = R * tau.segment<3>(j.iv);
        r.tau_in.segment<3>(j.riv + 3) = tau.segment<3>(j.iv + 3);
        r.ddq.segment<3>(j.riv) = R * (ddq_pin.segment<3>(j.iv) + w.cross(vl));
        r.ddq.segment<3>(j.riv + 3) = ddq_pin.segment<3>(j.iv + 3);
        r.du_bias.segment<3>(j.riv) = R * w.cross(vl);
        A.block<3, 3>(j.iv, j.riv) = R.transpose();
        A.block<3, 3>(j.iv + 3, j.riv + 3).setIdentity();
      } else {
        r.q[j.riq] = j.nq == 2 ? std::atan2(q[j.iq + 1], q[j.iq]) : q[j.iq];
        r.u[j.riv] = v[j.iv];
        r.du[j.riv] = a[j.iv];
        r.tau_in[j.riv] = tau[j.iv];
        r.ddq[j.riv] = ddq_pin[j.iv];
        A(j.iv, j.riv) = 1.0;
      }
    }
    for (auto it = s["body_placements_world"].begin(); it != s["body_placements_world"].end(); ++it)
      r.body_placements[it.key()] = placement(it.value());
    for (const auto& b : ref["bodies"]) {
      const Transform T = placement(b["placement_in_parent_joint"]);
      if (b["parent_frame"] == jac_joint && T.r.isZero(0.0) && T.C.isIdentity(0.0)) {
        r.jacobian_link = b["name"];
        break;
      }
    }
    r.jacobian = mat(s["jacobian_local_world_aligned"]) * A;
    r.M = A.transpose() * mat(s["M"]) * A;
    r.A_u = A;
    r.tau_rnea = A.transpose() * vec(s["tau_rnea"]);
    // nle = ID(q,u,0): Pinocchio's nle is at its own zero acceleration, which is not rodyn's
    // u̇ = 0 for a free-flyer, so take it from the converted ID: nle = τ − M u̇.
    r.nle = r.tau_rnea - r.M * r.du;
    r.g = A.transpose() * vec(s["g"]);
    r.kinetic_energy = s["kinetic_energy"];
    r.potential_energy = s["potential_energy"];
    r.com = vec(s["com"]);
    r.Ag = mat(s["Ag"]) * A;
    r.A = A;
    out.samples.push_back(std::move(r));
  }
  return out;
}

}  // namespace test
}  // namespace rodyn
