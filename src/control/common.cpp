#include "control/internal/common.hpp"

#include <cmath>
#include <string>

#include "rodyn/core/check.hpp"
#include "rodyn/core/error.hpp"

namespace rodyn {
namespace internal {

void require_fixed_base(const Model& model, const char* controller) {
  bool ok = model.nq == model.nv;
  for (std::size_t i = 1; i < model.joint_type.size() && ok; ++i)
    if (model.joint_type[i] == JointType::FreeFlyer) ok = false;
  if (!ok)
    throw ModelError(std::string(controller) + ": needs a fixed-base model with nq = nv, model '" +
                     model.name + "' has nq = " + std::to_string(model.nq) +
                     ", nv = " + std::to_string(model.nv));
}

void check_gain(const char* what, const Eigen::Ref<const Eigen::VectorXd>& g, Eigen::Index n) {
  check_vector(what, g, n);
  for (Eigen::Index i = 0; i < g.size(); ++i)
    if (g[i] < 0.0)
      throw DomainError(std::string(what) + ": negative gain at index " + std::to_string(i));
}

void check_state(const Model& model, const RobotState& x) {
  check_vector("x.q", x.q, model.nq);
  check_vector("x.u", x.u, model.nv);
  if (!std::isfinite(x.t)) throw DomainError("x.t: non-finite time");
}

}  // namespace internal
}  // namespace rodyn
