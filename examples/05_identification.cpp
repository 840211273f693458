// 05 — Inertial-parameter identification on the UR5.
//
// Simulates measured joint torques τ = rnea(q, u, u̇) (+ sensor noise) along random
// exciting states, stacks the regressors Y(q, u, u̇) (τ = Y θ, 10 parameters per body),
// finds the base (identifiable) parameter combinations by QR with column pivoting, fits
// them by least squares and predicts the torques of held-out states.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "rodyn/dynamics/identification.hpp"
#include "rodyn/dynamics/regressor.hpp"
#include "rodyn/dynamics/rnea.hpp"
#include "rodyn/model/configuration.hpp"
#include "rodyn/model/urdf.hpp"

int main() {
  using namespace rodyn;
  const Model model =
      load_urdf(std::string(RODYN_SHARED_MODELS_DIR) + "/ur5_robot.urdf", RootJoint::Fixed);
  Data data(model);
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::normal_distribution<double> sensor_noise(0.0, 0.01);  // 0.01 N·m torque noise

  auto sample = [&](bool noisy, std::vector<Eigen::MatrixXd>& Y, std::vector<Eigen::VectorXd>& tau,
                    std::vector<Eigen::VectorXd>& tau_true) {
    const Eigen::VectorXd q = random_configuration(model, rng);
    const Eigen::VectorXd u =
        Eigen::VectorXd::NullaryExpr(model.nv, [&] { return 2.0 * uniform(rng); });
    const Eigen::VectorXd du =
        Eigen::VectorXd::NullaryExpr(model.nv, [&] { return 5.0 * uniform(rng); });
    Y.push_back(joint_torque_regressor(model, data, q, u, du));
    tau_true.push_back(rnea(model, data, q, u, du));
    tau.push_back(tau_true.back());
    if (noisy)
      for (Eigen::Index i = 0; i < tau.back().size(); ++i) tau.back()[i] += sensor_noise(rng);
  };

  std::vector<Eigen::MatrixXd> Y_train, Y_test;
  std::vector<Eigen::VectorXd> tau_train, tau_test, truth_train, truth_test;
  for (int k = 0; k < 300; ++k) sample(true, Y_train, tau_train, truth_train);
  for (int k = 0; k < 50; ++k) sample(false, Y_test, tau_test, truth_test);

  const IdentificationResult id = identify_base_parameters(Y_train, tau_train);
  std::printf("model %s: %d joints, %d standard inertial parameters\n", model.name.c_str(),
              model.nv, id.num_parameters);
  std::printf("base parameters: %d (rank of the stacked %zu x %d regressor)\n", id.rank,
              Y_train.size() * static_cast<std::size_t>(model.nv), id.num_parameters);
  std::printf("condition number of the base regressor: %.3g\n", id.condition_number);
  std::printf("fit residual: rms %.3e N·m (sensor noise sigma 1.0e-02 N·m)\n", id.residual_rms);

  const Eigen::VectorXd theta_B_true = id.base_map * inertial_parameters(model);
  std::printf("relative error of the base parameters: %.3e\n",
              (id.theta_base - theta_B_true).norm() / theta_B_true.norm());

  double se = 0.0, max_tau = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < Y_test.size(); ++k) {
    se += (id.predict(Y_test[k]) - truth_test[k]).squaredNorm();
    max_tau = std::max(max_tau, truth_test[k].cwiseAbs().maxCoeff());
    n += model.nv;
  }
  std::printf("held-out torque prediction error: rms %.3e N·m (max |tau| %.1f N·m)\n",
              std::sqrt(se / n), max_tau);

  // the five largest base parameters (each named after the standard parameter whose column
  // it keeps; the others are merged into it by the base map)
  std::vector<int> order(id.rank);
  for (int j = 0; j < id.rank; ++j) order[j] = j;
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return std::abs(theta_B_true[a]) > std::abs(theta_B_true[b]); });
  std::printf("largest base parameters (body, standard parameter they are named after):\n");
  const char* names[10] = {"m", "mcx", "mcy", "mcz", "Ixx", "Ixy", "Iyy", "Ixz", "Iyz", "Izz"};
  for (int o = 0; o < std::min(5, id.rank); ++o) {
    const int j = order[o];
    const int c = id.base_columns[j];
    std::printf("  %-22s %-4s = %10.5f (true %10.5f)\n", model.body_name[1 + c / 10].c_str(),
                names[c % 10], id.theta_base[j], theta_B_true[j]);
  }
  return 0;
}
