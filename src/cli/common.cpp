#include "cli/common.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "rodyn/core/error.hpp"
#include "rodyn/model/urdf.hpp"

namespace rodyn {
namespace cli {

Model load_model(const std::string& path, bool floating_base, bool strict,
                 const std::vector<std::string>& package_paths) {
  UrdfOptions options;
  options.root = floating_base ? RootJoint::FreeFlyer : RootJoint::Fixed;
  options.strict = strict;
  options.package_paths = package_paths;
  return load_urdf(path, options);
}

nlohmann::json model_json(const Model& model) {
  nlohmann::json joints = nlohmann::json::array();
  for (int i = 1; i < model.nbodies; ++i)
    joints.push_back({{"name", model.joint_name[i]},
                      {"type", to_string(model.joint_type[i])},
                      {"idx_q", model.idx_q[i]},
                      {"idx_v", model.idx_v[i]},
                      {"nq", model.nq_joint[i]},
                      {"nv", model.nv_joint[i]}});
  nlohmann::json frames = nlohmann::json::array();
  for (const Frame& f : model.frames) frames.push_back(f.name);
  return {{"name", model.name}, {"nq", model.nq},
          {"nv", model.nv},     {"floating_base", model.floating_base},
          {"joints", joints},   {"frames", frames}};
}

nlohmann::json to_json(const Eigen::Ref<const Eigen::MatrixXd>& A) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < A.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < A.cols(); ++j) row.push_back(A(i, j));
    rows.push_back(std::move(row));
  }
  return rows;
}

nlohmann::json to_json_vector(const Eigen::Ref<const Eigen::VectorXd>& x) {
  nlohmann::json out = nlohmann::json::array();
  for (Eigen::Index i = 0; i < x.size(); ++i) out.push_back(x[i]);
  return out;
}

void write_file_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(path + ": cannot open for writing");
    out << text;
    out.flush();
    if (!out) throw Error(path + ": write failed");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw Error(path + ": cannot rename temporary file into place");
  }
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path + ": cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace cli
}  // namespace rodyn
