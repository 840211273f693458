// b + g, g and b: RNEA (src/dynamics/rnea.cpp) with u̇ = 0, and u = 0 or a_0 = 0 as needed.
//   nle = rnea(q, u, 0),   g = rnea(q, 0, 0),   b = rnea(q, u, 0)|_{a_0 = 0}
#include "rodyn/dynamics/nonlinear_effects.hpp"

#include "dynamics/internal/recursive_kernels.hpp"
#include "rodyn/model/configuration.hpp"

namespace rodyn {

const Eigen::VectorXd& nonlinear_effects(const Model& model, Data& data,
                                         const Eigen::Ref<const Eigen::VectorXd>& q,
                                         const Eigen::Ref<const Eigen::VectorXd>& u) {
  internal::check_dynamics_data(model, data, "nonlinear_effects");
  check_configuration(model, q, "q");
  check_vector("u", u, model.nv);
  internal::rnea_passes(model, data, q.data(), u.data(), nullptr, true, nullptr, data.nle);
  return data.nle;
}

const Eigen::VectorXd& generalized_gravity(const Model& model, Data& data,
                                           const Eigen::Ref<const Eigen::VectorXd>& q) {
  internal::check_dynamics_data(model, data, "generalized_gravity");
  check_configuration(model, q, "q");
  internal::rnea_passes(model, data, q.data(), nullptr, nullptr, true, nullptr, data.g);
  return data.g;
}

const Eigen::VectorXd& coriolis_centrifugal(const Model& model, Data& data,
                                            const Eigen::Ref<const Eigen::VectorXd>& q,
                                            const Eigen::Ref<const Eigen::VectorXd>& u) {
  internal::check_dynamics_data(model, data, "coriolis_centrifugal");
  check_configuration(model, q, "q");
  check_vector("u", u, model.nv);
  internal::rnea_passes(model, data, q.data(), u.data(), nullptr, false, nullptr, data.b);
  return data.b;
}

}  // namespace rodyn
