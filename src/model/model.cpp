#include "rodyn/model/model.hpp"

#include <algorithm>

#include "rodyn/core/error.hpp"
#include "rodyn/model/data.hpp"

namespace rodyn {

const char* to_string(JointType t) {
  switch (t) {
    case JointType::Revolute: return "revolute";
    case JointType::Continuous: return "continuous";
    case JointType::Prismatic: return "prismatic";
    case JointType::FreeFlyer: return "free_flyer";
  }
  return "unknown";
}

const char* to_string(FrameType t) {
  switch (t) {
    case FrameType::Body: return "body";
    case FrameType::Joint: return "joint";
    case FrameType::FixedJoint: return "fixed_joint";
    case FrameType::User: return "user";
  }
  return "unknown";
}

const char* to_string(ModelWarningKind kind) {
  switch (kind) {
    case ModelWarningKind::NegativeMass: return "negative_mass";
    case ModelWarningKind::PlaceholderInertia: return "placeholder_inertia";
    case ModelWarningKind::NonPositiveMoment: return "non_positive_moment";
    case ModelWarningKind::TriangleInequality: return "triangle_inequality";
    case ModelWarningKind::MasslessBody: return "massless_body";
  }
  return "unknown";
}

const char* to_string(ShapeType t) {
  switch (t) {
    case ShapeType::Box: return "box";
    case ShapeType::Cylinder: return "cylinder";
    case ShapeType::Sphere: return "sphere";
    case ShapeType::Mesh: return "mesh";
  }
  return "unknown";
}

namespace {

// Levenshtein distance, for "did you mean" suggestions.
int edit_distance(const std::string& a, const std::string& b) {
  std::vector<int> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    int diag = row[0];
    row[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

[[noreturn]] void unknown_name(const char* kind, const std::string& name,
                               const std::unordered_map<std::string, int>& table) {
  std::vector<std::pair<int, std::string>> ranked;
  for (const auto& kv : table) ranked.emplace_back(edit_distance(name, kv.first), kv.first);
  std::sort(ranked.begin(), ranked.end());
  std::string msg = std::string("unknown ") + kind + " '" + name + "'";
  if (!ranked.empty()) {
    msg += "; closest: ";
    for (size_t k = 0; k < std::min<size_t>(3, ranked.size()); ++k)
      msg += (k ? ", '" : "'") + ranked[k].second + "'";
  }
  throw NameError(msg);
}

int lookup(const char* kind, const std::string& name,
           const std::unordered_map<std::string, int>& table) {
  const auto it = table.find(name);
  if (it == table.end()) unknown_name(kind, name, table);
  return it->second;
}

}  // namespace

int Model::body_id(const std::string& n) const { return lookup("body", n, body_index_); }
int Model::joint_id(const std::string& n) const { return lookup("joint", n, joint_index_); }
int Model::frame_id(const std::string& n) const { return lookup("frame", n, frame_index_); }
bool Model::has_frame(const std::string& n) const { return frame_index_.count(n) > 0; }
bool Model::has_joint(const std::string& n) const { return joint_index_.count(n) > 0; }

void Model::index_frames() {
  frame_index_.clear();
  // A Body frame wins a name clash (a link and a joint may share a name).
  for (int k = 0; k < static_cast<int>(frames.size()); ++k)
    if (frames[k].type == FrameType::Body) frame_index_.emplace(frames[k].name, k);
  for (int k = 0; k < static_cast<int>(frames.size()); ++k) frame_index_.emplace(frames[k].name, k);
}

bool Model::supports(int ancestor, int body) const {
  for (int b = body; b >= 0; b = parent[b])
    if (b == ancestor) return true;
  return false;
}

double Model::total_mass() const {
  double m = 0.0;
  for (int i = 1; i < nbodies; ++i) m += inertia[i].mass();
  return m;
}

std::vector<std::string> Model::velocity_names() const {
  std::vector<std::string> names(nv);
  static const char* ff[6] = {"vx", "vy", "vz", "wx", "wy", "wz"};
  for (int i = 1; i < nbodies; ++i) {
    if (joint_type[i] == JointType::FreeFlyer)
      for (int k = 0; k < 6; ++k) names[idx_v[i] + k] = joint_name[i] + "." + ff[k];
    else names[idx_v[i]] = joint_name[i];
  }
  return names;
}

std::vector<std::string> Model::configuration_names() const {
  std::vector<std::string> names(nq);
  static const char* ff[7] = {"x", "y", "z", "qw", "qx", "qy", "qz"};
  for (int i = 1; i < nbodies; ++i) {
    if (joint_type[i] == JointType::FreeFlyer)
      for (int k = 0; k < 7; ++k) names[idx_q[i] + k] = joint_name[i] + "." + ff[k];
    else names[idx_q[i]] = joint_name[i];
  }
  return names;
}

Data::Data(const Model& model)
    : nq(model.nq),
      nv(model.nv),
      nbodies(model.nbodies),
      T_IB(model.nbodies),
      T_pB(model.nbodies),
      S(Matrix6X::Zero(6, model.nv)),
      v(model.nbodies),
      a(model.nbodies),
      c_J(model.nbodies),
      T_IF(model.frames.size()),
      J(Matrix6X::Zero(6, model.nv)),
      dJ(Matrix6X::Zero(6, model.nv)),
      tau(Eigen::VectorXd::Zero(model.nv)),
      nle(Eigen::VectorXd::Zero(model.nv)),
      g(Eigen::VectorXd::Zero(model.nv)),
      b(Eigen::VectorXd::Zero(model.nv)),
      du(Eigen::VectorXd::Zero(model.nv)),
      M(Eigen::MatrixXd::Zero(model.nv, model.nv)),
      Minv(Eigen::MatrixXd::Zero(model.nv, model.nv)),
      C(Eigen::MatrixXd::Zero(model.nv, model.nv)),
      a_gf(model.nbodies),
      f(model.nbodies),
      Ic(model.nbodies),
      J_com(Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, model.nv)),
      A_G(Matrix6X::Zero(6, model.nv)),
      crba(model),
      aba(model),
      minverse(model),
      coriolis(model),
      derivatives(model) {}

Data::Crba::Crba(const Model& model) : T_pB(model.nbodies) {}

Data::Aba::Aba(const Model& model)
    : IA(model.nbodies, Matrix6::Zero()),
      pA(model.nbodies),
      c(model.nbodies),
      U(Matrix6X::Zero(6, model.nv)),
      D_inv(Eigen::VectorXd::Zero(model.nv)),
      D6_inv(model.nbodies, Matrix6::Zero()),
      u(Eigen::VectorXd::Zero(model.nv)) {}

Data::Minverse::Minverse(const Model& model)
    : D_inv(Eigen::VectorXd::Zero(model.nv)), F(model.nbodies, Matrix6X::Zero(6, model.nv)) {}

Data::Coriolis::Coriolis(const Model& model)
    : I_Ic(model.nbodies), I_Bc(model.nbodies, Matrix6::Zero()) {}

Data::Derivatives::Derivatives(const Model& model)
    : dv(model.nbodies),
      da(model.nbodies),
      df(model.nbodies),
      hit(model.nbodies, 0),
      zero(Eigen::VectorXd::Zero(model.nv)),
      ddu(Eigen::VectorXd::Zero(model.nv)),
      dtau_dq(Eigen::MatrixXd::Zero(model.nv, model.nv)),
      dtau_du(Eigen::MatrixXd::Zero(model.nv, model.nv)),
      scratch(Eigen::MatrixXd::Zero(model.nv, model.nv)) {}

}  // namespace rodyn
