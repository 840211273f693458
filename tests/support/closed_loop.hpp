#pragma once
// Shared pieces of the closed-loop controller tests: the panda model and home posture, a
// classical RK4 loop with the controller evaluated at every stage, and number formatting
// for test properties (measured figures are recorded with RecordProperty, never printed).

#include <string>

#include "rodyn/control/controller.hpp"
#include "rodyn/model/data.hpp"

namespace rodyn {
namespace test {

/// The shared panda URDF, fixed base (loaded once).
const Model& panda();
/// A comfortable panda posture (9 coordinates, fingers open 2 cm).
Eigen::VectorXd panda_home();

/// u̇ = ABA(q, u, τ(t, q, u)) integrated by classical RK4 (vector-space update of q: fixed base).
class ClosedLoop {
 public:
  ClosedLoop(const Model& m, Controller& c);
  Eigen::VectorXd accel(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& u);
  void step(double& t, Eigen::VectorXd& q, Eigen::VectorXd& u, double h);

 private:
  const Model& m_;
  Data d_;
  Controller& c_;
  RobotState x_;
};

}  // namespace test
}  // namespace rodyn
