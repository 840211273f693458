// The controller types a scenario can name. Controllers of the control module
// (include/rodyn/control/*.hpp) are registered here, next to the built-in ones, so that a
// static link keeps them (no self-registering static objects).

#include "rodyn/dynamics/nonlinear_effects.hpp"
#include "rodyn/model/data.hpp"
#include "rodyn/sim/controller_registry.hpp"
#include "sim/internal/standard_controllers.hpp"

namespace rodyn {
namespace internal {

namespace {

// τ = 0 (free motion; passive runs).
class ZeroTorque final : public Controller {
 public:
  explicit ZeroTorque(const Model& model) : tau_(Eigen::VectorXd::Zero(model.nv)) {}
  const Eigen::VectorXd& compute(const RobotState&) override { return tau_; }
  std::string name() const override { return "none"; }

 private:
  Eigen::VectorXd tau_;
};

// τ = g(q): holds a fixed-base robot still wherever it is; free-flyer rows zero.
class GravityCompensation final : public Controller {
 public:
  explicit GravityCompensation(const Model& model)
      : model_(model), data_(model), tau_(Eigen::VectorXd::Zero(model.nv)) {}
  const Eigen::VectorXd& compute(const RobotState& x) override {
    tau_ = generalized_gravity(model_, data_, x.q);
    if (model_.floating_base) tau_.segment<6>(model_.idx_v[1]).setZero();
    return tau_;
  }
  std::string name() const override { return "gravity_compensation"; }

 private:
  Model model_;  // a copy: the controller may outlive the caller's model
  Data data_;
  Eigen::VectorXd tau_;
};

}  // namespace

void register_standard_controllers() {
  register_controller_type(
      "none",
      [](const Model& model, const ConfigNode& c, const ConfigNode&) {
        c.check_keys({"type"});
        return std::unique_ptr<Controller>(new ZeroTorque(model));
      },
      "zero torque: tau = 0");
  register_controller_type(
      "gravity_compensation",
      [](const Model& model, const ConfigNode& c, const ConfigNode&) {
        c.check_keys({"type"});
        return std::unique_ptr<Controller>(new GravityCompensation(model));
      },
      "tau = g(q) (model gravity)");
}

}  // namespace internal
}  // namespace rodyn
