// 07: a simulation loop written by hand: the double pendulum regulated to a set-point q* by
// PD + gravity compensation,
//   τ = K_p (q* − q) + K_d (0 − u) + g(q),
// integrated by RK4 at dt = 1 ms for 2 s with sim.step(), printing the joint error ‖q* − q‖
// (from the controller's diagnostics) and the energy E = T + U_g every 0.25 s.
//   ./example_07_simulation_loop
// Exit status 1 when the run stopped early or the final error is not below 1e-3 rad.
#include <cstdio>
#include <string>
#include <vector>

#include <rodyn/control/joint_impedance.hpp>
#include <rodyn/core/error.hpp>
#include <rodyn/model/urdf.hpp>
#include <rodyn/sim/simulator.hpp>

int main() {
  using namespace rodyn;
  try {
    // two links on parallel x axes; q = 0 is upright (inverted), so g(q) does real work
    const Model model = load_urdf(std::string(RODYN_SHARED_MODELS_DIR) + "/double_pendulum.urdf");
    const Eigen::Vector2d q0(0.8, -0.5), q_star(-0.4, 0.9);  // rad

    // Gains for M_kk ≈ 0.014 and 0.0046 kg·m²: ω_n = √(K_p/M_kk) ≈ 12 and 21 rad/s, damping
    // ratio ζ = (K_d + d)/(2√(K_p M_kk)) ≈ 0.7 and 1.3 with the URDF's d = 0.05 N·m·s/rad.
    PdGravityController controller(model, JointImpedanceGains::uniform(model.nv, 2.0, 0.2));
    controller.reference().set_point(q_star);

    SimulationOptions options;
    options.dt = 1e-3;
    options.duration = 2.0;
    options.integrator = IntegratorType::RK4;  // joint damping from the URDF stays on
    Simulator sim(model, controller, {}, options);
    sim.reset(q0, Eigen::Vector2d::Zero());

    // The diagnostics are declared once (names) and read as values into a fixed-size vector.
    const std::vector<std::string> names = diagnostic_names(controller);
    int i_error = -1;
    for (int i = 0; i < static_cast<int>(names.size()); ++i)
      if (names[i] == "joint_error_norm") i_error = i;
    Eigen::VectorXd diagnostics(names.size());

    // step() evaluates the controller at the state before it integrates (zero-order hold), so
    // after a step the diagnostics are one step old: re-evaluate at the state being printed
    // (PD + g has no memory, so this does not change the run).
    auto report = [&]() {
      controller.compute(RobotState{sim.t(), sim.q(), sim.u()});
      controller.diagnostic_values(diagnostics);
      std::printf("%5.2f  %12.3e  %10.6f  %10.6f\n", sim.t(), diagnostics[i_error], sim.energy(),
                  sim.work());
      return diagnostics[i_error];
    };
    std::printf("%5s  %12s  %10s  %10s\n", "t [s]", "|q*-q| [rad]", "E [J]", "W_act [J]");
    const long n_steps = 2000, print_every = 250;  // 2 s at 1 ms, a line every 0.25 s
    double error = report();
    for (long k = 1; k <= n_steps; ++k) {
      if (sim.step() != RunStatus::Running) break;  // Diverged/Failed: the result says why
      if (k % print_every == 0) error = report();
    }

    // run() marks a finished run Completed; a hand-written loop ends with the status still
    // Running when no step failed, so completion is "Running after all n_steps steps".
    const SimulationResult& r = sim.result();
    const bool completed = r.status == RunStatus::Running && sim.steps() == n_steps;
    std::printf("result: %s after %ld of %ld steps, t = %.3f s%s%s\n", to_string(r.status),
                sim.steps(), n_steps, sim.t(), r.message.empty() ? "" : ": ", r.message.c_str());
    // Threshold 1e-3 rad: the linearized closed loop M(q*) ë + (K_d + d) ė + K_p e = 0 decays
    // as e^(−σt) with σ = 7.6 s⁻¹ for its slowest mode, so ‖e(2 s)‖ ~ 1.8 e^(−15) ≈ 5e-7 rad,
    // while a missing g(q) would leave the offset K_p⁻¹ g(q*) ≈ 0.08 rad.
    const bool converged = error < 1e-3;
    std::printf("final joint error %.3e rad: %s\n", error,
                converged ? "converged" : "NOT below 1e-3 rad");
    return completed && converged ? 0 : 1;
  } catch (const Error& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
