#include "support/closed_loop.hpp"

#include <cstdio>

#include "rodyn/dynamics/aba.hpp"
#include "rodyn/model/urdf.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace test {

const Model& panda() {
  static const Model m = load_urdf(shared_model_path("panda"), RootJoint::Fixed);
  return m;
}

Eigen::VectorXd panda_home() {
  Eigen::VectorXd q(9);
  q << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02, 0.02;
  return q;
}

ClosedLoop::ClosedLoop(const Model& m, Controller& c) : m_(m), d_(m), c_(c) {}

Eigen::VectorXd ClosedLoop::accel(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& u) {
  x_.t = t;
  x_.q = q;
  x_.u = u;
  return aba(m_, d_, q, u, c_.compute(x_));
}

void ClosedLoop::step(double& t, Eigen::VectorXd& q, Eigen::VectorXd& u, double h) {
  const Eigen::VectorXd k1q = u, k1u = accel(t, q, u);
  const Eigen::VectorXd k2q = u + 0.5 * h * k1u;
  const Eigen::VectorXd k2u = accel(t + 0.5 * h, q + 0.5 * h * k1q, k2q);
  const Eigen::VectorXd k3q = u + 0.5 * h * k2u;
  const Eigen::VectorXd k3u = accel(t + 0.5 * h, q + 0.5 * h * k2q, k3q);
  const Eigen::VectorXd k4q = u + h * k3u;
  const Eigen::VectorXd k4u = accel(t + h, q + h * k3q, k4q);
  q += h / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
  u += h / 6.0 * (k1u + 2.0 * k2u + 2.0 * k3u + k4u);
  t += h;
}

}  // namespace test
}  // namespace rodyn
