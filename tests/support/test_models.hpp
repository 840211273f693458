#pragma once
// Models used by the test suites: the shared URDFs (fixed and floating base) and
// programmatic trees with random axes, placements and inertias.

#include <random>
#include <string>
#include <vector>

#include "rodyn/model/model.hpp"
#include "support/record.hpp"  // record() and sci(), used by most suites along with the models

namespace rodyn {
namespace test {

/// Absolute path of a shared URDF, e.g. shared_model_path("panda").
std::string shared_model_path(const std::string& stem);

struct NamedModel {
  std::string name;
  Model model;
};

/// Every shared URDF: the arms fixed-base, the legged robots and iris with a free-flyer root.
const std::vector<NamedModel>& shared_models();

/// A random tree of `n` bodies (seeded): revolute/prismatic/continuous joints with random
/// unit axes and placements, random physical inertias, optional free-flyer root, some fixed
/// links merged in and some branches.
Model random_tree(int n, std::uint64_t seed, bool floating_base);

/// shared_models() plus a few random trees (fixed and floating).
const std::vector<NamedModel>& test_models();

/// Random state within limits: q (via random_configuration), u and du uniform in [−1, 1].
struct State {
  Eigen::VectorXd q, u, du;
};
State random_state(const Model& model, std::mt19937_64& rng);

/// A shared model by stem ("panda", "solo12"; floating ones are loaded with a free-flyer).
const Model& shared_model(const std::string& stem);

/// rows×cols matrix of independent standard normal entries (column by column from rng).
Eigen::MatrixXd gaussian(std::mt19937_64& rng, int rows, int cols);

/// Max |a − b| / max(1, max|b|): the relative error measure used throughout.
double rel_err(const Eigen::Ref<const Eigen::MatrixXd>& a,
               const Eigen::Ref<const Eigen::MatrixXd>& b);

/// d/dt M(q(t)) at t = 0 along q(t) = integrate(q, u, t), by the 4-point central stencil
/// (error O(h⁴)): [8(M(h) − M(−h)) − (M(2h) − M(−2h))] / (12 h). With u = e_k on a fixed base,
/// ∂M/∂q_k.
Eigen::MatrixXd mass_matrix_rate(const Model& m, const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                                 double h);

}  // namespace test
}  // namespace rodyn
