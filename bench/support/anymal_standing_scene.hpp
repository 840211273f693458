#pragma once
// The ANYmal standing scene the contact benchmarks share (bench/contact_bench.cpp and the
// MuJoCo side by side in bench/peers/contact_peers_bench.cpp): anymal.urdf on a free-flyer,
// spheres of radius 0.031 m (the URDF's foot collision sphere) centred at LF/LH/RF/RH_FOOT on
// the plane z = 0 with μ = 0.8, rigid contacts with exact Coulomb friction, dt = 1 ms, the
// posture q_j = {0, 0.4, −0.8, 0, −0.4, 0.8, …} held by τ_j = 80 (q0_j − q_j) − 2 u_j (zero on
// the base), the feet just touching, then settled for 1 s.

#include <algorithm>
#include <string>

#include <Eigen/Core>

#include "rodyn/model/configuration.hpp"
#include "rodyn/model/urdf.hpp"
#include "rodyn/sim/time_stepping.hpp"

namespace rodyn {
namespace bench {

inline constexpr double kStandKp = 80.0, kStandKd = 2.0, kStandMu = 0.8;
inline constexpr double kStandFootRadius = 0.031, kStandDt = 1e-3;
inline constexpr double kStandPosture[12] = {0, 0.4, -0.8, 0, -0.4, 0.8,
                                             0, 0.4, -0.8, 0, -0.4, 0.8};

struct AnymalStanding {
  Model model;
  RigidContactStepper stepper;
  Eigen::VectorXd q0, q, u, tau;
  Eigen::VectorXd q_settled, u_settled;

  static Environment environment() {
    Environment env;
    ContactPlane ground;
    ground.mu = kStandMu;
    env.planes.push_back(ground);
    for (const char* f : {"LF_FOOT", "LH_FOOT", "RF_FOOT", "RH_FOOT"}) {
      ContactSphere c;
      c.frame = f;
      c.radius = kStandFootRadius;
      env.spheres.push_back(c);
    }
    return env;
  }

  explicit AnymalStanding(const std::string& models_dir)
      : model(load_urdf(models_dir + "/anymal.urdf", RootJoint::FreeFlyer)),
        stepper(model, environment()),
        q0(neutral(model)),
        u(Eigen::VectorXd::Zero(model.nv)),
        tau(Eigen::VectorXd::Zero(model.nv)) {
    for (int k = 0; k < 12; ++k) q0[7 + k] = kStandPosture[k];
    stepper.observe(q0);
    double lowest = 1e9;
    for (const RigidContactPair& c : stepper.pairs()) lowest = std::min(lowest, c.gap);
    q0[2] -= lowest;  // feet on the ground
    q = q0;
    for (int k = 0; k < 1000; ++k) step();
    q_settled = q;
    u_settled = u;
  }

  /// One step: the PD from the state, then RigidContactStepper::step.
  bool step() {
    for (int j = 6; j < model.nv; ++j) tau[j] = kStandKp * (q0[j + 1] - q[j + 1]) - kStandKd * u[j];
    return stepper.step(q, u, tau, kStandDt);
  }

  void reset() {
    q = q_settled;
    u = u_settled;
  }
};

}  // namespace bench
}  // namespace rodyn
