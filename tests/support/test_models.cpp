#include "support/test_models.hpp"

#include <Eigen/Geometry>
#include <stdexcept>

#include "rodyn/dynamics/crba.hpp"
#include "rodyn/math/quaternion.hpp"
#include "rodyn/model/builder.hpp"
#include "rodyn/model/configuration.hpp"
#include "rodyn/model/urdf.hpp"

namespace rodyn {
namespace test {

std::string shared_model_path(const std::string& stem) {
  return std::string(RODYN_SHARED_MODELS_DIR) + "/" + stem + ".urdf";
}

const std::vector<NamedModel>& shared_models() {
  static const std::vector<NamedModel> models = [] {
    std::vector<NamedModel> out;
    for (const char* s : {"double_pendulum", "panda", "ur5_robot"})
      out.push_back({s, load_urdf(shared_model_path(s), RootJoint::Fixed)});
    for (const char* s : {"solo12", "anymal", "talos_reduced", "iris_simple"})
      out.push_back({std::string(s) + "(ff)",
                     load_urdf(shared_model_path(s), RootJoint::FreeFlyer)});
    return out;
  }();
  return models;
}

namespace {

Vector3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vector3 v(n(rng), n(rng), n(rng));
  return v.normalized();
}

Matrix3 random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Quaternion(n(rng), n(rng), n(rng), n(rng)).normalized().rotation_matrix();
}

SpatialInertia random_inertia(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.1, 1.0);
  const double m = u(rng) * 3.0;
  // principal moments satisfying the triangle inequality: from a random box
  const double a = u(rng), b = u(rng), c = u(rng);
  const Vector3 d(m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12);
  const Matrix3 R = random_rotation(rng);
  const Vector3 com(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
  return SpatialInertia::from_com(m, 0.3 * com, R * d.asDiagonal() * R.transpose());
}

}  // namespace

Model random_tree(int n, std::uint64_t seed, bool floating_base) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> kind(0, 9);
  ModelBuilder b("random_tree_" + std::to_string(seed));
  int first = 0;
  if (floating_base)
    first = b.add_joint(0, JointType::FreeFlyer, "root_joint", Transform(), Vector3::Zero(), "base",
                        random_inertia(rng));
  for (int i = 0; i < n; ++i) {
    std::uniform_int_distribution<int> pick(first, b.nbodies() - 1);
    const int parent = (i % 3 == 2) ? pick(rng) : b.nbodies() - 1;  // some branching
    const Transform T(random_rotation(rng), 0.3 * Vector3(u(rng), u(rng), u(rng)));
    const int k = kind(rng);
    const JointType type = k < 6 ? JointType::Revolute
                                 : (k < 8 ? JointType::Prismatic : JointType::Continuous);
    JointLimits lim;
    if (type != JointType::Continuous) {
      lim.lower = -2.0;
      lim.upper = 2.0;
    }
    const std::string name = "j" + std::to_string(i);
    const int body = b.add_joint(parent, type, name, T, random_unit(rng), "l" + std::to_string(i),
                                 random_inertia(rng), lim);
    if (k == 9 || k == 3)
      b.add_fixed_link(body, "fixed" + std::to_string(i), "fl" + std::to_string(i),
                       Transform(random_rotation(rng), 0.2 * Vector3(u(rng), u(rng), u(rng))),
                       random_inertia(rng));
  }
  return b.build();
}

const std::vector<NamedModel>& test_models() {
  static const std::vector<NamedModel> models = [] {
    std::vector<NamedModel> out = shared_models();
    out.push_back({"random_tree_fixed", random_tree(9, 11, false)});
    out.push_back({"random_tree_floating", random_tree(8, 12, true)});
    return out;
  }();
  return models;
}

const Model& shared_model(const std::string& stem) {
  for (const auto& nm : shared_models())
    if (nm.name == stem || nm.name == stem + "(ff)") return nm.model;
  throw std::runtime_error("no shared model " + stem);
}

Eigen::MatrixXd gaussian(std::mt19937_64& rng, int rows, int cols) {
  std::normal_distribution<double> N(0.0, 1.0);
  Eigen::MatrixXd M(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) M(i, j) = N(rng);
  return M;
}

State random_state(const Model& model, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  State s;
  s.q = random_configuration(model, rng);
  s.u = Eigen::VectorXd::NullaryExpr(model.nv, [&]() { return u(rng); });
  s.du = Eigen::VectorXd::NullaryExpr(model.nv, [&]() { return u(rng); });
  return s;
}

double rel_err(const Eigen::Ref<const Eigen::MatrixXd>& a,
               const Eigen::Ref<const Eigen::MatrixXd>& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return std::numeric_limits<double>::infinity();
  if (a.size() == 0) return 0.0;
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

Eigen::MatrixXd mass_matrix_rate(const Model& m, const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                                 double h) {
  Data d(m);
  auto M_at = [&](double t) { return Eigen::MatrixXd(crba(m, d, integrate(m, q, u, t))); };
  return (8.0 * (M_at(h) - M_at(-h)) - (M_at(2 * h) - M_at(-2 * h))) / (12.0 * h);
}

}  // namespace test
}  // namespace rodyn
